/* The README's worked example: two inside tests with different conventions
 * in one library, described by a table (include/polyaudit/plugin.h):
 *   - Franklin's PNPOLY in float, the half-open crossing test;
 *   - a closed point-in-triangle test by edge functions in double.
 * Build with -DMINE_CHANGED to see a replay fail: the closed test then
 * answers "inside" on its edges. */
#include <polyaudit/plugin.h>

int pnpoly_f32(const float* xy, size_t n, float qx, float qy) {
  int inside = 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const float xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
    if ((yi > qy) != (yj > qy) && qx < (xj - xi) * (qy - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}
/* A descriptor beside the function: `--plugin libmine.so:pnpoly_f32` audits it alone */
const struct polyaudit_info pnpoly_f32_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                    .name = "pnpoly-f32",
                                                    .kind = "point-in-polygon",
                                                    .scalar = "float",
                                                    .policy = "half-open"};

int edge_closed(const double* xy, size_t n, double qx, double qy) {
  int pos = 0, neg = 0, zero = 0;
  for (size_t i = 0; i < n; ++i) {
    const double* a = xy + 2 * i;
    const double* b = xy + 2 * ((i + 1) % n);
    const double e = (b[0] - a[0]) * (qy - a[1]) - (b[1] - a[1]) * (qx - a[0]);
    pos += e > 0, neg += e < 0, zero += e == 0;
  }
  if (pos && neg) return 0;
#ifdef MINE_CHANGED
  return 1;
#else
  return zero ? 2 : 1;
#endif
}

/* The table: `--plugin libmine.so` audits every entry, each under its own conventions */
const struct polyaudit_info polyaudit_plugins[] = {
    {.abi_version = POLYAUDIT_ABI_VERSION,
     .name = "pnpoly-f32",
     .fn = (polyaudit_any_fn)pnpoly_f32,
     .kind = "point-in-polygon",
     .scalar = "float",
     .policy = "half-open"},
    {.abi_version = POLYAUDIT_ABI_VERSION,
     .name = "edge-closed",
     .fn = (polyaudit_any_fn)edge_closed,
     .kind = "point-in-triangle",
     .policy = "reports-boundary",
     .domain = "nondegenerate"},
    {.name = NULL},
};
