// polyaudit's benchmark: what exact checking costs next to the code it checks.
// All figures come from one process, so they are compared as ratios:
//  1. per kind, the implementation alone on pre-generated cases (the limit)
//     against a one-target campaign (generator + implementation + oracle +
//     comparator + verification), on uniform (generic) and on the targeted,
//     degenerate-heavy mix;
//  2. the orientation predicate: naive double, the static filter + CGAL,
//     CGAL Epick, Epeck and plain GMP rationals;
//  3. thread scaling, 1 thread against all;
//  4. a plugin audit (isolated child process) against the same algorithm built in,
//     and a plugin's audit (C, and Node's adapter) against its function alone;
//  5. time to first detection of each class per built-in, targeted against uniform;
//  6. heap allocations per case (a counting operator new), and the peak RSS
//     of a `polyaudit fuzz` campaign of --rss-seconds (default 600), sampled
//     every second.
// At the end, every ratio of issue 16 beside its target, met or missed.
// Usage: polyaudit_bench [--json FILE] [--polyaudit EXE] [--plugins DIR] [--seconds S] [--rss-seconds S]
//                        [--only scale|campaign|protocol|budget|threads|plugin]
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <new>
#include <thread>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "campaign/campaign.h"
#include "generate/rng.h"
#include "kinds/builtin.h"
#include "oracle/predicates.h"
#include "pipeline/plugins.h"
#include "pipeline/run.h"
#include "plugin_host/plugin_host.h"
#include "scale.h"

#include <optional>

using namespace polyaudit;
using nlohmann::json;

// Every heap allocation of the process, counted (relaxed: a count, not an
// order). GCC 12 takes the replaced operators' free() for a mismatch.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<std::uint64_t> g_allocations{0};
}
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

/// The representative built-in (double lane) measured for each kind.
const std::pair<Kind, const char*> kSubjects[] = {
    {Kind::point_in_polygon, "crossing-parity/double"},
    {Kind::point_in_convex_polygon, "halfspace-convex/double"},
    {Kind::point_in_triangle, "barycentric-inside/double"},
    {Kind::ray_triangle, "moller-trumbore/double"},
    {Kind::ray_polygon, "ray-plane+crossing-parity/double"},
    {Kind::barycentric, "barycentric-cramer/double"},
    {Kind::affine_barycentric, "affine+barycentric-3d/double"},
    {Kind::point_in_polyhedron, "mesh-crossing-signed/double"},
};
constexpr std::size_t kPregenerated = 4096;

/// Google Benchmark's results, kept by name for the ratios.
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> items_per_second;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      auto it = r.counters.find("items_per_second");
      const std::string name = r.benchmark_name();
      if (it != r.counters.end()) items_per_second[name.substr(0, name.find("/min_time:"))] = it->second;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

std::vector<Case> pregenerate(Kind kind, bool uniform) {
  std::vector<Case> cases;
  for (std::uint64_t i = 0; i < kPregenerated; ++i)
    cases.push_back(generate(kind, 1, i, GenOptions{false, uniform}).value);
  return cases;
}

void register_impl_alone(Kind kind, const Impl& impl, bool uniform) {
  auto cases = std::make_shared<std::vector<Case>>(pregenerate(kind, uniform));
  benchmark::RegisterBenchmark(fmt::format("impl/{}/{}", name(kind), uniform ? "generic" : "degenerate").c_str(),
                               [cases, &impl](benchmark::State& st) {
                                 Scratch scratch;
                                 std::size_t i = 0;
                                 for (auto _ : st) {
                                   ImplAnswer a = run_impl(impl, (*cases)[i++ % cases->size()], scratch);
                                   benchmark::DoNotOptimize(a);
                                 }
                                 st.SetItemsProcessed(st.iterations());
                               })
      ->MinTime(0.3);
}

/// Orientation queries: generic (uniform grid points) or degenerate (the
/// targeted generator's edges with their queries and next vertices).
template <bool ThreeD>
auto orientation_inputs(bool degenerate) {
  std::vector<std::array<std::conditional_t<ThreeD, Point3, Point2>, ThreeD ? 4 : 3>> out;
  for (std::uint64_t i = 0; out.size() < kPregenerated; ++i) {
    if constexpr (ThreeD) {
      const Case c = generate(Kind::ray_polygon, 3, i, GenOptions{false, !degenerate}).value;
      // degenerate: the polygon's own (coplanar) vertices; generic: the ray's origin
      for (std::size_t k = 3; degenerate && k < c.polygon3.size() && out.size() < kPregenerated; ++k)
        out.push_back({c.polygon3[0], c.polygon3[1], c.polygon3[2], c.polygon3[k]});
      out.push_back({c.polygon3[0], c.polygon3[1], c.polygon3[2], c.ray.origin});
    } else {
      const Case c = generate(Kind::point_in_polygon, 3, i, GenOptions{false, !degenerate}).value;
      for (std::size_t k = 0; k < c.polygon2.size() && out.size() < kPregenerated; ++k)
        out.push_back({c.polygon2[k], c.polygon2[(k + 1) % c.polygon2.size()], c.query2});
    }
  }
  return out;
}

void register_orientations() {
  const std::pair<PredicateEngine, const char*> engines[] = {{PredicateEngine::naive, "naive"},
                                                             {PredicateEngine::filtered, "filter+epick"},
                                                             {PredicateEngine::epick, "epick"},
                                                             {PredicateEngine::epeck, "epeck"},
                                                             {PredicateEngine::gmp, "gmp"}};
  for (bool degenerate : {false, true}) {
    auto in2 = std::make_shared<decltype(orientation_inputs<false>(false))>(orientation_inputs<false>(degenerate));
    auto in3 = std::make_shared<decltype(orientation_inputs<true>(false))>(orientation_inputs<true>(degenerate));
    const char* mix = degenerate ? "degenerate" : "generic";
    for (const auto& entry : engines) {
      const PredicateEngine engine = entry.first;  // a plain variable: lambdas capture it (clang 14)
      const char* ename = entry.second;
      benchmark::RegisterBenchmark(fmt::format("orient2d/{}/{}", ename, mix).c_str(), [in2,
                                                                                       engine](benchmark::State& st) {
        std::size_t i = 0;
        for (auto _ : st) {
          const auto& q = (*in2)[i++ % in2->size()];
          benchmark::DoNotOptimize(orientation(engine, q[0], q[1], q[2]));
        }
        st.SetItemsProcessed(st.iterations());
      })->MinTime(0.2);
      benchmark::RegisterBenchmark(fmt::format("orient3d/{}/{}", ename, mix).c_str(), [in3,
                                                                                       engine](benchmark::State& st) {
        std::size_t i = 0;
        for (auto _ : st) {
          const auto& q = (*in3)[i++ % in3->size()];
          benchmark::DoNotOptimize(orientation(engine, q[0], q[1], q[2], q[3]));
        }
        st.SetItemsProcessed(st.iterations());
      })->MinTime(0.2);
    }
  }
}

struct CampaignRate {
  double target_cases_per_second = 0;
  CampaignResult result;
};

CampaignRate time_campaign(const std::vector<Target>& targets, std::uint64_t cases, int jobs, bool uniform,
                           double seconds = 0) {
  CampaignOptions opt;
  opt.seed = 1, opt.cases = cases, opt.jobs = jobs, opt.uniform_inputs = uniform;
  if (seconds > 0) opt.cases = 0, opt.seconds = seconds;
  CampaignRate r;
  r.result = run_campaign(targets, opt, nullptr, nullptr);
  std::uint64_t n = 0;
  for (const TargetStats& s : r.result.stats) n += s.cases;
  r.target_cases_per_second = r.result.seconds > 0 ? double(n) / r.result.seconds : 0;
  return r;
}

/// Cases per second of the implementation alone on pre-generated cases, timed directly.
double impl_alone_rate(const Impl& impl, const std::vector<Case>& cases, double seconds) {
  Scratch scratch;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::uint64_t n = 0;
  double elapsed = 0;
  do {
    for (const Case& c : cases) {
      ImplAnswer a = run_impl(impl, c, scratch);
      benchmark::DoNotOptimize(a);
    }
    n += cases.size();
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  return double(n) / elapsed;
}

/// A rate against another (a campaign against its implementations alone;
/// two threads against one), measured as three interleaved pairs (the first,
/// then the second, back to back); the figure is the pair of the median
/// ratio, so that one disturbed measurement cannot decide it.
struct PairedRates {
  double alone = 0, campaign = 0, ratio = 0;  ///< the first rate, the second, second / first
  json pairs = json::array();
};
/// `names`: each pair's keys for the two rates in bench.json.
template <class Alone, class Campaign>
PairedRates median_of_three_pairs(Alone alone, Campaign campaign,
                                  std::pair<const char*, const char*> names = {"alone", "campaign"}) {
  std::vector<PairedRates> runs;
  PairedRates out;
  for (int k = 0; k < 3; ++k) {
    PairedRates& r = runs.emplace_back();
    r.alone = alone(), r.campaign = campaign();
    r.ratio = r.alone > 0 ? r.campaign / r.alone : 0;
    out.pairs.push_back({{names.first, r.alone}, {names.second, r.campaign}, {"ratio", r.ratio}});
  }
  std::sort(runs.begin(), runs.end(), [](const PairedRates& a, const PairedRates& b) { return a.ratio < b.ratio; });
  out.alone = runs[1].alone, out.campaign = runs[1].campaign, out.ratio = runs[1].ratio;
  return out;
}

/// The best rate of each of two campaigns over interleaved repeats: on a
/// shared machine the best run is the one least disturbed by others.
std::pair<double, double> best_of_interleaved(const std::vector<Target>& a, int jobs_a, const std::vector<Target>& b,
                                              int jobs_b, double seconds, int repeats = 3) {
  double ra = 0, rb = 0;
  for (int k = 0; k < repeats; ++k) {
    ra = std::max(ra, time_campaign(a, 0, jobs_a, false, seconds).target_cases_per_second);
    rb = std::max(rb, time_campaign(b, 0, jobs_b, false, seconds).target_cases_per_second);
  }
  return {ra, rb};
}

/// A ratio beside its target (issue 16), kept for the closing table.
struct Goal {
  std::string what;
  double figure, target;
};
std::vector<Goal> g_goals;
json goal(const std::string& what, double figure, double target) {
  g_goals.push_back({what, figure, target});
  return {{"target", target}, {"met", figure >= target}};
}

/// The target of a one-target row (none for degenerate mixes and barycentric kinds).
std::optional<double> one_target_goal(Kind k, bool uniform) {
  if (!uniform || is_barycentric_kind(k)) return std::nullopt;
  return is_ray_kind(k) ? 0.03 : 0.1;
}
/// The target of an all-targets row.
double all_targets_goal(Kind k, bool uniform) {
  if (is_barycentric_kind(k) || !uniform) return 0.1;
  return is_ray_kind(k) ? 0.3 : 0.5;
}

/// Heap allocations per target-case of a one-thread campaign of `cases` cases.
double allocations_per_case(const std::vector<Target>& targets, bool uniform, std::uint64_t cases) {
  CampaignOptions opt;
  opt.seed = 1, opt.cases = cases, opt.jobs = 1, opt.uniform_inputs = uniform;
  const std::uint64_t before = g_allocations.load();
  const CampaignResult r = run_campaign(targets, opt, nullptr, nullptr);
  const std::uint64_t after = g_allocations.load();
  std::uint64_t n = 0;
  for (const TargetStats& st : r.stats) n += st.cases;
  return n ? double(after - before) / double(n) : 0;
}

/// Resident set size of a process in MiB, from /proc (0 once it has gone).
double rss_mb(pid_t pid) {
  std::ifstream in(fmt::format("/proc/{}/status", pid));
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

/// Runs `polyaudit fuzz` on every built-in for `seconds`, with its log and
/// checkpoint in a temporary folder, sampling its RSS every second.
json fuzz_rss(const std::string& exe, double seconds) {
  char dir[] = "/tmp/polyaudit-bench-XXXXXX";
  if (!mkdtemp(dir)) return {{"error", "no temporary folder"}};
  const std::string log = std::string(dir) + "/fuzz.jsonl", checkpoint = std::string(dir) + "/fuzz.checkpoint";
  const std::string secs = fmt::format("{}", seconds);
  const pid_t pid = fork();
  if (pid == 0) {
    execl(exe.c_str(), exe.c_str(), "fuzz", "--seconds", secs.c_str(), "--log", log.c_str(), "--checkpoint",
          checkpoint.c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  double peak = 0, peak_first_minute = 0;
  json samples = json::array();
  const auto start = std::chrono::steady_clock::now();
  for (int status = 0; waitpid(pid, &status, WNOHANG) == 0;) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double r = rss_mb(pid);
    peak = std::max(peak, r);
    if (t <= 60) peak_first_minute = peak;
    if (samples.size() < 2000 && int(t) % 30 == 0) samples.push_back({{"seconds", int(t)}, {"rss_mb", r}});
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  std::remove(log.c_str()), std::remove(checkpoint.c_str()), rmdir(dir);
  const double growth = peak_first_minute > 0 ? peak / peak_first_minute : 0;
  return {{"seconds", seconds},
          {"peak_rss_mb", peak},
          {"peak_first_minute_mb", peak_first_minute},
          {"growth_after_first_minute", growth},
          {"samples", samples}};
}

std::string arg(int argc, char** argv, const char* flag, std::string fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], flag) == 0) return argv[i + 1];
  return fallback;
}

/// The campaign's cost over the implementation alone, one target.
void campaign_against_impl(json& out) {
  fmt::print("\n== campaign (one target, 1 thread) against the implementation alone (median of 3 pairs) ==\n");
  fmt::print("{:<26} {:<11} {:>14} {:>14} {:>8}\n", "kind", "mix", "impl alone/s", "campaign/s", "ratio");
  for (auto [kind, impl_name] : kSubjects) {
    const std::vector<Target> t = select_targets({impl_name}, {kind});
    for (bool uniform : {true, false}) {
      const std::string mix = uniform ? "generic" : "degenerate";
      const std::vector<Case> cases = pregenerate(kind, uniform);
      const PairedRates r =
          median_of_three_pairs([&] { return impl_alone_rate(*t[0].impl, cases, 0.3); },
                                [&] { return time_campaign(t, 0, 1, uniform, 1.0).target_cases_per_second; });
      fmt::print("{:<26} {:<11} {:>14.0f} {:>14.0f} {:>8.4f}\n", name(kind), mix, r.alone, r.campaign, r.ratio);
      json row = {{"kind", name(kind)},
                  {"impl", impl_name},
                  {"mix", mix},
                  {"impl_alone_per_second", r.alone},
                  {"campaign_per_second", r.campaign},
                  {"ratio", r.ratio},
                  {"pairs", r.pairs},
                  {"statistic", "median of 3 interleaved pairs"}};
      if (const auto g = one_target_goal(kind, uniform))
        row.update(goal(fmt::format("one target, {} {}", name(kind), mix), r.ratio, *g));
      out["campaign_vs_impl"].push_back(row);
    }
  }
}

/// The same with every double-input target of a kind, as audit runs them.
void campaign_all_targets(json& out) {
  fmt::print(
      "\n== campaign with every double-input target of a kind (as audit runs it), 1 thread, median of 3 pairs ==\n");
  fmt::print("{:<26} {:<11} {:>8} {:>14} {:>14} {:>8}\n", "kind", "mix", "targets", "impls alone/s", "campaign/s",
             "ratio");
  for (const auto& subject : kSubjects) {
    const Kind kind = subject.first;
    const std::vector<Target> targets = select_targets({"*/double", "*/double/fma"}, {kind});
    for (bool uniform : {true, false}) {
      const std::vector<Case> cases = pregenerate(kind, uniform);
      auto alone = [&] {  // cases per second with every target once, alone
        double seconds_per_case = 0;
        for (const Target& t : targets) seconds_per_case += 1 / impl_alone_rate(*t.impl, cases, 0.1);
        return 1 / seconds_per_case;
      };
      auto campaign = [&] {
        return time_campaign(targets, 0, 1, uniform, 1.0).target_cases_per_second / double(targets.size());
      };
      const PairedRates r = median_of_three_pairs(alone, campaign);
      const std::string mix = uniform ? "generic" : "degenerate";
      fmt::print("{:<26} {:<11} {:>8} {:>14.0f} {:>14.0f} {:>8.4f}\n", name(kind), mix, targets.size(), r.alone,
                 r.campaign, r.ratio);
      json row = {{"kind", name(kind)},
                  {"mix", mix},
                  {"targets", targets.size()},
                  {"impls_alone_cases_per_second", r.alone},
                  {"campaign_cases_per_second", r.campaign},
                  {"ratio", r.ratio},
                  {"pairs", r.pairs},
                  {"statistic", "median of 3 interleaved pairs"}};
      row.update(goal(fmt::format("all targets, {} {}", name(kind), mix), r.ratio, all_targets_goal(kind, uniform)));
      out["campaign_all_targets_vs_impls"].push_back(row);
    }
  }
}

/// The exact orientation predicates against naive double.
void predicate_costs(Collector& collector, json& out) {
  fmt::print("\n== orientation predicates, relative to naive double ==\n");
  for (const char* dim : {"orient2d", "orient3d"})
    for (const char* mix : {"generic", "degenerate"}) {
      const double naive = collector.items_per_second[fmt::format("{}/naive/{}", dim, mix)];
      for (const char* e : {"filter+epick", "epick", "epeck", "gmp"}) {
        const double v = collector.items_per_second[fmt::format("{}/{}/{}", dim, e, mix)];
        const double cost = v > 0 ? naive / v : 0;
        fmt::print("{} {:<11} {:<13} {:>7.1f}x naive\n", dim, mix, e, cost);
        out["predicate_cost_vs_naive"][dim][mix][e] = cost;
      }
    }
}

/// Every built-in on one thread against every core: the one- and all-thread
/// campaigns interleaved, three times each, and the median of the three
/// ratios (each of a pair run back to back), so one disturbed run cannot
/// decide it.
void thread_scaling(const std::vector<Target>& all, int cores, json& out) {
  fmt::print("\n== threads: every built-in, 1 thread against {} (3 interleaved pairs, the median ratio) ==\n", cores);
  const PairedRates r = median_of_three_pairs(
      [&] { return time_campaign(all, 0, 1, false, 2.0).target_cases_per_second; },
      [&] { return time_campaign(all, 0, cores, false, 2.0).target_cases_per_second; }, {"one", "all"});
  for (std::size_t k = 0; k < r.pairs.size(); ++k)
    fmt::print("pair {}: 1 thread {:.0f}/s, {} threads {:.0f}/s: {:.2f}x\n", k + 1, r.pairs[k]["one"].get<double>(),
               cores, r.pairs[k]["all"].get<double>(), r.pairs[k]["ratio"].get<double>());
  fmt::print("scaling, the median of 3: {:.2f}x\n", r.ratio);
  out["threads"] = {{"one", r.alone},     {"all", r.campaign}, {"cores", cores},
                    {"scaling", r.ratio}, {"pairs", r.pairs},  {"statistic", "median of 3 interleaved pairs"}};
  out["threads"].update(goal(fmt::format("threads, {} against 1 (median of 3 pairs)", cores), r.ratio, 1.8));
}

/// A plugin in its child process against the same test built in: its scalar
/// form (crossing_test, key plugin_vs_builtin, target 0.7) or its batch form
/// (crossing_soa, key batch_plugin_vs_builtin, target 0.9).
void plugin_against_builtin(int cores, const std::string& exe, const std::string& plugins, json& out,
                            bool batch = false) {
  fmt::print("\n== {} plugin (isolated child) against built-in, crossing test, point-in-polygon, {} threads ==\n",
             batch ? "batch" : "scalar", cores);
  PluginRequest request;
  request.specs = {
      plugins + (batch ? "/libexample_point_crossing.so:crossing_soa" : "/libexample_point_crossing.so:crossing_test")};
  request.kind = Kind::point_in_polygon;
  request.policy = Policy::half_open;
  request.server = exe;
  std::vector<const Impl*> loaded;
  std::string why;
  if (register_plugins(request, &loaded, &why)) {
    const Impl& plugin = *loaded.front();
    const auto [p, b] =
        best_of_interleaved({{&plugin, Kind::point_in_polygon}}, cores,
                            select_targets({"crossing-parity/double"}, {Kind::point_in_polygon}), cores, 2.0);
    const double ratio = b > 0 ? p / b : 0;
    fmt::print("plugin {:.0f}/s, built-in {:.0f}/s (best of 3 interleaved runs each): ratio {:.2f}\n", p, b, ratio);
    const char* key = batch ? "batch_plugin_vs_builtin" : "plugin_vs_builtin";
    out[key] = {{"plugin", p}, {"builtin", b}, {"ratio", ratio}};
    out[key].update(
        goal(batch ? "batch plugin against built-in" : "plugin against built-in", ratio, batch ? 0.9 : 0.7));
  } else {
    fmt::print("plugin not measured: {}\n", why);
  }
}

/// A plugin's audit rate (one thread, one child, over the protocol) against its
/// function alone on the same pre-decoded cases (the protocol's loop mode).
void audit_against_alone(const std::string& exe, const std::string& spec, const std::string& impl_name,
                         const std::string& what, std::optional<double> target, const std::string& key, json& out) {
  fmt::print("\n== {}: audit over the protocol against the function alone, point-in-polygon, 1 thread ==\n", what);
  PluginRequest request;
  request.specs = {spec};
  request.kind = Kind::point_in_polygon;
  request.server = exe;
  std::vector<const Impl*> loaded;
  std::string why;
  if (!register_plugins(request, &loaded, &why)) {
    fmt::print("not measured: {}\n", why);
    return;
  }
  const Impl* impl = nullptr;
  for (const Impl* i : loaded)
    if (i->name == impl_name) impl = i;
  std::vector<Case> cases = pregenerate(Kind::point_in_polygon, false);
  double audit = 0, served = 0, alone = 0, decoding = 0;
  for (int k = 0; impl && k < 3; ++k) {  // interleaved, best of 3 each
    audit = std::max(audit, time_campaign({{impl, Kind::point_in_polygon}}, 0, 1, false, 2.0).target_cases_per_second);
    served = std::max(served, plugin_served_rate(*impl, cases, 1.0, &why).value_or(0));
    ::unsetenv("POLYAUDIT_LOOP_DECODE");
    alone = std::max(alone, plugin_alone_rate(*impl, cases, 1.0, &why).value_or(0));
    ::setenv("POLYAUDIT_LOOP_DECODE", "1", 1);  // the adapters' loop builds each call's arguments again
    decoding = std::max(decoding, plugin_alone_rate(*impl, cases, 1.0, &why).value_or(0));
    ::unsetenv("POLYAUDIT_LOOP_DECODE");
  }
  if (!impl || alone <= 0 || served <= 0) {
    fmt::print("not measured: {}\n", impl ? why : "no entry " + impl_name);
    return;
  }
  fmt::print(
      "the function alone {:.0f} calls/s on pre-decoded arguments, {:.0f} with their decoding; served over the "
      "protocol {:.0f} cases/s (ratio {:.3f}; {:.3f} to the decoding loop); the whole audit {:.0f} cases/s (ratio "
      "{:.4f}); best of 3 interleaved runs each\n",
      alone, decoding, served, served / alone, served / decoding, audit, audit / alone);
  out[key] = {{"alone", alone},
              {"alone_decoding", decoding},
              {"served", served},
              {"ratio", served / alone},
              {"ratio_to_decoding", served / decoding},
              {"audit", audit},
              {"audit_ratio", audit / alone}};
  if (target) out[key].update(goal(what + ": served against alone", served / alone, *target));
}

/// The process protocol: Node's adapter (target 0.3) and a C plugin, each against its function alone.
void protocol_figures(const std::string& exe, const std::string& plugins, json& out) {
  audit_against_alone(exe, fmt::format("{}node {}/examples/node/pip_libraries.mjs", kExecPrefix, POLYAUDIT_SOURCE_DIR),
                      "plugin:npm-point-in-polygon", "Node adapter, npm point-in-polygon", 0.3, "node_adapter", out);
  // a name of its own: the plugin sections before registered the same function as plugin:crossing_test
  audit_against_alone(exe, plugins + "/libexample_point_crossing.so:crossing_test=crossing-protocol",
                      "plugin:crossing-protocol", "C plugin, crossing test", std::nullopt, "c_plugin_protocol", out);
}

/// Whole runs against their --seconds budget.
void runs_within_budget(int cores, json& out) {
  // --seconds bounds the whole run: campaign, minimizer and outputs, as `audit` runs them
  fmt::print("\n== whole runs against their budget (every built-in, {} threads) ==\n", cores);
  nlohmann::json budget = nlohmann::json::array();
  for (const double seconds : {5.0, 10.0}) {
    RunRequest rq;
    rq.impl_globs = {"*/float", "*/double", "*/double/fma"};
    rq.campaign.seconds = seconds;
    rq.campaign.jobs = cores;
    const auto start = std::chrono::steady_clock::now();
    const RunOutcome run = run_audit(rq, RunEvents{});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const WitnessSummary& m = run.result.minimized;
    fmt::print("--seconds {:.0f}: whole run {:.2f} s (ratio {:.3f}), campaign {:.2f} s, {} of {} witnesses minimized\n",
               seconds, wall, wall / seconds, run.result.seconds, m.verified, m.witnesses);
    // The check `make test` used to time: a whole run within its budget plus 3 s of start-up and load
    g_goals.push_back({fmt::format("--seconds {:.0f}: whole run within budget + 3 s ((s + 3) / wall)", seconds),
                       (seconds + 3) / wall, 1});
    budget.push_back({{"seconds", seconds},
                      {"wall", wall},
                      {"ratio", wall / seconds},
                      {"campaign", run.result.seconds},
                      {"witnesses", m.witnesses},
                      {"minimized", m.verified}});
  }
  out["budget"] = budget;
}

/// The wall time of `polyaudit audit --seconds S` with every output on, for
/// the built-ins and for a plugin, against S + 0.5 s: the whole command,
/// start-up, campaign, minimization and outputs (HTML included).
void budget_wall(const std::string& exe, const std::string& plugins, json& out) {
  fmt::print("\n== audit --seconds S with every output on, its wall time against S + 0.5 s ==\n");
  const std::string dir = fmt::format("/tmp/polyaudit-bench-{}", ::getpid());
  json runs = json::array();
  for (const bool plugin : {false, true})
    for (const double seconds : {5.0, 10.0}) {
      std::vector<std::string> argv{exe, "audit", "--seconds", fmt::format("{}", seconds), "--quiet"};
      if (plugin)
        argv.insert(argv.end(), {"--plugin", plugins + "/libexample_point_crossing.so:crossing_test", "--test",
                                 "point-in-polygon"});
      const std::vector<std::string> outputs{"report", "html", "markdown", "sarif", "junit", "log"};
      for (const std::string& o : outputs) argv.insert(argv.end(), {"--" + o, fmt::format("{}/out.{}", dir, o)});
      ::mkdir(dir.c_str(), 0700);
      std::string command;
      for (const std::string& a : argv) command += "'" + a + "' ";
      const auto start = std::chrono::steady_clock::now();
      const int rc = std::system((command + "> /dev/null 2>&1").c_str());
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double target = seconds + 0.5;
      const std::string what = plugin ? "a plugin" : "the built-ins";
      fmt::print("--seconds {:.0f}, {}: {:.2f} s wall (exit {}), target {:.1f} s\n", seconds, what, wall,
                 WEXITSTATUS(rc), target);
      runs.push_back({{"seconds", seconds},
                      {"wall", wall},
                      {"outputs", outputs},
                      {"subject", what},
                      {"target", target},
                      {"met", wall <= target}});
      g_goals.push_back(
          {fmt::format("--seconds {:.0f}, {}, every output: (S + 0.5) / wall", seconds, what), target / wall, 1});
      std::system(fmt::format("rm -rf '{}'", dir).c_str());
    }
  out["budget_wall"] = runs;
}

/// Time to first detection: targeted generators against uniform.
void first_detection(const std::vector<Target>& all, int cores, double detect_seconds, json& out) {
  fmt::print("\n== time to first detection, {} s each, {} threads: targeted generators against uniform ==\n",
             detect_seconds, cores);
  const CampaignRate targeted = time_campaign(all, 0, cores, false, detect_seconds);
  const CampaignRate uniform = time_campaign(all, 0, cores, true, detect_seconds);
  std::size_t found_t = 0, found_u = 0;
  for (std::size_t t = 0; t < all.size(); ++t) {
    const TargetStats &a = targeted.result.stats[t], &b = uniform.result.stats[t];
    std::string line;
    for (std::size_t c = 0; c < std::size(kAllMismatches); ++c) {
      const bool ta = a.first_index_by_class[c] != TargetStats::kNever,
                 ub = b.first_index_by_class[c] != TargetStats::kNever;
      if (!ta && !ub) continue;
      found_t += ta, found_u += ub;
      auto when = [](const TargetStats& s, std::size_t k) {
        return s.first_index_by_class[k] == TargetStats::kNever
                   ? std::string("never")
                   : fmt::format("#{} {:.3f}s", s.first_index_by_class[k], s.first_seconds_by_class[k]);
      };
      line += fmt::format(" {}: {} / {};", name(kAllMismatches[c]), when(a, c), when(b, c));
      out["first_detection"][fmt::format("{} {}", all[t].impl->name, name(all[t].kind))][std::string(
          name(kAllMismatches[c]))] = {{"targeted_case_index", ta ? json(a.first_index_by_class[c]) : json(nullptr)},
                                       {"targeted_seconds", ta ? json(a.first_seconds_by_class[c]) : json(nullptr)},
                                       {"uniform_case_index", ub ? json(b.first_index_by_class[c]) : json(nullptr)},
                                       {"uniform_seconds", ub ? json(b.first_seconds_by_class[c]) : json(nullptr)}};
    }
    if (!line.empty()) fmt::print("{} {}:{}\n", all[t].impl->name, name(all[t].kind), line);
  }
  fmt::print("(implementation, class) pairs found: targeted {}, uniform {}\n", found_t, found_u);
  out["first_detection_pairs"] = {{"targeted", found_t}, {"uniform", found_u}};
}

/// Heap allocations per target-case.
void allocations(json& out) {
  fmt::print("\n== heap allocations per target-case (one target, 1 thread, 20000 cases) ==\n");
  for (auto [kind, impl_name] : kSubjects) {
    const std::vector<Target> t = select_targets({impl_name}, {kind});
    for (bool generic : {true, false}) {
      const double a = allocations_per_case(t, generic, 20000);
      const char* mix = generic ? "generic" : "degenerate";
      fmt::print("{:<26} {:<11} {:>8.2f}\n", name(kind), mix, a);
      out["allocations_per_case"].push_back({{"kind", name(kind)}, {"mix", mix}, {"allocations", a}});
    }
  }
}

/// Peak RSS of a long fuzz run.
void fuzz_memory(const std::string& exe, double rss_seconds, json& out) {
  if (rss_seconds > 0) {
    fmt::print("\n== peak RSS of `polyaudit fuzz --seconds {}` (every built-in, bounded logs) ==\n", rss_seconds);
    const json rss = fuzz_rss(exe, rss_seconds);
    out["peak_rss_mb"] = rss;
    if (rss.contains("peak_rss_mb")) {
      const double peak = rss["peak_rss_mb"], first = rss["peak_first_minute_mb"];
      fmt::print("peak {:.1f} MiB, {:.1f} MiB within the first minute: growth {:.2f}x after it\n", peak, first,
                 rss["growth_after_first_minute"].get<double>());
      g_goals.push_back({"peak RSS below 500 MiB (500 / peak)", 500 / std::max(peak, 1e-9), 1});
      g_goals.push_back(
          {"RSS flat after the first minute (1.1 x first / peak)", 1.1 * first / std::max(peak, 1e-9), 1});
    }
  }
}

/// Every goal, met or missed.
void goals_met(json& out) {
  fmt::print("\n== the targets of issue 16 ==\n");
  std::size_t met = 0;
  for (const Goal& g : g_goals) {
    fmt::print("{:<58} {:>9.4f}  target {:>6.3f}  {}\n", g.what, g.figure, g.target,
               g.figure >= g.target ? "met" : "MISSED");
    met += g.figure >= g.target;
  }
  fmt::print("{} of {} met\n", met, g_goals.size());
  out["targets_met"] = {{"met", met}, {"of", g_goals.size()}};
}

}  // namespace

int main(int argc, char** argv) {
  polyaudit::register_builtin_kinds();
  const std::string json_path = arg(argc, argv, "--json", "bench.json");
  const std::string exe = arg(argc, argv, "--polyaudit", POLYAUDIT_EXE);
  const std::string plugins = arg(argc, argv, "--plugins", POLYAUDIT_PLUGIN_DIR);
  const double detect_seconds = std::stod(arg(argc, argv, "--seconds", "10"));
  const double rss_seconds = std::stod(arg(argc, argv, "--rss-seconds", "600"));
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  json out;
  out["machine"] = {{"cores", cores}};
  out["scale"] = bench::scale_figures();
  if (arg(argc, argv, "--only", "") == "scale") {  // this section alone
    std::ofstream(json_path) << out.dump(1) << "\n";
    return 0;
  }
  const std::string only = arg(argc, argv, "--only", "");
  if (only == "protocol" || only == "budget" || only == "threads" || only == "plugin") {  // one section alone
    if (only == "protocol") protocol_figures(exe, plugins, out);
    if (only == "plugin")
      plugin_against_builtin(cores, exe, plugins, out), plugin_against_builtin(cores, exe, plugins, out, true);
    if (only == "budget") budget_wall(exe, plugins, out);
    if (only == "threads") thread_scaling(select_targets({}, {}), cores, out);
    goals_met(out);
    std::ofstream(json_path) << out.dump(1) << "\n";
    return 0;
  }

  // 1 and 2: Google Benchmark on the implementations alone and the predicates
  for (auto [kind, impl_name] : kSubjects) {
    const std::vector<Target> t = select_targets({impl_name}, {kind});
    for (bool uniform : {true, false}) register_impl_alone(kind, *t.at(0).impl, uniform);
  }
  if (only != "campaign") register_orientations();
  int gb_argc = 1;
  benchmark::Initialize(&gb_argc, argv);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  for (const auto& [n, v] : collector.items_per_second) out["items_per_second"][n] = v;

  campaign_against_impl(out);
  campaign_all_targets(out);
  if (only == "campaign") {  // the campaign against the implementations alone, this section only
    goals_met(out);
    std::ofstream(json_path) << out.dump(1) << "\n";
    return 0;
  }
  predicate_costs(collector, out);
  const std::vector<Target> all = select_targets({}, {});
  thread_scaling(all, cores, out);
  plugin_against_builtin(cores, exe, plugins, out);
  plugin_against_builtin(cores, exe, plugins, out, true);
  protocol_figures(exe, plugins, out);
  runs_within_budget(cores, out);
  budget_wall(exe, plugins, out);
  first_detection(all, cores, detect_seconds, out);
  allocations(out);
  fuzz_memory(exe, rss_seconds, out);
  goals_met(out);

  std::ofstream(json_path) << out.dump(1) << "\n";
  fmt::print("\nwritten to {}\n", json_path);
  return 0;
}
