/* Exact controls (GMP rationals): correct answers under their declared
 * conventions, so that every finding polyaudit reports on them is a false
 * report. Variants are slow on some calls, or have a deliberate bug that a
 * trivial case shows. ABI version 2 (include/polyaudit/plugin.h). */
#include <gmp.h>
#include <math.h>
#include <polyaudit/plugin.h>
#include <time.h>

/* The exact vector (x, y, z) of three rationals. */
typedef struct {
  mpq_t v[3];
} vec;

static void vec_init(vec* a) {
  for (int k = 0; k < 3; ++k) mpq_init(a->v[k]);
}
static void vec_clear(vec* a) {
  for (int k = 0; k < 3; ++k) mpq_clear(a->v[k]);
}
static void vec_set(vec* a, const double* p) {
  for (int k = 0; k < 3; ++k) mpq_set_d(a->v[k], p[k]);
}
static void vec_sub(vec* out, const vec* a, const vec* b) {
  for (int k = 0; k < 3; ++k) mpq_sub(out->v[k], a->v[k], b->v[k]);
}
static void vec_cross(vec* out, const vec* a, const vec* b) {
  mpq_t p, q;
  mpq_inits(p, q, NULL);
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    mpq_mul(p, a->v[i], b->v[j]);
    mpq_mul(q, a->v[j], b->v[i]);
    mpq_sub(out->v[k], p, q);
  }
  mpq_clears(p, q, NULL);
}
static void vec_dot(mpq_t out, const vec* a, const vec* b) {
  mpq_t p;
  mpq_init(p);
  mpq_set_ui(out, 0, 1);
  for (int k = 0; k < 3; ++k) {
    mpq_mul(p, a->v[k], b->v[k]);
    mpq_add(out, out, p);
  }
  mpq_clear(p);
}

/* Exact ray/triangle with t in (t_min, t_max] (t_min exclusive): 0 miss, 1
 * hit, 2 hit on an edge or vertex (reports-boundary). A ray parallel to the
 * plane, or a zero-area triangle, is a miss. *t is the exact t rounded. */
static int exact_ray(const double* v, const double* o, const double* d, double t_min, double t_max, mpq_t t) {
  vec a, b, c, org, dir, e1, e2, n, w, x;
  vec* all[] = {&a, &b, &c, &org, &dir, &e1, &e2, &n, &w, &x};
  for (int k = 0; k < 10; ++k) vec_init(all[k]);
  mpq_t den, num, s, bound;
  mpq_inits(den, num, s, bound, NULL);
  vec_set(&a, v), vec_set(&b, v + 3), vec_set(&c, v + 6), vec_set(&org, o), vec_set(&dir, d);
  vec_sub(&e1, &b, &a), vec_sub(&e2, &c, &a), vec_cross(&n, &e1, &e2);
  vec_dot(den, &n, &dir);
  int result = 0;
  if (mpq_sgn(den) == 0) goto done;
  vec_sub(&w, &a, &org);
  vec_dot(num, &n, &w);
  mpq_div(t, num, den);
  if (isfinite(t_min)) {
    mpq_set_d(bound, t_min);
    if (mpq_cmp(t, bound) <= 0) goto done;
  }
  if (isfinite(t_max)) {
    mpq_set_d(bound, t_max);
    if (mpq_cmp(t, bound) > 0) goto done;
  }
  /* the hit point p = o + t d, then the side of each edge, signed by n */
  vec p;
  vec_init(&p);
  for (int k = 0; k < 3; ++k) mpq_mul(p.v[k], t, dir.v[k]), mpq_add(p.v[k], p.v[k], org.v[k]);
  const vec* corner[] = {&a, &b, &c};
  int zero = 0, negative = 0;
  for (int k = 0; k < 3; ++k) {
    vec_sub(&e1, corner[(k + 1) % 3], corner[k]);
    vec_sub(&e2, &p, corner[k]);
    vec_cross(&x, &e1, &e2);
    vec_dot(s, &n, &x);
    zero += mpq_sgn(s) == 0;
    negative += mpq_sgn(s) < 0;
  }
  vec_clear(&p);
  result = negative ? 0 : zero ? 2 : 1;
done:
  for (int k = 0; k < 10; ++k) vec_clear(all[k]);
  mpq_clears(den, num, s, bound, NULL);
  return result;
}

static int exact_ray_in(const double* v, size_t n, const double o[3], const double d[3], double* t, double t_min,
                        double t_max) {
  if (n != 3) return 0;
  mpq_t exact;
  mpq_init(exact);
  const int r = exact_ray(v, o, d, t_min, t_max, exact);
  if (r) *t = mpq_get_d(exact);
  mpq_clear(exact);
  return r;
}

/* The float signature: float inputs are doubles exactly; t rounded to float. */
static int exact_ray_f32_in(const float* v, size_t n, const float o[3], const float d[3], float* t, double t_min,
                            double t_max) {
  if (n != 3) return 0;
  double vd[9], od[3], dd[3], td = 0;
  for (int k = 0; k < 9; ++k) vd[k] = v[k];
  for (int k = 0; k < 3; ++k) od[k] = o[k], dd[k] = d[k];
  const int r = exact_ray_in(vd, n, od, dd, &td, t_min, t_max);
  if (r) *t = (float)td;
  return r;
}

/* --- a ray tracer's epsilon: t in (1e-4, 4] -------------------------------- */
int exact_ray_eps(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  return exact_ray_in(v, n, o, d, t, 1e-4, 4);
}
int exact_ray_eps_f32(const float* v, size_t n, const float o[3], const float d[3], float* t) {
  return exact_ray_f32_in(v, n, o, d, t, 1e-4, 4);
}

/* --- a shadow ray or segment: t in (0, 1] ---------------------------------- */
int exact_segment(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  return exact_ray_in(v, n, o, d, t, 0, 1);
}

/* --- slow on one call in 16: sleeps 400 ms (run with --timeout-ms 100) ----- */
static void sometimes_sleep(void) {
  static unsigned calls;
  if (++calls % 16 == 0) {
    const struct timespec pause = {0, 400 * 1000 * 1000};
    nanosleep(&pause, NULL);
  }
}
int exact_ray_slow(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  sometimes_sleep();
  return exact_ray_in(v, n, o, d, t, 0, INFINITY);
}

/* Exact point in polygon (even-odd, reports-boundary): crossings of the
 * ray to +x counted half-open in y, with exact orientations. */
static int orientation(const double* a, const double* b, double qx, double qy) {
  mpq_t ax, ay, bx, by, l, r;
  mpq_inits(ax, ay, bx, by, l, r, NULL);
  mpq_set_d(ax, a[0]), mpq_set_d(ay, a[1]), mpq_set_d(bx, b[0]), mpq_set_d(by, b[1]);
  mpq_set_d(l, qx), mpq_sub(bx, bx, ax), mpq_sub(ax, l, ax); /* bx = b.x - a.x, ax = q.x - a.x */
  mpq_set_d(l, qy), mpq_sub(by, by, ay), mpq_sub(ay, l, ay); /* by = b.y - a.y, ay = q.y - a.y */
  mpq_mul(l, bx, ay), mpq_mul(r, by, ax), mpq_sub(l, l, r);
  const int s = mpq_sgn(l);
  mpq_clears(ax, ay, bx, by, l, r, NULL);
  return s;
}
static int exact_point_ring(const double* xy, size_t first, size_t last, double qx, double qy, int* crossings) {
  for (size_t i = first, j = last - 1; i < last; j = i++) {
    const double* a = xy + 2 * j;
    const double* b = xy + 2 * i;
    const int s = orientation(a, b, qx, qy);
    const int between = (a[0] <= qx || b[0] <= qx) && (a[0] >= qx || b[0] >= qx) && (a[1] <= qy || b[1] <= qy) &&
                        (a[1] >= qy || b[1] >= qy);
    if (s == 0 && between) return 1;
    if ((a[1] > qy) != (b[1] > qy) && (s > 0) == (b[1] > a[1])) *crossings ^= 1;
  }
  return 0;
}
int exact_point_slow(const double* xy, size_t n, double qx, double qy) {
  sometimes_sleep();
  int crossings = 0;
  if (exact_point_ring(xy, 0, n, qx, qy, &crossings)) return 2;
  return crossings;
}

/* Exact barycentric coordinates by Cramer's rule in rationals, rounded;
 * 1 ("degenerate") for a zero-area triangle. Slow on one call in 16. */
static void area2(mpq_t out, const double* a, const double* b, double px, double py) {
  const double p[2] = {px, py};
  mpq_t t;
  mpq_init(t);
  mpq_set_ui(out, 0, 1);
  const double* v[3] = {a, b, p};
  for (int k = 0; k < 3; ++k) { /* sum of x_k y_{k+1} - x_{k+1} y_k */
    mpq_t x, y;
    mpq_inits(x, y, NULL);
    mpq_set_d(x, v[k][0]), mpq_set_d(y, v[(k + 1) % 3][1]), mpq_mul(t, x, y), mpq_add(out, out, t);
    mpq_set_d(x, v[(k + 1) % 3][0]), mpq_set_d(y, v[k][1]), mpq_mul(t, x, y), mpq_sub(out, out, t);
    mpq_clears(x, y, NULL);
  }
  mpq_clear(t);
}
int exact_barycentric_slow(const double tri[6], double px, double py, double lambda[3]) {
  sometimes_sleep();
  mpq_t whole, part;
  mpq_inits(whole, part, NULL);
  area2(whole, tri, tri + 2, tri[4], tri[5]);
  int degenerate = mpq_sgn(whole) == 0;
  for (int k = 0; k < 3 && !degenerate; ++k) { /* lambda_k: the area with the point in place of vertex k */
    const double* b = tri + 2 * ((k + 1) % 3);
    const double* c = tri + 2 * ((k + 2) % 3);
    area2(part, b, c, px, py);
    mpq_div(part, part, whole);
    lambda[k] = mpq_get_d(part);
  }
  mpq_clears(whole, part, NULL);
  return degenerate;
}

/* --- a multipolygon bug: the outer ring only, holes ignored ---------------- */
int multipolygon_ignores_holes(const double* xy, const size_t* ring_start, size_t rings, double qx, double qy) {
  if (rings == 0) return 0;
  int crossings = 0;
  if (exact_point_ring(xy, ring_start[0], ring_start[1], qx, qy, &crossings)) return 2;
  return crossings;
}

/* --- refusals: a polygon with a repeated vertex is refused, as a GIS
 * library throws on a polygon it considers invalid ------------------------ */
int exact_point_refuses_repeats(const double* xy, size_t n, double qx, double qy) {
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (xy[2 * i] == xy[2 * j] && xy[2 * i + 1] == xy[2 * j + 1]) return POLYAUDIT_REFUSED;
  int crossings = 0;
  if (exact_point_ring(xy, 0, n, qx, qy, &crossings)) return 2;
  return crossings;
}

/* Exact even-odd over every ring of a multipolygon, reports-boundary. */
int exact_multipolygon(const double* xy, const size_t* ring_start, size_t rings, double qx, double qy) {
  int crossings = 0;
  for (size_t k = 0; k < rings; ++k)
    if (exact_point_ring(xy, ring_start[k], ring_start[k + 1], qx, qy, &crossings)) return 2;
  return crossings;
}

/* Exact, closed at t = 0 (t_min = 0 inclusive), but an exact t = 0 comes
 * back as 2^-1000: a rounding no ray tracer would call an error. */
int exact_ray_t0_tiny(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  if (n != 3) return 0;
  mpq_t exact;
  mpq_init(exact);
  const int r = exact_ray(v, o, d, -INFINITY, INFINITY, exact);
  const int zero = mpq_sgn(exact) == 0, below = mpq_sgn(exact) < 0;
  if (r) *t = zero ? 0x1p-1000 : mpq_get_d(exact);
  mpq_clear(exact);
  return below ? 0 : r;
}

/* --- a changed plugin: misses every ray (replay must report, not refuse) --- */
int always_misses(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  (void)v, (void)n, (void)o, (void)d, (void)t;
  return 0;
}

#define RAY_ENTRY(FN, NAME, SCALAR, TMIN, TMAX)                                                             \
  {                                                                                                         \
    .abi_version = POLYAUDIT_ABI_VERSION, .name = NAME, .fn = (polyaudit_any_fn)FN, .kind = "ray-triangle", \
    .scalar = SCALAR, .policy = "reports-boundary", .t_min = TMIN, .t_max = TMAX                            \
  }

const struct polyaudit_info polyaudit_plugins[] = {RAY_ENTRY(exact_ray_eps, "exact-ray-eps", "double", 1e-4, 4),
                                                   RAY_ENTRY(exact_ray_eps_f32, "exact-ray-eps-f32", "float", 1e-4, 4),
                                                   RAY_ENTRY(exact_segment, "exact-segment", "double", 0, 1),
                                                   RAY_ENTRY(exact_ray_slow, "exact-ray-slow", "double", 0, 0),
                                                   {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "exact-point-slow",
                                                    .fn = (polyaudit_any_fn)exact_point_slow,
                                                    .kind = "point-in-polygon",
                                                    .policy = "reports-boundary"},
                                                   {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "multipolygon-ignores-holes",
                                                    .fn = (polyaudit_any_fn)multipolygon_ignores_holes,
                                                    .kind = "point-in-multipolygon",
                                                    .policy = "reports-boundary"},
                                                   {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "exact-point-refuses-repeats",
                                                    .fn = (polyaudit_any_fn)exact_point_refuses_repeats,
                                                    .kind = "point-in-polygon",
                                                    .policy = "reports-boundary"},
                                                   {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "exact-multipolygon",
                                                    .fn = (polyaudit_any_fn)exact_multipolygon,
                                                    .kind = "point-in-multipolygon",
                                                    .policy = "reports-boundary"},
                                                   {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "exact-ray-t0-tiny",
                                                    .fn = (polyaudit_any_fn)exact_ray_t0_tiny,
                                                    .kind = "ray-triangle",
                                                    .policy = "reports-boundary",
                                                    .t_min_inclusive = 1},
                                                   {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "exact-barycentric-slow",
                                                    .fn = (polyaudit_any_fn)exact_barycentric_slow,
                                                    .kind = "barycentric"},
                                                   {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "always-misses",
                                                    .fn = (polyaudit_any_fn)always_misses,
                                                    .kind = "ray-triangle"},
                                                   {.name = NULL}};
