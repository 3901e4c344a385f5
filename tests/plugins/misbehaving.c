/* Test plugins that misbehave on purpose: one dereferences NULL exactly when
 * the query is on a vertex, one loops forever there. Elsewhere both answer
 * exactly on small inputs (PNPOLY with the boundary reported). */
#include <stddef.h>

static int on_vertex(const double* xy, size_t n, double qx, double qy) {
  for (size_t i = 0; i < n; ++i)
    if (xy[2 * i] == qx && xy[2 * i + 1] == qy) return 1;
  return 0;
}

static int pnpoly(const double* xy, size_t n, double qx, double qy) {
  int inside = 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
    if ((yi > qy) != (yj > qy) && qx < (xj - xi) * (qy - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

int crash_on_vertex(const double* xy, size_t n, double qx, double qy) {
  if (on_vertex(xy, n, qx, qy)) {
    volatile int* p = NULL;
    return *p;
  }
  return pnpoly(xy, n, qx, qy);
}

int hang_on_vertex(const double* xy, size_t n, double qx, double qy) {
  volatile int forever = 1;
  if (on_vertex(xy, n, qx, qy))
    while (forever) {
    }
  return pnpoly(xy, n, qx, qy);
}

int returns_seven(const double* xy, size_t n, double qx, double qy) {
  (void)xy, (void)n, (void)qx, (void)qy;
  return 7;
}
