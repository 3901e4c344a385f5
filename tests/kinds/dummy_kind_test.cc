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
#include "minimize/kind_passes.h"
#include "minimize/minimize.h"
#include "oracle/oracle.h"
#include "report/svg.h"

namespace polyaudit::testing {
namespace {

/// How often the stages called each entry of the dummy's module.
struct ModuleCalls {
  std::uint64_t cgal = 0, gmp = 0, quick = 0, generate = 0, trivial = 0, write = 0, read = 0, coordinates = 0;
  std::uint64_t call = 0, compare = 0, compare_quick = 0, rewrite = 0, location = 0, slots = 0, draw = 0,
                truth_json = 0, cells_premise = 0;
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
    c.call_builtin = [](const Impl& impl, const Case& x, Scratch& s, ImplAnswer& a) {
      ++g_calls.call, polygon_module().call_builtin(impl, x, s, a);
    };
    c.compare = [](const Impl& impl, const Case& x, const Truth& t, const ImplAnswer& a, const CompareOptions& o) {
      return ++g_calls.compare, polygon_module().compare(impl, x, t, a, o);
    };
    c.compare_quick = [](const Impl& impl, const Case& x, const QuickTruth& q, const ImplAnswer& a,
                         const CompareOptions& o) {
      return ++g_calls.compare_quick, polygon_module().compare_quick(impl, x, q, a, o);
    };
    c.rewrite = [](const Case& x, Rewrite r, std::uint64_t salt, Case* out) {
      return ++g_calls.rewrite, polygon_module().rewrite(x, r, salt, out);
    };
    c.near_location = [](const Case& x, const Truth& t, bool in_float) {
      return ++g_calls.location, polygon_module().near_location(x, t, in_float);
    };
    c.coordinate_slots = [](Case& x, CoordinateSlots& k) { ++g_calls.slots, polygon_module().coordinate_slots(x, k); };
    c.draw = [](const Case& x, const SvgOptions& o) { return ++g_calls.draw, polygon_module().draw(x, o); };
    c.cells_premise = [](const Case& x, const std::vector<Truth>& cells, int sharing, int covering, bool* shared) {
      return ++g_calls.cells_premise, polygon_module().cells_premise(x, cells, sharing, covering, shared);
    };
    c.truth_json = [](const Truth& t, FillRule rule, nlohmann::json& j) {
      ++g_calls.truth_json, polygon_module().truth_json(t, rule, j);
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

BOOST_AUTO_TEST_CASE(the_later_stages_call_the_module_too) {
  const Kind dummy = dummy_kind();
  const ModuleCalls before = g_calls;
  CampaignOptions opt;
  opt.cases = 2000;
  opt.seed = 9;
  opt.jobs = 1;
  std::vector<Finding> findings;
  run_campaign(
      {{&dummy_impl(), dummy}}, opt, [&](const Finding& f, const Target&) { findings.push_back(f); }, nullptr);
  BOOST_REQUIRE(!findings.empty());
  BOOST_TEST(g_calls.call - before.call >= 2000u);  // the built-in, through the module's call
  BOOST_TEST(g_calls.compare_quick - before.compare_quick > 0u);
  BOOST_TEST(g_calls.rewrite - before.rewrite > 0u);
  BOOST_TEST(g_calls.location - before.location > 0u);            // the buckets' location class
  BOOST_TEST(g_calls.cells_premise - before.cells_premise > 0u);  // the cells cases' premise
  const Finding* plain = nullptr;
  for (const Finding& f : findings)
    if (!is_cells_case(f.value)) plain = &f;
  BOOST_REQUIRE(plain);
  MinimizeOptions mo;
  mo.max_evaluations = 200;
  const Minimized small = minimize(dummy_impl(), plain->value, plain->classes, mo, nullptr);
  BOOST_TEST((small.value.kind == dummy));
  BOOST_TEST(g_calls.slots - before.slots > 0u);
  // On the full truth (the campaign's lazy truth decided every point case)
  Scratch scratch;
  const Mismatches per_case =
      compare(dummy_impl(), small.value, small.truth, run_impl(dummy_impl(), small.value, scratch), CompareOptions{});
  BOOST_TEST(per_case != 0u);                     // the witness still fails
  BOOST_TEST((per_case & ~small.classes) == 0u);  // with its own classes (inconsistent needs a rewrite)
  BOOST_TEST(g_calls.compare - before.compare > 0u);
  BOOST_TEST(case_svg(small.value, SvgOptions{&dummy_impl()}).find("<svg") == 0u);
  BOOST_TEST(g_calls.draw - before.draw == 1u);
  BOOST_TEST(truth_to_json(small.truth, FillRule::evenodd).contains("side"));
  BOOST_TEST(g_calls.truth_json - before.truth_json >= 1u);
}

}  // namespace polyaudit::testing
