/* Point-in-polyhedron test plugins (ABI version 2, include/polyaudit/plugin.h):
 *  - exact-mesh, exact-mesh-f32: exact controls in GMP rationals, under
 *    reports-boundary and the nonzero rule: every finding on them would be a
 *    false report;
 *  - planted-mirrored: the exact answer, inverted on a mesh whose signed
 *    volume is negative (a sign convention flipped): its bucket must name
 *    the trait "clockwise";
 *  - exact-mesh-half-open: exact under half-open (the rule below, on the
 *    surface too): the partition check has nothing to report on it;
 *  - closed-declared-half-open: inside on the surface, declaring half-open:
 *    the partition check must show it;
 *  - alternates-on-surface: the exact answer off the surface; on it, under
 *    policy any (where every answer is allowed), inside and outside in turn
 *    from call to call, as a test that retries with a random ray does: only
 *    the determinism check (rewrite "repeat") can show it.
 * The exact answer: on the surface if the query lies in a closed face; else
 * the signed crossings along +x with the query's yz moved by (e, e^2). */
#include <gmp.h>
#include <polyaudit/plugin.h>

/* The sign of (v.y - u.y)(q.z - u.z) - (v.z - u.z)(q.y - u.y) in axes (i, j), exactly. */
static int orient2(const double* u, const double* v, const double* q, int i, int j) {
  mpq_t a, b, c, d;
  mpq_inits(a, b, c, d, NULL);
  mpq_set_d(a, v[i]), mpq_set_d(c, u[i]), mpq_sub(a, a, c); /* v.i - u.i */
  mpq_set_d(b, q[j]), mpq_set_d(c, u[j]), mpq_sub(b, b, c); /* q.j - u.j */
  mpq_mul(a, a, b);
  mpq_set_d(b, v[j]), mpq_set_d(c, u[j]), mpq_sub(b, b, c); /* v.j - u.j */
  mpq_set_d(d, q[i]), mpq_set_d(c, u[i]), mpq_sub(d, d, c); /* q.i - u.i */
  mpq_mul(b, b, d);
  mpq_sub(a, a, b);
  const int s = mpq_sgn(a);
  mpq_clears(a, b, c, d, NULL);
  return s;
}

/* The sign of det(b - a, c - a, q - a), exactly. */
static int orient3(const double* a, const double* b, const double* c, const double* q) {
  mpq_t m[3][3], t, u, det;
  mpq_inits(t, u, det, NULL);
  const double* p[3] = {b, c, q};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      mpq_init(m[r][k]), mpq_set_d(m[r][k], p[r][k]), mpq_set_d(t, a[k]), mpq_sub(m[r][k], m[r][k], t);
  mpq_set_ui(det, 0, 1);
  for (int k = 0; k < 3; ++k) { /* cofactor expansion along row 0 */
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    mpq_mul(t, m[1][i], m[2][j]);
    mpq_mul(u, m[1][j], m[2][i]);
    mpq_sub(t, t, u);
    mpq_mul(t, t, m[0][k]);
    mpq_add(det, det, t);
  }
  const int s = mpq_sgn(det);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) mpq_clear(m[r][k]);
  mpq_clears(t, u, det, NULL);
  return s;
}

/* q in the closed triangle (a, b, c) (any triangle: degenerate ones by their axis projections). */
static int on_triangle(const double* a, const double* b, const double* c, const double* q) {
  if (orient3(a, b, c, q) != 0) return 0;
  for (int axis = 0; axis < 3; ++axis) { /* a projection that keeps the triangle's area decides */
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    const int area = orient2(a, b, c, i, j);
    if (area == 0) continue;
    const int s0 = orient2(a, b, q, i, j), s1 = orient2(b, c, q, i, j), s2 = orient2(c, a, q, i, j);
    return s0 * area >= 0 && s1 * area >= 0 && s2 * area >= 0;
  }
  return 0; /* a collinear face: the meshes of these tests have none */
}

static int perturbed_side(const double* u, const double* v, const double* q) {
  const int o = orient2(u, v, q, 1, 2);
  if (o != 0) return o;
  if (v[2] != u[2]) return v[2] < u[2] ? 1 : -1;
  if (v[1] != u[1]) return v[1] > u[1] ? 1 : -1;
  return 0;
}

static int on_surface(const double* xyz, const unsigned* tri, size_t m, const double* q) {
  for (size_t f = 0; f < m; ++f)
    if (on_triangle(&xyz[3 * tri[3 * f]], &xyz[3 * tri[3 * f + 1]], &xyz[3 * tri[3 * f + 2]], q)) return 1;
  return 0;
}

/* The half-open rule: the winding number at q moved by (d, e, e^2), exactly. */
static long half_open_winding(const double* xyz, const unsigned* tri, size_t m, const double* q) {
  long w = 0;
  for (size_t f = 0; f < m; ++f) {
    const double *a = &xyz[3 * tri[3 * f]], *b = &xyz[3 * tri[3 * f + 1]], *c = &xyz[3 * tri[3 * f + 2]];
    const int s = perturbed_side(a, b, q);
    if (s == 0 || perturbed_side(b, c, q) != s || perturbed_side(c, a, q) != s) continue;
    const int offset = orient3(a, b, c, q);
    if (offset != 0 && (offset > 0) != (s > 0)) w += s;
  }
  return w;
}

static int exact_answer(const double* xyz, const unsigned* tri, size_t m, const double* q) {
  return on_surface(xyz, tri, m, q) ? 2 : half_open_winding(xyz, tri, m, q) != 0;
}

int exact_mesh_half_open(const double* xyz, size_t n, const unsigned* tri, size_t m, double qx, double qy, double qz) {
  (void)n;
  const double q[3] = {qx, qy, qz};
  return half_open_winding(xyz, tri, m, q) != 0;
}

/* Closed on the surface (inside there) while it declares half-open: every cell sharing a point claims it. */
int closed_declared_half_open(const double* xyz, size_t n, const unsigned* tri, size_t m, double qx, double qy,
                              double qz) {
  (void)n;
  const double q[3] = {qx, qy, qz};
  return on_surface(xyz, tri, m, q) || half_open_winding(xyz, tri, m, q) != 0;
}

int exact_mesh(const double* xyz, size_t n, const unsigned* tri, size_t m, double qx, double qy, double qz) {
  (void)n;
  const double q[3] = {qx, qy, qz};
  return exact_answer(xyz, tri, m, q);
}

int exact_mesh_f32(const float* xyz, size_t n, const unsigned* tri, size_t m, float qx, float qy, float qz) {
  static double d[3 * 65536];
  if (n > 65536) return POLYAUDIT_REFUSED;
  for (size_t i = 0; i < 3 * n; ++i) d[i] = xyz[i];
  const double q[3] = {qx, qy, qz};
  return exact_answer(d, tri, m, q);
}

int planted_mirrored(const double* xyz, size_t n, const unsigned* tri, size_t m, double qx, double qy, double qz) {
  (void)n;
  double volume = 0; /* six times the signed volume, in doubles: the planted fault's own (inexact) test */
  for (size_t f = 0; f < m; ++f) {
    const double *a = &xyz[3 * tri[3 * f]], *b = &xyz[3 * tri[3 * f + 1]], *c = &xyz[3 * tri[3 * f + 2]];
    volume +=
        a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  const double q[3] = {qx, qy, qz};
  const int r = exact_answer(xyz, tri, m, q);
  return volume < 0 && r != 2 ? !r : r;
}

int alternates_on_surface(const double* xyz, size_t n, const unsigned* tri, size_t m, double qx, double qy, double qz) {
  (void)n;
  static unsigned calls;
  const double q[3] = {qx, qy, qz};
  const int r = exact_answer(xyz, tri, m, q);
  return r == 2 ? (int)(calls++ & 1) : r;
}

#define MESH_ENTRY(FN, NAME, SCALAR, POLICY)                                                                       \
  {                                                                                                                \
    .abi_version = POLYAUDIT_ABI_VERSION, .name = NAME, .fn = (polyaudit_any_fn)FN, .kind = "point-in-polyhedron", \
    .scalar = SCALAR, .policy = POLICY, .fill_rule = "nonzero"                                                     \
  }

const struct polyaudit_info polyaudit_plugins[] = {
    MESH_ENTRY(exact_mesh, "exact-mesh", "double", "reports-boundary"),
    MESH_ENTRY(exact_mesh_f32, "exact-mesh-f32", "float", "reports-boundary"),
    MESH_ENTRY(planted_mirrored, "planted-mirrored", "double", "reports-boundary"),
    MESH_ENTRY(alternates_on_surface, "alternates-on-surface", "double", "any"),
    MESH_ENTRY(exact_mesh_half_open, "exact-mesh-half-open", "double", "half-open"),
    MESH_ENTRY(closed_declared_half_open, "closed-declared-half-open", "double", "half-open"),
    {.name = 0}};
