#include "cases/hexfloat.h"

#include <fmt/format.h>
#include <fmt/printf.h>

#include <bit>
#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace polyaudit {

std::string hexfloat(double d) {
  // glibc's %a is exact for every finite double, subnormals included.
  std::string text = fmt::sprintf("%a", d);
  assert(!std::isfinite(d) || std::bit_cast<std::uint64_t>(std::strtod(text.c_str(), nullptr)) ==
                                  std::bit_cast<std::uint64_t>(d));  // every double leaves memory bit for bit
  return text;
}

std::string decimal17(double d) { return fmt::sprintf("%.17g", d); }

bool parse_double(std::string_view text, double* out, std::string* err) {
  if (text.empty()) {
    *err = "empty number";
    return false;
  }
  // strtod skips leading blanks and accepts "nan"/"inf": refuse both up front.
  const unsigned char first = static_cast<unsigned char>(text.front());
  if (!(first == '-' || first == '+' || first == '.' || (first >= '0' && first <= '9'))) {
    *err = fmt::format("'{}' is not a number", text);
    return false;
  }
  const std::string s(text);
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) {
    *err = fmt::format("'{}' has trailing characters", text);
    return false;
  }
  if (std::isnan(d)) {
    *err = fmt::format("'{}' is NaN, not a valid coordinate", text);
    return false;
  }
  if (std::isinf(d)) {
    *err = fmt::format("'{}' overflows to infinity, not a valid coordinate", text);
    return false;
  }
  // ERANGE with a finite result is gradual underflow: subnormals are valid input.
  *out = d;
  return true;
}

}  // namespace polyaudit
