#pragma once
// The minimizer: shrinks a failing case to a witness a person can read, by
// named passes, each accepted only when the same implementation still shows
// the same mismatch classes on the exact oracle.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "polyaudit/check/compare.h"

namespace polyaudit {

/// The per-case classes of impl on c: compare() plus `inconsistent` when an
/// exact rewrite changes the answer. *truth receives the exact truth.
Mismatches classify_case(const Impl& impl, const Case& c, const CompareOptions& opt, Scratch& s, Truth* truth);

/// Significant bits of a double's mantissa (0 for zero, 1 for powers of two).
int significant_bits(double d);

/// The size of a case: vertices, the largest significant-bit count of any
/// coordinate (what `bits=` prints), and sums used to order candidates.
struct CaseSize {
  std::size_t vertices = 0;
  int max_bits = 0;
  long total_bits = 0;
  long total_exponent = 0;  ///< sum of |binary exponent| over nonzero coordinates
  int degeneracies = 0;     ///< how many oracle degeneracy classes the case has
};
CaseSize case_size(const Case& c, Degeneracies degeneracy);
/// True when a is simpler than b: fewer vertices, then simpler degeneracy, bits, exponents.
bool simpler(const CaseSize& a, const CaseSize& b);

struct MinimizeOptions {
  double seconds = 2;                ///< wall-clock bound per finding
  std::uint64_t max_evaluations = 20000;  ///< deterministic bound per finding
  CompareOptions compare;
};

/// One accepted step: `minimize: <pass> vertices=N bits=B`.
struct MinimizeStep {
  std::string pass;
  std::size_t vertices;
  int bits;
};

struct Minimized {
  Case value;
  Truth truth;
  Mismatches classes = 0;     ///< the classes the minimized case shows (a superset of the target)
  std::vector<MinimizeStep> steps;
  std::uint64_t evaluations = 0;
  bool verified = false;      ///< the second oracle agrees on the minimized case
};

/// Minimizes c for impl, keeping every class in `target`. Deterministic
/// unless the wall-clock bound is reached first.
Minimized minimize(const Impl& impl, const Case& c, Mismatches target, const MinimizeOptions& opt,
                   const std::function<void(const MinimizeStep&)>& on_step = nullptr);

}  // namespace polyaudit

#include "polyaudit/campaign/campaign.h"

namespace polyaudit {

/// Quality figures of minimized witnesses.
struct MinimizeSummary {
  std::size_t witnesses = 0, verified = 0, unverified = 0;
  double median_vertices = 0, median_bits = 0;
};

/// Minimizes every per-case witness of a campaign in place (fan witnesses of
/// partition and watertight are left as found), over `jobs` threads. A
/// witness whose minimized form the second oracle does not confirm keeps its
/// original case and counts as unverified.
MinimizeSummary minimize_witnesses(const std::vector<Target>& targets, CampaignResult& result,
                                   const MinimizeOptions& opt, int jobs);

}  // namespace polyaudit
