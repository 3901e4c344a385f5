#pragma once
// Checks that need several answers: the half-open partition of a fan's
// shared point, and the watertightness of a fan of triangles under a ray.
#include "polyaudit/check/compare.h"
#include "polyaudit/generate/generators.h"

namespace polyaudit {

/// What a fan check found: how many cells claimed the query, and the class.
struct FanVerdict {
  int claims = 0;
  Mismatches mismatch = 0;  ///< partition or watertight, or 0
  bool applicable = false;  ///< false when the policy promises nothing here
};

/// Half-open point tests: exactly one cell of the fan must claim the query.
FanVerdict check_partition(const Impl& impl, const Fan& fan, Scratch& s);

/// Ray/triangle tests: the ray through the fan's shared point must hit at
/// least one triangle (every policy but open), and exactly one under half-open.
FanVerdict check_watertight(const Impl& impl, const Fan& fan, Scratch& s);

/// Whether the checks' premise holds: the fan's query (or the ray's hit) is on
/// the boundary of at least two cells and in no cell's interior, and a ray
/// crosses every cell's plane the same way (it passes through the surface).
enum class Premise { holds, fails, oracles_disagree };

/// Checks the premise with both oracles.
Premise fan_premise(const Fan& fan, bool rays);

}  // namespace polyaudit
