#include "scale.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "check/domain.h"
#include "geom/contract.h"
#include "oracle/oracle.h"

namespace polyaudit::bench {
namespace {

Case polygon_case(Kind kind, const Polygon2& p) {
  Case c;
  c.kind = kind;
  c.polygon2 = p;
  c.query2 = {500, 3.5};
  return c;
}

/// A simple polygon of about n vertices whose every vertical line meets
/// n/2 edges: a comb of long teeth pointing right, closed along the left.
Polygon2 comb(std::size_t n) {
  Polygon2 p;
  for (std::size_t i = 0; i < (n - 2) / 2; ++i) {
    p.push_back({0, double(2 * i)});
    p.push_back({1000, double(2 * i) + 1});
  }
  p.push_back({-1, double(n - 2)});
  p.push_back({-1, 0});
  return p;
}

/// Two combs facing each other, touching at one tip: a valid multipolygon.
Case touching_combs(std::size_t n) {
  const Polygon2 left = comb(n / 2);
  Polygon2 right = left;
  for (Point2& v : right) v = {2000 - v.x, v.y + 0.5};
  right[1].y = left[1].y;
  Case c = polygon_case(Kind::point_in_multipolygon, left);
  c.polygon2.insert(c.polygon2.end(), right.begin(), right.end());
  c.ring_start = {0, left.size(), c.polygon2.size()};
  return c;
}

/// The best of three timings, in seconds.
double best_seconds(const std::function<void()>& f) {
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

}  // namespace

nlohmann::json scale_figures() {
  std::string err;
  const Domain valid = *parse_domain("valid", &err);
  const std::pair<const char*, std::function<void(std::size_t)>> checks[] = {
      {"simple domain", [](std::size_t n) { (void)simple_polygon(comb(n)); }},
      {"valid domain (2 rings)",
       [&](std::size_t n) {
         if (!in_domain(valid, touching_combs(n))) fmt::print("(not valid: the benchmark's case is wrong)\n");
       }},
      {"cgal truth", [](std::size_t n) { (void)cgal_truth(polygon_case(Kind::point_in_polygon, comb(n))); }},
      {"gmp truth", [](std::size_t n) { (void)gmp_truth(polygon_case(Kind::point_in_polygon, comb(n))); }},
  };
  nlohmann::json out;
  fmt::print("\n== exact checks at scale: seconds at n vertices, time per vertex 10^5 against 10^3 ==\n");
  fmt::print("{:<24} {:>10} {:>10} {:>10} {:>8}\n", "check", "10^3", "10^4", "10^5", "growth");
  for (const auto& check : checks) {
    const std::string& what = check.first;
    const auto& run = check.second;  // not a structured binding: a lambda captures it
    std::vector<double> seconds;
    for (std::size_t n : {1000, 10000, 100000}) seconds.push_back(best_seconds([&run, n] { run(n); }));
    const double growth = (seconds[2] / 1e5) / (seconds[0] / 1e3);
    fmt::print("{:<24} {:>10.4f} {:>10.4f} {:>10.4f} {:>8.2f}\n", what, seconds[0], seconds[1], seconds[2], growth);
    out[what] = {{"seconds", seconds}, {"vertices", {1000, 10000, 100000}}, {"per_vertex_growth", growth}};
  }
  return out;
}

}  // namespace polyaudit::bench
