#pragma once
// The floating-point units every stage measures in, defined once: the
// spacing of a lane's numbers (an ulp) and a step by whole ulps.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace polyaudit {

/// The spacing of the doubles (or, `in_float`, of the floats) at |x|: 2^(e -
/// p) for |x| in [2^(e-1), 2^e), p the precision; the subnormal spacing at
/// and below the smallest normal. Exact, and never rounds x to the lane.
inline double ulp(double x, bool in_float) {
  const int digits = in_float ? 24 : 53;
  const int min_exp = in_float ? -126 : -1022;
  const int field = int((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff);
  if (field == 0x7ff) {  // infinity or NaN: as frexp leaves them
    int e = min_exp + 1;
    std::frexp(std::fabs(x), &e);
    return std::ldexp(1.0, (e - 1 > min_exp ? e - 1 : min_exp) - digits + 1);
  }
  // |x| in [2^b, 2^(b+1)) for a normal double; a subnormal one is below every lane's normals
  const int binade = field == 0 ? min_exp : (field - 1023 > min_exp ? field - 1023 : min_exp);
  const int spacing = binade - digits + 1;  // -1074 at the least: a double's subnormal spacing
  if (spacing < -1022) return std::bit_cast<double>(std::uint64_t(1) << (spacing + 1074));
  return std::bit_cast<double>(std::uint64_t(spacing + 1023) << 52);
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
