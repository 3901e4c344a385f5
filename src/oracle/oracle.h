#pragma once
// The two exact oracles. Both take the case's doubles as exact rationals.
#include "cases/case.h"
#include "oracle/truth.h"

namespace polyaudit {

/// The primary oracle: CGAL's exact predicates (Epick) on the double inputs,
/// and CGAL kernels over GMP rationals for every constructed point. A cells
/// case's truth is that of its first cell the point touches (the truth a
/// finding on it is named by); check/cells.h judges the cells together.
Truth cgal_truth(const Case& c);

/// The second, independent oracle, on GMP rationals alone (no CGAL). Its
/// algorithms differ on purpose: winding by quadrant counting instead of
/// crossings, a different projection axis for rays, Cramer's rule by hand.
Truth gmp_truth(const Case& c);

/// The first cell of a cells case whose boundary or interior holds the
/// point, by the truths given; 0 when none does.
std::size_t first_touched_cell(const std::vector<Truth>& cells);

/// Empty when the two oracles agree on c (on every cell of a cells case) and
/// neither reports an internal error; else what differs.
std::string oracles_difference(const Case& c);

}  // namespace polyaudit
