#pragma once
// Each layout's side of the plugin ABI (include/polyaudit/plugin.h), as its
// kind module (kinds/kind_module.h) takes it: the child's call of a
// signature on a request's doubles, and the host's reading of the answer.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "impl/registry.h"

namespace polyaudit::kind_calls {

/// The child's call of the double signature `fn` on a request's doubles d
/// (the case's coordinates, then a multipolygon's ring starts; n vertices):
/// its return code, and t or lambda in values[0..2].
std::int32_t polygon_double(void* fn, std::vector<double>& d, std::size_t n, double* values);
std::int32_t multipolygon_double(void* fn, std::vector<double>& d, std::size_t n, double* values);
std::int32_t ray_double(void* fn, std::vector<double>& d, std::size_t n, double* values);
std::int32_t barycentric_double(void* fn, std::vector<double>& d, std::size_t n, double* values);
std::int32_t polyhedron_double(void* fn, std::vector<double>& d, std::size_t n, double* values);
std::int32_t box_double(void* fn, std::vector<double>& d, std::size_t n, double* values);       ///< t, t_exit
std::int32_t ray_mesh_double(void* fn, std::vector<double>& d, std::size_t n, double* values);  ///< t, face
/// ray-mesh's spawn signature: also told a spawn case's spawn face (-1 for a primary ray).
std::int32_t ray_mesh_spawn_double(void* fn, std::vector<double>& d, std::size_t n, double* values);

/// The same for the _f32 signature, on f, d converted to floats exactly.
std::int32_t polygon_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n, float* values);
std::int32_t multipolygon_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                                float* values);
std::int32_t ray_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n, float* values);
std::int32_t barycentric_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                               float* values);
std::int32_t polyhedron_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                              float* values);
std::int32_t box_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n, float* values);
std::int32_t ray_mesh_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                            float* values);
std::int32_t ray_mesh_spawn_float(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                                  float* values);

/// The answer of a return code and values, per answer type (a return code
/// outside the answer set stays out of it: invalid-answer).
void side_answer(std::int32_t ret, const double* values, ImplAnswer& a);
void hit_answer(std::int32_t ret, const double* values, ImplAnswer& a);
void lambda_answer(std::int32_t ret, const double* values, ImplAnswer& a);
void box_answer(std::int32_t ret, const double* values, ImplAnswer& a);       ///< values: t, t_exit
void mesh_hit_answer(std::int32_t ret, const double* values, ImplAnswer& a);  ///< values: t, face

/// Why an answer cannot come from the signature ("" if it can).
std::string side_out_of_range(const ImplAnswer& a);
std::string hit_out_of_range(const ImplAnswer& a);
std::string lambda_out_of_range(const ImplAnswer& a);

/// How an answer on a trivial case (inside, or outside; a ray's hit at t)
/// is wrong ("" if it is right, up to a rounding no trivial case can have).
std::string side_wrong_on_trivial(bool inside, double t, const ImplAnswer& a);
std::string hit_wrong_on_trivial(bool inside, double t, const ImplAnswer& a);
std::string lambda_wrong_on_trivial(bool inside, double t, const ImplAnswer& a);
/// A box: the hit must enter at 1 and leave at 3; the miss may be a hit (a conservative test's).
std::string box_wrong_on_trivial(bool inside, double t, const ImplAnswer& a);
/// A mesh: face 0 at t, or a miss.
std::string mesh_hit_wrong_on_trivial(bool inside, double t, const ImplAnswer& a);

}  // namespace polyaudit::kind_calls
