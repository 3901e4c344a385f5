#include "kinds/kind_table.h"

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>

#include "kinds/kind_module.h"

namespace polyaudit {
namespace {

using enum AnswerType;
using enum Layout;
using enum CellsCheck;

// The streams are frozen (generator version 2): the first eight kinds keep
// the numbers their enum ordinals gave them. A kind added later takes a
// hash of its name (register_kind, or a row written here with
// stream_of_name's value), so adding or reordering rows changes no case.
// clang-format off
const KindRow kRows[] = {
  //  kind                           name                       stream answer       dims layout    convex fill  transform cells       one_ring                 image                     module
  {Kind::point_in_polygon,        "point-in-polygon",        0, side,        2, polygon,  false, true,  false, partition,  Kind::point_in_polygon,        Kind::point_in_polygon,        "polygon"},
  {Kind::point_in_convex_polygon, "point-in-convex-polygon", 1, side,        2, polygon,  true,  false, false, partition,  Kind::point_in_convex_polygon, Kind::point_in_convex_polygon, "polygon"},
  {Kind::point_in_triangle,       "point-in-triangle",       2, side,        2, triangle, true,  false, false, partition,  Kind::point_in_triangle,       Kind::point_in_triangle,       "polygon"},
  {Kind::point_in_multipolygon,   "point-in-multipolygon",   3, side,        2, rings,    false, true,  false, partition,  Kind::point_in_polygon,        Kind::point_in_multipolygon,   "multipolygon"},
  {Kind::ray_triangle,            "ray-triangle",            4, hit,         3, triangle, true,  false, false, watertight, Kind::ray_triangle,            Kind::ray_triangle,            "ray"},
  {Kind::ray_polygon,             "ray-polygon",             5, hit,         3, polygon,  false, true,  false, watertight, Kind::ray_polygon,             Kind::ray_polygon,             "ray"},
  {Kind::barycentric,             "barycentric",             6, barycentric, 2, triangle, true,  false, false, none,       Kind::barycentric,             Kind::barycentric,             "barycentric"},
  {Kind::affine_barycentric,      "affine-barycentric",      7, barycentric, 3, triangle, true,  false, true,  none,       Kind::affine_barycentric,      Kind::barycentric,             "affine"},
  {Kind::point_in_polyhedron,     "point-in-polyhedron",    80, side,        3, mesh,     false, true,  false, partition,       Kind::point_in_polyhedron,     Kind::point_in_polyhedron,     "polyhedron"},
  {Kind::ray_box,                 "ray-box",               163, interval,    3, box,      true,  false, false, conservative,    Kind::ray_box,                 Kind::ray_box,                 "box",        nullptr, kBoxPolicies},
  {Kind::ray_mesh,                "ray-mesh",              231, hit,         3, triangles, false, false, false, none,           Kind::ray_mesh,                Kind::ray_mesh,                "raymesh",    nullptr, kNearestHitPolicies},
};
// clang-format on

/// The streams 0..7 are the frozen kinds'; every later kind's is a hash of its name.
constexpr std::uint64_t kFrozenStreams = 8;

std::uint64_t stream_of_name(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a of the name
  for (unsigned char c : name) h = (h ^ c) * 0x100000001b3ull;
  return kFrozenStreams + h % (256 - kFrozenStreams);  // 8 bits (shifted by 48 or 56), none frozen
}

using kind_table_detail::kMaxKinds;

/// Makes a row visible to kind_row's inline lookup (no static guard, no deque arithmetic).
void publish(const KindRow& row) {
  if (std::size_t(row.kind) >= kMaxKinds) std::abort();  // more kinds than streams
  kind_table_detail::rows[std::size_t(row.kind)].store(&row, std::memory_order_release);
}

/// The table: the rows above, then any registered kind (a deque: rows never move).
std::deque<KindRow>& table() {
  static std::deque<KindRow> t = [] {
    std::deque<KindRow> d;
    for (std::size_t i = 0; i < std::size(kRows); ++i) {
      if (std::size_t(kRows[i].kind) != i) std::abort();  // a row out of its enum order
      if (i >= kFrozenStreams && kRows[i].stream != stream_of_name(kRows[i].name)) std::abort();  // not its name's
      d.push_back(kRows[i]);
    }
    for (const KindRow& r : d) publish(r);
    return d;
  }();
  return t;
}

std::vector<Kind>& kinds() {
  static std::vector<Kind> k = [] {
    std::vector<Kind> v;
    for (const KindRow& r : table()) v.push_back(r.kind);
    return v;
  }();
  return k;
}

}  // namespace

std::array<std::atomic<const KindRow*>, kMaxKinds> kind_table_detail::rows{};

const KindRow& kind_table_detail::first_lookup(Kind k) {
  const std::size_t i = std::size_t(k);
  const std::deque<KindRow>& t = table();  // the first lookup builds the table
  if (i >= t.size()) std::abort();         // not a kind: a caller's bug
  return t[i];
}

const KindModule& kind_module(Kind k) {
  const KindModule* m = kind_row(k).module;
  if (!m) {  // a caller's bug: no entry point may run a stage before registering the modules
    std::fprintf(stderr, "polyaudit: internal error: kind '%s' has no module (register_builtin_kinds() not called)\n",
                 std::string(kind_row(k).name).c_str());
    std::abort();
  }
  return *m;
}

void attach_module(Kind k, const KindModule* m) {
  if (std::size_t(k) >= table().size()) std::abort();
  table()[std::size_t(k)].module = m;
}

const std::vector<Kind>& all_kinds() { return kinds(); }

std::string_view name(Kind k) { return std::size_t(k) < table().size() ? kind_row(k).name : "?"; }

std::optional<Kind> parse_kind(std::string_view s) {
  for (const KindRow& r : table())
    if (r.name == s) return r.kind;
  return std::nullopt;
}

Kind register_kind(KindRow row) {
  std::deque<KindRow>& t = table();
  std::vector<Kind>& every = kinds();  // made before the row is added, which it then gets once
  const Kind old = row.kind, k = Kind(t.size());
  row.kind = k;
  if (row.one_ring == old) row.one_ring = k;
  if (row.image == old) row.image = k;
  row.stream = stream_of_name(row.name);
  t.push_back(row);
  publish(t.back());
  every.push_back(k);
  return k;
}

}  // namespace polyaudit
