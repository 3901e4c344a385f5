// The cells checks: what each policy promises on a shared point, the premise
// (both oracles, the union's interior, one turn around the point), and the
// generated cells cases of every kind.
#include <boost/test/unit_test.hpp>

#include "cases/case_json.h"
#include "check/cells.h"
#include "check/test_impls.h"
#include "generate/generators.h"
#include "test_print.h"

namespace polyaudit::testing {
namespace {

/// The unit square split along its diagonal, and a query on the diagonal.
Case split_square(Point2 q) {
  Case c;
  c.kind = Kind::point_in_polygon;
  c.cells.resize(2);
  c.cells[0].polygon2 = {{0, 0}, {1, 0}, {1, 1}};
  c.cells[1].polygon2 = {{0, 0}, {1, 1}, {0, 1}};
  c.query2 = q;
  return c;
}

/// A tetrahedron as a mesh cell, its faces turned outward.
Case tetra_cell(Point3 a, Point3 b, Point3 c, Point3 d) {
  Case cell;
  cell.kind = Kind::point_in_polyhedron;
  cell.polygon3 = {a, b, c, d};
  cell.faces = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for (Face& f : cell.faces) {
    const unsigned other = 6 - f[0] - f[1] - f[2];  // the vertex not on the face
    const Point3 n = cross(cell.polygon3[f[1]] - cell.polygon3[f[0]], cell.polygon3[f[2]] - cell.polygon3[f[0]]);
    if (dot(n, cell.polygon3[other] - cell.polygon3[f[0]]) > 0) std::swap(f[1], f[2]);
  }
  return cell;
}

/// The tetrahedron (0,0,0), (4,0,0), (0,4,0), (0,0,4) split by the plane
/// through its edge on the x axis and the point (0, 2, 2), and a query.
Case split_tetra(Point3 q) {
  Case c;
  c.kind = Kind::point_in_polyhedron;
  c.cells = {tetra_cell({0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 2, 2}),
             tetra_cell({0, 0, 0}, {4, 0, 0}, {0, 2, 2}, {0, 0, 4})};
  c.query3 = q;
  return c;
}

Mismatches judge(PointTestFn fn, Policy policy, const Case& c) {
  const Impl impl = [&] {
    Impl i = make_impl("cells", {Kind::point_in_polygon}, policy);
    i.point = fn;
    return i;
  }();
  Scratch s;
  const CellsVerdict v = check_cells(impl, c, cells_truth(c, CellsOracles::both), s);
  BOOST_TEST(v.judged);
  return v.mismatch;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(check)

BOOST_AUTO_TEST_CASE(each_policy_promises_its_own_claims_on_a_shared_point) {
  const Case c = split_square({0.5, 0.5});
  const CellsTruth t = cells_truth(c, CellsOracles::both);
  BOOST_TEST(int(t.premise) == int(Premise::holds));
  BOOST_TEST(t.shared);
  const Mismatches part = Mismatches(Mismatch::partition);
  // Both cells claim it: right for closed, wrong for half-open and open
  BOOST_TEST(judge(closed_point, Policy::closed, c) == 0u);
  BOOST_TEST(judge(closed_point, Policy::half_open, c) == part);
  BOOST_TEST(judge(closed_point, Policy::open, c) == part);
  // Neither claims it: right for open only
  BOOST_TEST(judge(open_point, Policy::open, c) == 0u);
  BOOST_TEST(judge(open_point, Policy::closed, c) == part);
  BOOST_TEST(judge(open_point, Policy::half_open, c) == part);
  // Both say "boundary": reports-boundary's promise
  BOOST_TEST(judge(exact_point, Policy::reports_boundary, c) == 0u);
  BOOST_TEST(judge(closed_point, Policy::reports_boundary, c) == part);
}

BOOST_AUTO_TEST_CASE(a_point_inside_one_cell_must_be_claimed_once_under_every_policy) {
  const Case c = split_square({0.75, 0.25});
  const CellsTruth t = cells_truth(c, CellsOracles::both);
  BOOST_TEST(int(t.premise) == int(Premise::holds));
  BOOST_TEST(!t.shared);
  for (Policy p : {Policy::closed, Policy::open, Policy::half_open, Policy::any})
    BOOST_TEST(judge(exact_point, p, c) == 0u);
}

BOOST_AUTO_TEST_CASE(the_premise_needs_the_unions_interior_and_one_turn) {
  // On the outer boundary (a corner and an edge of the square): no promise
  BOOST_TEST(int(cells_truth(split_square({0, 0}), CellsOracles::both).premise) == int(Premise::fails));
  BOOST_TEST(int(cells_truth(split_square({0.5, 0}), CellsOracles::both).premise) == int(Premise::fails));
  // A cell collapsed to a segment covers nothing
  Case flat = split_square({0.5, 0.5});
  flat.cells[1].polygon2 = {{0, 0}, {1, 1}, {0.5, 0.5}};
  BOOST_TEST(int(cells_truth(flat, CellsOracles::both).premise) == int(Premise::fails));
  // Two cells on the same side of the shared edge (an overlap, not a partition)
  Case folded = split_square({0.5, 0.5});
  folded.cells[1].polygon2 = {{0, 0}, {1, 1}, {1, 0.5}};
  BOOST_TEST(int(cells_truth(folded, CellsOracles::both).premise) == int(Premise::fails));
}

BOOST_AUTO_TEST_CASE(solids_premise) {
  // On the shared face, inside the tetrahedron: shared by both cells
  const CellsTruth on_face = cells_truth(split_tetra({1, 1, 1}), CellsOracles::both);
  BOOST_TEST(int(on_face.premise) == int(Premise::holds));
  BOOST_TEST(on_face.shared);
  // Inside one cell only
  const CellsTruth inside = cells_truth(split_tetra({1, 0.5, 1}), CellsOracles::both);
  BOOST_TEST(int(inside.premise) == int(Premise::holds));
  BOOST_TEST(!inside.shared);
  // The shared face's vertex (0, 2, 2) is on the tetrahedron's own surface: one solid alone
  BOOST_TEST(int(cells_truth(split_tetra({0, 2, 2}), CellsOracles::both).premise) == int(Premise::fails));
  // Two cells that overlap (the second the whole tetrahedron) are no partition
  Case overlap = split_tetra({1, 1, 1});
  overlap.cells[1] = tetra_cell({0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 4});
  BOOST_TEST(int(cells_truth(overlap, CellsOracles::both).premise) == int(Premise::fails));
  // A cell turned inward is not a solid's
  Case inward = split_tetra({1, 1, 1});
  for (Face& f : inward.cells[0].faces) std::swap(f[1], f[2]);
  BOOST_TEST(int(cells_truth(inward, CellsOracles::both).premise) == int(Premise::fails));
}

BOOST_AUTO_TEST_CASE(generated_cells_cases_hold_their_premise_and_round_trip) {
  for (Kind k : all_kinds()) {
    if (!has_cells_checks(k)) continue;
    int holds = 0;
    const int n = 300;
    for (int i = 0; i < n; ++i) {
      const GeneratedCells g = generate_cells(k, 7, std::uint64_t(i), i % 3 == 0);
      BOOST_TEST_REQUIRE(g.value.cells.size() >= 2u);
      const CellsTruth t = cells_truth(g.value, CellsOracles::both);
      BOOST_TEST(int(t.premise) != int(Premise::oracles_disagree));
      holds += t.premise == Premise::holds;
      // Exact queries are shared (a nudge along an edge may stay on it); a generic one is inside one cell.
      // Nested boxes share no point: their premise is a hit triangle inside every box
      if (t.premise == Premise::holds && !has(g.classes, CaseClass::near_hit) &&
          kind_row(k).cells != CellsCheck::conservative)
        BOOST_TEST(t.shared != has(g.classes, CaseClass::generic));
      Case back;
      std::string err;
      BOOST_TEST_REQUIRE(case_from_json(case_to_json(g.value), &back, &err), err);
      BOOST_TEST(bitwise_equal(back, g.value));
    }
    BOOST_TEST_MESSAGE(name(k) << ": premise holds on " << holds << " of " << n);
    BOOST_TEST(holds >= n * 9 / 10, name(k) << ": the premise holds on " << holds << " of " << n);
  }
}

// The campaign decides a premise on the lazy truths' locations: the same
// premise, sharing and cell locations as on both oracles' full truths.
BOOST_AUTO_TEST_CASE(the_lazy_premise_is_the_full_one) {
  for (Kind k : all_kinds()) {
    if (!has_cells_checks(k)) continue;
    for (std::uint64_t i = 0; i < 3000; ++i) {
      const GeneratedCells g = generate_cells(k, 11, i, i % 3 == 0);
      const CellsTruth lazy = cells_truth(g.value, CellsOracles::lazy), full = cells_truth(g.value, CellsOracles::both);
      BOOST_TEST(int(lazy.premise) == int(full.premise), name(k) << " " << i);
      BOOST_TEST(lazy.shared == full.shared);
      BOOST_TEST_REQUIRE(lazy.cells.size() == full.cells.size());
      for (std::size_t c = 0; c < lazy.cells.size(); ++c) {
        BOOST_TEST(int(lazy.cells[c].boundary) == int(full.cells[c].boundary));
        BOOST_TEST(lazy.cells[c].index == full.cells[c].index);
        BOOST_TEST(lazy.cells[c].winding == full.cells[c].winding);
        BOOST_TEST(int(lazy.cells[c].meet) == int(full.cells[c].meet));
      }
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
