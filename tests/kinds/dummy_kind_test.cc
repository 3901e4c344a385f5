// A new kind is a new row of the kind table (kinds/kind_table.h). This
// binary adds a dummy kind, a copy of point-in-polygon's row under another
// name, and checks that nothing else changes: every existing kind's first
// 1000 cases keep their pinned digests (so every replay token stays), and
// the pipeline (generators, both oracles, the judge, the cells check and a
// whole campaign) treats the dummy exactly as the kind its row copies. It
// is a binary of its own: the added kind must not leak into other suites.
#define BOOST_TEST_MODULE dummy_kind
#include <boost/test/included/unit_test.hpp>

#include "campaign/campaign.h"
#include "check/judge.h"
#include "generate/stream_digest.h"
#include "generate/trivial.h"
#include "impl/registry.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "oracle/oracle.h"

namespace polyaudit::testing {
namespace {

/// How often the stages called each entry of the dummy's module.
struct ModuleCalls {
  std::uint64_t cgal = 0, gmp = 0, quick = 0, generate = 0, trivial = 0, write = 0, read = 0, coordinates = 0;
};
ModuleCalls g_calls;

/// The dummy's module: a module of its own, whose entries count their calls
/// and then do what point-in-polygon's do.
const KindModule& counting_module() {
  static const KindModule m = [] {
    KindModule c = polygon_module();
    c.name = "counting";
    c.cgal_truth = [](const Case& x) { return ++g_calls.cgal, polygon_module().cgal_truth(x); };
    c.gmp_truth = [](const Case& x) { return ++g_calls.gmp, polygon_module().gmp_truth(x); };
    c.quick_truth = [](const Case& x, QuickTruth& q) { return ++g_calls.quick, polygon_module().quick_truth(x, q); };
    c.generate = [](Kind k, Rng& rng, const GenOptions& opt, Generated& g) {
      ++g_calls.generate, polygon_module().generate(k, rng, opt, g);
    };
    c.trivial_case = [](bool inside, const RayRange& r, Case& x) {
      ++g_calls.trivial, polygon_module().trivial_case(inside, r, x);
    };
    c.write_polygon = [](const Case& x) { return ++g_calls.write, polygon_module().write_polygon(x); };
    c.read_polygon = [](const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* x) {
      return ++g_calls.read, polygon_module().read_polygon(r, j, field, x);
    };
    c.coordinates = [](const Case& x, std::vector<double>& v) {
      ++g_calls.coordinates, polygon_module().coordinates(x, v);
    };
    return c;
  }();
  return m;
}

Kind dummy_kind() {
  static const Kind k = [] {
    register_builtin_kinds();
    KindRow row = kind_row(Kind::point_in_polygon);
    row.name = "dummy-kind";
    row.module = &counting_module();
    return register_kind(row);
  }();
  return k;
}

/// A built-in implementation of point-in-polygon, offered for the dummy kind too.
const Impl& dummy_impl() {
  static const Impl& impl = [] {
    Impl copy = *find_impl("crossing-parity/double");
    copy.name = "crossing-parity/dummy";
    copy.kinds = {dummy_kind()};
    return std::cref(register_implementation(copy));
  }();
  return impl;
}

Case as_point_in_polygon(Case c) {
  c.kind = Kind::point_in_polygon;
  for (Case& cell : c.cells) cell.kind = Kind::point_in_polygon;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(adding_a_kind_changes_no_case_of_another) {
  const Kind dummy = dummy_kind();
  BOOST_TEST(all_kinds().size() == pinned_stream_digests().size() + 1);
  BOOST_TEST((parse_kind("dummy-kind") == dummy));
  BOOST_TEST(name(dummy) == "dummy-kind");
  for (Kind k : all_kinds()) {
    if (k == dummy) continue;
    BOOST_TEST(kind_stream(k) != kind_stream(dummy), name(k) << " shares the dummy's stream");
    const auto pinned = pinned_stream_digests().find(std::string(name(k)));
    BOOST_TEST((pinned != pinned_stream_digests().end() && pinned->second == digest(k)),
               name(k) << ": adding a kind changed its cases");
  }
}

BOOST_AUTO_TEST_CASE(the_pipeline_takes_the_new_kind_from_its_row) {
  const Kind dummy = dummy_kind();
  const Impl& impl = dummy_impl();
  const Impl& original = *find_impl("crossing-parity/double");
  Scratch s;
  std::uint64_t differing = 0, mismatching = 0, pip_equal = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const Case c = generate(dummy, 1, i).value;
    BOOST_REQUIRE(c.kind == dummy);
    pip_equal += bitwise_equal(as_point_in_polygon(c), generate(Kind::point_in_polygon, 1, i).value);
    std::string err;
    Case back;
    BOOST_REQUIRE_MESSAGE(case_from_json(case_to_json(c), &back, &err), err);
    BOOST_TEST(bitwise_equal(back, c));
    // The same classes and truth as the kind the row copies, on the same case
    Truth t, t_original;
    const Mismatches m = judge_case(impl, c, CompareOptions{}, s, &t);
    const Mismatches m_original = judge_case(original, as_point_in_polygon(c), CompareOptions{}, s, &t_original);
    differing += m != m_original || !truth_difference(t, t_original).empty();
    mismatching += m != 0;
    if (i < 200) {  // and a cells case (the partition check)
      const Case cells = generate_cells(dummy, 1, i, false).value;
      differing += judge_case(impl, cells, CompareOptions{}, s, &t) !=
                   judge_case(original, as_point_in_polygon(cells), CompareOptions{}, s, &t_original);
    }
  }
  BOOST_TEST(differing == 0u);
  BOOST_TEST(mismatching > 0u);  // the dummy's cases reach the degeneracies, as its row's generator promises
  BOOST_TEST(pip_equal < 20u);   // from a stream of its own
}

BOOST_AUTO_TEST_CASE(the_stages_call_the_module_of_the_row) {
  const Kind dummy = dummy_kind();
  const ModuleCalls before = g_calls;
  Scratch s;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const Case c = generate(dummy, 5, i).value;
    Case back;
    std::string err;
    BOOST_REQUIRE_MESSAGE(case_from_json(case_to_json(c), &back, &err), err);
    BOOST_TEST(oracles_difference(c).empty());  // both oracles' entries
    QuickTruth q;
    quick_truth(c, &q);
    BOOST_TEST(case_coordinates(c).size() == case_coordinates(as_point_in_polygon(c)).size());
  }
  BOOST_TEST(trivial_cases(dummy, RayRange{}).size() == 2u);
  BOOST_TEST(g_calls.generate - before.generate >= 200u);
  BOOST_TEST(g_calls.write - before.write == 200u);
  BOOST_TEST(g_calls.read - before.read == 200u);
  BOOST_TEST(g_calls.cgal - before.cgal == 200u);
  BOOST_TEST(g_calls.gmp - before.gmp == 200u);
  BOOST_TEST(g_calls.quick - before.quick == 200u);
  BOOST_TEST(g_calls.coordinates - before.coordinates >= 200u);
  BOOST_TEST(g_calls.trivial - before.trivial == 2u);
}

BOOST_AUTO_TEST_CASE(a_campaign_audits_the_new_kind) {
  const Kind dummy = dummy_kind();
  CampaignOptions opt;
  opt.cases = 4000;
  opt.seed = 3;
  opt.jobs = 2;
  const std::vector<Target> targets = {{&dummy_impl(), dummy},
                                       {find_impl("crossing-parity/double"), Kind::point_in_polygon}};
  std::uint64_t findings = 0;
  const CampaignResult r = run_campaign(
      targets, opt, [&](const Finding&, const Target& t) { findings += t.kind == dummy; }, nullptr);
  BOOST_TEST(r.stats[0].cases == 4000u);
  BOOST_TEST(r.stats[0].mismatches > 0u);
  BOOST_TEST(findings > 0u);
  BOOST_TEST(r.stats[0].cells_checked > 0u);
  BOOST_TEST(r.stats[1].cases == 4000u);  // the kinds before it are audited as ever
}

}  // namespace polyaudit::testing
