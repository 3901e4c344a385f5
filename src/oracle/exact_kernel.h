#pragma once
// The only place polyaudit includes CGAL (private to src/oracle).
//  - Epick: CGAL's exact predicates on the double inputs, filtered.
//  - Rational: CGAL's Cartesian kernel over GMP rationals, for constructed
//    points (transformed points, lambda).
//  - Integer: CGAL's Cartesian kernel over GMP integers, for a case's
//    doubles scaled onto one power-of-two grid (the ray/plane hit point in
//    homogeneous integers): ring operations only, no gcd.
//  - orient(): orientation by Epick's filtered predicate.
#ifdef __FAST_MATH__
#error "the exact oracle must not be compiled with -ffast-math"
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/gmpxx.h>

#include "geom/types.h"

namespace polyaudit::oracle {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Rational = CGAL::Simple_cartesian<mpq_class>;
using Integer = CGAL::Simple_cartesian<mpz_class>;

/// Double inputs as Epick points (no rounding: they are the doubles themselves).
inline Epick::Point_2 epick(Point2 p) { return {p.x, p.y}; }
inline Epick::Point_3 epick(Point3 p) { return {p.x, p.y, p.z}; }

/// Double inputs as exact rational points (mpq from a double is exact).
inline Rational::Point_2 exact(Point2 p) { return {mpq_class(p.x), mpq_class(p.y)}; }
inline Rational::Point_3 exact(Point3 p) { return {mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)}; }

/// CGAL's orientation. Epick's own static filter answers the clear cases:
/// the benchmark measured it faster than Shewchuk's stage-A filter in front
/// of it (static_filter.h, kept for that comparison and its guard test).
template <class P>
CGAL::Orientation orient(const P& a, const P& b, const P& c) {
  return CGAL::orientation(a, b, c);
}
template <class P>
CGAL::Orientation orient(const P& a, const P& b, const P& c, const P& d) {
  return CGAL::orientation(a, b, c, d);
}

}  // namespace polyaudit::oracle
