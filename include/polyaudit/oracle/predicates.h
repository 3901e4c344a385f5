#pragma once
// The orientation predicate on several exact engines, for the filter's guard
// test and the benchmark. The oracles use the filtered one.
#include "polyaudit/geom/types.h"

namespace polyaudit {

enum class Orientation { negative = -1, zero = 0, positive = 1 };

enum class PredicateEngine {
  filtered,  ///< Shewchuk's stage-A static filter, then CGAL Epick
  epick,     ///< CGAL's Exact_predicates_inexact_constructions_kernel alone
  epeck,     ///< CGAL's Exact_predicates_exact_constructions_kernel
  gmp,       ///< plain GMP rationals, no filter
  naive      ///< the double determinant, rounded (not exact: the floor)
};

/// The sign of det[q - p, r - p]: positive when p, q, r turn left.
Orientation orientation(PredicateEngine e, Point2 p, Point2 q, Point2 r);
/// The sign of det[q - p, r - p, s - p].
Orientation orientation(PredicateEngine e, Point3 p, Point3 q, Point3 r, Point3 s);

/// The static filter alone: its sign, or zero when it cannot decide.
Orientation filter_only(Point2 p, Point2 q, Point2 r);
Orientation filter_only(Point3 p, Point3 q, Point3 r, Point3 s);

}  // namespace polyaudit
