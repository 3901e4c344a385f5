/* A real library as a plugin: Intel Embree 3's ray/triangle intersection
 * (rtcIntersect1 on a scene of one triangle), in its default mode and with
 * RTC_SCENE_FLAG_ROBUST ("avoid optimizations that reduce arithmetic
 * accuracy"). Embree computes in float, so these are `_f32` signatures.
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

static int intersect(const float* xyz, size_t n, const float o[3], const float dir[3], float* t,
                     enum RTCSceneFlags flags) {
  if (n != 3) return POLYAUDIT_REFUSED;
  RTCDevice dev = device();
  if (!dev) return POLYAUDIT_REFUSED;
  RTCScene scene = rtcNewScene(dev);
  rtcSetSceneFlags(scene, flags);
  RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  float* v = (float*)rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3);
  unsigned* index =
      (unsigned*)rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 1);
  for (int k = 0; k < 9; ++k) v[k] = xyz[k];
  index[0] = 0, index[1] = 1, index[2] = 2;
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);

  struct RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  struct RTCRayHit rh;
  rh.ray.org_x = o[0], rh.ray.org_y = o[1], rh.ray.org_z = o[2];
  rh.ray.dir_x = dir[0], rh.ray.dir_y = dir[1], rh.ray.dir_z = dir[2];
  rh.ray.tnear = 0, rh.ray.tfar = INFINITY, rh.ray.time = 0;
  rh.ray.mask = 0xffffffffu, rh.ray.id = 0, rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  rtcReleaseScene(scene);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return 0;
  *t = rh.ray.tfar;
  return 1;
}

int embree_ray(const float* xyz, size_t n, const float o[3], const float d[3], float* t) {
  return intersect(xyz, n, o, d, t, RTC_SCENE_FLAG_NONE);
}

int embree_ray_robust(const float* xyz, size_t n, const float o[3], const float d[3], float* t) {
  return intersect(xyz, n, o, d, t, RTC_SCENE_FLAG_ROBUST);
}

#define EMBREE_ENTRY(FN, NAME)                                                                              \
  {                                                                                                         \
    .abi_version = POLYAUDIT_ABI_VERSION, .name = NAME, .fn = (polyaudit_any_fn)FN, .kind = "ray-triangle", \
    .scalar = "float", .policy = "any", .t_min = 0, .t_min_inclusive = 1, .domain = "magnitude=0..2^60"     \
  }

const struct polyaudit_info polyaudit_plugins[] = {
    EMBREE_ENTRY(embree_ray, "embree"), EMBREE_ENTRY(embree_ray_robust, "embree-robust"), {.name = NULL}};
