#pragma once
// The classes a generated case was built for. The report counts cases per
// class; the oracle confirms the exact ones (see tests/generate/generators_test.cc).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace polyaudit {

enum class CaseClass : std::uint64_t {
  // where the query is
  exact_vertex = 1ull << 0,    ///< query exactly on a vertex
  exact_edge = 1ull << 1,      ///< query exactly on an edge (dyadic point of it)
  through_vertex = 1ull << 2,  ///< query's horizontal line through a vertex
  tangent_vertex = 1ull << 3,  ///< ... through a local y-extremum vertex
  near_hit = 1ull << 4,        ///< an exact configuration nudged by 1..256 ulps
  generic = 1ull << 5,         ///< a random grid point, no built-in degeneracy
  // the polygon
  convex = 1ull << 6,
  star_shaped = 1ull << 7,
  non_simple = 1ull << 8,       ///< star polygon {n/k}: regions of winding >= 2
  repeated_vertex = 1ull << 9,  ///< zero-length edges
  collinear_run = 1ull << 10,   ///< three or more collinear consecutive vertices
  zero_area = 1ull << 11,
  clockwise = 1ull << 12,
  large_n = 1ull << 13,  ///< 64 vertices or more
  // magnitudes (exact power-of-two maps, so degeneracies survive)
  huge = 1ull << 14,  ///< coordinates >= 2^40
  tiny = 1ull << 15,  ///< coordinates <= 2^-500
  subnormal = 1ull << 16,
  signed_zero = 1ull << 17,       ///< some zero coordinates are -0.0
  far_small_extent = 1ull << 18,  ///< |x| in 1e6..1e15, extent < 1
  mixed_exponent = 1ull << 19,    ///< x and y scaled by different powers of two
  // rays
  ray_edge = 1ull << 20,           ///< the ray passes exactly through an edge
  ray_vertex = 1ull << 21,         ///< the ray passes exactly through a vertex
  nearly_parallel = 1ull << 22,    ///< n . d within a few ulps of 0
  in_plane = 1ull << 23,           ///< the ray lies in the plane
  origin_on_plane = 1ull << 24,    ///< t = 0
  origin_near_plane = 1ull << 25,  ///< origin within ulps of the plane
  front_facing = 1ull << 26,
  back_facing = 1ull << 27,
  behind = 1ull << 28,  ///< the plane is behind the origin
  // lanes and transforms
  float_representable = 1ull << 29,   ///< every input is a float (float lanes)
  degenerate_transform = 1ull << 30,  ///< singular or near-singular affine map
  // transform families (affine-barycentric; a composition has several)
  rotation_rational = 1ull << 31,  ///< from a Pythagorean triple (rounded once to double)
  rotation_angle = 1ull << 32,     ///< from an angle (cos and sin rounded once)
  scale = 1ull << 33,              ///< powers of two, mirrors, integer factors
  shear = 1ull << 34,
  translation = 1ull << 35,  ///< small or huge (2^40)
  composition = 1ull << 36,  ///< two or three maps multiplied in double
  // multipolygons (point-in-multipolygon)
  hole_touching = 1ull << 37,   ///< a hole touches the outer ring at a vertex
  hole_on_outer = 1ull << 38,   ///< a hole edge collinear with an outer edge, or shared with it
  island = 1ull << 39,          ///< a ring inside a hole (nested islands)
  zero_area_ring = 1ull << 40,  ///< one ring has zero area (collinear or repeated vertices)
  repeated_ring = 1ull << 41,   ///< the same ring twice (a plugin that drops duplicates answers otherwise)
  closed_ring = 1ull << 42,     ///< rings closed as in GeoJSON: the last vertex repeats the first
  // meshes (point-in-polyhedron)
  exact_face = 1ull << 43,  ///< query exactly inside a face (a dyadic point of it)
  non_convex = 1ull << 44,  ///< an L-solid or a solid with a tunnel
  // ray-box
  zero_direction = 1ull << 45,  ///< a direction component is +0 or -0
  bvh_node = 1ull << 46,        ///< a BVH node: the bounds of triangles, the ray at a point of one
  range_end = 1ull << 47,       ///< the t range ends at a slab plane's t, rounded
  // ray-mesh
  spawn = 1ull << 48,       ///< a secondary ray: its origin a face's point as the lane rounds it (spawn_face)
  thin_layer = 1ull << 49,  ///< a spawn case with a face beyond the origin closer than 2^-4 of the mesh's size
};
using CaseClasses = std::uint64_t;

inline constexpr int kCaseClassCount = 50;

/// The transform-family classes, in bit order.
inline constexpr CaseClass kTransformFamilies[] = {CaseClass::rotation_rational,
                                                   CaseClass::rotation_angle,
                                                   CaseClass::scale,
                                                   CaseClass::shear,
                                                   CaseClass::translation,
                                                   CaseClass::composition,
                                                   CaseClass::degenerate_transform};

std::string_view name(CaseClass c);
/// The names of the classes in `set`, in bit order.
std::vector<std::string> case_class_names(CaseClasses set);
constexpr bool has(CaseClasses set, CaseClass c) { return (set & std::uint64_t(c)) != 0; }
constexpr void add(CaseClasses& set, CaseClass c) { set |= std::uint64_t(c); }

}  // namespace polyaudit
