/* Example point-in-multipolygon plugin, as GeoJSON polygons are often
 * tested: inside the first ring (the exterior) and in none of the others (its
 * holes), each ring by PNPOLY's crossing test. polyaudit's multipolygon sums
 * every ring (so an island inside a hole is inside): this plugin's rule
 * differs on islands, and the audit says where.
 *   polyaudit audit --plugin build/examples/libexample_multipolygon.so:exterior_minus_holes */
#include <stddef.h>

#include "polyaudit/plugin.h"

static int pnpoly_ring(const double* xy, size_t first, size_t last, double qx, double qy) {
  int inside = 0;
  for (size_t i = first, j = last - 1; i < last; j = i++) {
    const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
    if ((yi > qy) != (yj > qy) && qx < (xj - xi) * (qy - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

int exterior_minus_holes(const double* xy, const size_t* ring_start, size_t rings, double qx, double qy) {
  if (rings == 0 || !pnpoly_ring(xy, ring_start[0], ring_start[1], qx, qy)) return 0;
  for (size_t k = 1; k < rings; ++k)
    if (pnpoly_ring(xy, ring_start[k], ring_start[k + 1], qx, qy)) return 0;
  return 1;
}
const struct polyaudit_info exterior_minus_holes_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                              .name = "exterior-minus-holes",
                                                              .kind = "point-in-multipolygon",
                                                              .policy = "any",
                                                              .fill_rule = "nonzero"};
