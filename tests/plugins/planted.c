/* Planted bugs, each triggered by one numeric trait or case class only: the
 * bucket tests check that the largest bucket's label names the trigger. Each
 * is half-open PNPOLY (or Woop's watertight test) with one deliberate fault. */
#include <math.h>
#include <polyaudit/plugin.h>

/* PNPOLY, half-open: examples/plugins/point_crossing.c, linked in beside. */
int crossing_test(const double* xy, size_t n, double qx, double qy);
static int pnpoly(const double* xy, size_t n, double qx, double qy) { return crossing_test(xy, n, qx, qy); }

/* Wrong on every clockwise polygon (a sign convention flipped). */
int planted_clockwise(const double* xy, size_t n, double qx, double qy) {
  double area = 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) area += xy[2 * j] * xy[2 * i + 1] - xy[2 * j + 1] * xy[2 * i];
  const int inside = pnpoly(xy, n, qx, qy);
  return area < 0 ? !inside : inside;
}

/* Wrong whenever some coordinate is -0.0 (a bit test where a compare belonged). */
int planted_signed_zero(const double* xy, size_t n, double qx, double qy) {
  int negative_zero = (qx == 0 && signbit(qx)) || (qy == 0 && signbit(qy));
  for (size_t i = 0; i < 2 * n; ++i) negative_zero |= xy[i] == 0 && signbit(xy[i]);
  const int inside = pnpoly(xy, n, qx, qy);
  return negative_zero ? !inside : inside;
}

/* Wrong whenever a coordinate reaches 2^40 (an int64 fixed-point conversion overflowing). */
int planted_huge(const double* xy, size_t n, double qx, double qy) {
  int huge = fabs(qx) >= 0x1p40 || fabs(qy) >= 0x1p40;
  for (size_t i = 0; i < 2 * n; ++i) huge |= fabs(xy[i]) >= 0x1p40;
  const int inside = pnpoly(xy, n, qx, qy);
  return huge ? !inside : inside;
}

const struct polyaudit_info planted_clockwise_polyaudit = {
    .abi_version = POLYAUDIT_ABI_VERSION, .name = "planted-clockwise", .kind = "point-in-polygon", .policy = "any"};
/* PNPOLY's own faults at tiny magnitudes would outnumber signed zeros: its domain excludes them. */
const struct polyaudit_info planted_signed_zero_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                             .name = "planted-signed-zero",
                                                             .kind = "point-in-polygon",
                                                             .policy = "any",
                                                             .domain = "magnitude=2^-60..2^60"};
const struct polyaudit_info planted_huge_polyaudit = {
    .abi_version = POLYAUDIT_ABI_VERSION, .name = "planted-huge", .kind = "point-in-polygon", .policy = "any"};

/* Woop, Benthin and Wald's watertight test in long double (its 11 extra
 * bits resolve the generators' near-edge offsets, so that the planted fault
 * below is what the audit finds), closed: t = 0 is a hit. */
static int woop_long_double(const double* v, const double o[3], const double d[3], double* t) {
  const long double adx = fabsl(d[0]), ady = fabsl(d[1]), adz = fabsl(d[2]);
  const int kz = adx > ady ? (adx > adz ? 0 : 2) : (ady > adz ? 1 : 2);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < 0) {
    const int s = kx;
    kx = ky, ky = s;
  }
  const long double sx = d[kx] / (long double)d[kz], sy = d[ky] / (long double)d[kz], sz = 1.0L / d[kz];
  long double p[3][3];
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) p[j][k] = (long double)v[3 * j + k] - o[k];
  long double x[3], y[3];
  for (int j = 0; j < 3; ++j) x[j] = p[j][kx] - sx * p[j][kz], y[j] = p[j][ky] - sy * p[j][kz];
  const long double u = x[2] * y[1] - y[2] * x[1], w1 = x[0] * y[2] - y[0] * x[2], w2 = x[1] * y[0] - y[1] * x[0];
  if ((u < 0 || w1 < 0 || w2 < 0) && (u > 0 || w1 > 0 || w2 > 0)) return 0;
  const long double det = u + w1 + w2;
  if (det == 0) return 0;
  const long double tz = u * (sz * p[0][kz]) + w1 * (sz * p[1][kz]) + w2 * (sz * p[2][kz]);
  if ((det < 0 && tz > 0) || (det > 0 && tz < 0)) return 0;
  *t = (double)(tz / det);
  return 1;
}

/* Wrong on every ray within 2^-20 of parallel to the triangle's plane (an
 * epsilon test that decides those rays by the wrong branch). */
int planted_near_parallel(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  if (n != 3) return 0;
  const double e1[3] = {v[3] - v[0], v[4] - v[1], v[5] - v[2]}, e2[3] = {v[6] - v[0], v[7] - v[1], v[8] - v[2]};
  const double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double nd = nrm[0] * d[0] + nrm[1] * d[1] + nrm[2] * d[2];
  const double nn = sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
  const double dd = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const int hit = woop_long_double(v, o, d, t);
  if (!(fabs(nd) <= 0x1p-20 * nn * dd) || nd == 0) return hit;
  *t = 1;
  return !hit;
}
const struct polyaudit_info planted_near_parallel_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                               .name = "planted-near-parallel",
                                                               .kind = "ray-triangle",
                                                               .policy = "any",
                                                               .t_min_inclusive = 1};
