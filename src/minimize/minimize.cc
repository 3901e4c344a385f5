#include "minimize/minimize.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

#include "check/cells.h"
#include "check/judge.h"
#include "check/metamorphic.h"
#include "kinds/kind_module.h"
#include "minimize/kind_passes.h"
#include "oracle/oracle.h"

namespace polyaudit {
namespace {

using Clock = std::chrono::steady_clock;

/// v rounded to b significant bits (to nearest, ties to even).
double round_to_bits(double v, int b) {
  if (v == 0 || !std::isfinite(v)) return v;
  int e = 0;
  const double m = std::frexp(v, &e);
  return std::ldexp(std::nearbyint(std::ldexp(m, b)), e - b);
}

/// The coordinates of a case: positions (translated and scaled together),
/// directions (scaled on their own) and transform entries.
struct Coordinates : CoordinateSlots {
  /// A cells case's positions start with its cells' vertices; a vertex shared by
  /// two cells moves only with its copies (snap_shared_values), never alone.
  std::size_t cell_positions = 0;
};

Coordinates coordinates(Case& c) {
  Coordinates k;
  for (Case& cell : c.cells) {
    for (Point2& p : cell.polygon2) k.positions.insert(k.positions.end(), {&p.x, &p.y});
    for (Point3& p : cell.polygon3) k.positions.insert(k.positions.end(), {&p.x, &p.y, &p.z});
  }
  k.cell_positions = k.positions.size();
  kind_module(c.kind).coordinate_slots(c, k);
  return k;
}

/// Simpler values than v, simplest first: 0, v in fewer bits, nearby small integers.
std::vector<double> simpler_values(double v, const std::vector<double>& others) {
  std::vector<double> out{0};
  const int bits = significant_bits(v);
  for (int b = 1; b < bits; ++b) out.push_back(round_to_bits(v, b));
  if (std::fabs(v) < 0x1p20)
    for (double d : {0.0, 1.0, -1.0}) out.push_back(std::trunc(v) + d);
  for (double o : others) out.push_back(o);  // equal to another coordinate: a simpler incidence
  std::vector<double> kept;
  for (double c : out)
    if (std::isfinite(c) && c != v && significant_bits(c) <= bits) kept.push_back(c);
  std::stable_sort(kept.begin(), kept.end(), [](double a, double b) {
    const int ba = significant_bits(a), bb = significant_bits(b);
    if (ba != bb) return ba < bb;
    return std::abs(a == 0 ? 0 : std::ilogb(a)) < std::abs(b == 0 ? 0 : std::ilogb(b));
  });
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

class Search {
 public:
  Search(const Impl& impl, const Case& c, Mismatches target, const MinimizeOptions& opt,
         const std::function<void(const MinimizeStep&)>& on_step, Scratch& scratch)
      : impl_(impl),
        target_(target),
        opt_(opt),
        on_step_(on_step),
        deadline_(std::min(opt.deadline, Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                            std::chrono::duration<double>(opt.seconds)))),
        scratch_(scratch),
        rewrites_(has(target, Mismatch::inconsistent)) {
    out_.value = c;
    out_.classes = judge_case(impl_, c, opt_.compare, scratch_, &out_.truth);
    size_ = case_size(c, out_.truth.degeneracy);
    original_degeneracy_ = out_.truth.degeneracy;
  }

  Minimized run() {
    for (bool progress = true; progress && !exhausted();) {
      progress = false;
      progress |= drop_cells();
      progress |= drop_rings();
      progress |= drop_vertices();
      progress |= snap_coordinates();
      progress |= snap_shared_values();
      progress |= shrink_ulps();
      progress |= translate_and_scale();
      progress |= simplify_transform();
    }
    out_.evaluations = evaluations_;
    out_.verified = is_cells_case(out_.value) ? cells_truth(out_.value, CellsOracles::both).premise == Premise::holds
                                              : truth_difference(out_.truth, gmp_truth(out_.value)).empty();
    return out_;
  }

 private:
  bool exhausted() const { return evaluations_ >= opt_.max_evaluations || Clock::now() >= deadline_; }

  /// Takes c if it still shows every target class and is simpler.
  bool accept(const Case& c, const char* pass) {
    if (exhausted()) return false;
    // A candidate the case format refuses (a box turned inside out, a ray without direction) is no case
    if (const auto defect = kind_module(c.kind).defect; defect && !defect(c).empty()) return false;
    ++evaluations_;
    Truth t;
    const Mismatches m = judge_case(impl_, c, opt_.compare, scratch_, &t, rewrites_);
    if ((m & target_) != target_) return false;
    // The same failure, not another one: no degeneracy class the original lacks
    if ((t.degeneracy & ~original_degeneracy_) != 0) return false;
    if (opt_.keep && !opt_.keep(c, t)) return false;
    const CaseSize s = case_size(c, t.degeneracy);
    if (!simpler(s, size_)) return false;
    out_.value = c, out_.truth = std::move(t), out_.classes = m, size_ = s;
    const MinimizeStep step{pass, s.vertices, s.max_bits};
    out_.steps.push_back(step);
    if (on_step_) on_step_(step);
    return true;
  }

  /// The first of `candidates` that accept() takes, if any. A plugin's
  /// answers to all of them come first, in one round trip (a pass's
  /// candidates differ in one value: most are asked, and one round trip per
  /// candidate was most of a ray witness's minimizing time).
  bool accept_first(const std::vector<Case>& candidates, const char* pass) {
    if (candidates.empty() || exhausted()) return false;
    ask_ahead(candidates);
    for (const Case& c : candidates)
      if (accept(c, pass)) return true;
    return false;
  }

  /// A plugin's answers to these cases, in one round trip, for the accept() calls that follow.
  void ask_ahead(const std::vector<Case>& candidates) {
    if (scratch_.external && !impl_.plugin.empty() && candidates.size() > 1 && !is_cells_case(candidates[0]))
      scratch_.external->prefetch(impl_, candidates, deadline_);
  }

  /// A multipolygon: each ring the finding does not need, keeping one.
  bool drop_rings() {
    if (kind_row(out_.value.kind).layout != Layout::rings || is_cells_case(out_.value)) return false;
    bool any = false;
    for (std::size_t k = ring_count(out_.value); k-- > 0 && ring_count(out_.value) > 1 && !exhausted();) {
      if (k >= ring_count(out_.value)) continue;  // a later ring went first
      Case c = out_.value;
      const auto [first, last] = ring_span(c, k);
      c.polygon2.erase(c.polygon2.begin() + std::ptrdiff_t(first), c.polygon2.begin() + std::ptrdiff_t(last));
      c.ring_start.erase(c.ring_start.begin() + std::ptrdiff_t(k + 1));
      for (std::size_t j = k + 1; j < c.ring_start.size(); ++j) c.ring_start[j] -= last - first;
      any |= accept(c, "drop_rings");
    }
    return any;
  }

  /// A cells case: each cell that the finding does not need, keeping two.
  bool drop_cells() {
    bool any = false;
    for (std::size_t k = out_.value.cells.size(); k-- > 0 && out_.value.cells.size() > 2 && !exhausted();) {
      Case c = out_.value;
      c.cells.erase(c.cells.begin() + std::ptrdiff_t(k));
      any |= accept(c, "drop_cells");
    }
    return any;
  }

  /// ddmin over the vertex list, keeping at least 3 (triangles keep exactly 3).
  /// A cells case keeps its cells whole (their shared edges must match).
  bool drop_vertices() {
    if (kind_row(out_.value.kind).layout == Layout::triangle || is_cells_case(out_.value)) return false;
    bool any = false;
    for (std::size_t chunk = vertex_count(out_.value) / 2; chunk >= 1 && !exhausted(); chunk /= 2)
      for (std::size_t start = 0; start + chunk <= vertex_count(out_.value) && !exhausted();) {
        if (vertex_count(out_.value) - chunk < 3) break;
        Case c = out_.value;
        if (!kind_module(c.kind).erase_vertices(c, start, chunk)) {
          start += chunk;
          continue;
        }
        if (accept(c, "drop_vertices"))
          any = true;
        else
          start += chunk;
      }
    return any;
  }

  /// Each coordinate to the simplest double that keeps the failure.
  bool snap_coordinates() {
    bool any = false;
    const Coordinates at = coordinates(out_.value);
    const std::size_t n = at.positions.size() + at.directions.size();
    for (std::size_t k = at.cell_positions; k < n && !exhausted(); ++k) {
      Case base = out_.value;
      Coordinates co = coordinates(base);
      std::vector<double*> all = co.positions;
      all.insert(all.end(), co.directions.begin(), co.directions.end());
      std::vector<double> others;
      for (double* p : all)
        if (p != all[k]) others.push_back(*p);
      std::vector<Case> candidates;
      for (double v : simpler_values(*all[k], others)) {
        Case& c = candidates.emplace_back(out_.value);
        Coordinates cc = coordinates(c);
        std::vector<double*> ca = cc.positions;
        ca.insert(ca.end(), cc.directions.begin(), cc.directions.end());
        *ca[k] = v;
      }
      any |= accept_first(candidates, "snap_coordinates");
    }
    return any;
  }

  /// Every coordinate equal to a value at once, so that incidences (a query on
  /// a vertex, on a vertex's horizontal line) survive the snap.
  bool snap_shared_values() {
    bool any = false;
    std::vector<double> values;
    for (double* p : coordinates(out_.value).positions) values.push_back(*p);
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    for (double v : values) {
      if (exhausted()) break;
      std::vector<double> others;
      for (double o : values)
        if (o != v) others.push_back(o);
      std::vector<Case> candidates;
      for (double target : simpler_values(v, others)) {
        Case c = out_.value;
        bool touched = false;
        for (double* p : coordinates(c).positions)
          if (std::bit_cast<std::uint64_t>(*p) == std::bit_cast<std::uint64_t>(v)) *p = target, touched = true;
        if (touched) candidates.push_back(std::move(c));
      }
      any |= accept_first(candidates, "snap_shared_values");
    }
    return any;
  }

  /// Each coordinate a few ulps from a short value: halve the ulp distance.
  bool shrink_ulps() {
    bool any = false;
    const Coordinates at = coordinates(out_.value);
    const std::size_t n = at.positions.size();
    for (std::size_t k = at.cell_positions; k < n && !exhausted(); ++k) {
      const double v = *coordinates(out_.value).positions[k];
      const double anchor = round_to_bits(v, std::max(1, significant_bits(v) - 12));
      if (anchor == v || std::signbit(anchor) != std::signbit(v)) continue;
      const std::int64_t from = std::bit_cast<std::int64_t>(anchor), to = std::bit_cast<std::int64_t>(v);
      // Each candidate differs from the case only in this coordinate: all are built, and asked, at once
      std::vector<Case> candidates;
      for (std::int64_t dist = (to - from) / 2; dist != 0; dist /= 2) {
        Case& c = candidates.emplace_back(out_.value);
        *coordinates(c).positions[k] = std::bit_cast<double>(from + dist);
      }
      ask_ahead(candidates);
      for (const Case& c : candidates) any |= accept(c, "shrink_ulps");
    }
    return any;
  }

  /// Translate positions by a short amount, and scale by powers of two, toward small magnitudes.
  bool translate_and_scale() {
    bool any = false;
    const int dims = kind_row(out_.value.kind).dims;
    for (int axis = 0; axis < dims && !exhausted(); ++axis) {
      const double first = *coordinates(out_.value).positions[axis];
      std::vector<Case> candidates;
      for (int b = 1; b <= 8; ++b) {
        const double shift = round_to_bits(first, b);
        if (shift == 0) continue;
        Case c = out_.value;
        bool exact = true;
        const auto pos = coordinates(c).positions;
        for (std::size_t i = axis; i < pos.size(); i += dims) {
          exact &= exact_sum(*pos[i], -shift);
          *pos[i] -= shift;
        }
        if (exact) candidates.push_back(std::move(c));
      }
      any |= accept_first(candidates, "translate");
    }
    auto rescale = [&](bool directions) {
      const Coordinates co = coordinates(out_.value);
      const auto& vals = directions ? co.directions : co.positions;
      int top = -1100;
      for (double* p : vals)
        if (*p != 0) top = std::max(top, std::ilogb(*p));
      if (top == -1100 || top == 0) return;
      std::vector<Case> candidates;
      for (int k : {-top, -top + 2, -top / 2}) {
        if (k == 0) continue;
        Case c = out_.value;
        const Coordinates cc = coordinates(c);
        bool exact = true;
        for (double* p : directions ? cc.directions : cc.positions) {
          const double s = std::ldexp(*p, k);
          exact &= std::isfinite(s) && std::ldexp(s, -k) == *p;
          *p = s;
        }
        if (exact) candidates.push_back(std::move(c));
      }
      any |= accept_first(candidates, "scale");
    };
    rescale(false);
    rescale(true);
    return any;
  }

  /// Transform entries toward the identity, then toward short values.
  bool simplify_transform() {
    if (!kind_row(out_.value.kind).transform) return false;
    bool any = false;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4 && !exhausted(); ++j) {
        const double v = out_.value.transform.m[i][j], identity = i == j ? 1 : 0;
        std::vector<double> candidates{identity};
        for (double s : simpler_values(v, {})) candidates.push_back(s);
        std::vector<Case> cases;
        for (double s : candidates)
          if (s != v) cases.push_back(out_.value), cases.back().transform.m[i][j] = s;
        any |= accept_first(cases, "simplify_transform");
      }
    return any;
  }

  const Impl& impl_;
  const Mismatches target_;
  const MinimizeOptions& opt_;
  const std::function<void(const MinimizeStep&)>& on_step_;
  const Clock::time_point deadline_;
  Scratch& scratch_;
  const bool rewrites_;  ///< the metamorphic rewrites are asked only for a finding that needs them
  Minimized out_;
  CaseSize size_;
  Degeneracies original_degeneracy_ = 0;
  std::uint64_t evaluations_ = 0;
};

}  // namespace

CaseSize case_size(const Case& c, Degeneracies degeneracy) {
  const CaseMeasure m = measure_case(c);
  CaseSize s;
  s.vertices = m.vertices;
  s.max_bits = std::max(m.max_bits, m.transform_max_bits);
  s.total_bits = m.bits + m.transform_bits;
  s.total_exponent = m.total_exponent;
  s.degeneracies = std::popcount(degeneracy);
  return s;
}

bool simpler(const CaseSize& a, const CaseSize& b) {
  if (a.vertices != b.vertices) return a.vertices < b.vertices;
  if (a.total_bits != b.total_bits) return a.total_bits < b.total_bits;
  if (a.degeneracies != b.degeneracies) return a.degeneracies < b.degeneracies;
  return a.total_exponent < b.total_exponent;
}

Minimized minimize(const Impl& impl, const Case& c, Mismatches target, const MinimizeOptions& opt,
                   const std::function<void(const MinimizeStep&)>& on_step, Scratch* scratch) {
  if (scratch) return Search(impl, c, target, opt, on_step, *scratch).run();
  Scratch own;
  return Search(impl, c, target, opt, on_step, own).run();
}

namespace kind_passes {

void planar_slots(Case& c, CoordinateSlots& k) {
  for (Point2& p : c.polygon2) k.positions.insert(k.positions.end(), {&p.x, &p.y});
  k.positions.insert(k.positions.end(), {&c.query2.x, &c.query2.y});
}

void ray_slots(Case& c, CoordinateSlots& k) {
  for (Point3& p : c.polygon3) k.positions.insert(k.positions.end(), {&p.x, &p.y, &p.z});
  k.positions.insert(k.positions.end(), {&c.ray.origin.x, &c.ray.origin.y, &c.ray.origin.z});
  k.directions = {&c.ray.direction.x, &c.ray.direction.y, &c.ray.direction.z};
}

void box_slots(Case& c, CoordinateSlots& k) {
  const auto add = [&k](Point3& p) { k.positions.insert(k.positions.end(), {&p.x, &p.y, &p.z}); };
  for (Case& cell : c.cells) add(cell.box.lo), add(cell.box.hi);  // a cells case's nested boxes
  if (!is_cells_case(c)) add(c.box.lo), add(c.box.hi);
  for (Point3& p : c.polygon3) add(p);
  add(c.ray.origin);
  k.directions = {&c.ray.direction.x, &c.ray.direction.y, &c.ray.direction.z};
}

bool erase_nothing(Case&, std::size_t, std::size_t) { return false; }

bool erase_faces(Case& c, std::size_t start, std::size_t chunk) {
  // The vertex run [start, start + chunk) scaled to the faces, which outnumber the vertices
  const std::size_t f = c.faces.size(), v = std::max<std::size_t>(1, c.polygon3.size());
  const std::size_t first = start * f / v, last = std::min(f, (start + chunk) * f / v);
  if (first >= last || last - first >= f) return false;  // one face stays
  const auto spawn = std::size_t(c.spawn_face);
  if (c.spawn_face >= 0 && spawn >= first && spawn < last) return false;  // a spawn case keeps the face it leaves
  if (c.spawn_face >= 0 && spawn >= last) c.spawn_face -= std::int64_t(last - first);
  c.faces.erase(c.faces.begin() + std::ptrdiff_t(first), c.faces.begin() + std::ptrdiff_t(last));
  // Only the vertices the faces still use, renumbered in order
  std::vector<unsigned> index(c.polygon3.size(), ~0u);
  for (const Face& face : c.faces)
    for (unsigned i : face) index[i] = 0;
  Polygon3 kept;
  for (std::size_t i = 0; i < index.size(); ++i)
    if (index[i] == 0) index[i] = unsigned(kept.size()), kept.push_back(c.polygon3[i]);
  for (Face& face : c.faces)
    for (unsigned& i : face) i = index[i];
  c.polygon3 = std::move(kept);
  return true;
}

void affine_slots(Case& c, CoordinateSlots& k) {
  for (Point3& p : c.polygon3) k.positions.insert(k.positions.end(), {&p.x, &p.y, &p.z});
  k.positions.insert(k.positions.end(), {&c.query3.x, &c.query3.y, &c.query3.z});
  for (auto& row : c.transform.m)
    for (double& v : row) k.transform.push_back(&v);
}

bool erase_polygon2(Case& c, std::size_t start, std::size_t chunk) {
  c.polygon2.erase(c.polygon2.begin() + std::ptrdiff_t(start), c.polygon2.begin() + std::ptrdiff_t(start + chunk));
  return true;
}

bool erase_polygon3(Case& c, std::size_t start, std::size_t chunk) {
  c.polygon3.erase(c.polygon3.begin() + std::ptrdiff_t(start), c.polygon3.begin() + std::ptrdiff_t(start + chunk));
  return true;
}

void mesh_slots(Case& c, CoordinateSlots& k) {
  for (Point3& p : c.polygon3) k.positions.insert(k.positions.end(), {&p.x, &p.y, &p.z});
  k.positions.insert(k.positions.end(), {&c.query3.x, &c.query3.y, &c.query3.z});
}

bool collapse_mesh_vertices(Case& c, std::size_t start, std::size_t chunk) {
  const auto erased = [&](unsigned v) { return v >= start && v < start + chunk; };
  std::vector<unsigned> onto(c.polygon3.size());
  for (unsigned v = 0; v < onto.size(); ++v) onto[v] = v;
  for (unsigned v = unsigned(start); v < start + chunk; ++v) {
    bool found = false;
    for (const Face& f : c.faces)
      for (int k = 0; k < 3 && !found; ++k)
        if (f[k] == v && !erased(f[(k + 1) % 3])) onto[v] = f[(k + 1) % 3], found = true;
    if (!found) return false;  // a vertex of no face, or one whose neighbours all go too
  }
  // Each collapse keeps every edge's uses balanced: the faces that lose an edge are dropped whole
  std::vector<Face> kept;
  for (Face f : c.faces) {
    for (unsigned& v : f) v = onto[v];
    if (f[0] != f[1] && f[1] != f[2] && f[2] != f[0]) kept.push_back(f);
  }
  if (kept.size() < 4) return false;
  std::vector<unsigned> renumber(c.polygon3.size());
  Polygon3 vertices;
  for (unsigned v = 0; v < renumber.size(); ++v)
    if (!erased(v)) renumber[v] = unsigned(vertices.size()), vertices.push_back(c.polygon3[v]);
  for (Face& f : kept)
    for (unsigned& v : f) v = renumber[v];
  c.polygon3 = std::move(vertices), c.faces = std::move(kept);
  return true;
}

bool erase_in_ring(Case& c, std::size_t start, std::size_t chunk) {
  std::size_t k = 0;
  while (c.ring_start[k + 1] <= start) ++k;
  if (start + chunk > c.ring_start[k + 1] || c.ring_start[k + 1] - c.ring_start[k] - chunk < 3) return false;
  for (std::size_t j = k + 1; j < c.ring_start.size(); ++j) c.ring_start[j] -= chunk;
  return erase_polygon2(c, start, chunk);
}

}  // namespace kind_passes

}  // namespace polyaudit
