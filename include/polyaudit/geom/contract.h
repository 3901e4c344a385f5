#pragma once
// What an implementation promises and what it is asked: boundary
// conventions, fill rules and the test kinds.
#include <optional>
#include <string_view>

namespace polyaudit {

/// Boundary convention an implementation promises.
enum class Policy {
  closed,            ///< boundary points count as inside
  open,              ///< boundary points count as outside
  half_open,         ///< each boundary point belongs to exactly one cell sharing it
  reports_boundary,  ///< boundary points, and only they, are answered "boundary"
  any,               ///< no promise on boundary points
};

/// Which points a self-overlapping polygon covers.
enum class FillRule { evenodd, nonzero };

/// The fixed test kinds, as named in the CLI and in JSON.
enum class Kind {
  point_in_polygon,
  point_in_convex_polygon,
  point_in_triangle,
  ray_triangle,
  ray_polygon,
  barycentric,
  affine_barycentric,
};

inline constexpr Kind kAllKinds[] = {Kind::point_in_polygon,  Kind::point_in_convex_polygon,
                                     Kind::point_in_triangle, Kind::ray_triangle,
                                     Kind::ray_polygon,       Kind::barycentric,
                                     Kind::affine_barycentric};
inline constexpr Policy kAllPolicies[] = {Policy::closed, Policy::open, Policy::half_open, Policy::reports_boundary,
                                          Policy::any};

std::string_view name(Policy p);
std::string_view name(FillRule f);
std::string_view name(Kind k);

std::optional<Policy> parse_policy(std::string_view s);
std::optional<FillRule> parse_fill_rule(std::string_view s);
std::optional<Kind> parse_kind(std::string_view s);

/// True for the kinds whose query is a 2D point and whose answer is a Side.
constexpr bool is_point_kind(Kind k) {
  return k == Kind::point_in_polygon || k == Kind::point_in_convex_polygon || k == Kind::point_in_triangle;
}
/// True for the kinds whose query is a ray and whose answer is a Hit.
constexpr bool is_ray_kind(Kind k) { return k == Kind::ray_triangle || k == Kind::ray_polygon; }

}  // namespace polyaudit
