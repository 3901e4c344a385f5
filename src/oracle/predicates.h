#pragma once
// THE exact orientation predicates, for every stage that needs one outside
// the oracles (danger maps, fan premises), on several engines for the
// filter's guard test and the benchmark. The oracles use Epick's: the
// benchmark measures it faster than the stage-A filter in front of it.
#include "geom/types.h"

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

/// Exact orientations, by Epick (the engine the oracles use).
Orientation exact_orientation(Point2 p, Point2 q, Point2 r);
Orientation exact_orientation(Point3 p, Point3 q, Point3 r, Point3 s);

/// The sign of d . ((b - a) x (c - a)), exactly: which way the direction d
/// crosses the plane of the triangle a, b, c (zero: parallel to it).
Orientation crossing_direction(Point3 a, Point3 b, Point3 c, Point3 d);

/// The static filter alone: its sign, or zero when it cannot decide.
Orientation filter_only(Point2 p, Point2 q, Point2 r);
Orientation filter_only(Point3 p, Point3 q, Point3 r, Point3 s);

}  // namespace polyaudit
