/* Example ray/triangle plugin: Moller-Trumbore with the paper's EPSILON.
 *   polyaudit audit --plugin build/examples/libexample_ray.so:moller_trumbore \
 *     --test ray-triangle --policy closed */
#include <math.h>
#include <stddef.h>

#define EPSILON 0.000001

int moller_trumbore(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  if (n != 3) return 0;
  const double e1[3] = {v[3] - v[0], v[4] - v[1], v[5] - v[2]};
  const double e2[3] = {v[6] - v[0], v[7] - v[1], v[8] - v[2]};
  const double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
  const double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
  if (fabs(det) < EPSILON) return 0;
  const double inv = 1.0 / det;
  const double s[3] = {o[0] - v[0], o[1] - v[1], o[2] - v[2]};
  const double u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) * inv;
  if (u < 0 || u > 1) return 0;
  const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
  const double w = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) * inv;
  if (w < 0 || u + w > 1) return 0;
  *t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) * inv;
  return *t >= 0 ? 1 : 0;
}
