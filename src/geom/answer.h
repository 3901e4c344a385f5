#pragma once
// Three-valued answers of the inside tests.
#include <string_view>

namespace polyaudit {

/// Answer of a point-in-polygon test.
enum class Side { outside, boundary, inside };

/// Answer of a ray test: boundary means an edge, a vertex, or t = 0.
enum class Hit { miss, boundary, hit };

std::string_view name(Side s);
std::string_view name(Hit h);

}  // namespace polyaudit
