/* Test plugins for the cells checks (partition, watertight), with descriptors.
 * Each has one deliberate convention bug, or none (woop_double). */
#include <math.h>
#include <polyaudit/plugin.h>

/* Half-open PNPOLY, except that a query equal to a vertex is claimed: under
 * half-open, every cell sharing that vertex then claims it. */
int pnpoly_claims_vertices(const double* xy, size_t n, double qx, double qy) {
  int inside = 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    if (xy[2 * i] == qx && xy[2 * i + 1] == qy) return 1;
    const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
    if ((yi > qy) != (yj > qy) && qx < (xj - xi) * (qy - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}
const struct polyaudit_info pnpoly_claims_vertices_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                                .name = "pnpoly-claims-vertices",
                                                                .kind = "point-in-polygon",
                                                                .policy = "half-open"};

/* Woop, Benthin and Wald's watertight test in double, closed: t = 0 is a hit. */
static double at(const double* p, int k) { return p[k]; }
int woop_double(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  if (n != 3) return 0;
  const double adx = fabs(d[0]), ady = fabs(d[1]), adz = fabs(d[2]);
  const int kz = adx > ady ? (adx > adz ? 0 : 2) : (ady > adz ? 1 : 2);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < 0) {
    const int s = kx;
    kx = ky, ky = s;
  }
  const double sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1.0 / d[kz];
  double a[3], b[3], c[3];
  for (int k = 0; k < 3; ++k) a[k] = v[k] - o[k], b[k] = v[3 + k] - o[k], c[k] = v[6 + k] - o[k];
  const double ax = at(a, kx) - sx * at(a, kz), ay = at(a, ky) - sy * at(a, kz);
  const double bx = at(b, kx) - sx * at(b, kz), by = at(b, ky) - sy * at(b, kz);
  const double cx = at(c, kx) - sx * at(c, kz), cy = at(c, ky) - sy * at(c, kz);
  const double u = cx * by - cy * bx, w1 = ax * cy - ay * cx, w2 = bx * ay - by * ax;
  if ((u < 0 || w1 < 0 || w2 < 0) && (u > 0 || w1 > 0 || w2 > 0)) return 0;
  const double det = u + w1 + w2;
  if (det == 0) return 0;
  const double tz = u * (sz * at(a, kz)) + w1 * (sz * at(b, kz)) + w2 * (sz * at(c, kz));
  if ((det < 0 && tz > 0) || (det > 0 && tz < 0)) return 0;
  *t = tz / det;
  return 1;
}
const struct polyaudit_info woop_double_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                     .name = "woop-double",
                                                     .kind = "ray-triangle",
                                                     .policy = "closed",
                                                     .t_min_inclusive = 1};

/* Ray/convex polygon: the plane hit, then strict half-space tests in the
 * polygon's dominant plane. It says closed, but a hit exactly on an edge
 * gets a 0 cross product and misses: every quad of a mesh misses its shared edges. */
int ray_polygon_strict(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  if (n < 3) return 0;
  const double e1[3] = {v[3] - v[0], v[4] - v[1], v[5] - v[2]}, e2[3] = {v[6] - v[0], v[7] - v[1], v[8] - v[2]};
  const double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double denom = nrm[0] * d[0] + nrm[1] * d[1] + nrm[2] * d[2];
  if (denom == 0) return 0;
  const double tt = (nrm[0] * (v[0] - o[0]) + nrm[1] * (v[1] - o[1]) + nrm[2] * (v[2] - o[2])) / denom;
  if (!(tt >= 0)) return 0;
  const double p[3] = {o[0] + tt * d[0], o[1] + tt * d[1], o[2] + tt * d[2]};
  const int drop =
      fabs(nrm[0]) > fabs(nrm[1]) ? (fabs(nrm[0]) > fabs(nrm[2]) ? 0 : 2) : (fabs(nrm[1]) > fabs(nrm[2]) ? 1 : 2);
  const int i0 = (drop + 1) % 3, i1 = (drop + 2) % 3;
  int sign = 0;
  for (size_t k = 0; k < n; ++k) {
    const double* a = v + 3 * k;
    const double* b = v + 3 * ((k + 1) % n);
    const double c = (b[i0] - a[i0]) * (p[i1] - a[i1]) - (b[i1] - a[i1]) * (p[i0] - a[i0]);
    const int s = c > 0 ? 1 : c < 0 ? -1 : 0;
    if (s == 0 || (sign != 0 && s != sign)) return 0;
    sign = s;
  }
  *t = tt;
  return 1;
}
const struct polyaudit_info ray_polygon_strict_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                            .name = "ray-polygon-strict",
                                                            .kind = "ray-polygon",
                                                            .policy = "closed",
                                                            .t_min_inclusive = 1,
                                                            .domain = "convex"};

/* Crossing parity over every ring of a multipolygon, in float (PNPOLY's rule: half-open). */
int multipolygon_parity_f32(const float* xy, const size_t* ring_start, size_t rings, float qx, float qy) {
  int inside = 0;
  for (size_t k = 0; k < rings; ++k)
    for (size_t i = ring_start[k], j = ring_start[k + 1] - 1; i < ring_start[k + 1]; j = i++) {
      const float xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
      if ((yi > qy) != (yj > qy) && qx < (xj - xi) * (qy - yi) / (yj - yi) + xi) inside = !inside;
    }
  return inside;
}
const struct polyaudit_info multipolygon_parity_f32_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                                 .name = "multipolygon-parity-f32",
                                                                 .kind = "point-in-multipolygon",
                                                                 .scalar = "float",
                                                                 .policy = "half-open",
                                                                 .fill_rule = "evenodd"};
