#pragma once
// Pictures of cases: the polygon with the point or the ray's hit, and an
// inset in ulp-offset coordinates around it, where each dot is one double.
#include <string>

#include "check/compare.h"

namespace polyaudit {

struct SvgOptions {
  const Impl* impl = nullptr;  ///< when set, the inset rings the dots it answers wrongly
  int half_width = 8;          ///< the inset spans [-half_width, half_width] ulps per axis
};

/// An SVG drawing of c: left, the polygon (3D polygons projected along the
/// dominant normal axis), the query (or the exact hit point) and its exact
/// location; right, the doubles around it, coloured by their exact side,
/// with the edges drawn exactly.
std::string case_svg(const Case& c, const SvgOptions& opt);

}  // namespace polyaudit
