#include "check/bucket.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>

#include <fmt/format.h>

#include "generate/case_class.h"
#include "geom/numerics.h"
#include "io/text_file.h"
#include "kinds/kind_module.h"
#include "oracle/predicates.h"

namespace polyaudit {
namespace {

/// The lane's limits: what "subnormal", "huge" and an ulp mean in its precision.
struct LaneScale {
  bool in_float;
  double min_normal, tiny, huge, overflowing;
};
LaneScale lane_scale(Lane lane) {
  if (lane == Lane::float32) return {true, FLT_MIN, std::ldexp(1.0, -60), std::ldexp(1.0, 20), std::ldexp(1.0, 62)};
  return {false, DBL_MIN, std::ldexp(1.0, -500), std::ldexp(1.0, 40), std::ldexp(1.0, 510)};
}

MagnitudeBand band_of(const std::vector<double>& xs, const LaneScale& s) {
  double largest = 0;
  bool subnormal = false;
  for (double x : xs) {
    const double a = std::fabs(x);
    if (!(a <= DBL_MAX)) return MagnitudeBand::overflowing;  // inf (a NaN never reaches a case)
    largest = std::max(largest, a);
    subnormal |= a != 0 && a < s.min_normal;
  }
  if (largest >= s.overflowing) return MagnitudeBand::overflowing;
  if (subnormal) return MagnitudeBand::subnormal;
  if (largest >= s.huge) return MagnitudeBand::huge;
  if (largest != 0 && largest < s.tiny) return MagnitudeBand::tiny;
  return MagnitudeBand::normal;
}

/// Whether the box [lo, hi]^2 meets segment ab: their bounding boxes
/// overlap, and the box's corners are not all strictly on one side (exactly).
bool box_meets_segment(Point2 lo, Point2 hi, Point2 a, Point2 b) {
  if (std::max(a.x, b.x) < lo.x || std::min(a.x, b.x) > hi.x || std::max(a.y, b.y) < lo.y || std::min(a.y, b.y) > hi.y)
    return false;
  int pos = 0, neg = 0;
  for (Point2 q : {lo, hi, Point2{lo.x, hi.y}, Point2{hi.x, lo.y}}) {
    const Orientation o = exact_orientation(a, b, q);
    pos += o != Orientation::negative, neg += o != Orientation::positive;
  }
  return pos > 0 && neg > 0;
}

/// near-vertex, near-edge or strict for a planar query off the boundary.
LocationClass near_planar(const Case& c, double h) {
  const Point2 q = c.query2, lo{q.x - h, q.y - h}, hi{q.x + h, q.y + h};
  const auto in_box = [&](Point2 v) { return v.x >= lo.x && v.x <= hi.x && v.y >= lo.y && v.y <= hi.y; };
  for (Point2 v : c.polygon2)
    if (in_box(v)) return LocationClass::near_vertex;
  for (std::size_t k = 0; k < ring_count(c); ++k) {
    const auto [first, last] = ring_span(c, k);
    for (std::size_t i = first; i < last; ++i)
      if (box_meets_segment(lo, hi, c.polygon2[i], c.polygon2[i + 1 == last ? first : i + 1]))
        return LocationClass::near_edge;
  }
  return LocationClass::strict;
}

double max_norm(Point3 a) { return std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)}); }

/// The same in 3D around p (the rounded hit point or the query), in doubles: a label, not a proof.
LocationClass near_spatial(const Polygon3& poly, Point3 p, double h) {
  for (Point3 v : poly)
    if (max_norm(v - p) <= h) return LocationClass::near_vertex;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point3 a = poly[i], e = poly[(i + 1) % poly.size()] - a;
    const double ee = dot(e, e);
    const double s = ee > 0 ? std::clamp(dot(p - a, e) / ee, 0.0, 1.0) : 0.0;
    if (max_norm(a + s * e - p) <= h) return LocationClass::near_edge;
  }
  return LocationClass::strict;
}

/// Newell's normal of a 3D polygon, in doubles.
Point3 newell_normal(const Polygon3& p) {
  Point3 n{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point3 a = p[i], b = p[(i + 1) % p.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n;
}

Traits planar_traits(const Case& c) {
  Traits t = 0;
  const auto [first, last] = ring_span(c, 0);
  double area = 0;
  for (std::size_t i = first; i < last; ++i) {
    const Point2 a = c.polygon2[i], b = c.polygon2[i + 1 == last ? first : i + 1];
    area += a.x * b.y - a.y * b.x;
  }
  if (area < 0) t |= std::uint32_t(Trait::clockwise);
  double mx = std::fabs(c.query2.x), my = std::fabs(c.query2.y);
  for (Point2 v : c.polygon2) mx = std::max(mx, std::fabs(v.x)), my = std::max(my, std::fabs(v.y));
  if (mx > 0 && my > 0 && std::abs(std::ilogb(mx) - std::ilogb(my)) >= 32) t |= std::uint32_t(Trait::mixed_exponent);
  return t;
}

Traits ray_traits(const Case& c, const Truth& truth) {
  Traits t = 0;
  if (truth.meet == PlaneMeet::behind) t |= std::uint32_t(Trait::behind);
  const Point3 n = newell_normal(c.polygon3), d = c.ray.direction;
  const double nd = dot(n, d);
  if (truth.meet == PlaneMeet::crosses && nd > 0) t |= std::uint32_t(Trait::back_facing);
  const bool exactly_parallel = truth.meet == PlaneMeet::parallel || truth.meet == PlaneMeet::in_plane;
  if (!exactly_parallel && std::fabs(nd) <= std::ldexp(std::sqrt(dot(n, n)) * std::sqrt(dot(d, d)), -20))
    t |= std::uint32_t(Trait::nearly_parallel);
  return t;
}

/// Traits every kind has: signed zeros, a far small extent, many vertices.
Traits common_traits(const Case& c, const std::vector<double>& xs) {
  Traits t = 0;
  for (double x : xs)
    if (x == 0 && std::signbit(x)) t |= std::uint32_t(Trait::signed_zero);
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY}, largest = 0;
  const auto extend = [&](int k, double v) { lo[k] = std::min(lo[k], v), hi[k] = std::max(hi[k], v); };
  const auto add2 = [&](Point2 p) {
    extend(0, p.x), extend(1, p.y), largest = std::max({largest, std::fabs(p.x), std::fabs(p.y)});
  };
  const auto add3 = [&](Point3 p) {
    extend(0, p.x), extend(1, p.y), extend(2, p.z), largest = std::max(largest, max_norm(p));
  };
  std::size_t vertices = c.polygon2.size() + c.polygon3.size();
  for (Point2 p : c.polygon2) add2(p);
  for (Point3 p : c.polygon3) add3(p);
  for (const Case& cell : c.cells) {
    for (Point2 p : cell.polygon2) add2(p);
    for (Point3 p : cell.polygon3) add3(p);
  }
  if (kind_row(c.kind).dims == 2) add2(c.query2);  // a 3D query is no vertex: only the extent of 2D cases takes it
  double extent = 0;
  for (int k = 0; k < 3; ++k)
    if (hi[k] >= lo[k]) extent = std::max(extent, hi[k] - lo[k]);
  if (extent > 0 && largest >= std::ldexp(extent, 20)) t |= std::uint32_t(Trait::far_small_extent);
  if (vertices >= 64) t |= std::uint32_t(Trait::large_n);
  return t;
}

LocationClass location_of(const Case& c, const Truth& t, const LaneScale& s) {
  if (t.boundary == Boundary::vertex) return LocationClass::on_vertex;
  if (t.boundary == Boundary::edge) return LocationClass::on_edge;
  if (t.boundary == Boundary::face) return LocationClass::on_face;
  if (is_cells_case(c)) return LocationClass::strict;  // a cells case's point is near every cell
  return kind_module(c.kind).near_location(c, t, s.in_float);
}

template <class E, std::size_t N>
std::vector<std::string> names_of(std::uint32_t set, const E (&all)[N]) {
  std::vector<std::string> out;
  for (E e : all)
    if (set & std::uint32_t(e)) out.emplace_back(name(e));
  return out;
}

/// on-edge, on-vertex and on-face: the location class already says them.
constexpr Degeneracies kLocationDegeneracies =
    std::uint32_t(Degeneracy::on_edge) | std::uint32_t(Degeneracy::on_vertex) | std::uint32_t(Degeneracy::on_face);

}  // namespace

std::string_view name(LocationClass l) {
  switch (l) {
    case LocationClass::on_vertex: return "on-vertex";
    case LocationClass::on_edge: return "on-edge";
    case LocationClass::near_vertex: return "near-vertex";
    case LocationClass::near_edge: return "near-edge";
    case LocationClass::strict: return "strict";
    case LocationClass::on_face: return "on-face";
  }
  return "?";
}

std::string_view name(MagnitudeBand b) {
  switch (b) {
    case MagnitudeBand::subnormal: return "subnormal";
    case MagnitudeBand::tiny: return "tiny";
    case MagnitudeBand::normal: return "normal";
    case MagnitudeBand::huge: return "huge";
    case MagnitudeBand::overflowing: return "overflowing";
  }
  return "?";
}

std::string_view name(Trait t) {
  switch (t) {
    case Trait::clockwise: return "clockwise";
    case Trait::signed_zero: return "signed-zero";
    case Trait::mixed_exponent: return "mixed-exponent";
    case Trait::far_small_extent: return "far-small-extent";
    case Trait::large_n: return "large-n";
    case Trait::nearly_parallel: return "nearly-parallel";
    case Trait::back_facing: return "back-facing";
    case Trait::behind: return "behind";
  }
  return "?";
}

std::vector<std::string> trait_names(Traits set) { return names_of(set, kAllTraits); }

BucketKey bucket_key(const Impl& impl, const Case& c, const Truth& t, Mismatches classes) {
  const LaneScale s = lane_scale(impl.lane);
  return {classes, location_of(c, t, s), band_of(case_coordinates(c), s)};
}

Traits case_traits(const Case& c, const Truth& t) {
  Traits traits = common_traits(c, case_coordinates(c));
  if (!is_cells_case(c)) traits |= kind_module(c.kind).traits(c, t);
  return traits;
}

namespace kind_buckets {

LocationClass near_planar_query(const Case& c, const Truth&, bool in_float) {
  const double m = std::max(std::fabs(c.query2.x), std::fabs(c.query2.y));
  return near_planar(c, kNearUlps * ulp(m == 0 ? DBL_TRUE_MIN : m, in_float));
}

LocationClass near_hit_point(const Case& c, const Truth& t, bool in_float) {
  if (t.meet != PlaneMeet::crosses && t.meet != PlaneMeet::origin_on_plane) return LocationClass::strict;
  const Point3 p{t.hit_point[0].get_d(), t.hit_point[1].get_d(), t.hit_point[2].get_d()};
  const double m = max_norm(p);
  return near_spatial(c.polygon3, p, kNearUlps * ulp(m == 0 ? DBL_TRUE_MIN : m, in_float));
}

LocationClass near_spatial_query(const Case& c, const Truth&, bool in_float) {
  const double m = max_norm(c.query3);
  return near_spatial(c.polygon3, c.query3, kNearUlps * ulp(m == 0 ? DBL_TRUE_MIN : m, in_float));
}

LocationClass near_mesh_query(const Case& c, const Truth&, bool in_float) {
  const double m = max_norm(c.query3);
  const double h = kNearUlps * ulp(m == 0 ? DBL_TRUE_MIN : m, in_float);
  LocationClass best = LocationClass::strict;
  for (const Face& f : c.faces) {
    const LocationClass l = near_spatial({c.polygon3[f[0]], c.polygon3[f[1]], c.polygon3[f[2]]}, c.query3, h);
    if (l == LocationClass::near_vertex) return l;
    if (l == LocationClass::near_edge) best = l;
  }
  return best;
}

Traits mesh(const Case& c, const Truth&) {
  double volume = 0;  // six times the signed volume, in doubles: a label, not a proof
  for (const Face& f : c.faces) volume += dot(c.polygon3[f[0]], cross(c.polygon3[f[1]], c.polygon3[f[2]]));
  return volume < 0 ? std::uint32_t(Trait::clockwise) : 0;
}

LocationClass near_box_entry(const Case& c, const Truth& t, bool in_float) {
  if (t.meet != PlaneMeet::crosses) return LocationClass::strict;
  const std::array<double, 3> lo{c.box.lo.x, c.box.lo.y, c.box.lo.z}, hi{c.box.hi.x, c.box.hi.y, c.box.hi.z};
  const std::array<double, 3> o{c.ray.origin.x, c.ray.origin.y, c.ray.origin.z},
      d{c.ray.direction.x, c.ray.direction.y, c.ray.direction.z};
  int near_planes = 0;  // the axes in which the entry point is within h of a plane
  for (int a = 0; a < 3; ++a) {
    const double p = mpq_class(o[a] + t.t * d[a]).get_d();
    const double h = kNearUlps * ulp(std::max(std::fabs(p), DBL_TRUE_MIN), in_float);
    near_planes += std::fabs(p - lo[a]) <= h || std::fabs(p - hi[a]) <= h;
  }
  return near_planes >= 3 ? LocationClass::near_vertex
                          : (near_planes == 2 ? LocationClass::near_edge : LocationClass::strict);
}

LocationClass near_mesh_hit(const Case& c, const Truth& t, bool in_float) {
  if (t.meet != PlaneMeet::crosses || t.index < 0) return LocationClass::strict;
  const Face& f = c.faces[std::size_t(t.index)];
  const Point3 o = c.ray.origin, d = c.ray.direction;
  const Point3 p{mpq_class(o.x + t.t * d.x).get_d(), mpq_class(o.y + t.t * d.y).get_d(),
                 mpq_class(o.z + t.t * d.z).get_d()};
  const double m = max_norm(p);
  return near_spatial({c.polygon3[f[0]], c.polygon3[f[1]], c.polygon3[f[2]]}, p,
                      kNearUlps * ulp(m == 0 ? DBL_TRUE_MIN : m, in_float));
}

Traits box(const Case& c, const Truth&) {
  const Point3 d = c.ray.direction;
  const double largest = max_norm(d);
  for (double v : {d.x, d.y, d.z})
    if (v != 0 && std::fabs(v) <= 0x1p-20 * largest) return std::uint32_t(Trait::nearly_parallel);
  return 0;
}

/// How near a boundary is near, relative to a case's largest coordinate, for the rewrites' sample.
constexpr double kRewriteNear = 0x1p-10;

bool planar_near_boundary(const Case& c) {
  double scale = std::max(std::fabs(c.query2.x), std::fabs(c.query2.y));
  for (Point2 v : c.polygon2) scale = std::max({scale, std::fabs(v.x), std::fabs(v.y)});
  return !(scale <= DBL_MAX) || near_planar(c, kRewriteNear * scale) != LocationClass::strict;
}

bool ray_near_boundary(const Case& c) {
  const Point3 o = c.ray.origin, d = c.ray.direction;
  const Point3 n = newell_normal(c.polygon3);
  double scale = max_norm(o);
  for (Point3 v : c.polygon3) scale = std::max(scale, max_norm(v));
  const double along = dot(n, d), size = max_norm(n) * max_norm(d);
  if (!(std::fabs(along) > kRewriteNear * size)) return true;  // nearly parallel (or not finite)
  const double t = dot(n, c.polygon3.front() - o) / along;
  if (!(std::fabs(t) * max_norm(d) > kRewriteNear * scale)) return true;  // the origin near the plane
  if (t < 0) return false;                                                // the plane well behind
  const Point3 p = o + t * d;
  return near_spatial(c.polygon3, p, kRewriteNear * std::max(scale, max_norm(p))) != LocationClass::strict;
}

Traits planar(const Case& c, const Truth&) { return planar_traits(c); }
Traits ray(const Case& c, const Truth& t) { return ray_traits(c, t); }
Traits none(const Case&, const Truth&) { return 0; }

}  // namespace kind_buckets

Shared common(const Shared& a, const Shared& b) {
  return {a.degeneracy & b.degeneracy, a.traits & b.traits, a.case_classes & b.case_classes};
}

void Prevalence::add(const Shared& s) {
  ++findings;
  for (std::size_t d = 0; d < std::size(kAllDegeneracies); ++d) degeneracy[d] += has(s.degeneracy, kAllDegeneracies[d]);
  for (std::size_t t = 0; t < std::size(kAllTraits); ++t) traits[t] += (s.traits & std::uint32_t(kAllTraits[t])) != 0;
  for (int c = 0; c < 64; ++c) case_classes[c] += (s.case_classes >> c) & 1;
}

void Prevalence::add(const Prevalence& p) {
  findings += p.findings;
  for (std::size_t d = 0; d < std::size(kAllDegeneracies); ++d) degeneracy[d] += p.degeneracy[d];
  for (std::size_t t = 0; t < std::size(kAllTraits); ++t) traits[t] += p.traits[t];
  for (int c = 0; c < 64; ++c) case_classes[c] += p.case_classes[c];
}

Shared Prevalence::at_least(double share) const {
  Shared s;
  const auto enough = [&](std::uint64_t n) { return findings && double(n) >= share * double(findings); };
  for (std::size_t d = 0; d < std::size(kAllDegeneracies); ++d)
    if (enough(degeneracy[d])) s.degeneracy |= std::uint32_t(kAllDegeneracies[d]);
  for (std::size_t t = 0; t < std::size(kAllTraits); ++t)
    if (enough(traits[t])) s.traits |= std::uint32_t(kAllTraits[t]);
  for (int c = 0; c < 64; ++c)
    if (enough(case_classes[c])) s.case_classes |= std::uint64_t(1) << c;
  return s;
}

namespace {

/// The names of what `s` holds, without what the key already says and
/// without what every float-lane case is (float-representable: not a trigger).
std::vector<std::string> shared_names(const BucketKey& k, const Shared& s, const std::vector<std::string>& skip) {
  std::vector<std::string> out;
  const auto add = [&](const std::string& n) {
    if (std::find(out.begin(), out.end(), n) == out.end() && std::find(skip.begin(), skip.end(), n) == skip.end() &&
        n != name(k.band))
      out.push_back(n);
  };
  for (const std::string& d : degeneracy_names(s.degeneracy & ~kLocationDegeneracies)) add(d);
  for (const std::string& t : trait_names(s.traits)) add(t);
  for (const std::string& c : case_class_names(s.case_classes & ~std::uint64_t(CaseClass::float_representable))) add(c);
  return out;
}

}  // namespace

std::string bucket_label(const BucketKey& k, const Shared& always, const Shared& mostly) {
  std::vector<std::string> parts = mismatch_names(k.classes);
  parts.emplace_back(name(k.location));
  parts.emplace_back(name(k.band));
  return fmt::format("{}", fmt::join(parts, " ")) + shared_label(k, always, mostly);
}

std::string shared_label(const BucketKey& k, const Shared& always, const Shared& mostly) {
  std::string label;
  const std::vector<std::string> all = shared_names(k, always, {});
  const std::vector<std::string> most = shared_names(k, mostly, all);
  if (!all.empty()) label += fmt::format("; always: {}", fmt::join(all, " "));
  if (!most.empty()) label += fmt::format("; mostly: {}", fmt::join(most, " "));
  return label;
}

nlohmann::json bucket_key_json(const BucketKey& k) {
  return {{"classes", mismatch_names(k.classes)},
          {"location", std::string(name(k.location))},
          {"band", std::string(name(k.band))}};
}

nlohmann::json shared_json(const Shared& s) {
  return {{"degeneracy", degeneracy_names(s.degeneracy & ~kLocationDegeneracies)},
          {"traits", trait_names(s.traits)},
          {"case_classes", case_class_names(s.case_classes)}};
}

std::string bucket_id(const Impl& impl, Kind kind, const BucketKey& k) {
  return content_hash(fmt::format("{}|{}|{}|{}", impl.name, name(impl.lane), name(kind), bucket_key_json(k).dump()));
}

}  // namespace polyaudit
