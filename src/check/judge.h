#pragma once
// The one judge of an implementation's outcome on a case. Every stage that
// decides classes asks it: the campaign (with the lazy truth, and for its
// probe cases), the fuzz targets, and, for a bare case, the corpus, eval,
// `minimize` and the minimizer. A non-answer (crash, timeout, refusal) is
// its own class and is never compared as an answer (compare.h).
#include <optional>

#include "check/compare.h"
#include "oracle/lazy_truth.h"

namespace polyaudit {

/// The per-case classes of `got`, impl's outcome on c: by the lazy truth
/// where its bounds decide them, else by the full truth. nullopt when the
/// full truth was needed and the primary oracle's own cross-check failed on
/// it: an internal error, which the caller counts and reports. The classes
/// include the cost classes (compare.h: kCostClasses), which the caller counts apart.
std::optional<Mismatches> judge_outcome(const Impl& impl, const Case& c, LazyTruth& truth, const ImplAnswer& got,
                                        const CompareOptions& opt);

/// Every class of impl on one bare case: none outside its contract (see
/// domain.h) or when the oracle's cross-check fails; else judge_outcome's,
/// `inconsistent` when one of a few exact rewrites changes the answer, and
/// on a cells case its partition or watertight check. *truth receives the
/// exact truth (a cells case's: of the first cell the point touches). No
/// cost class is among them: a conservative test's false hit is no finding.
/// Without `rewrites`, `inconsistent` is not looked for (the minimizer, for
/// a finding without it: the rewrites ask impl six times more).
Mismatches judge_case(const Impl& impl, const Case& c, const CompareOptions& opt, Scratch& s, Truth* truth,
                      bool rewrites = true);

}  // namespace polyaudit
