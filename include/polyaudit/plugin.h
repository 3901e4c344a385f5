/* polyaudit's C plugin ABI, version 3: audit your own inside tests. Build a
 * shared library exporting a function of one of the signatures below and,
 * beside it, a descriptor that states its contract:
 *
 *   #include <polyaudit/plugin.h>
 *   int my_inside(const float *xy, size_t n, float qx, float qy) { ... }
 *   const struct polyaudit_info my_inside_polyaudit = {
 *       .abi_version = POLYAUDIT_ABI_VERSION, .name = "my-inside",
 *       .kind = "point-in-polygon", .scalar = "float", .policy = "half-open"};
 *
 *   polyaudit audit --plugin ./libmine.so:my_inside
 *
 * A library with several functions may export one table instead,
 * `const struct polyaudit_info polyaudit_plugins[]`, each entry with its
 * `fn`, ended by an entry whose name is NULL; `--plugin ./libmine.so` (no
 * symbol) then audits every entry. Without a descriptor, say the contract on
 * the command line: `--plugin PATH:SYMBOL[=NAME] --test KIND [--scalar ...]`.
 * Command-line conventions (--policy, --fill-rule, --t-min, ...) override a
 * descriptor's; its kind and scalar are facts of the signature and a
 * contradicting --test or --scalar is an error.
 *
 * Every call runs in an isolated child process: a crash, a hang or an
 * exhausted memory limit is a finding, not the end of the audit.
 *
 * Stability: fields are only ever appended, and abi_version says which
 * exist (version 2 descriptors, without spawn_face, are still read). Zero or NULL in any field after `kind` means "the
 * default". */
#ifndef POLYAUDIT_PLUGIN_H
#define POLYAUDIT_PLUGIN_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define POLYAUDIT_ABI_VERSION 3

/* Every kind: return POLYAUDIT_REFUSED for "I refuse this input" (a library
 * that throws on a polygon it considers invalid, say). A refusal is never
 * compared with the truth: it is counted per plugin, and it is a finding
 * (class `refused`) only when the function declares a `domain` (below) and
 * so promises to answer every case inside it, the only cases it is asked. */
#define POLYAUDIT_REFUSED (-1)

/* point-in-polygon, point-in-convex-polygon, point-in-triangle.
 * xy holds n vertices as x0,y0,x1,y1,...
 * Returns 0 outside, 1 inside, 2 on the boundary. */
typedef int (*polyaudit_point_fn)(const double* xy, size_t n, double qx, double qy);
typedef int (*polyaudit_point_f32_fn)(const float* xy, size_t n, float qx, float qy);

/* point-in-multipolygon: outer rings, holes and islands. xy holds every
 * ring's vertices, ring after ring; ring k is vertices ring_start[k] ..
 * ring_start[k+1]-1, and ring_start has rings + 1 entries. Even-odd counts
 * crossings over all rings; non-zero sums the winding numbers of all rings
 * (with GeoJSON's orientation, RFC 7946: exteriors anticlockwise, holes
 * clockwise, winding is 1 inside and 0 in holes). A point on any ring's edge
 * is on the boundary. Returns 0 outside, 1 inside, 2 on the boundary. */
typedef int (*polyaudit_multipolygon_fn)(const double* xy, const size_t* ring_start, size_t rings, double qx,
                                         double qy);
typedef int (*polyaudit_multipolygon_f32_fn)(const float* xy, const size_t* ring_start, size_t rings, float qx,
                                             float qy);

/* ray-triangle, ray-polygon. xyz holds n vertices as x0,y0,z0,...; the ray is
 * origin + t * dir for t in the declared range (see t_min below).
 * Returns 0 miss, 1 hit, 2 hit on an edge or a vertex, and writes t on a hit. */
typedef int (*polyaudit_ray_fn)(const double* xyz, size_t n, const double origin[3], const double dir[3], double* t);
typedef int (*polyaudit_ray_f32_fn)(const float* xyz, size_t n, const float origin[3], const float dir[3], float* t);

/* barycentric. tri holds x0,y0,x1,y1,x2,y2. Returns 0 and writes lambda,
 * POLYAUDIT_REFUSED, or any other nonzero value for "degenerate triangle" (the contract for a zero-area triangle:
 * any lambda given for one is an invalid answer). */
typedef int (*polyaudit_barycentric_fn)(const double tri[6], double px, double py, double lambda[3]);
typedef int (*polyaudit_barycentric_f32_fn)(const float tri[6], float px, float py, float lambda[3]);

/* point-in-polyhedron. xyz holds n vertices as x0,y0,z0,...; tri holds m
 * faces as three vertex indices each, counterclockwise seen from outside.
 * The mesh is closed (every edge used as often in each direction), and its
 * winding number is the fill rule's count: a mirrored mesh (clockwise
 * faces) has winding -1 inside. Returns 0 outside, 1 inside, 2 on the
 * surface (a face, an edge or a vertex). */
typedef int (*polyaudit_polyhedron_fn)(const double* xyz, size_t n, const unsigned* tri, size_t m, double qx, double qy,
                                       double qz);
typedef int (*polyaudit_polyhedron_f32_fn)(const float* xyz, size_t n, const unsigned* tri, size_t m, float qx,
                                           float qy, float qz);

/* ray-box, the BVH node test. box holds the minimum corner x, y, z, then the
 * maximum one; the box is closed. The ray is origin + t * dir, asked for t in
 * [t_min, t_max], both included (t_max may be +infinity). Returns 0 miss, 1
 * hit, 2 a touch (the ray meets only the box's surface, or only at t_min or
 * t_max), and on a hit writes t[0], where the ray enters the box within the
 * range, and t[1], where it leaves it. Declare policy "conservative" for a
 * node test that may hit a box the ray misses (its false hits are counted
 * as cost, never reported), "closed" for an exact test. */
typedef int (*polyaudit_ray_box_fn)(const double box[6], const double origin[3], const double dir[3], double t_min,
                                    double t_max, double t[2]);
typedef int (*polyaudit_ray_box_f32_fn)(const float box[6], const float origin[3], const float dir[3], float t_min,
                                        float t_max, float t[2]);

/* ray-mesh, the nearest hit. xyz holds n vertices as x0,y0,z0,...; tri holds
 * m faces as three vertex indices each (the mesh may be open). The ray is
 * origin + t * dir for t in the declared range (see t_min below). Returns 0
 * miss, 1 hit, 2 hit on an edge or a vertex, and on a hit writes the nearest
 * hit's t and its face (an index below m). A ray through an edge or vertex
 * that several faces share may name any of them. */
typedef int (*polyaudit_ray_mesh_fn)(const double* xyz, size_t n, const unsigned* tri, size_t m, const double origin[3],
                                     const double dir[3], double* t, unsigned* face);
typedef int (*polyaudit_ray_mesh_f32_fn)(const float* xyz, size_t n, const unsigned* tri, size_t m,
                                         const float origin[3], const float dir[3], float* t, unsigned* face);

/* ray-mesh with the spawn signature (declare spawn_face = 1): the same, and
 * spawn_face, the face a secondary ray leaves, or -1 for a primary ray. A
 * spawn case's origin is a point of that face as a lane rounds it (a few
 * ulps off its plane, on either side), its direction a unit vector off the
 * face; its nearest hit is the nearest face met exactly beyond the origin
 * (t > 0, whatever the declared t range) other than spawn_face. Hitting
 * spawn_face is self-hit; missing a face that lies beyond, skipped-surface.
 * A function that is not told the face (the signature above) gets the same
 * cases and is judged alike: it can only trade one class for the other. */
typedef int (*polyaudit_ray_mesh_spawn_fn)(const double* xyz, size_t n, const unsigned* tri, size_t m,
                                           const double origin[3], const double dir[3], long spawn_face, double* t,
                                           unsigned* face);
typedef int (*polyaudit_ray_mesh_spawn_f32_fn)(const float* xyz, size_t n, const unsigned* tri, size_t m,
                                               const float origin[3], const float dir[3], long spawn_face, float* t,
                                               unsigned* face);

/* Batch forms (optional; point-in-polygon, point-in-convex-polygon,
 * point-in-triangle, ray-triangle and ray-polygon). A library that exports
 * SYMBOL_batch beside a function SYMBOL has the batch form called instead, on
 * `count` cases of one layout (n vertices each) at a time, as structure of
 * arrays: SIMD or packet code audited in its real form. answers[k] gets what
 * the scalar function returns for case k (and t[k] its t). Every case goes
 * through it, a case asked alone too (count 1). A crash in a batch is pinned
 * on its case: polyaudit asks the case it blames again, alone.
 *   point kinds: xy holds count polygons (polygon k at xy + 2 n k), q count
 *     queries (qx, qy at q + 2 k);
 *   ray kinds: xyz holds count polygons (at xyz + 3 n k), origins and dirs
 *     count points each (at + 3 k). */
typedef void (*polyaudit_point_batch_fn)(const double* xy, size_t n, const double* q, size_t count, int* answers);
typedef void (*polyaudit_point_batch_f32_fn)(const float* xy, size_t n, const float* q, size_t count, int* answers);
typedef void (*polyaudit_ray_batch_fn)(const double* xyz, size_t n, const double* origins, const double* dirs,
                                       size_t count, int* answers, double* t);
typedef void (*polyaudit_ray_batch_f32_fn)(const float* xyz, size_t n, const float* origins, const float* dirs,
                                           size_t count, int* answers, float* t);

/* Any of the above, as stored in a table entry. */
typedef void (*polyaudit_any_fn)(void);

struct polyaudit_info {
  int abi_version;       /* POLYAUDIT_ABI_VERSION */
  const char* name;      /* stable name for reports and the corpus: [A-Za-z0-9._-]+ */
  polyaudit_any_fn fn;   /* table entries: the function; NULL beside a symbol `f` (f is used) */
  const char* kind;      /* "point-in-polygon", "point-in-convex-polygon", "point-in-triangle",
                            "ray-triangle", "ray-polygon", "barycentric", "affine-barycentric",
                            "point-in-polyhedron", "ray-box", "ray-mesh" */
  const char* scalar;    /* "double" (default) or "float": which signature fn has */
  const char* policy;    /* boundary convention: "closed" (default), "open", "half-open",
                            "reports-boundary", "any"; ray-box also "conservative" */
  const char* fill_rule; /* point-in-polygon, -multipolygon, -polyhedron and ray-polygon: "evenodd"
                            (default) or "nonzero" */
  /* Rays: the hits counted are those with t_min < t <= t_max (t_min <= t when
   * t_min_inclusive). Defaults: t_min = 0 exclusive, as renderers do; t_max =
   * 0 means no upper bound (+infinity). */
  double t_min;
  int t_min_inclusive;
  double t_max;
  /* The inputs the function is documented for, comma-separated; cases outside
   * are not generated for it (the report counts them). NULL: every input.
   *   simple         no self-intersection and no repeated vertex
   *   convex         convex, in either orientation (implies simple)
   *   nondegenerate  non-zero area (triangles: not collinear)
   *   finite         every coordinate finite
   *   valid          polygons and multipolygons valid in the OGC sense: every
   *                  ring simple with non-zero area, holes inside their shell,
   *                  no two rings crossing or sharing an edge (they may touch
   *                  at points), decided exactly
   *   magnitude=A..B every non-zero coordinate has A <= |x| <= B, where A and
   *                  B are numbers or powers of two written 2^E (2^-60..2^60) */
  const char* domain;
  /* Version 3. ray-mesh: nonzero when fn has the spawn signature (above).
   * A table's entries all have the version of its first. */
  int spawn_face;
};

#ifdef __cplusplus
}
#endif

#endif /* POLYAUDIT_PLUGIN_H */
