#pragma once
// Points and vectors in exact numbers (GMP): the one exact kernel of the
// stages that construct outside CGAL: the GMP oracle, the cells premise and
// the SVG pictures.
// Nothing rounds; predicates are signs of these exact expressions.
#include <algorithm>
#include <climits>
#include <cmath>

#include <gmpxx.h>

#include "geom/types.h"

namespace polyaudit::exact {

/// A point of the plane in exact numbers: rationals, or integers (the GMP
/// oracle's shape classes scale every input double by one power of two).
template <class N>
struct P2 {
  N x, y;
  bool operator==(const P2& o) const { return x == o.x && y == o.y; }
};
using Q2 = P2<mpq_class>;
using Z2 = P2<mpz_class>;

/// A point or vector of space in exact rationals.
struct Q3 {
  mpq_class x, y, z;
  bool operator==(const Q3& o) const { return x == o.x && y == o.y && z == o.z; }
};

/// A point or vector of space in exact integers (doubles scaled onto one grid).
struct Z3 {
  mpz_class x, y, z;
  bool operator==(const Z3& o) const { return x == o.x && y == o.y && z == o.z; }
};

inline Q2 q2(Point2 p) { return {mpq_class(p.x), mpq_class(p.y)}; }
inline Q3 q3(Point3 p) { return {mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)}; }
inline Q2 sub(const Q2& a, const Q2& b) { return {a.x - b.x, a.y - b.y}; }
inline Q3 sub(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Q3 cross(const Q3& a, const Q3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline mpq_class dot(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline bool is_zero(const Q3& v) { return sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.z) == 0; }
inline Z3 sub(const Z3& a, const Z3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Z3 cross(const Z3& a, const Z3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline mpz_class dot(const Z3& a, const Z3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline bool is_zero(const Z3& v) { return sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.z) == 0; }

/// The y of the line through a and b (a.x != b.x) at x: a construction.
inline mpq_class line_y_at(const Q2& a, const Q2& b, const mpq_class& x) {
  return a.y + (b.y - a.y) / (b.x - a.x) * (x - a.x);
}
/// Where v lies from lo (0) to hi (1), lo < hi, rounded to a double only at the end.
inline double fraction(const mpq_class& lo, const mpq_class& hi, const mpq_class& v) {
  return mpq_class((v - lo) / (hi - lo)).get_d();
}

/// A double is m * 2^e exactly (|m| < 2^53): *m, and the exponent e of its
/// last mantissa unit. Scaling every input by 2^-min(e) (scaled_integer)
/// gives integers in the same configuration, whose products need no gcd.
inline int mantissa_unit(double v, long* m) {
  int e = 0;
  *m = long(std::ldexp(std::frexp(v, &e), 53));
  return e - 53;
}
/// v * 2^-low as an integer, low <= mantissa_unit(v) (0 stays 0).
inline mpz_class scaled_integer(double v, int low) {
  if (v == 0) return 0;
  long m = 0;
  const int e = mantissa_unit(v, &m);
  mpz_class z(m);
  mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), mp_bitcnt_t(e - low));
  return z;
}

/// The finest power-of-two grid of some doubles: each is integer * 2^low.
struct Grid {
  int low = INT_MAX;
  void add(double v) {
    long m = 0;
    if (v != 0) low = std::min(low, mantissa_unit(v, &m));
  }
  void add(Point2 p) { add(p.x), add(p.y); }
  void add(Point3 p) { add(p.x), add(p.y), add(p.z); }
  /// The grid's exponent (0 when every double added was 0).
  int exponent() const { return low == INT_MAX ? 0 : low; }
  Z2 integers(Point2 p) const { return {scaled_integer(p.x, exponent()), scaled_integer(p.y, exponent())}; }
  Z3 integers(Point3 p) const {
    return {scaled_integer(p.x, exponent()), scaled_integer(p.y, exponent()), scaled_integer(p.z, exponent())};
  }
  /// integer * 2^low / w (w != 0) as a rational in lowest terms.
  mpq_class value(const mpz_class& integer, const mpz_class& w) const {
    mpq_class q(integer, w);
    q.canonicalize();
    const int e = exponent();
    if (e < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), mp_bitcnt_t(-e));
    if (e > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), mp_bitcnt_t(e));
    return q;
  }
};

}  // namespace polyaudit::exact
