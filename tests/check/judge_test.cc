// The one judge on users' code: for plugins under their own conventions
// (policies, fill rules, t ranges, domains, the float lane), through the
// plugin host's child processes, the judge gives the full truth's classes
// whichever truth it takes, and takes the lazy one on most cases.
#include <boost/test/unit_test.hpp>
#include <string>
#include <vector>

#include "cases/case_json.h"
#include "check/domain.h"
#include "check/judge.h"
#include "generate/generators.h"
#include "oracle/oracle.h"
#include "pipeline/plugins.h"
#include "test_print.h"

namespace polyaudit::testing {

BOOST_AUTO_TEST_SUITE(check)

BOOST_AUTO_TEST_CASE(the_judge_gives_the_full_truths_classes_on_plugins) {
  PluginRequest request;
  for (const char* symbol : {"pnpoly_claims_vertices", "woop_double", "ray_polygon_strict", "multipolygon_parity_f32",
                             "planted_clockwise", "planted_signed_zero", "planted_near_parallel"})
    request.specs.push_back(std::string(POLYAUDIT_TEST_PLUGINS) + ":" + symbol);
  request.server = POLYAUDIT_EXE;
  std::vector<const Impl*> plugins;
  std::string why;
  BOOST_TEST_REQUIRE(register_plugins(request, &plugins, &why), why);
  BOOST_TEST_REQUIRE(plugins.size() == request.specs.size());
  Scratch scratch;  // after registering: its external caller reaches the plugin children
  const CompareOptions opt;
  LazyTruth lazy;
  for (const Impl* impl : plugins) {
    const Kind kind = impl->kinds.at(0);
    const bool in_float = impl->lane == Lane::float32;
    std::uint64_t judged = 0, lazily = 0, found = 0, differ = 0;
    for (std::uint64_t i = 0; i < 40000 && judged < 10000; ++i) {  // 10 000 asked: domains skip some
      const Case c = generate(kind, 20261217, i, GenOptions{in_float, i % 10 == 0}).value;
      if (!in_contract(*impl, c)) continue;
      const ImplAnswer got = run_impl(*impl, c, scratch);
      const Truth full = cgal_truth(c);
      if (!full.internal_error.empty()) continue;
      const Mismatches exact = compare(*impl, c, full, got, opt);
      lazy.reset(c);
      const std::optional<Mismatches> m = judge_outcome(*impl, c, lazy, got, opt);
      ++judged;
      lazily += !lazy.has_full();
      found += exact != 0;
      if (m != exact && ++differ <= 3)
        BOOST_TEST_MESSAGE(impl->name << ": judged " << m.value_or(0) << ", the full truth " << exact << " on "
                                      << case_to_json(c).dump());
    }
    BOOST_TEST_MESSAGE(impl->name << ": " << judged << " judged, " << lazily << " on the lazy truth alone, " << found
                                  << " with classes");
    BOOST_TEST(differ == 0u, impl->name);
    BOOST_TEST(judged == 10000u, impl->name);
    BOOST_TEST(lazily > judged / 2, impl->name << ": the lazy truth must decide most cases");
    BOOST_TEST(found > 0u, impl->name << ": every plugin here has a planted or convention bug");
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
