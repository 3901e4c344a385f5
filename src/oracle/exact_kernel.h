#pragma once
// The only place polyaudit includes CGAL (private to src/oracle).
//  - Epick: CGAL's exact predicates on the double inputs, filtered.
//  - Rational: CGAL's Cartesian kernel over GMP rationals, for constructed
//    points (the ray/plane hit point, transformed points, lambda).
//  - orient(): orientation through the static filter first.
#ifdef __FAST_MATH__
#error "the exact oracle must not be compiled with -ffast-math"
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/gmpxx.h>

#include "polyaudit/geom/types.h"
#include "static_filter.h"

namespace polyaudit::oracle {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Rational = CGAL::Simple_cartesian<mpq_class>;

/// Double inputs as Epick points (no rounding: they are the doubles themselves).
inline Epick::Point_2 epick(Point2 p) { return {p.x, p.y}; }
inline Epick::Point_3 epick(Point3 p) { return {p.x, p.y, p.z}; }

/// Double inputs as exact rational points (mpq from a double is exact).
inline Rational::Point_2 exact(Point2 p) { return {mpq_class(p.x), mpq_class(p.y)}; }
inline Rational::Point_3 exact(Point3 p) { return {mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)}; }

/// CGAL's orientation behind Shewchuk's stage-A filter (static_filter.h): the
/// filter answers the clear cases, CGAL the rest. Any other kernel: CGAL alone.
template <class P>
CGAL::Orientation orient(const P& a, const P& b, const P& c) {
  return CGAL::orientation(a, b, c);
}
template <class P>
CGAL::Orientation orient(const P& a, const P& b, const P& c, const P& d) {
  return CGAL::orientation(a, b, c, d);
}
inline CGAL::Orientation orient(const Epick::Point_2& a, const Epick::Point_2& b, const Epick::Point_2& c) {
  const FilteredSign s = filtered_orientation(Point2{a.x(), a.y()}, Point2{b.x(), b.y()}, Point2{c.x(), c.y()});
  return s != FilteredSign::zero_or_uncertain ? CGAL::Orientation(int(s)) : CGAL::orientation(a, b, c);
}
inline CGAL::Orientation orient(const Epick::Point_3& a, const Epick::Point_3& b, const Epick::Point_3& c,
                                const Epick::Point_3& d) {
  const FilteredSign s = filtered_orientation(Point3{a.x(), a.y(), a.z()}, Point3{b.x(), b.y(), b.z()},
                                              Point3{c.x(), c.y(), c.z()}, Point3{d.x(), d.y(), d.z()});
  return s != FilteredSign::zero_or_uncertain ? CGAL::Orientation(int(s)) : CGAL::orientation(a, b, c, d);
}

}  // namespace polyaudit::oracle
