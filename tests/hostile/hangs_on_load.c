/* A plugin library whose constructor never returns: loading it must time out. */
#include <unistd.h>

__attribute__((constructor)) static void never_returns(void) {
  for (;;) pause();
}

int pnpoly_never_loaded(const double* xy, unsigned long n, double qx, double qy) {
  (void)xy, (void)n, (void)qx, (void)qy;
  return 0;
}
