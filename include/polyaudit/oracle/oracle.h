#pragma once
// The two exact oracles. Both take the case's doubles as exact rationals.
#include "polyaudit/cases/case.h"
#include "polyaudit/oracle/truth.h"

namespace polyaudit {

/// The primary oracle: CGAL's exact predicates (Epick) on the double inputs,
/// and CGAL kernels over GMP rationals for every constructed point.
Truth cgal_truth(const Case& c);

/// The second, independent oracle, on GMP rationals alone (no CGAL). Its
/// algorithms differ on purpose: winding by quadrant counting instead of
/// crossings, a different projection axis for rays, Cramer's rule by hand.
Truth gmp_truth(const Case& c);

}  // namespace polyaudit
