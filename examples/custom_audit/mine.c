/* The code under test of examples/custom_audit: the half-space test with a
 * (bad) absolute epsilon, a closed convex-polygon test in double. */
#include <polyaudit/plugin.h>

int halfspace_eps(const double* xy, size_t n, double qx, double qy) {
  int neg = 0, pos = 0;
  for (size_t i = 0; i < n; ++i) {
    const double* a = xy + 2 * i;
    const double* b = xy + 2 * ((i + 1) % n);
    const double s = (b[0] - a[0]) * (qy - a[1]) - (b[1] - a[1]) * (qx - a[0]);
    neg |= s < -1e-12;
    pos |= s > 1e-12;
  }
  return neg && pos ? 0 : 1;
}
const struct polyaudit_info halfspace_eps_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                       .name = "mine-halfspace-eps",
                                                       .kind = "point-in-convex-polygon",
                                                       .policy = "closed"};
