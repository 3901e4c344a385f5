// The truths of a ray against a triangle mesh (ray-mesh): every face the ray
// meets, each face's truth that of a ray-triangle case, by each oracle's own
// ray/triangle computation (CGAL's, the GMP one's, the lazy one's). The
// nearest hit is then a set: the faces met at the smallest t within a range,
// so that a ray through a shared edge or vertex has every face there.
//  - hits: every face met at t >= 0 in its interior or on its boundary (the
//    ray crossing its plane, or starting in it inside the face), by t;
//  - grazed: the faces whose plane the ray runs in, and degenerate faces: a
//    ray-triangle case accepts any answer there, and so does a mesh's;
//  - location: the nearest hit's (the lowest face at the smallest t): meet
//    crosses, t, its boundary and index (the face), winding 1; else a miss.
// A spawn case's spawn face is no face of its truth: the secondary ray
// leaving it must not meet it again (the spawn check, check/compare.cc).
// The primary skips the faces whose lazy truth decides a miss (its decided
// locations are the full truth's: lazy_truth.h); the GMP oracle skips those
// whose edges' Plucker signs differ, in its own rationals.
#include <algorithm>

#include <fmt/format.h>

#include "oracle/kind_truths.h"
#include "oracle/rational.h"

namespace polyaudit {
namespace {

/// Face f of a mesh case as a ray-triangle case (the mesh's kind kept: the ray truths read only the polygon and ray).
void face_case(const Case& c, std::size_t f, Case& out) {
  out.kind = c.kind;
  out.polygon3 = {c.polygon3[c.faces[f][0]], c.polygon3[c.faces[f][1]], c.polygon3[c.faces[f][2]]};
  out.ray = c.ray;
}

/// A face's ray-triangle truth as a mesh truth's entry: hit, grazed, or neither.
void add_face(const Truth& face, int f, Truth& t) {
  if (face.meet == PlaneMeet::in_plane || face.meet == PlaneMeet::undefined ||
      has(face.degeneracy, Degeneracy::degenerate_polygon)) {
    t.grazed.push_back(f);
    return;
  }
  const bool meets = face.meet == PlaneMeet::crosses || face.meet == PlaneMeet::origin_on_plane;
  if (!meets || exact_side(face, FillRule::evenodd) == Side::outside) return;
  t.hits.push_back({face.t, f, face.boundary, face.index});
}

/// The location of the nearest hit, from the sorted hits.
void locate_nearest(Truth& t) {
  std::sort(t.hits.begin(), t.hits.end());
  if (t.hits.empty()) {
    t.meet = PlaneMeet::behind;  // no face met: a miss at every range
    return;
  }
  const FaceHit& first = t.hits.front();
  t.meet = PlaneMeet::crosses, t.t = first.t, t.winding = 1;
  t.boundary = first.boundary, t.index = first.face;
  if (first.boundary == Boundary::vertex) add(t.degeneracy, Degeneracy::on_vertex);
  if (first.boundary == Boundary::edge) add(t.degeneracy, Degeneracy::on_edge);
}

/// What a face's lazy ray truth decides: the ray misses it, meets it (in its
/// interior or on its boundary, q.t bounding the t), or nothing (a face it
/// grazes too: the full truth takes those). Where it decides, its location
/// is the full truth's (lazy_truth.h).
enum class LazyFace { missed, met, undecided };
LazyFace lazy_face(const Case& face, QuickTruth& q) {
  q.location = Truth{};
  q.location.kind = face.kind;
  if (!lazy_oracle::ray(face, q)) return LazyFace::undecided;
  const Truth& l = q.location;
  if (l.meet == PlaneMeet::in_plane || l.meet == PlaneMeet::undefined ||
      has(l.degeneracy, Degeneracy::degenerate_polygon))
    return LazyFace::undecided;
  const bool meets = l.meet == PlaneMeet::crosses || l.meet == PlaneMeet::origin_on_plane;
  return meets && exact_side(l, FillRule::evenodd) != Side::outside ? LazyFace::met : LazyFace::missed;
}

/// The GMP oracle's own rejection, in rationals: the ray's line misses the
/// closed triangle when two of its edges' Plucker signs, det(d, a - o, b - o),
/// are of opposite sign (all zero: the line lies in its plane; a degenerate
/// face is grazed: both are left to the full truth).
bool line_misses(const Case& face) {
  using namespace exact;
  const Q3 o = q3(face.ray.origin), d = q3(face.ray.direction);
  const Q3 a = sub(q3(face.polygon3[0]), o), b = sub(q3(face.polygon3[1]), o), c = sub(q3(face.polygon3[2]), o);
  if (is_zero(cross(sub(b, a), sub(c, a)))) return false;
  const int s1 = sgn(dot(d, cross(a, b))), s2 = sgn(dot(d, cross(b, c))), s3 = sgn(dot(d, cross(c, a)));
  return (s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0);
}

/// How an oracle passes over the faces the ray cannot hit: by the lazy
/// truth's decided misses (the primary, CGAL's filters), by the Plucker
/// signs (the GMP oracle, its own exact test).
enum class Skip { lazy, plucker };

/// The mesh's truth from each face's truth; the faces `skip` finds missed are passed over.
template <Truth (*FaceTruth)(const Case&), Skip skip>
Truth mesh_truth(const Case& c) {
  Truth t;
  t.kind = c.kind;
  Case face;
  thread_local QuickTruth quick;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    if (std::int64_t(f) == c.spawn_face) continue;
    face_case(c, f, face);
    if (skip == Skip::lazy ? lazy_face(face, quick) == LazyFace::missed : line_misses(face)) continue;
    const Truth ft = FaceTruth(face);
    if (!ft.internal_error.empty()) return t.internal_error = ft.internal_error, t;
    add_face(ft, int(f), t);
  }
  locate_nearest(t);
  return t;
}

}  // namespace

namespace cgal_oracle {
Truth ray_mesh(const Case& c) { return mesh_truth<&cgal_oracle::ray, Skip::lazy>(c); }
}  // namespace cgal_oracle

namespace gmp_oracle {
Truth ray_mesh(const Case& c) { return mesh_truth<&gmp_oracle::ray, Skip::plucker>(c); }
}  // namespace gmp_oracle

namespace lazy_oracle {

bool ray_mesh(const Case& c, QuickTruth& q) {
  // Decided when every face's lazy truth is, no face is grazed, and the
  // nearest hit is one face whose t bound is apart from every other's
  q.location.kind = c.kind;
  thread_local QuickTruth face_q;
  thread_local Case face;
  int nearest = -1;
  Bound best{}, second{};
  bool has_second = false;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    if (std::int64_t(f) == c.spawn_face) continue;
    face_case(c, f, face);
    const LazyFace lazy = lazy_face(face, face_q);
    if (lazy == LazyFace::undecided) return false;
    if (lazy == LazyFace::missed) continue;
    const Truth& l = face_q.location;
    if (l.boundary != Boundary::none) return false;  // an edge or vertex hit: the full truth has the set
    if (nearest < 0 || face_q.t.hi < best.lo) {
      if (nearest >= 0) second = best, has_second = true;
      nearest = int(f), best = face_q.t;
    } else {
      if (!(face_q.t.lo > best.hi)) return false;  // two hits too close to order
      if (!has_second || face_q.t.lo < second.lo) second = face_q.t, has_second = true;
    }
  }
  if (has_second && !(best.hi < second.lo)) return false;
  if (nearest < 0) {
    q.location.meet = PlaneMeet::behind;
    return true;
  }
  q.location.meet = PlaneMeet::crosses, q.location.winding = 1, q.location.index = nearest;
  q.t = best;
  // The second hit's lower bound: a range starting past the nearest one sees it
  q.t_exit = has_second ? second : Bound{INFINITY, INFINITY};
  return true;
}

}  // namespace lazy_oracle

namespace answer_truths {

std::string mesh_hit_location(const Truth& t, FillRule) {
  if (t.meet != PlaneMeet::crosses)
    return t.grazed.empty() ? "miss" : fmt::format("miss (grazing {})", t.grazed.size());
  std::string faces;
  for (const FaceHit& h : t.hits)
    if (h.t == t.t) faces += fmt::format("{}{}", faces.empty() ? "" : ",", h.face);
  const char* where =
      t.boundary == Boundary::vertex ? "hit-vertex" : (t.boundary == Boundary::edge ? "hit-edge" : "hit");
  return fmt::format("{}(faces {})", where, faces);
}

void mesh_hit_json(const Truth& t, FillRule, nlohmann::json& j) {
  j["hit"] = t.meet == PlaneMeet::crosses ? "hit" : "miss";
  nlohmann::json hits = nlohmann::json::array();
  for (const FaceHit& h : t.hits) hits.push_back({{"face", h.face}, {"t", h.t.get_str()}, {"on", int(h.boundary)}});
  j["hits"] = hits;
  if (!t.grazed.empty()) j["grazed"] = t.grazed;
}

void mesh_hit_difference(const Truth& a, const Truth& b, std::string& d) {
  const auto list = [](const Truth& t) {
    std::string s;
    for (const FaceHit& h : t.hits) s += fmt::format("{}@{}/{} ", h.face, h.t.get_str(), int(h.boundary));
    s += "grazed";
    for (int f : t.grazed) s += fmt::format(" {}", f);
    return s;
  };
  const std::string x = list(a), y = list(b);
  if (x != y) d += fmt::format("hits: {} vs {}; ", x, y);
}

}  // namespace answer_truths
}  // namespace polyaudit
