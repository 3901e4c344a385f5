#pragma once
// Private to src/impl: the two lane translation units' entry points.
#include <vector>

#include "impl/registry.h"

namespace polyaudit::impl {

/// Float and double lanes, compiled with -ffp-contract=off.
void add_strict_lanes(std::vector<Impl>& out);

/// The double lane compiled with -ffp-contract=fast -mfma.
void add_fma_lane(std::vector<Impl>& out, bool available);

}  // namespace polyaudit::impl
