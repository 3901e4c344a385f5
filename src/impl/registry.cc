#include "impl/registry.h"

#include <cassert>

#include <fnmatch.h>

#include <algorithm>

#include "impl/builtin_calls.h"
#include "kinds/kind_module.h"
#include "lanes.h"

namespace polyaudit {

std::string_view name(Lane l) {
  switch (l) {
    case Lane::float32: return "float";
    case Lane::float64: return "double";
    case Lane::float64_fma: return "double/fma";
  }
  return "?";
}

bool cpu_has_fma() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

namespace {

std::deque<Impl>& table() {
  static std::deque<Impl> t = [] {
    std::vector<Impl> v;
    impl::add_strict_lanes(v);
    impl::add_fma_lane(v, cpu_has_fma());
    return std::deque<Impl>(v.begin(), v.end());
  }();
  return t;
}

ExternalCallerFactory g_external_factory = nullptr;

}  // namespace

void set_external_caller_factory(ExternalCallerFactory f) { g_external_factory = f; }

Scratch::Scratch() {
  if (g_external_factory) external = g_external_factory();
}

const std::deque<Impl>& registered_impls() { return table(); }

const Impl& register_implementation(Impl impl) {
  table().push_back(std::move(impl));  // a deque keeps earlier references valid
  return table().back();
}

void unregister_implementation(const Impl& impl) {
  assert(!table().empty() && &table().back() == &impl);
  (void)impl;          // read by the assert alone
  table().pop_back();  // a deque's pop_back keeps every other reference valid
}

const Impl* find_impl(std::string_view n) {
  for (const Impl& i : registered_impls())
    if (i.name == n) return &i;
  return nullptr;
}

bool impl_matches(const Impl& impl, const std::string& glob) {
  // An algorithm without its lane means every lane: crossing-parity is crossing-parity/*
  return fnmatch(glob.c_str(), impl.name.c_str(), 0) == 0 || fnmatch(glob.c_str(), impl.algorithm.c_str(), 0) == 0;
}

namespace {
/// Levenshtein distance, for the names nearest a mistyped one.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::vector<std::string> nearest_impl_names(std::string_view wanted, std::size_t n) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  std::vector<std::string> seen;
  for (const Impl& i : registered_impls())
    for (const std::string& candidate : {i.algorithm, i.name}) {
      if (std::find(seen.begin(), seen.end(), candidate) != seen.end()) continue;
      seen.push_back(candidate);
      scored.emplace_back(edit_distance(wanted, candidate), candidate);
    }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t k = 0; k < scored.size() && k < n; ++k) out.push_back(scored[k].second);
  return out;
}

bool applies(const Impl& impl, Kind k) {
  return std::find(impl.kinds.begin(), impl.kinds.end(), k) != impl.kinds.end();
}

ImplAnswer run_impl(const Impl& impl, const Case& c, Scratch& s) {
  if (!impl.plugin.empty()) {
    if (s.external) return s.external->call(impl, c);
    ImplAnswer none;
    none.outcome = Outcome::crashed;  // no way to reach it: never silently "answered"
    return none;
  }
  ImplAnswer a;
  kind_module(c.kind).call_builtin(impl, c, s, a);
  return a;
}

namespace builtin_calls {
void polygon(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a) {
  a.side = impl.point(c.polygon2, c.query2, s);
}
void multipolygon(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a) {
  a.side = impl.multipolygon(c.polygon2, c.ring_start, c.query2, s);
}
void ray(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a) { a.ray = impl.ray(c.polygon3, c.ray, s); }
void polyhedron(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a) {
  a.side = impl.polyhedron(c.polygon3, c.faces, c.query3, s);
}
void ray_mesh(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a) {
  a.ray = impl.ray_mesh(c.polygon3, c.faces, c.ray, impl.spawn_face ? c.spawn_face : -1, s);
}
void ray_box(const Impl& impl, const Case& c, Scratch&, ImplAnswer& a) {
  a.ray = impl.ray_box(c.box, c.ray, c.t_range);
}
void barycentric(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a) {
  a.bary = impl.barycentric(c.polygon2, c.query2, s);
}
void affine(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a) {
  a.bary = impl.affine_barycentric(c.polygon3, c.query3, c.transform, s);
}
}  // namespace builtin_calls

}  // namespace polyaudit
