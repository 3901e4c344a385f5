#pragma once
// The trivial cases of each kind: far from every boundary, float-exact, with
// coordinates of magnitude 1 to 9. The plugin probe asks them to check a
// signature; the campaign asks them first, so that a wrong answer on one is
// the first and smallest witness of its implementation.
#include <vector>

#include "cases/case.h"
#include "geom/contract.h"

namespace polyaudit {

/// A t inside `range` for the trivial ray cases: 2 when the range holds it,
/// else a float-exact value well inside it.
double trivial_t(const RayRange& range);

/// A point inside (at (1, 1); for rays a hit at trivial_t(range) from
/// straight above; lambda = (1/2, 1/4, 1/4)), then one outside (for a
/// multipolygon, in its hole).
std::vector<Case> trivial_cases(Kind kind, const RayRange& range);

/// "the point (1, 1) and the triangle (0,0), (4,0), (0,4)": a trivial case in words.
std::string describe_trivial(const Case& c);

}  // namespace polyaudit
