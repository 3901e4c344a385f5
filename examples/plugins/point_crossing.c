/* Example point-in-polygon plugin: PNPOLY's crossing test (even-odd rule).
 * Audit it with:
 *   polyaudit audit --plugin build/examples/libexample_point.so:crossing_test \
 *     --test point-in-polygon --policy half-open --fill-rule evenodd */
#include <stddef.h>

int crossing_test(const double* xy, size_t n, double qx, double qy) {
  int inside = 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
    if ((yi > qy) != (yj > qy) && qx < (xj - xi) * (qy - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside; /* 0 outside, 1 inside; never reports the boundary */
}

/* The same test in the batch form (plugin.h): polyaudit calls crossing_soa_batch
 * on a whole batch of cases at a time, as structure of arrays:
 *   polyaudit audit --plugin build/examples/libexample_point.so:crossing_soa --test point-in-polygon */
int crossing_soa(const double* xy, size_t n, double qx, double qy) { return crossing_test(xy, n, qx, qy); }
void crossing_soa_batch(const double* xy, size_t n, const double* q, size_t count, int* answers) {
  for (size_t k = 0; k < count; ++k) answers[k] = crossing_test(xy + 2 * n * k, n, q[2 * k], q[2 * k + 1]);
}
