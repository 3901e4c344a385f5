// The float and double lanes: every operation rounded as written (-ffp-contract=off).
#include "lane_table.h"
#include "lanes.h"

namespace polyaudit::impl {

void add_strict_lanes(std::vector<Impl>& out) {
  add_lane<float>(out, Lane::float32, true);
  add_lane<double>(out, Lane::float64, true);
}

}  // namespace polyaudit::impl
