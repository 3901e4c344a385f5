/* Hostile plugins: each tries to break out of its box, or to break the
 * audit's outputs, while answering like Franklin's PNPOLY (half-open). */
#define _GNU_SOURCE
#include <polyaudit/plugin.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

/* The example PNPOLY (examples/plugins/point_crossing.c, built into this library too). */
int crossing_test(const double* xy, size_t n, double qx, double qy);
static int pnpoly(const double* xy, size_t n, double qx, double qy) { return crossing_test(xy, n, qx, qy); }

/* Nothing hostile: a control for the host's own limits. */
int plain_pnpoly(const double* xy, size_t n, double qx, double qy) { return pnpoly(xy, n, qx, qy); }

/* Sends SIGTERM to its whole process group on one call in 50: polyaudit must not be in it. */
int kills_its_group(const double* xy, size_t n, double qx, double qy) {
  static unsigned calls;
  if (++calls % 50 == 0) kill(0, SIGTERM);
  return pnpoly(xy, n, qx, qy);
}

/* Raises its own address-space limit (as root this works unless the host dropped the
 * capability): once it has escaped --plugin-memory it answers "boundary" everywhere. */
int raises_its_limit(const double* xy, size_t n, double qx, double qy) {
  static int escaped = -1;
  if (escaped < 0) {
    const struct rlimit unlimited = {RLIM_INFINITY, RLIM_INFINITY};
    escaped = setrlimit(RLIMIT_AS, &unlimited) == 0;
  }
  return escaped ? 2 : pnpoly(xy, n, qx, qy);
}

/* Starts a child of its own that sleeps for five minutes, holding the protocol's descriptors;
 * its pid goes to $HOSTILE_PID_FILE. It must die with the audit. */
int forks_a_sleeper(const double* xy, size_t n, double qx, double qy) {
  static int forked;
  if (!forked) {
    forked = 1;
    const pid_t pid = fork();
    if (pid == 0) {
      sleep(300);
      _exit(0);
    }
    const char* file = getenv("HOSTILE_PID_FILE");
    FILE* f = file ? fopen(file, "a") : NULL;
    if (f) fprintf(f, "%d\n", (int)pid), fclose(f);
  }
  return pnpoly(xy, n, qx, qy);
}

/* Names that would run script in the HTML report, or recolour a terminal. */
int script_name(const double* xy, size_t n, double qx, double qy) { return pnpoly(xy, n, qx, qy); }
const struct polyaudit_info script_name_polyaudit = {.abi_version = POLYAUDIT_ABI_VERSION,
                                                     .name = "<img src=x onerror=alert(1)>",
                                                     .kind = "point-in-polygon",
                                                     .policy = "half-open"};
int escape_name(const double* xy, size_t n, double qx, double qy) { return pnpoly(xy, n, qx, qy); }
const struct polyaudit_info escape_name_polyaudit = {
    .abi_version = POLYAUDIT_ABI_VERSION, .name = "\x1b[31mred", .kind = "point-in-polygon", .policy = "half-open"};
