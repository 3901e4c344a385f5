#pragma once
// The kind table: one row per test kind, saying everything the pipeline
// asks about a kind (its name, case stream, case layout, answer, checks).
// The rest of the tree asks the row, never the kind by name, so that a new
// kind is a new row (CONTRIBUTING.md, "Add a kind").
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "geom/contract.h"

namespace polyaudit {

struct KindModule;

/// What an implementation of the kind answers.
enum class AnswerType {
  side,         ///< inside, outside or boundary (ImplAnswer::side)
  hit,          ///< a ray's hit and its t (ImplAnswer::ray)
  barycentric,  ///< barycentric coordinates, or "degenerate" (ImplAnswer::bary)
  /// a ray's hit of a box and its entry and exit t, within the case's own t
  /// range (ImplAnswer::ray: t, t_exit)
  interval,
};

/// How the case's polygon is laid out.
enum class Layout {
  triangle,   ///< exactly three vertices
  polygon,    ///< one ring of three or more
  rings,      ///< several rings (Case::ring_start): outer rings, holes, islands
  mesh,       ///< a closed triangle mesh (Case::faces)
  box,        ///< an axis-aligned box (Case::box), no polygon
  triangles,  ///< a triangle mesh, open or closed (Case::faces): any index triples
};

/// The check a cells case (a fan or mesh around one point; nested boxes
/// around a triangle a ray hits) gets.
enum class CellsCheck { none, partition, watertight, conservative };

/// The policies a kind's answers are judged under (bit k: the Policy of value k).
using PolicySet = std::uint32_t;
constexpr PolicySet policy_bit(Policy p) { return PolicySet(1) << unsigned(p); }
/// closed, open, half-open, reports-boundary and any: every kind's but the two below.
inline constexpr PolicySet kUsualPolicies = policy_bit(Policy::closed) | policy_bit(Policy::open) |
                                            policy_bit(Policy::half_open) | policy_bit(Policy::reports_boundary) |
                                            policy_bit(Policy::any);
/// A box: no partition to be half-open on; and conservative, a node test's promise.
inline constexpr PolicySet kBoxPolicies =
    (kUsualPolicies & ~policy_bit(Policy::half_open)) | policy_bit(Policy::conservative);
/// A nearest hit on a mesh is judged closed (an edge hit is a hit, a tie any of its faces).
inline constexpr PolicySet kNearestHitPolicies = policy_bit(Policy::closed);

struct KindRow {
  Kind kind;
  std::string_view name;  ///< in the CLI, JSON and tokens
  /// The kind's case stream, fixed for good by its name (generate/generators.h)
  std::uint64_t stream;
  AnswerType answer;
  int dims;  ///< 2: polygon2 and query2; 3: polygon3 with a ray (hit) or query3
  Layout layout;
  bool convex;     ///< every polygon is convex (in either orientation)
  bool fill_rule;  ///< a fill rule changes the answer (general polygons)
  bool transform;  ///< the case carries an affine map of its triangle and query
  CellsCheck cells;
  /// The kind one ring of a rings case is asked as, alone; the kind the image
  /// of a transform case is asked as. Itself for the other kinds.
  Kind one_ring, image;
  /// Its module (kind_module.h): the functions of its layout and answer,
  /// by name, and as attached by register_builtin_kinds() (or register_kind).
  std::string_view module_name;
  const KindModule* module = nullptr;
  /// The policies a contract may declare for the kind (the plugin contract refuses the others).
  PolicySet policies = kUsualPolicies;
};

namespace kind_table_detail {
/// Every published row by its Kind's value, for the inline lookup below; a
/// kind not yet published (before the table's first use) goes the slow way.
inline constexpr std::size_t kMaxKinds = 256;
extern std::array<std::atomic<const KindRow*>, kMaxKinds> rows;
const KindRow& first_lookup(Kind k);
}  // namespace kind_table_detail

/// The row of a kind (every Kind value that exists has one).
inline const KindRow& kind_row(Kind k) {
  const std::size_t i = std::size_t(k);
  const KindRow* row =
      i < kind_table_detail::kMaxKinds ? kind_table_detail::rows[i].load(std::memory_order_acquire) : nullptr;
  return row ? *row : kind_table_detail::first_lookup(k);
}
/// Every kind, in table order.
const std::vector<Kind>& all_kinds();

std::string_view name(Kind k);
std::optional<Kind> parse_kind(std::string_view s);

/// Adds a kind to the table (tests: a dummy kind): its stream is a hash of
/// its name, unused by every other kind; row.kind, one_ring and image are
/// set to the new Kind where they are that value; row.module must be set.
/// Not thread-safe: call it before any campaign starts. Returns the new kind.
Kind register_kind(KindRow row);

/// The answer types, as the pipeline asks them.
inline bool is_point_kind(Kind k) { return kind_row(k).answer == AnswerType::side; }
inline bool is_ray_kind(Kind k) { return kind_row(k).answer == AnswerType::hit; }
inline bool is_barycentric_kind(Kind k) { return kind_row(k).answer == AnswerType::barycentric; }
/// True for the kinds whose answer carries a t (a hit's, or a box's entry and exit).
inline bool answers_t(Kind k) { return is_ray_kind(k) || kind_row(k).answer == AnswerType::interval; }
/// True for the kinds a fill rule changes the answer of (general polygons).
inline bool uses_fill_rule(Kind k) { return kind_row(k).fill_rule; }
/// True when the kind's polygon must have exactly three vertices.
inline bool is_triangle_kind(Kind k) { return kind_row(k).layout == Layout::triangle; }
/// True for a kind whose polygon is convex with more than three vertices.
inline bool is_convex_polygon_kind(Kind k) { return kind_row(k).convex && kind_row(k).layout == Layout::polygon; }
/// True for a kind whose polygon is several rings (Case::ring_start).
inline bool is_rings_kind(Kind k) { return kind_row(k).layout == Layout::rings; }
/// True when the kind stores its polygon and query in 2D.
inline bool is_planar_kind(Kind k) { return kind_row(k).dims == 2; }
/// True for a kind whose case carries an affine transform.
inline bool is_transform_kind(Kind k) { return kind_row(k).transform; }
/// The kinds a cells case exists for: the point kinds and the ray kinds.
inline bool has_cells_checks(Kind k) { return kind_row(k).cells != CellsCheck::none; }

}  // namespace polyaudit
