#include "plugin_host/kind_calls.h"

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "polyaudit/plugin.h"

namespace polyaudit::kind_calls {
namespace {

/// A multipolygon's ring starts, after its 2 n coordinates and its query.
const std::vector<std::size_t>& ring_starts(const std::vector<double>& d, std::size_t n) {
  static thread_local std::vector<std::size_t> starts;
  starts.assign(d.begin() + std::ptrdiff_t(2 * n + 2), d.end());
  if (starts.empty()) starts.push_back(0);  // no rings at all
  return starts;
}

/// A mesh's faces, after its 3 n coordinates and `query` more (a point's 3, a ray's 6).
const std::vector<unsigned>& mesh_faces(const std::vector<double>& d, std::size_t n, std::size_t query = 3) {
  static thread_local std::vector<unsigned> faces;
  faces.assign(d.begin() + std::ptrdiff_t(3 * n + query), d.end());
  return faces;
}

Side side_of(int r) {
  switch (r) {
    case 0: return Side::outside;
    case 1: return Side::inside;
    case 2: return Side::boundary;
  }
  return static_cast<Side>(100 + r);  // outside the answer set: invalid-answer
}

Hit hit_of(int r) {
  switch (r) {
    case 0: return Hit::miss;
    case 1: return Hit::hit;
    case 2: return Hit::boundary;
  }
  return static_cast<Hit>(100 + r);
}

}  // namespace

// --- the child's calls -------------------------------------------------------

std::int32_t polygon_double(void* fn, std::vector<double>& d, std::size_t n, double*) {
  return reinterpret_cast<polyaudit_point_fn>(fn)(d.data(), n, d[2 * n], d[2 * n + 1]);
}

std::int32_t multipolygon_double(void* fn, std::vector<double>& d, std::size_t n, double*) {
  const std::vector<std::size_t>& starts = ring_starts(d, n);
  return reinterpret_cast<polyaudit_multipolygon_fn>(fn)(d.data(), starts.data(), starts.size() - 1, d[2 * n],
                                                         d[2 * n + 1]);
}

std::int32_t ray_double(void* fn, std::vector<double>& d, std::size_t n, double* values) {
  return reinterpret_cast<polyaudit_ray_fn>(fn)(d.data(), n, &d[3 * n], &d[3 * n + 3], &values[0]);
}

std::int32_t barycentric_double(void* fn, std::vector<double>& d, std::size_t, double* values) {
  return reinterpret_cast<polyaudit_barycentric_fn>(fn)(d.data(), d[6], d[7], values);
}

std::int32_t polyhedron_double(void* fn, std::vector<double>& d, std::size_t n, double*) {
  const std::vector<unsigned>& faces = mesh_faces(d, n);
  return reinterpret_cast<polyaudit_polyhedron_fn>(fn)(d.data(), n, faces.data(), faces.size() / 3, d[3 * n],
                                                       d[3 * n + 1], d[3 * n + 2]);
}

std::int32_t polygon_float(void* fn, std::vector<float>& f, const std::vector<double>&, std::size_t n, float*) {
  return reinterpret_cast<polyaudit_point_f32_fn>(fn)(f.data(), n, f[2 * n], f[2 * n + 1]);
}

std::int32_t multipolygon_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n, float*) {
  const std::vector<std::size_t>& starts = ring_starts(d, n);
  return reinterpret_cast<polyaudit_multipolygon_f32_fn>(fn)(f.data(), starts.data(), starts.size() - 1, f[2 * n],
                                                             f[2 * n + 1]);
}

std::int32_t ray_float(void* fn, std::vector<float>& f, const std::vector<double>&, std::size_t n, float* values) {
  return reinterpret_cast<polyaudit_ray_f32_fn>(fn)(f.data(), n, &f[3 * n], &f[3 * n + 3], &values[0]);
}

std::int32_t barycentric_float(void* fn, std::vector<float>& f, const std::vector<double>&, std::size_t,
                               float* values) {
  return reinterpret_cast<polyaudit_barycentric_f32_fn>(fn)(f.data(), f[6], f[7], values);
}

std::int32_t polyhedron_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n, float*) {
  const std::vector<unsigned>& faces = mesh_faces(d, n);
  return reinterpret_cast<polyaudit_polyhedron_f32_fn>(fn)(f.data(), n, faces.data(), faces.size() / 3, f[3 * n],
                                                           f[3 * n + 1], f[3 * n + 2]);
}

namespace {

/// A spawn case's spawn face, sent after its faces (wire.cc), or -1.
long spawn_face_of(const std::vector<unsigned>& faces) { return faces.size() % 3 == 1 ? long(faces.back()) : -1; }

/// ray-mesh's two signatures in scalar S, as plugin.h declares them.
template <class S>
using PlainMeshFn = int (*)(const S*, std::size_t, const unsigned*, std::size_t, const S*, const S*, S*, unsigned*);
template <class S>
using SpawnMeshFn = int (*)(const S*, std::size_t, const unsigned*, std::size_t, const S*, const S*, long, S*,
                            unsigned*);
static_assert(std::is_same_v<PlainMeshFn<double>, polyaudit_ray_mesh_fn> &&
              std::is_same_v<PlainMeshFn<float>, polyaudit_ray_mesh_f32_fn> &&
              std::is_same_v<SpawnMeshFn<double>, polyaudit_ray_mesh_spawn_fn> &&
              std::is_same_v<SpawnMeshFn<float>, polyaudit_ray_mesh_spawn_f32_fn>);

/// A ray-mesh call in scalar S (xyz: the case's coordinates in S; the faces
/// from d): the plain signature, or the spawn signature told the spawn face.
template <class S, bool Spawn>
std::int32_t mesh_call(void* fn, const S* xyz, const std::vector<double>& d, std::size_t n, S* values) {
  const std::vector<unsigned>& faces = mesh_faces(d, n, 6);
  unsigned face = 0;
  const S* o = &xyz[3 * n];
  const std::int32_t r =
      Spawn ? reinterpret_cast<SpawnMeshFn<S>>(fn)(xyz, n, faces.data(), faces.size() / 3, o, o + 3,
                                                   spawn_face_of(faces), &values[0], &face)
            : reinterpret_cast<PlainMeshFn<S>>(fn)(xyz, n, faces.data(), faces.size() / 3, o, o + 3, &values[0], &face);
  values[1] = S(face);  // a float: exact below 2^24 faces
  return r;
}

}  // namespace

std::int32_t ray_mesh_double(void* fn, std::vector<double>& d, std::size_t n, double* values) {
  return mesh_call<double, false>(fn, d.data(), d, n, values);
}

std::int32_t ray_mesh_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                            float* values) {
  return mesh_call<float, false>(fn, f.data(), d, n, values);
}

std::int32_t ray_mesh_spawn_double(void* fn, std::vector<double>& d, std::size_t n, double* values) {
  return mesh_call<double, true>(fn, d.data(), d, n, values);
}

std::int32_t ray_mesh_spawn_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                                  float* values) {
  return mesh_call<float, true>(fn, f.data(), d, n, values);
}

std::int32_t box_double(void* fn, std::vector<double>& d, std::size_t, double* values) {
  // The box's six coordinates, the origin, the direction, t_min and t_max
  return reinterpret_cast<polyaudit_ray_box_fn>(fn)(&d[0], &d[6], &d[9], d[12], d[13], &values[0]);
}

std::int32_t box_float(void* fn, std::vector<float>& f, const std::vector<double>&, std::size_t, float* values) {
  return reinterpret_cast<polyaudit_ray_box_f32_fn>(fn)(&f[0], &f[6], &f[9], f[12], f[13], &values[0]);
}

// --- the host's reading ------------------------------------------------------

void side_answer(std::int32_t ret, const double*, ImplAnswer& a) { a.side = side_of(ret); }

void hit_answer(std::int32_t ret, const double* values, ImplAnswer& a) {
  a.ray.hit = hit_of(ret);
  a.ray.t = values[0];
}

void mesh_hit_answer(std::int32_t ret, const double* values, ImplAnswer& a) {
  a.ray.hit = hit_of(ret);
  a.ray.t = values[0];
  // A process plugin's face may be any double: one that is no index is an invalid answer, not a conversion's UB
  const double face = values[1];
  a.ray.face = face >= 0 && face < 0x1p53 && face == std::floor(face) ? std::int64_t(face)
                                                                      : std::numeric_limits<std::int64_t>::max();
}

void box_answer(std::int32_t ret, const double* values, ImplAnswer& a) {
  a.ray.hit = hit_of(ret);
  a.ray.t = values[0];
  a.ray.t_exit = values[1];
}

void lambda_answer(std::int32_t ret, const double* values, ImplAnswer& a) {
  a.bary.degenerate = ret != 0;
  a.bary.lambda = {values[0], values[1], values[2]};
}

std::string side_out_of_range(const ImplAnswer& a) {
  return int(a.side) < 0 || int(a.side) > 2 ? fmt::format("it returned {}", int(a.side) - 100) : "";
}

std::string hit_out_of_range(const ImplAnswer& a) {
  return int(a.ray.hit) < 0 || int(a.ray.hit) > 2 ? fmt::format("it returned {}", int(a.ray.hit) - 100) : "";
}

std::string lambda_out_of_range(const ImplAnswer&) { return ""; }  // every return code means "degenerate" or not

std::string side_wrong_on_trivial(bool inside, double, const ImplAnswer& a) {
  if (a.side == (inside ? Side::inside : Side::outside)) return "";
  return fmt::format("it answered {}, where the answer is {}", name(a.side), inside ? "inside" : "outside");
}

std::string hit_wrong_on_trivial(bool inside, double t, const ImplAnswer& a) {
  if ((a.ray.hit != Hit::miss) == inside && (!inside || std::fabs(a.ray.t - t) < 1e-3 * t)) return "";
  return fmt::format("it answered {} (t = {}), where the answer is {}", name(a.ray.hit), a.ray.t,
                     inside ? fmt::format("a hit at t = {}", t) : std::string("a miss"));
}

std::string mesh_hit_wrong_on_trivial(bool inside, double t, const ImplAnswer& a) {
  if (!inside && a.ray.hit == Hit::miss) return "";
  if (inside && a.ray.hit != Hit::miss && a.ray.face == 0 && std::fabs(a.ray.t - t) < 1e-3 * t) return "";
  return fmt::format("it answered {} (t = {}, face {}), where the answer is {}", name(a.ray.hit), a.ray.t, a.ray.face,
                     inside ? fmt::format("face 0 at t = {}", t) : std::string("a miss"));
}

std::string box_wrong_on_trivial(bool inside, double, const ImplAnswer& a) {
  // A conservative test may hit the box it passes: only the hit is checked
  if (!inside) return "";
  if (a.ray.hit != Hit::miss && std::fabs(a.ray.t - 1) < 1e-3 && std::fabs(a.ray.t_exit - 3) < 1e-3) return "";
  return fmt::format("it answered {} (t = {} .. {}), where the answer is a hit entering at t = 1, leaving at t = 3",
                     name(a.ray.hit), a.ray.t, a.ray.t_exit);
}

std::string lambda_wrong_on_trivial(bool inside, double, const ImplAnswer& a) {
  const std::array<double, 3> exact = inside ? std::array{0.5, 0.25, 0.25} : std::array{-1.5, 2.25, 0.25};
  for (int k = 0; k < 3; ++k)
    if (a.bary.degenerate || !(std::fabs(a.bary.lambda[k] - exact[k]) < 1e-3))
      return fmt::format("its lambda is not ({}, {}, {})", exact[0], exact[1], exact[2]);
  return "";
}

}  // namespace polyaudit::kind_calls
