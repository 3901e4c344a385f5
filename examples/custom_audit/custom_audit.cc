// A custom audit binary: link your implementation, register it, and get the
// whole polyaudit command line with it in the table (audit, fuzz, corpus...).
//   ./custom_audit audit --impl 'mine/*'
#include "commands.h"
#include "polyaudit/impl/registry.h"

namespace {

/// Your inside test: here, the half-space test with a (bad) absolute epsilon.
polyaudit::Side my_inside(const polyaudit::Polygon2& poly, polyaudit::Point2 q, polyaudit::Scratch&) {
  bool neg = false, pos = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto a = poly[i], b = poly[(i + 1) % poly.size()];
    const double s = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    neg |= s < -1e-12;
    pos |= s > 1e-12;
  }
  return neg && pos ? polyaudit::Side::outside : polyaudit::Side::inside;
}

}  // namespace

int main(int argc, char** argv) {
  polyaudit::Impl mine;
  mine.name = "mine/halfspace-eps";
  mine.algorithm = "mine";
  mine.summary = "half-space test with |s| <= 1e-12 as zero";
  mine.kinds = {polyaudit::Kind::point_in_convex_polygon, polyaudit::Kind::point_in_triangle};
  mine.policy = polyaudit::Policy::closed;
  mine.point = my_inside;
  polyaudit::register_implementation(mine);
  return polyaudit::cli::run(argc, argv);
}
