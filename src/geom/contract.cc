#include "polyaudit/geom/contract.h"

#include <array>
#include <utility>

namespace polyaudit {
namespace {

template <class E, std::size_t N>
std::optional<E> parse(const std::array<std::pair<E, std::string_view>, N>& table, std::string_view s) {
  for (auto& [e, n] : table)
    if (n == s) return e;
  return std::nullopt;
}
template <class E, std::size_t N>
std::string_view lookup(const std::array<std::pair<E, std::string_view>, N>& table, E e) {
  for (auto& [v, n] : table)
    if (v == e) return n;
  return "?";
}

constexpr std::array<std::pair<Policy, std::string_view>, 5> kPolicyNames{{
    {Policy::closed, "closed"},
    {Policy::open, "open"},
    {Policy::half_open, "half-open"},
    {Policy::reports_boundary, "reports-boundary"},
    {Policy::any, "any"},
}};
constexpr std::array<std::pair<FillRule, std::string_view>, 2> kFillNames{{
    {FillRule::evenodd, "evenodd"},
    {FillRule::nonzero, "nonzero"},
}};
constexpr std::array<std::pair<Kind, std::string_view>, 7> kKindNames{{
    {Kind::point_in_polygon, "point-in-polygon"},
    {Kind::point_in_convex_polygon, "point-in-convex-polygon"},
    {Kind::point_in_triangle, "point-in-triangle"},
    {Kind::ray_triangle, "ray-triangle"},
    {Kind::ray_polygon, "ray-polygon"},
    {Kind::barycentric, "barycentric"},
    {Kind::affine_barycentric, "affine-barycentric"},
}};

}  // namespace

std::string_view name(Policy p) { return lookup(kPolicyNames, p); }
std::string_view name(FillRule f) { return lookup(kFillNames, f); }
std::string_view name(Kind k) { return lookup(kKindNames, k); }
std::optional<Policy> parse_policy(std::string_view s) { return parse(kPolicyNames, s); }
std::optional<FillRule> parse_fill_rule(std::string_view s) { return parse(kFillNames, s); }
std::optional<Kind> parse_kind(std::string_view s) { return parse(kKindNames, s); }

}  // namespace polyaudit
