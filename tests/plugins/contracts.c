/* Test plugins with descriptors (include/polyaudit/plugin.h, ABI version 2). */
#include <math.h>
#include <polyaudit/plugin.h>

/* A float point function whose descriptor says it is a ray test. */
int pnpoly_wrong_kind(const float* xy, size_t n, float qx, float qy) {
  (void)xy, (void)n;
  return qx > 0 && qy > 0;
}
const struct polyaudit_info pnpoly_wrong_kind_polyaudit = {
    .abi_version = POLYAUDIT_ABI_VERSION, .name = "wrong-kind", .kind = "ray-triangle", .scalar = "float"};

/* Moller-Trumbore in double; t_scale multiplies the returned t. */
static int moller(const double* v, size_t n, const double o[3], const double d[3], double* t, double t_scale) {
  (void)n;
  const double e1[3] = {v[3] - v[0], v[4] - v[1], v[5] - v[2]}, e2[3] = {v[6] - v[0], v[7] - v[1], v[8] - v[2]};
  const double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
  const double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
  if (det == 0) return 0;
  const double s[3] = {o[0] - v[0], o[1] - v[1], o[2] - v[2]};
  const double u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
  if (u < 0 || u > 1) return 0;
  const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
  const double w = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
  if (w < 0 || u + w > 1) return 0;
  const double tt = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
  if (tt < 0) return 0;
  *t = tt * t_scale;
  return 1;
}
int moller_exact_t(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  return moller(v, n, o, d, t, 1.0);
}
/* t scaled by (1 + 2^-12): its hits and misses are Moller-Trumbore's, its t is wrong by 2^-12 relative. */
int moller_scaled_t(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  return moller(v, n, o, d, t, 1.0 + ldexp(1.0, -12));
}
