// Danger maps: the counts equal a direct exact computation done here.
#include <cmath>

#include <gmpxx.h>
#include <boost/test/unit_test.hpp>

#include "oracle/oracle.h"
#include "report/grid.h"

using namespace polyaudit;

BOOST_AUTO_TEST_SUITE(grid)

BOOST_AUTO_TEST_CASE(classroom_counts_match_a_direct_computation) {
  // Configuration 1: p = (0.5, 0.5) + (i, j) ulps, q = (12, 12), r = (24, 24)
  const int n = 64;
  long false_zero = 0, wrong = 0, correct = 0;
  double py = 0.5;
  for (int j = 0; j < n; ++j, py = std::nextafter(py, 1.0)) {
    double px = 0.5;
    for (int i = 0; i < n; ++i, px = std::nextafter(px, 1.0)) {
      const double naive = (12 - px) * (24 - py) - (12 - py) * (24 - px);
      const int exact =
          sgn(mpq_class(mpq_class(12) - px) * (mpq_class(24) - py) - (mpq_class(12) - py) * (mpq_class(24) - px));
      const int got = naive > 0 ? 1 : (naive < 0 ? -1 : 0);
      if (got == exact)
        ++correct;
      else if (got == 0)
        ++false_zero;
      else
        ++wrong;
    }
  }
  const DangerMap m = orientation_map(1, n);
  BOOST_TEST(m.counts[int(Cell::false_zero)] == false_zero);
  BOOST_TEST(m.counts[int(Cell::wrong_side)] == wrong);
  BOOST_TEST(m.counts[0] + m.counts[1] + m.counts[2] == correct);
  BOOST_TEST(false_zero + wrong > 0);  // the configuration does fail
}

BOOST_AUTO_TEST_CASE(implementation_counts_match_a_direct_computation) {
  const Impl& impl = *find_impl("halfspace-convex/double");
  const int n = 32;
  const DangerMap m = implementation_map(impl, false, n);
  // the same grid, recomputed: queries around (0.5, 0.5) on the edge (-24,-24)-(24,24)
  long wrong = 0;
  Scratch s;
  Case c;
  c.kind = Kind::point_in_triangle;
  c.polygon2 = {{-24, -24}, {24, 24}, {24, -24}};
  auto step = [](double v, int k) {
    for (int t = 0; t < std::abs(k); ++t) v = std::nextafter(v, k > 0 ? INFINITY : -INFINITY);
    return v;
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      c.query2 = {step(0.5, i - n / 2), step(0.5, j - n / 2)};
      const Side exact = exact_side(cgal_truth(c), FillRule::evenodd);
      const Side got = run_impl(impl, c, s).side;
      if (exact != Side::boundary && got != exact) ++wrong;
    }
  BOOST_TEST(m.counts[int(Cell::wrong_side)] + m.counts[int(Cell::false_zero)] == wrong);
  BOOST_TEST(wrong > 0);
  BOOST_TEST(std::size_t(m.size * m.size) == m.cells.size());
}

BOOST_AUTO_TEST_CASE(png_and_svg_are_written) {
  const DangerMap m = orientation_map(3, 16);
  std::string err;
  BOOST_TEST_REQUIRE(write_map_png(m, "grid_test.png", &err), err);
  std::FILE* f = std::fopen("grid_test.png", "rb");
  BOOST_TEST_REQUIRE(f != nullptr);
  unsigned char magic[8] = {};
  BOOST_TEST(std::fread(magic, 1, 8, f) == 8u);
  std::fclose(f);
  std::remove("grid_test.png");
  BOOST_TEST(magic[1] == 'P');
  BOOST_TEST(magic[2] == 'N');
  const std::string svg = map_svg(m);
  BOOST_TEST(svg.find("<svg") == 0u);
  BOOST_TEST(svg.find(map_counts(m)) != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
