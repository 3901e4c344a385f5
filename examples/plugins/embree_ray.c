/* A real library as a plugin: Intel Embree 3's ray/triangle intersection
 * (rtcIntersect1 on a scene of one triangle: ray-triangle) and its nearest
 * hit on a mesh (the whole mesh one geometry, its BVH Embree's own:
 * ray-mesh), each in its default mode and with RTC_SCENE_FLAG_ROBUST ("avoid
 * optimizations that reduce arithmetic accuracy"). Embree computes in
 * float, so these are `_f32` signatures. For the spawn check, embree-mesh-
 * spawn has the spawn signature: robust, and an intersection filter passes
 * over the face a secondary ray leaves (by its primID, as Embree's own
 * tutorials skip self-intersections); the other two are not told the face,
 * so a secondary ray from just behind it hits it again.
 *   polyaudit audit --plugin build/examples/libexample_embree_ray.so
 * Built only where Debian's libembree-dev is installed (CMakeLists.txt).
 * Conventions as Embree documents them: hits count for tnear <= t <= tfar,
 * here [0, inf); no culling; nothing promised on edges (policy any: the
 * watertight check still asks that a ray through a shared edge hit some
 * face); coordinates within 2^60, since Embree asserts that rays lie
 * within 1.844e18 (its ray.valid()). One scene per call: slow, but every
 * call is independent. */
#include <embree3/rtcore.h>
#include <math.h>
#include <polyaudit/plugin.h>

static RTCDevice device(void) {
  static RTCDevice d = NULL;
  if (!d) d = rtcNewDevice("threads=1"); /* one child per plugin instance: no thread pool needed */
  return d;
}

/* An intersection context that knows the face a secondary ray leaves (-1: none). */
struct SpawnContext {
  struct RTCIntersectContext base; /* first: Embree hands the filter a pointer to it */
  long spawn_face;
};

/* The context filter: a hit on the spawn face is no hit. (The hits are in
 * SOA layout: primID is the sixth array of N.) */
static void pass_over_spawn_face(const struct RTCFilterFunctionNArguments* args) {
  const struct SpawnContext* context = (const struct SpawnContext*)args->context;
  for (unsigned i = 0; i < args->N; ++i)
    if (args->valid[i] && (long)((const unsigned*)args->hit)[5 * args->N + i] == context->spawn_face)
      args->valid[i] = 0;
}

/* The nearest hit of a ray on the mesh (n vertices, m faces), face spawn_face passed over: its t and face. */
static int intersect(const float* xyz, size_t n, const unsigned* tri, size_t m, const float o[3], const float dir[3],
                     long spawn_face, float* t, unsigned* face, enum RTCSceneFlags flags) {
  RTCDevice dev = device();
  if (!dev) return POLYAUDIT_REFUSED;
  RTCScene scene = rtcNewScene(dev);
  if (spawn_face >= 0) flags |= RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION;
  rtcSetSceneFlags(scene, flags);
  RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  float* v = (float*)rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), n);
  unsigned* index =
      (unsigned*)rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m);
  for (size_t k = 0; k < 3 * n; ++k) v[k] = xyz[k];
  for (size_t k = 0; k < 3 * m; ++k) index[k] = tri[k];
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);

  struct SpawnContext context;
  rtcInitIntersectContext(&context.base);
  context.spawn_face = spawn_face;
  if (spawn_face >= 0) context.base.filter = pass_over_spawn_face;
  struct RTCRayHit rh;
  rh.ray.org_x = o[0], rh.ray.org_y = o[1], rh.ray.org_z = o[2];
  rh.ray.dir_x = dir[0], rh.ray.dir_y = dir[1], rh.ray.dir_z = dir[2];
  rh.ray.tnear = 0, rh.ray.tfar = INFINITY, rh.ray.time = 0;
  rh.ray.mask = 0xffffffffu, rh.ray.id = 0, rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context.base, &rh);
  rtcReleaseScene(scene);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return 0;
  *t = rh.ray.tfar;
  *face = rh.hit.primID;
  return 1;
}

static const unsigned kOneTriangle[3] = {0, 1, 2};

int embree_ray(const float* xyz, size_t n, const float o[3], const float d[3], float* t) {
  unsigned face;
  return n == 3 ? intersect(xyz, 3, kOneTriangle, 1, o, d, -1, t, &face, RTC_SCENE_FLAG_NONE) : POLYAUDIT_REFUSED;
}

int embree_ray_robust(const float* xyz, size_t n, const float o[3], const float d[3], float* t) {
  unsigned face;
  return n == 3 ? intersect(xyz, 3, kOneTriangle, 1, o, d, -1, t, &face, RTC_SCENE_FLAG_ROBUST) : POLYAUDIT_REFUSED;
}

int embree_mesh(const float* xyz, size_t n, const unsigned* tri, size_t m, const float o[3], const float d[3], float* t,
                unsigned* face) {
  return intersect(xyz, n, tri, m, o, d, -1, t, face, RTC_SCENE_FLAG_NONE);
}

int embree_mesh_robust(const float* xyz, size_t n, const unsigned* tri, size_t m, const float o[3], const float d[3],
                       float* t, unsigned* face) {
  return intersect(xyz, n, tri, m, o, d, -1, t, face, RTC_SCENE_FLAG_ROBUST);
}

int embree_mesh_spawn(const float* xyz, size_t n, const unsigned* tri, size_t m, const float o[3], const float d[3],
                      long spawn_face, float* t, unsigned* face) {
  return intersect(xyz, n, tri, m, o, d, spawn_face, t, face, RTC_SCENE_FLAG_ROBUST);
}

#define EMBREE_ENTRY(FN, NAME, KIND, POLICY, SPAWN)                                                                  \
  {                                                                                                                  \
    .abi_version = POLYAUDIT_ABI_VERSION, .name = NAME, .fn = (polyaudit_any_fn)FN, .kind = KIND, .scalar = "float", \
    .policy = POLICY, .t_min = 0, .t_min_inclusive = 1, .domain = "magnitude=0..2^60", .spawn_face = SPAWN           \
  }

/* ray-mesh is judged closed (the only policy of a nearest hit): a ray
 * through a shared edge that misses every face there is a false miss. */
const struct polyaudit_info polyaudit_plugins[] = {
    EMBREE_ENTRY(embree_ray, "embree", "ray-triangle", "any", 0),
    EMBREE_ENTRY(embree_ray_robust, "embree-robust", "ray-triangle", "any", 0),
    EMBREE_ENTRY(embree_mesh, "embree-mesh", "ray-mesh", "closed", 0),
    EMBREE_ENTRY(embree_mesh_robust, "embree-mesh-robust", "ray-mesh", "closed", 0),
    EMBREE_ENTRY(embree_mesh_spawn, "embree-mesh-spawn", "ray-mesh", "closed", 1),
    {.name = NULL}};
