#pragma once
// The floating-point units every stage measures in, defined once: the
// spacing of a lane's numbers (an ulp) and a step by whole ulps.
#include <cmath>
#include <cstdlib>

namespace polyaudit {

/// The spacing of the doubles (or, `in_float`, of the floats) at |x|: 2^(e -
/// p) for |x| in [2^(e-1), 2^e), p the precision; the subnormal spacing at
/// and below the smallest normal. Exact, and never rounds x to the lane.
inline double ulp(double x, bool in_float) {
  const int digits = in_float ? 24 : 53;
  const int min_exp = in_float ? -126 : -1022;
  int e = min_exp + 1;                       // 0: the subnormal spacing
  if (x != 0) std::frexp(std::fabs(x), &e);  // |x| in [2^(e-1), 2^e)
  return std::ldexp(1.0, (e - 1 > min_exp ? e - 1 : min_exp) - digits + 1);
}

/// v moved by k representable numbers (k < 0: down), in floats when
/// `in_float` (v is then a float); past the largest finite one, infinity.
inline double step_ulps(double v, long k, bool in_float) {
  const double dir = k > 0 ? INFINITY : -INFINITY;
  for (long i = 0; i < std::labs(k); ++i)
    v = in_float ? double(std::nextafter(float(v), float(dir))) : std::nextafter(v, dir);
  return v;
}

}  // namespace polyaudit
