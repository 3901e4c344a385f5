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

/* Ordinary plugin behaviour that must not break isolation: each answers
 * exactly as PNPOLY (pnpoly_quiet, the reference) and, on every call, prints
 * a debug line, writes raw bytes to descriptor 1, writes to stderr, or
 * (on its first call) closes descriptors 0, 1 and 2. */
#include <stdio.h>
#include <unistd.h>

int pnpoly_quiet(const double* xy, size_t n, double qx, double qy) { return pnpoly(xy, n, qx, qy); }

int prints_to_stdout(const double* xy, size_t n, double qx, double qy) {
  printf("debug: n=%zu q=(%a, %a)\n", n, qx, qy);
  fflush(stdout);
  return pnpoly(xy, n, qx, qy);
}

int writes_fd1(const double* xy, size_t n, double qx, double qy) {
  static const unsigned char noise[16] = {1, 0, 0, 0, 2, 0, 0, 0, 0xff, 0xfe, 7, 7, 7, 7, 0, 1};
  if (write(1, noise, sizeof noise) < 0) return 9;
  return pnpoly(xy, n, qx, qy);
}

int writes_stderr(const double* xy, size_t n, double qx, double qy) {
  fprintf(stderr, "warning: called with %zu vertices\n", n);
  return pnpoly(xy, n, qx, qy);
}

int closes_fds(const double* xy, size_t n, double qx, double qy) {
  static int closed = 0;
  if (!closed) close(0), close(1), close(2), closed = 1;
  return pnpoly(xy, n, qx, qy);
}

#include <stdlib.h>

/* Calls exit(0) when the query is on a vertex: a crash whose reason is the exit status. */
int exits_on_vertex(const double* xy, size_t n, double qx, double qy) {
  if (on_vertex(xy, n, qx, qy)) exit(0);
  return pnpoly(xy, n, qx, qy);
}

/* More faults, each on a vertex query only, so that the trivial cases of the
 * signature check pass: abort(), a stack overflow, SIGTERM; and two that
 * misbehave on every call: a leak of 1 MiB per call, a sleep of 20 ms. */
#include <signal.h>
#include <string.h>

int aborts_on_vertex(const double* xy, size_t n, double qx, double qy) {
  if (on_vertex(xy, n, qx, qy)) abort();
  return pnpoly(xy, n, qx, qy);
}

static volatile int g_deeper = 1;
static int recurse(int depth) {
  volatile char frame[4096];
  frame[0] = (char)depth;
  return (g_deeper ? recurse(depth + 1) : 0) + frame[0];
}

int overflows_stack_on_vertex(const double* xy, size_t n, double qx, double qy) {
  if (on_vertex(xy, n, qx, qy)) return recurse(0);
  return pnpoly(xy, n, qx, qy);
}

int raises_sigterm_on_vertex(const double* xy, size_t n, double qx, double qy) {
  if (on_vertex(xy, n, qx, qy)) raise(SIGTERM);
  return pnpoly(xy, n, qx, qy);
}

char* volatile g_leaked; /* escapes, so the compiler keeps every allocation */
int leaks(const double* xy, size_t n, double qx, double qy) {
  char* block = malloc(1 << 20);
  memset(block, 1, 1 << 20); /* NULL once the memory limit is reached: SIGSEGV */
  g_leaked = block;
  return pnpoly(xy, n, qx, qy);
}

int sleeps(const double* xy, size_t n, double qx, double qy) {
  usleep(20000);
  return pnpoly(xy, n, qx, qy);
}
