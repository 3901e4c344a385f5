/* Ray-mesh test plugins (ABI version 3, include/polyaudit/plugin.h):
 *  - exact-nearest, exact-nearest-f32: exact controls in GMP rationals with
 *    the spawn signature, the nearest face hit at t > 0 (the default range)
 *    other than the spawn face, closed triangles, the lowest face of a tie:
 *    every finding on them would be a false report;
 *  - planted-last-hit: exact per face, but the last face hit wins, as the
 *    bug reports have it: wrong-face;
 *  - planted-not-told: exact, but with the plain signature: a secondary ray
 *    whose rounded origin lies behind the face it leaves hits it (self-hit);
 *  - planted-epsilon: exact, plain, hits at t > 0.001 only (declared): a
 *    face beyond the origin closer than that is lost (skipped-surface).
 * Per face, Moller-Trumbore's solution in rationals: o + t d = a + u e1 + v e2. */
#include <gmp.h>
#include <polyaudit/plugin.h>

typedef struct {
  mpq_t x, y, z;
} Q3;

static void q3_init(Q3* p) { mpq_inits(p->x, p->y, p->z, NULL); }
static void q3_clear(Q3* p) { mpq_clears(p->x, p->y, p->z, NULL); }
static void q3_set(Q3* p, const double* v) { mpq_set_d(p->x, v[0]), mpq_set_d(p->y, v[1]), mpq_set_d(p->z, v[2]); }
static void q3_sub(Q3* r, const Q3* a, const Q3* b) {
  mpq_sub(r->x, a->x, b->x), mpq_sub(r->y, a->y, b->y), mpq_sub(r->z, a->z, b->z);
}
static void q3_cross(Q3* r, const Q3* a, const Q3* b, mpq_t tmp) {
  mpq_mul(r->x, a->y, b->z), mpq_mul(tmp, a->z, b->y), mpq_sub(r->x, r->x, tmp);
  mpq_mul(r->y, a->z, b->x), mpq_mul(tmp, a->x, b->z), mpq_sub(r->y, r->y, tmp);
  mpq_mul(r->z, a->x, b->y), mpq_mul(tmp, a->y, b->x), mpq_sub(r->z, r->z, tmp);
}
static void q3_dot(mpq_t r, const Q3* a, const Q3* b, mpq_t tmp) {
  mpq_mul(r, a->x, b->x), mpq_mul(tmp, a->y, b->y), mpq_add(r, r, tmp), mpq_mul(tmp, a->z, b->z), mpq_add(r, r, tmp);
}

/* Face f's hit at t > 0 into t (1), or 0. */
static int face_hit(const double* xyz, const unsigned* tri, const double* o, const double* d, mpq_t t) {
  Q3 a, b, c, qo, qd, e1, e2, s, p, q;
  Q3* all[] = {&a, &b, &c, &qo, &qd, &e1, &e2, &s, &p, &q};
  for (int k = 0; k < 10; ++k) q3_init(all[k]);
  mpq_t det, u, v, tmp;
  mpq_inits(det, u, v, tmp, NULL);
  q3_set(&a, &xyz[3 * tri[0]]), q3_set(&b, &xyz[3 * tri[1]]), q3_set(&c, &xyz[3 * tri[2]]);
  q3_set(&qo, o), q3_set(&qd, d);
  q3_sub(&e1, &b, &a), q3_sub(&e2, &c, &a), q3_sub(&s, &qo, &a);
  q3_cross(&p, &qd, &e2, tmp);
  q3_dot(det, &e1, &p, tmp);
  int hit = 0;
  if (mpq_sgn(det) != 0) { /* a face the ray runs in the plane of is never hit here (any answer is accepted) */
    q3_dot(u, &s, &p, tmp), mpq_div(u, u, det);
    q3_cross(&q, &s, &e1, tmp);
    q3_dot(v, &qd, &q, tmp), mpq_div(v, v, det);
    q3_dot(t, &e2, &q, tmp), mpq_div(t, t, det);
    mpq_add(tmp, u, v);
    hit = mpq_sgn(u) >= 0 && mpq_sgn(v) >= 0 && mpq_cmp_ui(tmp, 1, 1) <= 0 && mpq_sgn(t) > 0;
  }
  mpq_clears(det, u, v, tmp, NULL);
  for (int k = 0; k < 10; ++k) q3_clear(all[k]);
  return hit;
}

/* The nearest (or, planted, the last) face hit past t_min, face `skip` passed over: its t and index. */
static int mesh_hit(const double* xyz, const unsigned* tri, size_t m, const double* o, const double* d, int last,
                    long skip, double t_min, double* t, unsigned* face) {
  mpq_t best, ft, min;
  mpq_inits(best, ft, min, NULL);
  mpq_set_d(min, t_min);
  int found = 0;
  for (size_t f = 0; f < m; ++f) {
    if ((long)f == skip || !face_hit(xyz, &tri[3 * f], o, d, ft) || mpq_cmp(ft, min) <= 0) continue;
    if (!found || last || mpq_cmp(ft, best) < 0) mpq_set(best, ft), *face = (unsigned)f, found = 1;
  }
  if (found) *t = mpq_get_d(best);
  mpq_clears(best, ft, min, NULL);
  return found;
}

int exact_nearest(const double* xyz, size_t n, const unsigned* tri, size_t m, const double o[3], const double d[3],
                  long spawn_face, double* t, unsigned* face) {
  (void)n;
  return mesh_hit(xyz, tri, m, o, d, 0, spawn_face, 0, t, face);
}

int planted_last_hit(const double* xyz, size_t n, const unsigned* tri, size_t m, const double o[3], const double d[3],
                     long spawn_face, double* t, unsigned* face) {
  (void)n;
  return mesh_hit(xyz, tri, m, o, d, 1, spawn_face, 0, t, face);
}

int planted_not_told(const double* xyz, size_t n, const unsigned* tri, size_t m, const double o[3], const double d[3],
                     double* t, unsigned* face) {
  (void)n;
  return mesh_hit(xyz, tri, m, o, d, 0, -1, 0, t, face);
}

int planted_epsilon(const double* xyz, size_t n, const unsigned* tri, size_t m, const double o[3], const double d[3],
                    double* t, unsigned* face) {
  (void)n;
  return mesh_hit(xyz, tri, m, o, d, 0, -1, 0.001, t, face);
}

int exact_nearest_f32(const float* xyz, size_t n, const unsigned* tri, size_t m, const float o[3], const float d[3],
                      long spawn_face, float* t, unsigned* face) {
  static double v[3 * 4096 * 4];
  if (n > 4096 * 4) return POLYAUDIT_REFUSED;
  for (size_t k = 0; k < 3 * n; ++k) v[k] = xyz[k];
  const double od[3] = {o[0], o[1], o[2]}, dd[3] = {d[0], d[1], d[2]};
  double td = 0;
  const int r = mesh_hit(v, tri, m, od, dd, 0, spawn_face, 0, &td, face);
  if (r) *t = (float)td;
  return r;
}

/* A ray-triangle function without a descriptor (the contract's checks name it with --test). */
int undescribed_triangle(const double* xyz, size_t n, const double o[3], const double d[3], double* t) {
  (void)xyz, (void)n, (void)o, (void)d, (void)t;
  return 0;
}

const struct polyaudit_info polyaudit_plugins[] = {
    {.abi_version = POLYAUDIT_ABI_VERSION,
     .name = "exact-nearest",
     .fn = (polyaudit_any_fn)exact_nearest,
     .kind = "ray-mesh",
     .spawn_face = 1},
    {.abi_version = POLYAUDIT_ABI_VERSION,
     .name = "exact-nearest-f32",
     .fn = (polyaudit_any_fn)exact_nearest_f32,
     .kind = "ray-mesh",
     .scalar = "float",
     .spawn_face = 1},
    {.abi_version = POLYAUDIT_ABI_VERSION,
     .name = "planted-last-hit",
     .fn = (polyaudit_any_fn)planted_last_hit,
     .kind = "ray-mesh",
     .spawn_face = 1},
    {.abi_version = POLYAUDIT_ABI_VERSION,
     .name = "planted-not-told",
     .fn = (polyaudit_any_fn)planted_not_told,
     .kind = "ray-mesh"},
    {.abi_version = POLYAUDIT_ABI_VERSION,
     .name = "planted-epsilon",
     .fn = (polyaudit_any_fn)planted_epsilon,
     .kind = "ray-mesh",
     .t_min = 0.001},
    {0},
};
