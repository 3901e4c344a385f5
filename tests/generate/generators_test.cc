// The generators: deterministic, and every class they claim is really there.
#include <algorithm>
#include <cmath>
#include <map>

#include <boost/test/unit_test.hpp>

#include "cases/case_json.h"
#include "cases/case_layouts.h"
#include "generate/generators.h"
#include "oracle/oracle.h"
#include "test_print.h"

using namespace polyaudit;

namespace {

constexpr std::uint64_t kSeed = 7;

/// Exact degeneracy each exact generator class must produce, by the oracle.
struct Claim {
  CaseClass made;
  Degeneracy confirmed;
};

}  // namespace

BOOST_AUTO_TEST_SUITE(generators)

BOOST_AUTO_TEST_CASE(same_seed_and_index_give_the_same_bits) {
  for (Kind k : all_kinds())
    for (std::uint64_t i = 0; i < 300; ++i) {
      const Generated a = generate(k, kSeed, i), b = generate(k, kSeed, i);
      BOOST_TEST(bitwise_equal(a.value, b.value));
      BOOST_TEST(a.classes == b.classes);
    }
  // and a different index gives a different case (not a constant generator)
  BOOST_TEST(!bitwise_equal(generate(Kind::point_in_polygon, kSeed, 0).value,
                            generate(Kind::point_in_polygon, kSeed, 1).value));
}

// The campaign generates into one reused Generated: nothing of the previous
// case may leak into the next, whatever kinds and generators alternate.
BOOST_AUTO_TEST_CASE(generating_into_a_reused_case_gives_the_same_bits) {
  Generated reused;
  for (std::uint64_t i = 0; i < 400; ++i)
    for (Kind k : all_kinds()) {
      const GenOptions opt{i % 3 == 1, i % 3 == 2};
      generate(k, kSeed, i, opt, &reused);
      const Generated fresh = generate(k, kSeed, i, opt);
      BOOST_TEST(bitwise_equal(reused.value, fresh.value), name(k) << " " << i);
      BOOST_TEST(reused.classes == fresh.classes);
    }
}

BOOST_AUTO_TEST_CASE(exact_classes_are_confirmed_by_the_oracle) {
  const Claim point_claims[] = {{CaseClass::exact_vertex, Degeneracy::on_vertex},
                                {CaseClass::through_vertex, Degeneracy::ray_through_vertex},
                                {CaseClass::repeated_vertex, Degeneracy::zero_length_edge},
                                {CaseClass::collinear_run, Degeneracy::collinear_edges},
                                {CaseClass::zero_area, Degeneracy::degenerate_polygon},
                                {CaseClass::non_simple, Degeneracy::self_intersecting}};
  for (std::uint64_t i = 0; i < 4000; ++i) {
    const Generated g = generate(Kind::point_in_polygon, kSeed, i);
    const Truth t = cgal_truth(g.value);
    for (const Claim& c : point_claims)
      if (has(g.classes, c.made))
        BOOST_TEST(has(t.degeneracy, c.confirmed), name(c.made)
                                                       << " at index " << i << ": " << case_to_json(g.value).dump());
    // a query on an edge is on that edge or, where edges meet, on a vertex
    if (has(g.classes, CaseClass::exact_edge)) BOOST_TEST((t.boundary != Boundary::none), "exact-edge at index " << i);
  }
  for (std::uint64_t i = 0; i < 4000; ++i) {
    const Generated g = generate(Kind::ray_polygon, kSeed, i);
    const Truth t = cgal_truth(g.value);
    if (has(t.degeneracy, Degeneracy::degenerate_polygon)) continue;
    auto ctx = [&] { return case_to_json(g.value).dump(); };
    if (has(g.classes, CaseClass::in_plane)) BOOST_TEST(t.meet == PlaneMeet::in_plane, ctx());
    if (has(g.classes, CaseClass::origin_on_plane)) BOOST_TEST(t.meet == PlaneMeet::origin_on_plane, ctx());
    if (has(g.classes, CaseClass::behind)) BOOST_TEST(t.meet == PlaneMeet::behind, ctx());
    // ray-vertex and ray-edge are claimed only when the ray meets the target exactly
    if (has(g.classes, CaseClass::ray_vertex)) BOOST_TEST(has(t.degeneracy, Degeneracy::on_vertex), ctx());
    if (has(g.classes, CaseClass::ray_edge)) BOOST_TEST(t.boundary != Boundary::none, ctx());
  }
}

// Every generated mesh is closed; every exact class of a query is confirmed,
// and a mirrored (clockwise) mesh has winding -1 inside, 0 outside.
BOOST_AUTO_TEST_CASE(mesh_classes_are_confirmed_by_the_oracle) {
  int inside = 0, on_surface = 0;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    const Generated g = generate(Kind::point_in_polyhedron, kSeed, i, GenOptions{i % 2 == 1});
    auto ctx = [&] { return std::to_string(i) + ": " + case_to_json(g.value).dump(); };
    BOOST_TEST(mesh_defect(g.value.faces, g.value.polygon3.size()).empty(), ctx());
    const Truth t = cgal_truth(g.value);
    if (has(g.classes, CaseClass::exact_vertex)) BOOST_TEST((t.boundary == Boundary::vertex), ctx());
    if (has(g.classes, CaseClass::exact_edge))
      BOOST_TEST((t.boundary == Boundary::edge || t.boundary == Boundary::vertex), ctx());
    if (has(g.classes, CaseClass::exact_face)) BOOST_TEST((t.boundary != Boundary::none), ctx());
    if (has(g.classes, CaseClass::through_vertex)) BOOST_TEST(has(t.degeneracy, Degeneracy::ray_through_vertex), ctx());
    const long expected_inside = has(g.classes, CaseClass::clockwise) ? -1 : 1;
    BOOST_TEST((t.winding == 0 || t.winding == expected_inside), ctx());
    inside += t.winding != 0;
    on_surface += t.boundary != Boundary::none;
  }
  // Neither side nor the surface is rare
  BOOST_TEST(inside > 400);
  BOOST_TEST(on_surface > 400);
}

// Every generated box case is one the reader takes; the classes the generator
// claims hold exactly; strict hits, touches and misses are all common.
BOOST_AUTO_TEST_CASE(box_classes_are_confirmed_by_the_oracle) {
  int hits = 0, touches = 0, misses = 0;
  for (std::uint64_t i = 0; i < 6000; ++i) {
    const Generated g = generate(Kind::ray_box, kSeed, i, GenOptions{i % 2 == 1});
    const Case& c = g.value;
    auto ctx = [&] { return std::to_string(i) + ": " + case_to_json(c).dump(); };
    BOOST_TEST(case_layouts::box_defect(c).empty(), ctx());
    const Truth t = cgal_truth(c);
    const Point3 d = c.ray.direction;
    if (has(g.classes, CaseClass::zero_direction)) BOOST_TEST((d.x == 0 || d.y == 0 || d.z == 0), ctx());
    if (has(g.classes, CaseClass::in_plane)) BOOST_TEST(t.winding == 0, ctx());  // never a strict hit
    const bool exact = !has(g.classes, CaseClass::near_hit);
    if (exact && has(g.classes, CaseClass::ray_vertex)) {  // the ray's line holds a corner of the box
      bool through = false;
      for (int k = 0; k < 8; ++k) {
        const Point3 corner{k & 1 ? c.box.hi.x : c.box.lo.x, k & 2 ? c.box.hi.y : c.box.lo.y,
                            k & 4 ? c.box.hi.z : c.box.lo.z};
        const mpq_class ux = mpq_class(corner.x) - c.ray.origin.x, uy = mpq_class(corner.y) - c.ray.origin.y,
                        uz = mpq_class(corner.z) - c.ray.origin.z;
        through |= sgn(ux * d.y - uy * d.x) == 0 && sgn(uy * d.z - uz * d.y) == 0 && sgn(uz * d.x - ux * d.z) == 0;
      }
      BOOST_TEST(through, ctx());
    }
    // A BVH node's ray aims at a point of a triangle it holds: over [0, inf) it meets the box
    if (exact && has(g.classes, CaseClass::bvh_node) && c.t_range.min == 0 && std::isinf(c.t_range.max))
      BOOST_TEST((t.meet == PlaneMeet::crosses), ctx());
    hits += t.winding == 1, touches += t.boundary != Boundary::none, misses += t.meet != PlaneMeet::crosses;
  }
  BOOST_TEST(hits > 600);
  BOOST_TEST(touches > 600);
  BOOST_TEST(misses > 600);
}

// A ray-mesh case's ray is aimed at its exact point of interest (t = 2):
// where the generator claims a vertex, an edge or a face point, a face is met
// there; the nearest hits are sometimes several faces (a tie on an edge).
BOOST_AUTO_TEST_CASE(ray_mesh_targets_are_met) {
  int ties = 0, misses = 0;
  for (std::uint64_t i = 0; i < 1500; ++i) {
    const Generated g = generate(Kind::ray_mesh, kSeed, i, GenOptions{i % 2 == 1});
    auto ctx = [&] { return std::to_string(i) + ": " + case_to_json(g.value).dump(); };
    const Truth t = cgal_truth(g.value);
    const bool exact = has(g.classes, CaseClass::exact_vertex) || has(g.classes, CaseClass::exact_edge) ||
                       has(g.classes, CaseClass::exact_face);
    if (exact) {  // met there, or grazed: the ray runs in the plane of a face
      bool met = !t.grazed.empty();
      for (const FaceHit& h : t.hits) met |= h.t == 2;
      BOOST_TEST(met, ctx());
    }
    ties += t.hits.size() >= 2 && t.hits[0].t == t.hits[1].t;
    misses += t.hits.empty();
  }
  BOOST_TEST(ties > 50);
  BOOST_TEST(misses > 50);
}

// A spawn case leaves its spawn face from a point within a few ulps of it
// (the face's own exact ray truth would meet it at a t tiny against the
// mesh's size, or behind the origin), and a thin-layer case has a face met
// strictly beyond the origin (the origin on no other face) within 2^-4 of
// the mesh's size (a unit direction: t is a distance). The spawn face is no
// face of the truth.
BOOST_AUTO_TEST_CASE(spawn_cases_leave_their_face) {
  int spawns = 0, layers = 0, behind = 0;
  for (std::uint64_t i = 0; i < 1500; ++i) {
    const Generated g = generate(Kind::ray_mesh, kSeed, i, GenOptions{i % 2 == 1});
    if (!has(g.classes, CaseClass::spawn)) continue;
    ++spawns;
    const Case& c = g.value;
    auto ctx = [&] { return std::to_string(i) + ": " + case_to_json(c).dump(); };
    BOOST_TEST_REQUIRE(c.spawn_face >= 0, ctx());
    double size = 0;
    for (Point3 p : c.polygon3) size = std::max({size, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    Case own = c;  // the spawn face alone, as a ray-triangle case
    own.kind = Kind::ray_triangle;
    const Face& f = c.faces[std::size_t(c.spawn_face)];
    own.polygon3 = {c.polygon3[f[0]], c.polygon3[f[1]], c.polygon3[f[2]]};
    own.faces.clear(), own.spawn_face = -1;
    const Truth face = cgal_truth(own);
    BOOST_TEST_REQUIRE(face.meet != PlaneMeet::in_plane, ctx());
    BOOST_TEST(std::fabs(mpq_class(face.t).get_d()) < size * 0x1p-16, ctx());
    behind += face.t > 0;
    const Truth t = cgal_truth(c);
    for (const FaceHit& h : t.hits) BOOST_TEST(h.face != c.spawn_face, ctx());
    if (has(g.classes, CaseClass::thin_layer)) {
      ++layers;
      BOOST_TEST_REQUIRE(!t.hits.empty(), ctx());
      BOOST_TEST(t.hits.front().t > 0, ctx());
      BOOST_TEST(mpq_class(t.hits.front().t).get_d() <= size * 0x1p-3 * (1 + 0x1p-8), ctx());
    }
  }
  BOOST_TEST(spawns > 300);
  BOOST_TEST(layers > 100);
  BOOST_TEST(behind > spawns / 10);  // the rounded origin lies behind its face often (acne)
}

BOOST_AUTO_TEST_CASE(every_class_appears_early) {
  // Within the first 2 000 cases of each kind, every class of that kind appears.
  std::map<std::string, int> seen;
  for (Kind k : all_kinds())
    for (bool f : {false, true})
      for (std::uint64_t i = 0; i < 2000; ++i)
        for (const std::string& c : case_class_names(generate(k, kSeed, i, GenOptions{f}).classes)) ++seen[c];
  for (int b = 0; b < kCaseClassCount; ++b) {
    const std::string n(name(CaseClass(std::uint64_t(1) << b)));
    BOOST_TEST(seen[n] > 0, "class " << n << " never generated");
    BOOST_TEST_MESSAGE(n << ": " << seen[n]);
  }
}

BOOST_AUTO_TEST_CASE(float_inputs_are_floats) {
  for (Kind k : all_kinds())
    for (std::uint64_t i = 0; i < 2000; ++i) {
      Generated g = generate(k, kSeed, i, GenOptions{true});
      std::string bad;
      auto check = [&](double v) {
        if (double(float(v)) != v) bad = "not a float";
      };
      for (Point2 p : g.value.polygon2) check(p.x), check(p.y);
      for (Point3 p : g.value.polygon3) check(p.x), check(p.y), check(p.z);
      check(g.value.query2.x), check(g.value.query2.y);
      check(g.value.ray.origin.x), check(g.value.ray.direction.z);
      for (Point3 p : {g.value.box.lo, g.value.box.hi}) check(p.x), check(p.y), check(p.z);
      check(g.value.t_range.min), check(g.value.t_range.max);
      BOOST_TEST(bad.empty(), name(k) << " index " << i << ": " << case_to_json(g.value).dump());
    }
}

BOOST_AUTO_TEST_SUITE_END()
