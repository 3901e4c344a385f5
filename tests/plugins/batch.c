/* Batch forms (plugin.h: SYMBOL_batch beside SYMBOL), for tests/cli/batch_plugin_test.sh:
 * PNPOLY and Moller-Trumbore as scalar functions and as batch forms of the same
 * code (their findings must be the same), in double and float, and a batch form
 * that aborts on a whole batch when one of its queries has x < 0 (its crashes must
 * be pinned on those cases alone). */
#include <math.h>
#include <stdlib.h>

#include <polyaudit/plugin.h>

#define PNPOLY(T, NAME)                                                                              \
  int NAME(const T* xy, size_t n, T qx, T qy) {                                                      \
    int inside = 0;                                                                                  \
    for (size_t i = 0, j = n - 1; i < n; j = i++) {                                                  \
      const T xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];                \
      if ((yi > qy) != (yj > qy) && qx < (xj - xi) * (qy - yi) / (yj - yi) + xi) inside = !inside;   \
    }                                                                                                \
    return inside;                                                                                   \
  }                                                                                                  \
  int NAME##_soa(const T* xy, size_t n, T qx, T qy) { return NAME(xy, n, qx, qy); }                  \
  void NAME##_soa_batch(const T* xy, size_t n, const T* q, size_t count, int* answers) {             \
    for (size_t k = 0; k < count; ++k) answers[k] = NAME(xy + 2 * n * k, n, q[2 * k], q[2 * k + 1]); \
  }

PNPOLY(double, pnpoly)
PNPOLY(float, pnpoly_f32)

int pnpoly_aborts(const double* xy, size_t n, double qx, double qy) { return pnpoly(xy, n, qx, qy); }
void pnpoly_aborts_batch(const double* xy, size_t n, const double* q, size_t count, int* answers) {
  for (size_t k = 0; k < count; ++k)
    if (q[2 * k] < 0) abort();
  pnpoly_soa_batch(xy, n, q, count, answers);
}

static int moller(const double* v, const double o[3], const double d[3], double* t) {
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
  *t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
  return *t > 0;
}

int moller_trumbore(const double* xyz, size_t n, const double origin[3], const double dir[3], double* t) {
  return n == 3 ? moller(xyz, origin, dir, t) : 0;
}
int moller_trumbore_soa(const double* xyz, size_t n, const double origin[3], const double dir[3], double* t) {
  return moller_trumbore(xyz, n, origin, dir, t);
}
void moller_trumbore_soa_batch(const double* xyz, size_t n, const double* origins, const double* dirs, size_t count,
                               int* answers, double* t) {
  for (size_t k = 0; k < count; ++k)
    answers[k] = moller_trumbore(xyz + 3 * n * k, n, origins + 3 * k, dirs + 3 * k, t + k);
}
