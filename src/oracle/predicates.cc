// The exact predicates for the other stages, and the orientation on each
// engine (see predicates.h). A CGAL translation unit of its own, so that
// Epeck is compiled once, here.
#include "oracle/predicates.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "exact_kernel.h"
#include "static_filter.h"

namespace polyaudit {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

Orientation from(CGAL::Sign s) { return Orientation(int(s)); }
Orientation from(oracle::FilteredSign s) { return Orientation(int(s)); }
template <class T>
Orientation sign_of(const T& v) {
  return v > 0 ? Orientation::positive : v < 0 ? Orientation::negative : Orientation::zero;
}

}  // namespace

Orientation orientation(PredicateEngine e, Point2 p, Point2 q, Point2 r) {
  switch (e) {
    case PredicateEngine::filtered: {
      const oracle::FilteredSign f = oracle::filtered_orientation(p, q, r);
      if (f != oracle::FilteredSign::zero_or_uncertain) return from(f);
      return from(CGAL::orientation(oracle::epick(p), oracle::epick(q), oracle::epick(r)));
    }
    case PredicateEngine::epick: return from(CGAL::orientation(oracle::epick(p), oracle::epick(q), oracle::epick(r)));
    case PredicateEngine::epeck:
      return from(CGAL::orientation(Epeck::Point_2(p.x, p.y), Epeck::Point_2(q.x, q.y), Epeck::Point_2(r.x, r.y)));
    case PredicateEngine::gmp: {
      const mpq_class px(p.x), py(p.y);
      return sign_of(
          mpq_class((mpq_class(q.x) - px) * (mpq_class(r.y) - py) - (mpq_class(q.y) - py) * (mpq_class(r.x) - px)));
    }
    case PredicateEngine::naive: return sign_of((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
  }
  return Orientation::zero;
}

Orientation orientation(PredicateEngine e, Point3 p, Point3 q, Point3 r, Point3 s) {
  switch (e) {
    case PredicateEngine::filtered: {
      const oracle::FilteredSign f = oracle::filtered_orientation(p, q, r, s);
      if (f != oracle::FilteredSign::zero_or_uncertain) return from(f);
      return from(CGAL::orientation(oracle::epick(p), oracle::epick(q), oracle::epick(r), oracle::epick(s)));
    }
    case PredicateEngine::epick:
      return from(CGAL::orientation(oracle::epick(p), oracle::epick(q), oracle::epick(r), oracle::epick(s)));
    case PredicateEngine::epeck:
      return from(CGAL::orientation(Epeck::Point_3(p.x, p.y, p.z), Epeck::Point_3(q.x, q.y, q.z),
                                    Epeck::Point_3(r.x, r.y, r.z), Epeck::Point_3(s.x, s.y, s.z)));
    case PredicateEngine::gmp: {
      const oracle::Rational::Point_3 a = oracle::exact(p), b = oracle::exact(q), c = oracle::exact(r),
                                      d = oracle::exact(s);
      const mpq_class ax = b.x() - a.x(), ay = b.y() - a.y(), az = b.z() - a.z();
      const mpq_class bx = c.x() - a.x(), by = c.y() - a.y(), bz = c.z() - a.z();
      const mpq_class cx = d.x() - a.x(), cy = d.y() - a.y(), cz = d.z() - a.z();
      return sign_of(mpq_class(ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)));
    }
    case PredicateEngine::naive: {
      const Point3 a = q - p, b = r - p, c = s - p;
      return sign_of(a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x));
    }
  }
  return Orientation::zero;
}

Orientation exact_orientation(Point2 p, Point2 q, Point2 r) { return orientation(PredicateEngine::epick, p, q, r); }
Orientation exact_orientation(Point3 p, Point3 q, Point3 r, Point3 s) {
  return orientation(PredicateEngine::epick, p, q, r, s);
}

Orientation crossing_direction(Point3 a, Point3 b, Point3 c, Point3 d) {
  const oracle::Rational::Point_3 ea = oracle::exact(a);
  const oracle::Rational::Vector_3 dir(mpq_class(d.x), mpq_class(d.y), mpq_class(d.z));
  return from(CGAL::orientation(oracle::exact(b) - ea, oracle::exact(c) - ea, dir));
}

Orientation filter_only(Point2 p, Point2 q, Point2 r) { return from(oracle::filtered_orientation(p, q, r)); }
Orientation filter_only(Point3 p, Point3 q, Point3 r, Point3 s) {
  return from(oracle::filtered_orientation(p, q, r, s));
}

}  // namespace polyaudit
