#include "polyaudit/check/partition.h"

#include "polyaudit/oracle/oracle.h"
#include "polyaudit/oracle/predicates.h"

namespace polyaudit {
namespace {

Case cell_case(const Fan& fan, std::size_t i, bool rays) {
  Case c;
  if (rays) {
    c.kind = Kind::ray_triangle;
    c.polygon3 = fan.cells3[i];
    c.ray = fan.ray;
  } else {
    c.kind = Kind::point_in_triangle;
    c.polygon2 = fan.cells2[i];
    c.query2 = fan.query;
  }
  return c;
}

}  // namespace

FanVerdict check_partition(const Impl& impl, const Fan& fan, Scratch& s) {
  FanVerdict v;
  v.applicable = impl.policy == Policy::half_open && impl.point && applies(impl, Kind::point_in_triangle);
  if (!v.applicable) return v;
  for (std::size_t i = 0; i < fan.cells2.size(); ++i)
    if (run_impl(impl, cell_case(fan, i, false), s).side != Side::outside) ++v.claims;
  if (v.claims != 1) v.mismatch = Mismatches(Mismatch::partition);
  return v;
}

FanVerdict check_watertight(const Impl& impl, const Fan& fan, Scratch& s) {
  FanVerdict v;
  v.applicable = impl.policy != Policy::open && impl.ray && applies(impl, Kind::ray_triangle);
  if (!v.applicable) return v;
  for (std::size_t i = 0; i < fan.cells3.size(); ++i)
    if (run_impl(impl, cell_case(fan, i, true), s).ray.hit != Hit::miss) ++v.claims;
  const bool leak = v.claims == 0 || (impl.policy == Policy::half_open && v.claims > 1);
  if (leak) v.mismatch = Mismatches(Mismatch::watertight);
  return v;
}

/// Which way the direction d crosses a cell's plane, exactly.
Orientation crossing_sign(const Polygon3& cell, Point3 d) { return crossing_direction(cell[0], cell[1], cell[2], d); }

Premise fan_premise(const Fan& fan, bool rays) {
  const std::size_t n = rays ? fan.cells3.size() : fan.cells2.size();
  std::size_t on_boundary = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Case c = cell_case(fan, i, rays);
    const Truth a = cgal_truth(c), b = gmp_truth(c);
    if (!truth_difference(a, b).empty()) return Premise::oracles_disagree;
    if (rays && a.meet != PlaneMeet::crosses) return Premise::fails;
    if (a.boundary != Boundary::none)
      ++on_boundary;
    else if (covered(a.winding, FillRule::evenodd))
      return Premise::fails;  // inside a cell: not shared
  }
  if (rays) {
    // The ray must cross the surface there, not graze it: every cell's plane
    // crossed in the same direction (a flat fan always is)
    const Orientation first = crossing_sign(fan.cells3[0], fan.ray.direction);
    for (const Polygon3& cell : fan.cells3)
      if (first == Orientation::zero || crossing_sign(cell, fan.ray.direction) != first) return Premise::fails;
  }
  return on_boundary >= 2 ? Premise::holds : Premise::fails;
}

}  // namespace polyaudit
