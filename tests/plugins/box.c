/* Ray-box test plugins, built as a plugin of ABI version 2 was (its
 * descriptors of that version's layout, without spawn_face): a version 2
 * table must still load (include/polyaudit/plugin.h):
 *  - exact-box, exact-box-f32: exact controls in GMP rationals under
 *    reports-boundary (a touch answered 2): every finding on them would be
 *    a false report;
 *  - exact-box-open: the same under policy open (a touch answered miss);
 *  - always-hit: a conservative test at its most wasteful, every ray a hit on
 *    [t_min, t_max]: no finding, every exact miss a false hit (a cost);
 *  - planted-negative-zero: exact, but a -0 direction component makes it miss
 *    (the slab order taken from d >= 0): its buckets must name signed-zero;
 *  - planted-shrunk: exact, but its exit t is the exact one less 1 %: a
 *    conservative test that shrinks the interval has t-errors.
 * The exact answer: the slab method in rationals (the truth's definition,
 * src/oracle/box_truth.h). */
#include <gmp.h>
#include <math.h>
#include <polyaudit/plugin.h>

/* The ray's meeting with the closed box within [t_min, t_max], exactly:
 * 0 miss, 1 hit, 2 touch; the entry and exit t rounded to doubles. */
static int exact_box(const double* box, const double* o, const double* d, double t_min, double t_max, double* t) {
  mpq_t enter, leave, near, far, x;
  mpq_inits(enter, leave, near, far, x, NULL);
  mpq_set_d(enter, t_min);
  int bounded = isfinite(t_max), met = 1, in_plane = 0, flat = 0;
  if (bounded) mpq_set_d(leave, t_max);
  for (int a = 0; a < 3 && met; ++a) {
    const double lo = box[a], hi = box[a + 3];
    flat |= lo == hi;
    if (d[a] == 0) {
      met = lo <= o[a] && o[a] <= hi;
      in_plane |= o[a] == lo || o[a] == hi;
      continue;
    }
    mpq_set_d(near, lo), mpq_set_d(x, o[a]), mpq_sub(near, near, x), mpq_set_d(x, d[a]), mpq_div(near, near, x);
    mpq_set_d(far, hi), mpq_set_d(x, o[a]), mpq_sub(far, far, x), mpq_set_d(x, d[a]), mpq_div(far, far, x);
    if (d[a] < 0) mpq_swap(near, far);
    if (mpq_cmp(near, enter) > 0) mpq_set(enter, near);
    if (!bounded || mpq_cmp(far, leave) < 0) mpq_set(leave, far), bounded = 1;
  }
  int answer = 0;
  if (met && mpq_cmp(enter, leave) <= 0) {
    t[0] = mpq_get_d(enter), t[1] = mpq_get_d(leave); /* truncation: within an ulp */
    answer = mpq_cmp(enter, leave) == 0 || in_plane || flat ? 2 : 1;
  }
  mpq_clears(enter, leave, near, far, x, NULL);
  return answer;
}

int exact_box_double(const double box[6], const double origin[3], const double dir[3], double t_min, double t_max,
                     double t[2]) {
  return exact_box(box, origin, dir, t_min, t_max, t);
}

int exact_box_float(const float box[6], const float origin[3], const float dir[3], float t_min, float t_max,
                    float t[2]) {
  double b[6], o[3], d[3], td[2];
  for (int k = 0; k < 6; ++k) b[k] = box[k];
  for (int k = 0; k < 3; ++k) o[k] = origin[k], d[k] = dir[k];
  const int r = exact_box(b, o, d, t_min, t_max, td);
  if (r) t[0] = (float)td[0], t[1] = (float)td[1];
  return r;
}

int exact_box_open(const double box[6], const double origin[3], const double dir[3], double t_min, double t_max,
                   double t[2]) {
  const int r = exact_box(box, origin, dir, t_min, t_max, t);
  return r == 2 ? 0 : r;
}

int always_hit(const double box[6], const double origin[3], const double dir[3], double t_min, double t_max,
               double t[2]) {
  (void)box, (void)origin, (void)dir;
  t[0] = t_min, t[1] = t_max;
  return 1;
}

int planted_negative_zero(const double box[6], const double origin[3], const double dir[3], double t_min, double t_max,
                          double t[2]) {
  for (int a = 0; a < 3; ++a)
    if (dir[a] == 0 && signbit(dir[a])) return 0;
  return exact_box(box, origin, dir, t_min, t_max, t);
}

int planted_shrunk(const double box[6], const double origin[3], const double dir[3], double t_min, double t_max,
                   double t[2]) {
  const int r = exact_box(box, origin, dir, t_min, t_max, t);
  if (r) t[1] = t[0] + 0.99 * (t[1] - t[0]);
  return r;
}

/* struct polyaudit_info as ABI version 2 had it: its fields up to domain. */
struct polyaudit_info_v2 {
  int abi_version;
  const char* name;
  polyaudit_any_fn fn;
  const char *kind, *scalar, *policy, *fill_rule;
  double t_min;
  int t_min_inclusive;
  double t_max;
  const char* domain;
};

const struct polyaudit_info_v2 polyaudit_plugins[] = {
    {.abi_version = 2,
     .name = "exact-box",
     .fn = (polyaudit_any_fn)exact_box_double,
     .kind = "ray-box",
     .policy = "reports-boundary"},
    {.abi_version = 2,
     .name = "exact-box-f32",
     .fn = (polyaudit_any_fn)exact_box_float,
     .kind = "ray-box",
     .scalar = "float",
     .policy = "reports-boundary"},
    {.abi_version = 2,
     .name = "exact-box-open",
     .fn = (polyaudit_any_fn)exact_box_open,
     .kind = "ray-box",
     .policy = "open"},
    {.abi_version = 2,
     .name = "always-hit",
     .fn = (polyaudit_any_fn)always_hit,
     .kind = "ray-box",
     .policy = "conservative"},
    {.abi_version = 2,
     .name = "planted-negative-zero",
     .fn = (polyaudit_any_fn)planted_negative_zero,
     .kind = "ray-box",
     .policy = "closed"},
    {.abi_version = 2,
     .name = "planted-shrunk",
     .fn = (polyaudit_any_fn)planted_shrunk,
     .kind = "ray-box",
     .policy = "conservative"},
    {0},
};
