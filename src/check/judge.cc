#include "check/judge.h"

#include "check/cells.h"
#include "check/domain.h"
#include "check/metamorphic.h"
#include "oracle/oracle.h"

namespace polyaudit {

namespace {

/// A cells case's class: its check, with the premise decided by the primary
/// oracle (as for a single case; the minimizer's result and every report are
/// confirmed by the second); *truth receives the first cell the point touches.
Mismatches judge_cells(const Impl& impl, const Case& c, Scratch& s, Truth* truth) {
  const CellsTruth ct = cells_truth(c, CellsOracles::primary);
  if (ct.cells.empty()) return 0;
  *truth = ct.cells[first_touched_cell(ct.cells)];
  if (ct.premise != Premise::holds || !in_contract(impl, c)) return 0;
  return check_cells(impl, c, ct, s).mismatch;
}

}  // namespace

std::optional<Mismatches> judge_outcome(const Impl& impl, const Case& c, LazyTruth& truth, const ImplAnswer& got,
                                        const CompareOptions& opt) {
  if (const QuickTruth* quick = truth.quick())
    if (const std::optional<Mismatches> m = compare_quick(impl, c, *quick, got, opt)) return m;
  const Truth& full = truth.full();
  if (!full.internal_error.empty()) return std::nullopt;
  return compare(impl, c, full, got, opt);
}

Mismatches judge_case(const Impl& impl, const Case& c, const CompareOptions& opt, Scratch& s, Truth* truth,
                      bool rewrites) {
  if (is_cells_case(c)) return judge_cells(impl, c, s, truth);
  *truth = cgal_truth(c);
  // Outside the contract nothing is asked, so nothing can be wrong
  if (!truth->internal_error.empty() || !in_contract(impl, c)) return 0;
  const ImplAnswer got = run_impl(impl, c, s);
  LazyTruth lazy;
  lazy.reset(c, truth);
  // A cost (a conservative test's false hit) is no finding
  Mismatches m = judge_outcome(impl, c, lazy, got, opt).value_or(0) & ~kCostClasses;
  // A few salts: rotations by several offsets, scales by several powers of two
  for (std::uint64_t salt : {0, 1, 2, 3, 9, 10})
    if (rewrites && !find_inconsistencies(impl, c, lazy, got, salt, s, nullptr).empty()) {
      m |= Mismatches(Mismatch::inconsistent);
      break;
    }
  return m;
}

}  // namespace polyaudit
