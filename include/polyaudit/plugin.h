/* polyaudit's C plugin ABI: audit your own inside tests without a polyaudit
 * header. Build a shared library exporting one of these functions, then:
 *   polyaudit audit --plugin ./libmine.so:my_symbol --test KIND [--policy P]
 *                   [--fill-rule R] [--max-ulps K]
 * Every call runs in a child process, so a crash or a hang is reported as a
 * finding (classes `crash`, `timeout`) instead of ending the audit. */
#ifndef POLYAUDIT_PLUGIN_H
#define POLYAUDIT_PLUGIN_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* point-in-polygon, point-in-convex-polygon, point-in-triangle.
 * xy holds n vertices as x0,y0,x1,y1,...
 * Returns 0 outside, 1 inside, 2 on the boundary. */
typedef int (*polyaudit_point_fn)(const double* xy, size_t n, double qx, double qy);

/* ray-triangle, ray-polygon. xyz holds n vertices as x0,y0,z0,...; the ray is
 * origin + t * dir, t >= 0. Returns 0 miss, 1 hit, 2 hit on the boundary
 * (edge, vertex, or t = 0), and writes t on a hit. */
typedef int (*polyaudit_ray_fn)(const double* xyz, size_t n, const double origin[3], const double dir[3], double* t);

/* barycentric. tri holds x0,y0,x1,y1,x2,y2. Returns 0 and writes lambda, or
 * nonzero for "degenerate triangle". */
typedef int (*polyaudit_barycentric_fn)(const double tri[6], double px, double py, double lambda[3]);

#ifdef __cplusplus
}
#endif

#endif /* POLYAUDIT_PLUGIN_H */
