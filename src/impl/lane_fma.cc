// The deliberate FMA lane: the same templates in double, compiled with
// -ffp-contract=fast -mfma (set on this file in CMakeLists.txt), in their own
// namespace so they cannot merge with the strict instantiations.
#define POLYAUDIT_FP_LANE fma_fp
#if !defined(__FMA__)
#error "lane_fma.cc must be compiled with -mfma"
#endif
#include "lane_table.h"
#include "lanes.h"

namespace polyaudit::impl {

void add_fma_lane(std::vector<Impl>& out, bool available) { add_lane<double>(out, Lane::float64_fma, available); }

}  // namespace polyaudit::impl
