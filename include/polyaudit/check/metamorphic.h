#pragma once
// Exact rewrites of a case that preserve its exact answer and every boundary
// convention; an answer that changes under one is `inconsistent`.
#include <cstdint>
#include <string_view>

#include "polyaudit/cases/case.h"

namespace polyaudit {

enum class Rewrite { rotate, reverse, scale };
inline constexpr Rewrite kAllRewrites[] = {Rewrite::rotate, Rewrite::reverse, Rewrite::scale};

std::string_view name(Rewrite r);

/// Writes into *out the rewrite of c: a cyclic rotation of the vertex list,
/// its reversal, or a scale of every position by 2^k (directions unchanged).
/// `salt` picks the rotation and k. Returns false when the rewrite does not
/// apply to the kind or would not be exact (overflow, underflow).
bool rewrite_case(const Case& c, Rewrite r, std::uint64_t salt, Case* out);

}  // namespace polyaudit
