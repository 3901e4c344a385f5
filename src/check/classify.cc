#include "polyaudit/check/classify.h"

#include "polyaudit/check/cells.h"
#include "polyaudit/check/domain.h"
#include "polyaudit/check/metamorphic.h"
#include "polyaudit/oracle/oracle.h"

namespace polyaudit {

namespace {

/// A cells case's class: its check, with the premise decided by the primary
/// oracle (as for a single case; the minimizer's result and every report are
/// confirmed by the second); *truth receives the first cell the point touches.
Mismatches classify_cells(const Impl& impl, const Case& c, Scratch& s, Truth* truth) {
  const CellsTruth ct = cells_truth(c, CellsOracles::primary);
  if (ct.cells.empty()) return 0;
  *truth = ct.cells[first_touched_cell(ct.cells)];
  if (ct.premise != Premise::holds || !in_contract(impl, c)) return 0;
  return check_cells(impl, c, ct, s).mismatch;
}

}  // namespace

Mismatches classify_case(const Impl& impl, const Case& c, const CompareOptions& opt, Scratch& s, Truth* truth) {
  if (is_cells_case(c)) return classify_cells(impl, c, s, truth);
  *truth = cgal_truth(c);
  // Outside the contract nothing is asked, so nothing can be wrong
  if (!truth->internal_error.empty() || !in_contract(impl, c)) return 0;
  const ImplAnswer got = run_impl(impl, c, s);
  Mismatches m = compare(impl, c, *truth, got, opt);
  // A few salts: rotations by several offsets, scales by several powers of two
  LazyTruth lazy;
  lazy.reset(c, truth);
  for (std::uint64_t salt : {0, 1, 2, 3, 9, 10})
    if (!find_inconsistencies(impl, c, lazy, got, salt, s, nullptr).empty()) {
      m |= Mismatches(Mismatch::inconsistent);
      break;
    }
  return m;
}

}  // namespace polyaudit
