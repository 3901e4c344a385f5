#include "check/compare.h"

#include <bit>
#include <cassert>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "check/kind_comparisons.h"
#include "geom/numerics.h"
#include "kinds/kind_module.h"
#include "oracle/oracle.h"

namespace polyaudit {
namespace {

constexpr Mismatches bit(Mismatch m) { return Mismatches(m); }

/// The Side implied by lambdas (closed convention: inside iff all >= 0).
Side side_of_lambda(const std::array<double, 3>& l) {
  if (l[0] < 0 || l[1] < 0 || l[2] < 0) return Side::outside;
  if (l[0] == 0 || l[1] == 0 || l[2] == 0) return Side::boundary;
  return Side::inside;
}

/// Spacing of the lane's floating-point numbers at |x|.
double lane_ulp(double x, Lane lane) { return ulp(x, lane == Lane::float32); }

Mismatches compare_side(Policy policy, Side expected, Side got) {
  if (expected == Side::boundary) return boundary_answer_allowed(policy, got) ? 0 : bit(Mismatch::boundary_policy);
  if (got == Side::boundary) return bit(Mismatch::false_boundary);
  return got == expected ? 0 : bit(Mismatch::misclassified);
}

Side as_side(Hit h) { return h == Hit::hit ? Side::inside : (h == Hit::boundary ? Side::boundary : Side::outside); }

/// The lane's largest finite value: an exact t beyond it rounds to infinity.
double lane_max(Lane lane) { return lane == Lane::float32 ? double(FLT_MAX) : DBL_MAX; }

/// A hit's t error in ulps of the exact t (at t = 0: of zero_scale), in the
/// lane's precision (inf for a non-finite t; 0 for the infinity an exact t
/// beyond the lane's range rounds to).
double t_error_ulps(const mpq_class& exact, double got, Lane lane, double zero_scale) {
  if (std::isinf(got) && (got > 0 ? exact >= lane_max(lane) : exact <= -lane_max(lane))) return 0;  // its rounding
  if (!std::isfinite(got)) return std::numeric_limits<double>::infinity();
  const mpq_class err = abs(mpq_class(got) - exact);  // exactly, then rounded once
  // An ulp of 0 is the smallest subnormal: at t = 0 the unit is an ulp of the ray's extent instead
  return err.get_d() / lane_ulp(sgn(exact) == 0 ? zero_scale : exact.get_d(), lane);
}

/// The lambda error in ulps as defined in CompareOptions (inf if got is degenerate or NaN).
double lambda_error_ulps(const std::array<mpq_class, 3>& exact, const BarycentricAnswer& got, Lane lane) {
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

/// The comparator's questions about the exact rationals (t, lambda), asked
/// of the full truth (always answered) or of the lazy truth's bounds
/// (nullopt when they cannot tell). One comparison algorithm serves both.
struct ExactNumbers {
  const Truth& truth;
  double t_zero_scale = 1;  ///< ray kinds: the unit of a t-error at an exact t = 0 (t_scale_at_zero)
  std::optional<RangePlace> place(const RayRange& r) const { return range_place(truth, r); }
  std::optional<bool> t_exceeds(double got, Lane lane, double max, bool exit = false) const {
    return t_error_ulps(exit ? truth.t_exit : truth.t, got, lane, t_zero_scale) > max;
  }
  /// The sign of got - t (or t_exit): which way an answered t is off.
  std::optional<int> t_direction(double got, bool exit) const {
    if (std::isinf(got)) return got > 0 ? 1 : -1;
    return sgn(mpq_class(got) - (exit ? truth.t_exit : truth.t));
  }
  std::optional<bool> lambda_exceeds(const BarycentricAnswer& got, Lane lane, double max) const {
    return lambda_error_ulps(truth.lambda, got, lane) > max;
  }
  /// lambda rounded to the lane's precision has a zero and no negative
  std::optional<bool> rounds_to_boundary(Lane lane) const {
    std::array<double, 3> rounded;
    for (int k = 0; k < 3; ++k)
      rounded[k] = lane == Lane::float32 ? double(float(truth.lambda[k].get_d())) : truth.lambda[k].get_d();
    return side_of_lambda(rounded) == Side::boundary;
  }
};

using Wide = long double;

/// An error e in [lo, hi] (computed bounds, each within a few roundings)
/// against max * unit: whether e / unit > max, or nullopt too near to tell.
std::optional<bool> exceeds(Wide lo, Wide hi, double unit, double max) {
  if (!(max > 0x1p-900 && max < 0x1p900) || !(unit > 0) || !std::isfinite(unit)) return std::nullopt;
  constexpr Wide kSlack = 0x1p-40L;  // far above the roundings of the bounds and of get_d
  if (std::isfinite(hi) && hi / unit <= Wide(max) * (1 - kSlack)) return false;
  if (std::isfinite(lo) && lo >= 0x1p-1000L && lo / unit >= Wide(max) * (1 + kSlack)) return true;
  return std::nullopt;
}

/// Bounds on |got - x| for x in b.
std::pair<Wide, Wide> distance(double got, const Bound& b) {
  const Wide g = got, a = std::fabs(g - b.lo), c = std::fabs(g - b.hi);
  if (g >= b.lo && g <= b.hi) return {0, std::max(a, c)};
  return {std::min(a, c), std::max(a, c)};
}

/// The double next to d (finite, nonzero) toward zero: its magnitude's bits less one.
double next_toward_zero(double d) { return std::bit_cast<double>(std::bit_cast<std::uint64_t>(d) - 1); }

/// x rounded toward zero to a double: never across a power of two away from zero.
double toward_zero(Wide x) {
  double d = double(x);
  if (std::fabs(Wide(d)) > std::fabs(x)) d = next_toward_zero(d);  // d != 0: it is beyond x
  return d;
}

/// The one spacing of the lane at every |x| in [lo, hi], as get_d (which
/// truncates) gives it, or 0 when [lo, hi] spans binades (or 0, or
/// overflows). `open`: |x| is strictly below the larger end.
double common_ulp(Wide lo, Wide hi, Lane lane, bool open = false) {
  if (!(std::fabs(lo) <= Wide(DBL_MAX) && std::fabs(hi) <= Wide(DBL_MAX))) return 0;
  double a = toward_zero(lo), b = toward_zero(hi);
  if ((a < 0) != (b < 0) || a == 0 || b == 0) return 0;
  double& larger = std::fabs(a) > std::fabs(b) ? a : b;
  if (open) larger = next_toward_zero(larger);
  const double u = lane_ulp(a, lane);
  return lane_ulp(b, lane) == u ? u : 0;
}
double common_ulp(const Bound& b, Lane lane) { return common_ulp(b.lo, b.hi, lane, b.open); }

/// The spacing of the lane at max_k |lambda_k|, or 0 when the bounds cannot tell.
double largest_ulp(const std::array<Bound, 3>& lambda, Lane lane) {
  Wide smin = 0, smax = 0;
  bool open = true;  // the largest end is strict when every bound reaching it is
  for (const Bound& b : lambda) {
    const Wide low = (b.lo > 0 || b.hi < 0) ? std::min(std::fabs(b.lo), std::fabs(b.hi)) : 0;
    const Wide high = std::max(std::fabs(b.lo), std::fabs(b.hi));
    smin = std::max(smin, low);
    if (high > smax)
      smax = high, open = b.open;
    else if (high == smax)
      open = open && b.open;
  }
  return common_ulp(smin, smax, lane, open);
}

/// Bounds on max_k |got_k - lambda_k|; nullopt for a non-finite answer (infinitely wrong).
std::optional<std::pair<Wide, Wide>> largest_distance(const BarycentricAnswer& got,
                                                      const std::array<Bound, 3>& lambda) {
  Wide lo = 0, hi = 0;
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(got.lambda[k])) return std::nullopt;
    const auto [a, b] = distance(got.lambda[k], lambda[k]);
    lo = std::max(lo, a), hi = std::max(hi, b);
  }
  return std::pair{lo, hi};
}

struct BoundedNumbers {
  const QuickTruth& q;
  std::optional<RangePlace> place(const RayRange& r) const {
    const Wide lo = q.t.lo, hi = q.t.hi, min = r.min;
    if (hi < min) return RangePlace::below;
    if (lo == min && hi == min) return RangePlace::at_min;
    if (!(lo > min)) return std::nullopt;
    if (!std::isfinite(r.max) || hi <= Wide(r.max)) return RangePlace::within;
    if (lo > Wide(r.max)) return RangePlace::above;
    return std::nullopt;
  }
  std::optional<bool> t_exceeds(double got, Lane lane, double max, bool exit = false) const {
    const Bound& b = exit ? q.t_exit : q.t;
    if (std::isinf(got) && (got > 0 ? b.lo >= lane_max(lane) : b.hi <= -lane_max(lane))) return false;  // its rounding
    if (!std::isfinite(got)) return true;
    const auto [lo, hi] = distance(got, b);
    return exceeds(lo, hi, common_ulp(b, lane), max);
  }
  std::optional<int> t_direction(double got, bool exit) const {
    if (std::isinf(got)) return got > 0 ? 1 : -1;
    const Bound& b = exit ? q.t_exit : q.t;
    if (Wide(got) < b.lo) return -1;
    if (Wide(got) > b.hi) return 1;
    return std::nullopt;
  }
  std::optional<bool> lambda_exceeds(const BarycentricAnswer& got, Lane lane, double max) const {
    const std::optional<std::pair<Wide, Wide>> worst = largest_distance(got, q.lambda);
    if (!worst) return true;
    return exceeds(worst->first, worst->second, largest_ulp(q.lambda, lane), max);
  }
  /// Rounded lambda has a zero only where lambda is within the lanes' underflow
  std::optional<bool> rounds_to_boundary(Lane) const {
    for (const Bound& b : q.lambda)
      if (!(b.lo > 0x1p-140L || b.hi < -0x1p-140L)) return std::nullopt;
    return false;
  }
};

/// A ray answer against the truth: the range decides first (t = min by
/// min_inclusive, where "boundary" is also accepted), then the edge policy,
/// then the returned t.
template <class Numbers>
std::optional<Mismatches> compare_ray(const Impl& impl, const Truth& truth, const Numbers& num, const RayAnswer& got,
                                      const CompareOptions& opt) {
  if (int(got.hit) < 0 || int(got.hit) > 2) return bit(Mismatch::invalid_answer);
  if (got.hit != Hit::miss && !std::isfinite(got.t)) return bit(Mismatch::invalid_answer);
  // A ray in the plane, or a zero-area or non-planar polygon: any valid answer
  if (truth.meet == PlaneMeet::in_plane || truth.meet == PlaneMeet::undefined ||
      has(truth.degeneracy, Degeneracy::degenerate_polygon))
    return 0;
  const bool meets = truth.meet == PlaneMeet::crosses || truth.meet == PlaneMeet::origin_on_plane;
  const std::optional<RangePlace> place = meets ? num.place(impl.t_range) : RangePlace::below;
  if (!place) return std::nullopt;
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
  if (got.hit != Hit::miss && spatial != Side::outside) {
    const std::optional<bool> t_wrong = num.t_exceeds(got.t, impl.lane, opt.max_t_ulps);
    if (!t_wrong) return std::nullopt;
    if (*t_wrong) m |= bit(Mismatch::t_error);
  }
  return m;
}

/// An entry (or exit) t against the exact one: off by more than max ulps;
/// for a conservative test only when late (an exit: early), since padding
/// that widens the interval is what it is for.
template <class Numbers>
std::optional<bool> box_t_wrong(const Impl& impl, const Numbers& num, double got, bool exit, double max) {
  if (impl.policy == Policy::conservative) {
    const std::optional<int> dir = num.t_direction(got, exit);
    if (dir && (exit ? *dir >= 0 : *dir <= 0)) return false;
  }
  return num.t_exceeds(got, impl.lane, max, exit);
}

/// A box answer against the truth: the meeting first (a miss where the ray
/// meets the box is a false miss, a touch included under closed and
/// conservative; a hit where it misses is a false hit, which a conservative
/// test may make: a cost), then a touch's policy, then the entry and exit t.
template <class Numbers>
std::optional<Mismatches> compare_box(const Impl& impl, const Truth& truth, const Numbers& num, const RayAnswer& got,
                                      const CompareOptions& opt) {
  if (int(got.hit) < 0 || int(got.hit) > 2) return bit(Mismatch::invalid_answer);
  const bool hit = got.hit != Hit::miss;
  // A NaN, or an exit before the entry; an infinite t is compared (it may be the exact t's overflow)
  if (hit && !(got.t <= got.t_exit)) return bit(Mismatch::invalid_answer);
  const Side expected = exact_side(truth, FillRule::evenodd);
  if (expected == Side::outside) {
    if (!hit) return 0;
    return bit(impl.policy == Policy::conservative ? Mismatch::false_hit : Mismatch::misclassified);
  }
  const bool must_hit =
      expected == Side::inside || impl.policy == Policy::closed || impl.policy == Policy::conservative;
  if (!hit && must_hit) return bit(Mismatch::false_miss);
  Mismatches m = compare_side(impl.policy, expected, as_side(got.hit));
  if (!hit) return m;
  for (const bool exit : {false, true}) {
    const std::optional<bool> wrong = box_t_wrong(impl, num, exit ? got.t_exit : got.t, exit, opt.max_t_ulps);
    if (!wrong) return std::nullopt;
    if (*wrong) m |= bit(Mismatch::t_error);
  }
  return m;
}

template <class Numbers>
std::optional<Mismatches> compare_lambda(const Impl& impl, const Truth& truth, const Numbers& num,
                                         const BarycentricAnswer& got, bool after_affine, const CompareOptions& opt) {
  // "degenerate" for a triangle that is not: lambda is infinitely wrong
  if (got.degenerate) return bit(Mismatch::barycentric_error);
  for (double l : got.lambda)
    if (std::isnan(l)) return bit(Mismatch::invalid_answer);
  Mismatches m = 0;
  const Side expected = exact_side(truth, FillRule::evenodd);
  const Side implied = side_of_lambda(got.lambda);
  Mismatches sides = compare_side(impl.policy, expected, implied);
  // A lambda below the lane's smallest subnormal rounds to 0 even when exact:
  // answering 0 there is the best a lambda can do, so it is no false boundary.
  if (sides && expected != Side::boundary && implied == Side::boundary) {
    const std::optional<bool> zero_by_rounding = num.rounds_to_boundary(impl.lane);
    if (!zero_by_rounding) return std::nullopt;
    if (*zero_by_rounding) sides = 0;
  }
  if (sides) m |= after_affine ? bit(Mismatch::affine_flip) : sides;
  const std::optional<bool> far = num.lambda_exceeds(got, impl.lane, opt.max_ulps);
  if (!far) return std::nullopt;
  if (*far) m |= bit(Mismatch::barycentric_error);
  return m;
}

/// A side answer (the point kinds).
template <class Numbers>
std::optional<Mismatches> compare_side_answer(const Impl& impl, const Case&, const Truth& truth, const Numbers&,
                                              const ImplAnswer& got, const CompareOptions&) {
  if (int(got.side) < 0 || int(got.side) > 2) return bit(Mismatch::invalid_answer);
  return compare_side(impl.policy, exact_side(truth, impl.fill_rule), got.side);
}

/// A ray's hit and t (the ray kinds).
template <class Numbers>
std::optional<Mismatches> compare_hit_answer(const Impl& impl, const Case&, const Truth& truth, const Numbers& num,
                                             const ImplAnswer& got, const CompareOptions& opt) {
  return compare_ray(impl, truth, num, got.ray, opt);
}

/// What a mesh's nearest hit is within a range, from either truth.
struct NearestHits {
  bool any = false;         ///< a face is met within the range
  std::vector<int> faces;   ///< the faces met at the smallest t within it
  std::vector<int> grazed;  ///< faces the ray runs in the plane of, or degenerate: any answer naming one is accepted
  std::vector<int> at_min;  ///< faces met at exactly t_min where the range excludes it (the boundary case)
};

bool contains(const std::vector<int>& v, std::int64_t f) { return std::find(v.begin(), v.end(), f) != v.end(); }

/// The nearest hits of the full truth within the implementation's range:
/// the faces met at the smallest t, and with a tolerance (`tie` of `lane`'s
/// ulps, in the t-error's unit: CompareOptions), every face met that close
/// to it, which no rounded t can tell apart. Returns the smallest t in *t_star.
NearestHits nearest_in_range(const Truth& truth, const RayRange& r, double tie = 0, Lane lane = Lane::float64,
                             double zero_scale = 1, mpq_class* t_star = nullptr) {
  NearestHits n;
  n.grazed = truth.grazed;
  const mpq_class min(r.min);
  const FaceHit* nearest = nullptr;
  for (const FaceHit& h : truth.hits) {
    if (h.t < min || (std::isfinite(r.max) && h.t > mpq_class(r.max))) continue;
    if (h.t == min && !r.min_inclusive) {
      n.at_min.push_back(h.face);
      continue;
    }
    if (!nearest) nearest = &h;
    const bool tied = h.t == nearest->t || t_error_ulps(nearest->t, mpq_class(h.t).get_d(), lane, zero_scale) <= tie;
    if (!tied) break;  // sorted by t: the nearest set is complete
    n.any = true, n.faces.push_back(h.face);
  }
  if (nearest && t_star) *t_star = nearest->t;
  return n;
}

/// A mesh's answer against its nearest hits: a miss where a face is met is a
/// false miss; a face not among the nearest, wrong-face (a grazed one
/// accepted); a hit where none is met, misclassified (at t = t_min excluded,
/// boundary-policy, as for one triangle); then the t against `t_wrong`.
template <class TWrong>
std::optional<Mismatches> compare_nearest(const NearestHits& n, const Case& c, const RayAnswer& got, TWrong t_wrong) {
  if (int(got.hit) < 0 || int(got.hit) > 2) return bit(Mismatch::invalid_answer);
  const bool hit = got.hit != Hit::miss;
  if (hit && (!std::isfinite(got.t) || got.face < 0 || got.face >= std::int64_t(c.faces.size())))
    return bit(Mismatch::invalid_answer);
  if (!hit) return n.any ? bit(Mismatch::false_miss) : 0;
  if (contains(n.grazed, got.face)) return 0;
  if (!n.any) return bit(contains(n.at_min, got.face) ? Mismatch::boundary_policy : Mismatch::misclassified);
  if (!contains(n.faces, got.face)) return bit(Mismatch::wrong_face);
  const std::optional<bool> wrong = t_wrong(got.t);
  if (!wrong) return std::nullopt;
  return *wrong ? bit(Mismatch::t_error) : 0;
}

/// The spawn check (a spawn case): whatever the implementation's t range,
/// the nearest hits are the faces met exactly beyond the origin (t > 0); the
/// truth holds no spawn face (oracle/raymesh.cc), and an answer naming it is
/// self-hit. A miss, or a face met farther (`farther`: nullopt when the truth
/// cannot tell), where a face lies beyond, is skipped-surface.
const RayRange kBeyondOrigin{0, false};
bool is_self_hit(const Case& c, const RayAnswer& a) {
  return c.spawn_face >= 0 && a.hit != Hit::miss && a.face == c.spawn_face && int(a.hit) >= 0 && int(a.hit) <= 2 &&
         std::isfinite(a.t);
}
template <class Farther>
std::optional<Mismatches> spawn_classes(const Case& c, std::optional<Mismatches> m, Farther farther) {
  if (c.spawn_face < 0 || !m) return m;
  if (*m == bit(Mismatch::false_miss)) return bit(Mismatch::skipped_surface);
  if (*m != bit(Mismatch::wrong_face)) return m;
  const std::optional<bool> skipped = farther();
  if (!skipped) return std::nullopt;
  return *skipped ? bit(Mismatch::skipped_surface) : m;
}

/// The nearest hit of a mesh (ray-mesh), on the full truth.
std::optional<Mismatches> compare_mesh_full(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                                            const CompareOptions& opt) {
  if (is_self_hit(c, got.ray)) return bit(Mismatch::self_hit);
  const double scale = t_scale_at_zero(c);
  mpq_class t_star;
  const RayRange& range = c.spawn_face >= 0 ? kBeyondOrigin : impl.t_range;
  const NearestHits n = nearest_in_range(truth, range, opt.max_t_ulps, impl.lane, scale, &t_star);
  const std::optional<Mismatches> m = compare_nearest(n, c, got.ray, [&](double t) -> std::optional<bool> {
    return t_error_ulps(t_star, t, impl.lane, scale) > opt.max_t_ulps;
  });
  return spawn_classes(c, m, [&]() -> std::optional<bool> {
    return std::any_of(truth.hits.begin(), truth.hits.end(),
                       [&](const FaceHit& h) { return h.face == got.ray.face && h.t > t_star; });
  });
}

/// The same on the lazy truth: decided only where its one nearest face lies clearly within the range.
std::optional<Mismatches> compare_mesh_quick(const Impl& impl, const Case& c, const QuickTruth& q,
                                             const ImplAnswer& got, const CompareOptions& opt) {
  if (is_self_hit(c, got.ray)) return bit(Mismatch::self_hit);
  NearestHits n;
  const RayRange& r = c.spawn_face >= 0 ? kBeyondOrigin : impl.t_range;
  if (q.location.meet == PlaneMeet::crosses) {
    const bool above_min = q.t.lo > Wide(r.min), below_max = !std::isfinite(r.max) || q.t.hi <= Wide(r.max);
    if (!above_min || !below_max) return std::nullopt;
    // The next hit (in t_exit) must lie beyond the tie tolerance, or the full truth decides the nearest set
    const double unit = lane_ulp(double(q.t.hi), impl.lane);
    if (!(q.t_exit.lo - q.t.hi > Wide(opt.max_t_ulps + 1) * unit)) return std::nullopt;
    n.any = true, n.faces = {q.location.index};
  }
  const BoundedNumbers num{q};
  const std::optional<Mismatches> m =
      compare_nearest(n, c, got.ray, [&](double t) { return num.t_exceeds(t, impl.lane, opt.max_t_ulps); });
  return spawn_classes(c, m, [] { return std::optional<bool>(); });  // a farther face: the full truth knows
}

/// A box's hit and its entry and exit t (ray-box).
template <class Numbers>
std::optional<Mismatches> compare_box_answer(const Impl& impl, const Case&, const Truth& truth, const Numbers& num,
                                             const ImplAnswer& got, const CompareOptions& opt) {
  return compare_box(impl, truth, num, got.ray, opt);
}

/// A 2D triangle's lambda (barycentric); with after_affine, of a 3D
/// triangle's image against the untransformed lambda (affine-barycentric).
template <bool after_affine, class Numbers>
std::optional<Mismatches> compare_lambda_answer(const Impl& impl, const Case&, const Truth& truth, const Numbers& num,
                                                const ImplAnswer& got, const CompareOptions& opt) {
  // A zero-area triangle has no lambda: the contract is to answer "degenerate"
  if (truth.triangle_degenerate) return got.bary.degenerate ? 0 : bit(Mismatch::invalid_answer);
  if (after_affine && (truth.image_degenerate || has(truth.degeneracy, Degeneracy::non_planar))) return 0;
  return compare_lambda(impl, truth, num, got.bary, after_affine, opt);
}

/// The classes of a non-answer, or nullopt for an answer (which is compared).
std::optional<Mismatches> non_answer_classes(const Impl& impl, const ImplAnswer& got) {
  // A non-answer is its own class and nothing else: it is never compared
  switch (got.outcome) {
    case Outcome::answered: return std::nullopt;
    case Outcome::crashed: return bit(Mismatch::crash);
    case Outcome::timed_out: return bit(Mismatch::timeout);
    case Outcome::refused: return refusal_is_finding(impl) ? bit(Mismatch::refused) : 0;
    case Outcome::host_failed: return 0;  // the run stops with an internal error: nothing of the plugin's
  }
  return std::nullopt;
}

/// An answer's comparison on the full truth, and on the lazy truth's bounds.
template <auto compare_answer>
Mismatches on_full_truth(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                         const CompareOptions& opt, double t_zero_scale) {
  return *compare_answer(impl, c, truth, ExactNumbers{truth, t_zero_scale}, got, opt);
}
template <auto compare_answer>
std::optional<Mismatches> on_lazy_truth(const Impl& impl, const Case& c, const QuickTruth& quick, const ImplAnswer& got,
                                        const CompareOptions& opt) {
  return compare_answer(impl, c, quick.location, BoundedNumbers{quick}, got, opt);
}

}  // namespace

bool refusal_is_finding(const Impl& impl) {
  // Without a declared domain a plugin has not said which inputs it accepts;
  // with one, every case it is asked lies inside it (domain.h), so it must answer
  return !impl.domain.everything();
}

std::string_view name(FlipCause c) { return c == FlipCause::transform_rounding ? "transform-rounding" : "inside-test"; }

FlipCause flip_cause(const Impl& impl, const Case& c, const Truth& truth) {
  if (!impl.affine_transform) return FlipCause::inside_test;
  Case image;
  image.kind = c.kind;
  for (Point3 v : c.polygon3) image.polygon3.push_back(impl.affine_transform(c.transform, v));
  image.query3 = impl.affine_transform(c.transform, c.query3);  // the identity transform is the default
  const Truth rounded = cgal_truth(image);
  if (rounded.triangle_degenerate) return FlipCause::transform_rounding;  // the image collapsed
  return exact_side(rounded, FillRule::evenodd) == exact_side(truth, FillRule::evenodd) ? FlipCause::inside_test
                                                                                        : FlipCause::transform_rounding;
}

bool class_applies(const Impl& impl, Kind k, Mismatch m) {
  switch (m) {
    case Mismatch::boundary_policy: return impl.policy != Policy::any || answers_t(k);
    case Mismatch::partition: return kind_row(k).cells == CellsCheck::partition;
    case Mismatch::watertight: return kind_row(k).cells == CellsCheck::watertight;
    case Mismatch::leak: return kind_row(k).cells == CellsCheck::conservative;
    case Mismatch::false_hit: return impl.policy == Policy::conservative;
    case Mismatch::false_miss:
      return kind_row(k).answer == AnswerType::interval || kind_row(k).layout == Layout::triangles;
    case Mismatch::wrong_face:
    case Mismatch::self_hit:
    case Mismatch::skipped_surface: return kind_row(k).layout == Layout::triangles;
    case Mismatch::affine_flip: return is_transform_kind(k);
    case Mismatch::barycentric_error: return is_barycentric_kind(k);
    case Mismatch::t_error: return answers_t(k);
    case Mismatch::crash:
    case Mismatch::timeout: return !impl.plugin.empty();
    case Mismatch::refused: return !impl.plugin.empty() && !impl.domain.everything();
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
    case Mismatch::refused: return "refused";
    case Mismatch::false_miss: return "false-miss";
    case Mismatch::false_hit: return "false-hit";
    case Mismatch::wrong_face: return "wrong-face";
    case Mismatch::leak: return "leak";
    case Mismatch::self_hit: return "self-hit";
    case Mismatch::skipped_surface: return "skipped-surface";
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
    case Policy::closed:
    case Policy::conservative: return got != Side::outside;
    case Policy::open: return got != Side::inside;
    case Policy::reports_boundary: return got == Side::boundary;
    case Policy::half_open:  // judged over a partition, not per case
    case Policy::any: return true;
  }
  return true;
}

double t_scale_at_zero(const Case& c) {
  const Point3 o = c.ray.origin, d = c.ray.direction;
  const double reach = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
  double far = 0;
  for (Point3 v : c.polygon3) far = std::max({far, std::fabs(v.x - o.x), std::fabs(v.y - o.y), std::fabs(v.z - o.z)});
  const double extent = far / reach;
  return std::isfinite(extent) && extent > 0 ? extent : 1;
}

double barycentric_error_ulps(const Truth& truth, const BarycentricAnswer& got, Lane lane) {
  return lambda_error_ulps(truth.lambda, got, lane);
}

Mismatches compare(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                   const CompareOptions& opt) {
  if (const std::optional<Mismatches> m = non_answer_classes(impl, got)) return *m;
  assert(got.outcome == Outcome::answered);  // only an answer is ever compared
  return kind_module(c.kind).compare(impl, c, truth, got, opt);
}

std::optional<Mismatches> compare_quick(const Impl& impl, const Case& c, const QuickTruth& quick, const ImplAnswer& got,
                                        const CompareOptions& opt) {
  if (const std::optional<Mismatches> m = non_answer_classes(impl, got)) return *m;
  assert(got.outcome == Outcome::answered);
  return kind_module(c.kind).compare_quick(impl, c, quick, got, opt);
}

namespace kind_comparisons {
Mismatches side(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got, const CompareOptions& opt) {
  return on_full_truth<compare_side_answer<ExactNumbers>>(impl, c, truth, got, opt, 1);
}
Mismatches hit(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got, const CompareOptions& opt) {
  return on_full_truth<compare_hit_answer<ExactNumbers>>(impl, c, truth, got, opt, t_scale_at_zero(c));
}
Mismatches lambda(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                  const CompareOptions& opt) {
  return on_full_truth<compare_lambda_answer<false, ExactNumbers>>(impl, c, truth, got, opt, 1);
}
Mismatches affine_lambda(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                         const CompareOptions& opt) {
  return on_full_truth<compare_lambda_answer<true, ExactNumbers>>(impl, c, truth, got, opt, 1);
}
std::optional<Mismatches> side_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                     const CompareOptions& opt) {
  return on_lazy_truth<compare_side_answer<BoundedNumbers>>(impl, c, q, got, opt);
}
std::optional<Mismatches> hit_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                    const CompareOptions& opt) {
  return on_lazy_truth<compare_hit_answer<BoundedNumbers>>(impl, c, q, got, opt);
}
Mismatches mesh_hit(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                    const CompareOptions& opt) {
  return *compare_mesh_full(impl, c, truth, got, opt);
}
std::optional<Mismatches> mesh_hit_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                         const CompareOptions& opt) {
  return compare_mesh_quick(impl, c, q, got, opt);
}
Side mesh_hit_truth_side(const Truth& t, FillRule, const RayRange& range) {
  return nearest_in_range(t, range).any ? Side::inside : Side::outside;
}
Mismatches box(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got, const CompareOptions& opt) {
  return on_full_truth<compare_box_answer<ExactNumbers>>(impl, c, truth, got, opt, 1);
}
std::optional<Mismatches> box_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                    const CompareOptions& opt) {
  return on_lazy_truth<compare_box_answer<BoundedNumbers>>(impl, c, q, got, opt);
}
std::optional<Mismatches> lambda_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                       const CompareOptions& opt) {
  return on_lazy_truth<compare_lambda_answer<false, BoundedNumbers>>(impl, c, q, got, opt);
}
std::optional<Mismatches> affine_lambda_quick(const Impl& impl, const Case& c, const QuickTruth& q,
                                              const ImplAnswer& got, const CompareOptions& opt) {
  return on_lazy_truth<compare_lambda_answer<true, BoundedNumbers>>(impl, c, q, got, opt);
}

Side side_answer_side(const ImplAnswer& a) { return a.side; }
Side hit_answer_side(const ImplAnswer& a) { return as_side(a.ray.hit); }
Side lambda_answer_side(const ImplAnswer& a) {
  return a.bary.degenerate ? Side::outside : side_of_lambda(a.bary.lambda);
}
Side side_truth_side(const Truth& t, FillRule rule, const RayRange&) { return exact_side(t, rule); }
Side hit_truth_side(const Truth& t, FillRule rule, const RayRange& range) { return as_side(exact_hit(t, rule, range)); }
std::string_view side_answer_name(const ImplAnswer& a) { return name(a.side); }
std::string_view hit_answer_name(const ImplAnswer& a) { return name(a.ray.hit); }
std::string_view lambda_answer_name(const ImplAnswer& a) { return a.bary.degenerate ? "degenerate" : "lambda"; }
bool side_accepts_any(const Truth&) { return false; }
bool same_side(const ImplAnswer& a, const ImplAnswer& b) { return a.side == b.side; }
bool same_hit(const ImplAnswer& a, const ImplAnswer& b) { return a.ray.hit == b.ray.hit; }
bool hit_accepts_any(const Truth& t) {
  return t.meet == PlaneMeet::in_plane || t.meet == PlaneMeet::undefined ||
         has(t.degeneracy, Degeneracy::degenerate_polygon);
}
}  // namespace kind_comparisons

namespace {
/// The lazy truth's bounds on barycentric_error_ulps, in long double (infinite
/// for a "degenerate" answer); nullopt when the ulp itself is not decided.
/// The ulp is a power of two: dividing by it is exact.
std::optional<std::pair<Wide, Wide>> quick_error_in_ulps(const QuickTruth& quick, const BarycentricAnswer& got,
                                                         Lane lane) {
  constexpr Wide inf = std::numeric_limits<Wide>::infinity();
  if (got.degenerate) return std::pair{inf, inf};
  const std::optional<std::pair<Wide, Wide>> worst = largest_distance(got, quick.lambda);
  if (!worst) return std::pair{inf, inf};
  const double unit = largest_ulp(quick.lambda, lane);
  if (unit == 0) return std::nullopt;
  return std::pair{worst->first / unit, worst->second / unit};
}
}  // namespace

std::optional<std::pair<double, double>> quick_barycentric_error_bounds(const QuickTruth& quick,
                                                                        const BarycentricAnswer& got, Lane lane) {
  const auto e = quick_error_in_ulps(quick, got, lane);
  if (!e) return std::nullopt;
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (std::isinf(e->second)) return std::pair{inf, inf};
  // rounded to double outward: the lower end down, the upper end up
  return std::pair{std::nextafter(double(e->first), 0.0), std::nextafter(double(e->second), inf)};
}

std::optional<double> quick_barycentric_error_ulps(const QuickTruth& quick, const BarycentricAnswer& got, Lane lane) {
  const auto e = quick_error_in_ulps(quick, got, lane);
  if (!e) return std::nullopt;
  const auto [lo, hi] = *e;
  if (std::isinf(hi)) return std::numeric_limits<double>::infinity();
  // The statistic to 1/256 ulp (a finding's error is exact: it takes the full truth)
  if (hi - lo > 0x1p-8L) return std::nullopt;
  return double(hi);
}

}  // namespace polyaudit
