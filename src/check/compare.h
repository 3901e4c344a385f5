#pragma once
// The comparator: an implementation's answer against the exact truth, under
// the implementation's declared policy and fill rule, as mismatch classes.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "impl/registry.h"
#include "oracle/lazy_truth.h"
#include "oracle/truth.h"

namespace polyaudit {

/// Mismatch classes (bit flags), named as in JSON.
enum class Mismatch : std::uint32_t {
  misclassified = 1u << 0,      ///< a strict case got the wrong answer
  false_boundary = 1u << 1,     ///< a strict case was answered "boundary"
  boundary_policy = 1u << 2,    ///< a boundary case answered against the declared policy
  partition = 1u << 3,          ///< half-open: a shared point claimed by 0 or >= 2 cells
  watertight = 1u << 4,         ///< a ray through a shared edge/vertex missed by every triangle
  inconsistent = 1u << 5,       ///< the answer changed under an exact, convention-preserving rewrite
  affine_flip = 1u << 6,        ///< inside/outside/boundary pattern changed by an affine map
  barycentric_error = 1u << 7,  ///< lambda off by more than the declared ulp bound
  invalid_answer = 1u << 8,     ///< a value outside the answer set, or a NaN lambda
  crash = 1u << 9,
  timeout = 1u << 10,
  t_error = 1u << 11,  ///< a hit's t off the exact t by more than the declared ulp bound
  refused = 1u << 12,  ///< a refusal of a case inside the plugin's declared domain
  /// a box test's miss where the exact ray meets the box within its t range
  /// (a touch too, under closed and conservative): a hole in a BVH
  false_miss = 1u << 15,
  /// a conservative test's hit where the exact ray misses the box: a cost
  /// (kCostClasses), counted per target and never a finding
  false_hit = 1u << 13,
  /// a ray that exactly hits a triangle inside nested boxes (a BVH's path to
  /// it) misses one of them: the triangle is lost (the conservative cells check)
  leak = 1u << 14,
  /// ray-mesh: a hit on a face that is not among the faces met at the
  /// smallest t within the range (a farther face, or one the ray misses)
  wrong_face = 1u << 16,
  /// ray-mesh, a spawn case: the secondary ray hit the face it leaves
  /// (self-intersection, "acne")
  self_hit = 1u << 17,
  /// ray-mesh, a spawn case: a miss or a farther face, where a face lies
  /// exactly beyond the origin (closer than the implementation's t_min, or
  /// than an offset origin, or lost otherwise)
  skipped_surface = 1u << 18,
};
using Mismatches = std::uint32_t;

inline constexpr Mismatch kAllMismatches[] = {
    Mismatch::misclassified,  Mismatch::false_boundary, Mismatch::boundary_policy, Mismatch::partition,
    Mismatch::watertight,     Mismatch::inconsistent,   Mismatch::affine_flip,     Mismatch::barycentric_error,
    Mismatch::invalid_answer, Mismatch::crash,          Mismatch::timeout,         Mismatch::t_error,
    Mismatch::refused,        Mismatch::false_miss,     Mismatch::false_hit,       Mismatch::leak,
    Mismatch::wrong_face,     Mismatch::self_hit,       Mismatch::skipped_surface};

/// The classes that are costs, not findings: counted per target (by_class),
/// never logged, bucketed, minimized or in the exit status.
inline constexpr Mismatches kCostClasses = Mismatches(Mismatch::false_hit);

std::string_view name(Mismatch m);
std::vector<std::string> mismatch_names(Mismatches set);
constexpr bool has(Mismatches set, Mismatch m) { return (set & std::uint32_t(m)) != 0; }

/// True when class m can arise for impl on kind k at all; the tables print
/// "–" where it cannot (a t-error without a t, a crash of a built-in, a
/// partition without cells, a boundary-policy without a policy).
bool class_applies(const Impl& impl, Kind k, Mismatch m);

struct CompareOptions {
  /// barycentric-error threshold. lambda error in ulps is
  /// max_k |lambda'_k - lambda_k| / ulp(max_k |lambda_k|), ulp in the lane's
  /// precision: a normwise error, since the lambdas sum to 1.
  double max_ulps = 8;
  /// t-error threshold: |t' - t| / ulp(t), ulp of the exact t in the lane's precision.
  double max_t_ulps = 8;
};

/// True when impl's refusals are findings (class refused): it declared a
/// domain, and every case it is asked lies inside it. Without one, refusals
/// are counted, never judged.
bool refusal_is_finding(const Impl& impl);

/// True when the boundary answer `got` is allowed under `policy`
/// (`inside`/`outside` as the answer's side, `boundary` if it said so).
bool boundary_answer_allowed(Policy policy, Side got);

/// Compares one answer with the truth. Only per-case classes arise here;
/// partition, watertight and inconsistent need several answers (see check/).
Mismatches compare(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                   const CompareOptions& opt);

/// compare() on the lazy truth: the same classes wherever its bounds decide
/// them, nullopt where they cannot (the caller then compares with the full truth).
std::optional<Mismatches> compare_quick(const Impl& impl, const Case& c, const QuickTruth& quick, const ImplAnswer& got,
                                        const CompareOptions& opt);

/// barycentric_error_ulps from the lazy truth's bounds, to 1/256 ulp (the
/// drift tables' statistic, whose quantiles are binned to 4.4 % anyway);
/// nullopt when the bounds are wider than that.
std::optional<double> quick_barycentric_error_ulps(const QuickTruth& quick, const BarycentricAnswer& got, Lane lane);
/// Bounds lo <= error <= hi on barycentric_error_ulps from the lazy truth's
/// bounds, however wide (infinite for a "degenerate" answer); nullopt when
/// the ulp itself is not decided (the largest lambda's binade).
std::optional<std::pair<double, double>> quick_barycentric_error_bounds(const QuickTruth& quick,
                                                                        const BarycentricAnswer& got, Lane lane);

/// Why an affine-flip happened: the transform's rounding moved the point
/// across an edge (the exact test on the rounded image already disagrees
/// with the untransformed truth), or the inside test failed on what it got.
enum class FlipCause { transform_rounding, inside_test };
std::string_view name(FlipCause c);

/// The cause of an affine-flip of impl on c (impl.affine_transform is the
/// pipeline's first stage; without one the inside test is blamed).
FlipCause flip_cause(const Impl& impl, const Case& c, const Truth& truth);

/// The scale of t on a ray case: the t at which the ray has come as far (in
/// its largest coordinate) as the polygon's farthest vertex from its origin;
/// 1 when that is 0 or not finite. A t-error at an exact t = 0 is measured
/// in ulps of it, since an ulp of 0 itself would make any nonzero t an error.
double t_scale_at_zero(const Case& c);

/// The lambda error in ulps of the truth's exact lambda, as defined in
/// CompareOptions (inf if got is degenerate or NaN).
double barycentric_error_ulps(const Truth& truth, const BarycentricAnswer& got, Lane lane);

}  // namespace polyaudit
