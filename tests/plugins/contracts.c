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

/* The example plugin's Moller-Trumbore (examples/plugins/ray_moller.c, built into this library too) with
 * its t scaled by (1 + 2^-12): the same hits and misses, a t wrong by 2^-12 relative. */
int moller_trumbore(const double* v, size_t n, const double o[3], const double d[3], double* t);
int moller_scaled_t(const double* v, size_t n, const double o[3], const double d[3], double* t) {
  const int hit = moller_trumbore(v, n, o, d, t);
  if (hit) *t *= 1.0 + ldexp(1.0, -12);
  return hit;
}
