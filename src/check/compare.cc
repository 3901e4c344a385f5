#include "polyaudit/check/compare.h"

#include <cmath>
#include <limits>

#include "polyaudit/oracle/oracle.h"

namespace polyaudit {
namespace {

constexpr Mismatches bit(Mismatch m) { return Mismatches(m); }

/// The Side implied by lambdas (closed convention: inside iff all >= 0).
Side side_of_lambda(const std::array<double, 3>& l) {
  if (l[0] < 0 || l[1] < 0 || l[2] < 0) return Side::outside;
  if (l[0] == 0 || l[1] == 0 || l[2] == 0) return Side::boundary;
  return Side::inside;
}

/// Spacing of the lane's floating-point numbers at |x| (normal range floor).
double lane_ulp(double x, Lane lane) {
  const int digits = lane == Lane::float32 ? 24 : 53;
  const int min_exp = lane == Lane::float32 ? -126 : -1022;
  int e = min_exp + 1;                       // 0: the subnormal spacing
  if (x != 0) std::frexp(std::fabs(x), &e);  // |x| in [2^(e-1), 2^e)
  return std::ldexp(1.0, std::max(e - 1, min_exp) - digits + 1);
}

Mismatches compare_side(Policy policy, Side expected, Side got) {
  if (expected == Side::boundary) return boundary_answer_allowed(policy, got) ? 0 : bit(Mismatch::boundary_policy);
  if (got == Side::boundary) return bit(Mismatch::false_boundary);
  return got == expected ? 0 : bit(Mismatch::misclassified);
}

Side as_side(Hit h) { return h == Hit::hit ? Side::inside : (h == Hit::boundary ? Side::boundary : Side::outside); }

/// A ray answer against the truth: the range decides first (t = min by
/// min_inclusive, where "boundary" is also accepted), then the edge policy,
/// then the returned t.
Mismatches compare_ray(const Impl& impl, const Truth& truth, const RayAnswer& got, const CompareOptions& opt) {
  if (int(got.hit) < 0 || int(got.hit) > 2) return bit(Mismatch::invalid_answer);
  if (got.hit != Hit::miss && !std::isfinite(got.t)) return bit(Mismatch::invalid_answer);
  // A ray in the plane, or a zero-area or non-planar polygon: any valid answer
  if (truth.meet == PlaneMeet::in_plane || truth.meet == PlaneMeet::undefined ||
      has(truth.degeneracy, Degeneracy::degenerate_polygon))
    return 0;
  const bool meets = truth.meet == PlaneMeet::crosses || truth.meet == PlaneMeet::origin_on_plane;
  const RangePlace place = meets ? range_place(truth, impl.t_range) : RangePlace::below;
  const bool at_min = place == RangePlace::at_min;
  if (place == RangePlace::below || place == RangePlace::above || (at_min && !impl.t_range.min_inclusive)) {
    // Outside the declared range every answer but a miss is wrong; t = t_min itself is a boundary case
    if (got.hit == Hit::miss) return 0;
    return bit(at_min ? Mismatch::boundary_policy : Mismatch::misclassified);
  }
  const Side spatial = exact_side(truth, impl.fill_rule);
  const Side answered = as_side(got.hit);
  Mismatches m = 0;
  if (!(at_min && spatial == Side::inside && answered == Side::boundary))
    m = compare_side(impl.policy, spatial, answered);
  if (got.hit != Hit::miss && spatial != Side::outside && t_error_ulps(truth.t, got.t, impl.lane) > opt.max_t_ulps)
    m |= bit(Mismatch::t_error);
  return m;
}

Mismatches compare_lambda(const Impl& impl, const Truth& truth, const BarycentricAnswer& got,
                          const std::array<mpq_class, 3>& exact, bool after_affine, const CompareOptions& opt) {
  // "degenerate" for a triangle that is not: lambda is infinitely wrong
  if (got.degenerate) return bit(Mismatch::barycentric_error);
  for (double l : got.lambda)
    if (std::isnan(l)) return bit(Mismatch::invalid_answer);
  Mismatches m = 0;
  const Side expected = exact_side(truth, FillRule::evenodd);
  const Side implied = side_of_lambda(got.lambda);
  // A lambda below the lane's smallest subnormal rounds to 0 even when exact:
  // answering 0 there is the best a lambda can do, so it is no false boundary.
  std::array<double, 3> rounded;
  for (int k = 0; k < 3; ++k)
    rounded[k] = impl.lane == Lane::float32 ? double(float(exact[k].get_d())) : exact[k].get_d();
  const bool zero_by_rounding = expected != Side::boundary && side_of_lambda(rounded) == Side::boundary;
  Mismatches sides = 0;
  if (!(zero_by_rounding && implied == Side::boundary)) sides = compare_side(impl.policy, expected, implied);
  if (sides) m |= after_affine ? bit(Mismatch::affine_flip) : sides;
  if (barycentric_error_ulps(exact, got, impl.lane) > opt.max_ulps) m |= bit(Mismatch::barycentric_error);
  return m;
}

}  // namespace

std::string_view name(FlipCause c) { return c == FlipCause::transform_rounding ? "transform-rounding" : "inside-test"; }

FlipCause flip_cause(const Impl& impl, const Case& c, const Truth& truth) {
  if (!impl.affine_transform) return FlipCause::inside_test;
  Case image;
  image.kind = Kind::affine_barycentric;
  for (Point3 v : c.polygon3) image.polygon3.push_back(impl.affine_transform(c.transform, v));
  image.query3 = impl.affine_transform(c.transform, c.query3);  // the identity transform is the default
  const Truth rounded = cgal_truth(image);
  if (rounded.triangle_degenerate) return FlipCause::transform_rounding;  // the image collapsed
  return exact_side(rounded, FillRule::evenodd) == exact_side(truth, FillRule::evenodd) ? FlipCause::inside_test
                                                                                        : FlipCause::transform_rounding;
}

bool class_applies(const Impl& impl, Kind k, Mismatch m) {
  switch (m) {
    case Mismatch::boundary_policy: return impl.policy != Policy::any || is_ray_kind(k);
    case Mismatch::partition: return is_point_kind(k);
    case Mismatch::watertight: return is_ray_kind(k);
    case Mismatch::affine_flip: return k == Kind::affine_barycentric;
    case Mismatch::barycentric_error: return is_barycentric_kind(k);
    case Mismatch::t_error: return is_ray_kind(k);
    case Mismatch::crash:
    case Mismatch::timeout: return !impl.plugin.empty();
    default: return true;
  }
}

std::string_view name(Mismatch m) {
  switch (m) {
    case Mismatch::misclassified: return "misclassified";
    case Mismatch::false_boundary: return "false-boundary";
    case Mismatch::boundary_policy: return "boundary-policy";
    case Mismatch::partition: return "partition";
    case Mismatch::watertight: return "watertight";
    case Mismatch::inconsistent: return "inconsistent";
    case Mismatch::affine_flip: return "affine-flip";
    case Mismatch::barycentric_error: return "barycentric-error";
    case Mismatch::invalid_answer: return "invalid-answer";
    case Mismatch::t_error: return "t-error";
    case Mismatch::crash: return "crash";
    case Mismatch::timeout: return "timeout";
  }
  return "?";
}

std::vector<std::string> mismatch_names(Mismatches set) {
  std::vector<std::string> out;
  for (Mismatch m : kAllMismatches)
    if (has(set, m)) out.emplace_back(name(m));
  return out;
}

bool boundary_answer_allowed(Policy policy, Side got) {
  switch (policy) {
    case Policy::closed: return got != Side::outside;
    case Policy::open: return got != Side::inside;
    case Policy::reports_boundary: return got == Side::boundary;
    case Policy::half_open:  // judged over a partition, not per case
    case Policy::any: return true;
  }
  return true;
}

double barycentric_error_ulps(const std::array<mpq_class, 3>& exact, const BarycentricAnswer& got, Lane lane) {
  if (got.degenerate) return std::numeric_limits<double>::infinity();
  double scale = 0;
  for (const mpq_class& l : exact) scale = std::max(scale, std::fabs(l.get_d()));
  const double unit = lane_ulp(scale, lane);
  double worst = 0;
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(got.lambda[k])) return std::numeric_limits<double>::infinity();
    // |got - exact| exactly in rationals, then rounded once
    const mpq_class err = abs(mpq_class(got.lambda[k]) - exact[k]);
    worst = std::max(worst, err.get_d() / unit);
  }
  return worst;
}

double t_error_ulps(const mpq_class& exact, double got, Lane lane) {
  if (!std::isfinite(got)) return std::numeric_limits<double>::infinity();
  const mpq_class err = abs(mpq_class(got) - exact);  // exactly, then rounded once
  return err.get_d() / lane_ulp(exact.get_d(), lane);
}

Mismatches compare(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                   const CompareOptions& opt) {
  if (got.outcome == Outcome::crashed) return bit(Mismatch::crash);
  if (got.outcome == Outcome::timed_out) return bit(Mismatch::timeout);
  if (is_point_kind(c.kind)) {
    if (int(got.side) < 0 || int(got.side) > 2) return bit(Mismatch::invalid_answer);
    return compare_side(impl.policy, exact_side(truth, impl.fill_rule), got.side);
  }
  if (is_ray_kind(c.kind)) return compare_ray(impl, truth, got.ray, opt);
  // A zero-area triangle has no lambda: the contract is to answer "degenerate"
  if (truth.triangle_degenerate) return got.bary.degenerate ? 0 : bit(Mismatch::invalid_answer);
  if (c.kind == Kind::barycentric) return compare_lambda(impl, truth, got.bary, truth.lambda, false, opt);
  // affine-barycentric: against the lambda of the untransformed input
  if (truth.image_degenerate || has(truth.degeneracy, Degeneracy::non_planar)) return 0;
  return compare_lambda(impl, truth, got.bary, truth.lambda, true, opt);
}

}  // namespace polyaudit
