// Hand-computed exact answers for every oracle function, checked in both oracles.
#include <boost/test/unit_test.hpp>

#include "oracle/oracle.h"
#include "test_print.h"

using namespace polyaudit;

namespace {

Case point_case(Polygon2 poly, Point2 q, Kind kind = Kind::point_in_polygon) {
  Case c;
  c.kind = kind;
  c.polygon2 = std::move(poly);
  c.query2 = q;
  return c;
}

Case ray_case(Polygon3 poly, Point3 origin, Point3 dir) {
  Case c;
  c.kind = poly.size() == 3 ? Kind::ray_triangle : Kind::ray_polygon;
  c.polygon3 = std::move(poly);
  c.ray = {origin, dir};
  return c;
}

/// The tetrahedron (0,0,0), (4,0,0), (0,4,0), (0,0,4), faces outward, and a query.
Case tetra_case(Point3 q, double scale = 1) {
  Case c;
  c.kind = Kind::point_in_polyhedron;
  c.polygon3 = {{0, 0, 0}, {4 * scale, 0, 0}, {0, 4 * scale, 0}, {0, 0, 4 * scale}};
  c.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  c.query3 = q;
  return c;
}

/// Both oracles' truth, required to agree.
Truth truth(const Case& c) {
  Truth a = cgal_truth(c);
  const Truth b = gmp_truth(c);
  BOOST_TEST(truth_difference(a, b) == "");
  BOOST_TEST(a.internal_error == "");
  return a;
}

std::string where(const Case& c, FillRule rule = FillRule::evenodd) { return location_name(truth(c), rule); }

const Polygon2 kSquare{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
// {5/2} through a pentagon's vertices: the centre has winding number 2
const Polygon2 kPentagram{{0, 10}, {6, -8}, {-9, 3}, {9, 3}, {-6, -8}};
const Polygon3 kTriangle{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};

}  // namespace

BOOST_AUTO_TEST_SUITE(oracle)

BOOST_AUTO_TEST_CASE(mesh_locations) {
  BOOST_TEST(where(tetra_case({1, 1, 1})) == "inside");
  BOOST_TEST(truth(tetra_case({1, 1, 1})).winding == 1);
  BOOST_TEST(where(tetra_case({5, 1, 1})) == "outside");
  BOOST_TEST(where(tetra_case({-1, 1, 1})) == "outside");
  BOOST_TEST(where(tetra_case({0, 0, 4})) == "on-vertex(3)");
  BOOST_TEST(where(tetra_case({2, 0, 0})) == "on-edge(2)");  // face 0 (0, 2, 1): its corner 2 -> 0 is edge 0-1
  BOOST_TEST(where(tetra_case({1, 1, 0})) == "on-face(0)");
  BOOST_TEST(where(tetra_case({1, 1, 2})) == "on-face(3)");
  // Level with vertices along +x, inside and outside: the +x rule's ties
  BOOST_TEST(where(tetra_case({-3, 0, 0})) == "outside");
  BOOST_TEST(where(tetra_case({-3, 4, 0})) == "outside");
  BOOST_TEST(has(truth(tetra_case({-3, 4, 0})).degeneracy, Degeneracy::ray_through_vertex));
  BOOST_TEST(where(tetra_case({0.5, 0.5, 0.5})) == "inside");
  // Mirrored (every face turned inward): winding -1, inside under both rules
  Case mirrored = tetra_case({1, 1, 1});
  for (Face& f : mirrored.faces) std::swap(f[1], f[2]);
  BOOST_TEST(truth(mirrored).winding == -1);
  BOOST_TEST(where(mirrored, FillRule::nonzero) == "inside");
  // The same solid twice: winding 2, inside under nonzero only
  Case twice = tetra_case({1, 1, 1});
  for (Face f : tetra_case({}).faces) twice.faces.push_back(f);
  BOOST_TEST(truth(twice).winding == 2);
  BOOST_TEST(where(twice, FillRule::evenodd) == "outside");
  BOOST_TEST(where(twice, FillRule::nonzero) == "inside");
  // On a face, the half-open winding is the +x rule's: beyond the face, or not
  BOOST_TEST(truth(tetra_case({1, 1, 2})).half_open_winding == 0);  // the slanted face: leaving it in +x
  BOOST_TEST(truth(tetra_case({0, 1, 1})).half_open_winding == 1);  // the face x = 0: entering in +x
}

BOOST_AUTO_TEST_CASE(point_locations) {
  BOOST_TEST(where(point_case(kSquare, {2, 2})) == "inside");
  BOOST_TEST(where(point_case(kSquare, {5, 2})) == "outside");
  BOOST_TEST(where(point_case(kSquare, {4, 2})) == "on-edge(1)");
  BOOST_TEST(where(point_case(kSquare, {4, 4})) == "on-vertex(2)");
  BOOST_TEST(where(point_case(kSquare, {0, 0})) == "on-vertex(0)");
  BOOST_TEST(where(point_case(kSquare, {0, 1})) == "on-edge(3)");
  BOOST_TEST(truth(point_case(kSquare, {2, 2})).winding == 1);
  const Polygon2 clockwise{{0, 0}, {0, 4}, {4, 4}, {4, 0}};
  BOOST_TEST(truth(point_case(clockwise, {2, 2})).winding == -1);
  BOOST_TEST(exact_side(truth(point_case(kSquare, {4, 2})), FillRule::nonzero) == Side::boundary);
  // the horizontal line through the top vertices
  BOOST_TEST(has(truth(point_case(kSquare, {6, 4})).degeneracy, Degeneracy::ray_through_vertex));
  BOOST_TEST(where(point_case(kSquare, {6, 4})) == "outside");
}

BOOST_AUTO_TEST_CASE(pentagram_has_winding_two) {
  const Truth centre = truth(point_case(kPentagram, {0, 0}));
  BOOST_TEST(std::labs(centre.winding) == 2);
  BOOST_TEST(location_name(centre, FillRule::evenodd) == "outside");
  BOOST_TEST(location_name(centre, FillRule::nonzero) == "inside");
  const Truth tip = truth(point_case(kPentagram, {0, 8}));
  BOOST_TEST(std::labs(tip.winding) == 1);
  BOOST_TEST(has(centre.degeneracy, Degeneracy::self_intersecting));
  BOOST_TEST(where(point_case(kPentagram, {0, 20})) == "outside");
}

BOOST_AUTO_TEST_CASE(zero_area_repeated_and_collinear_vertices) {
  const Polygon2 flat{{0, 0}, {2, 0}, {4, 0}};
  BOOST_TEST(where(point_case(flat, {1, 0})) == "on-edge(0)");
  BOOST_TEST(where(point_case(flat, {3, 0})) == "on-edge(1)");
  BOOST_TEST(where(point_case(flat, {2, 0})) == "on-vertex(1)");
  BOOST_TEST(where(point_case(flat, {1, 1}), FillRule::nonzero) == "outside");
  BOOST_TEST(where(point_case(flat, {5, 0})) == "outside");
  BOOST_TEST(has(truth(point_case(flat, {1, 1})).degeneracy, Degeneracy::degenerate_polygon));

  const Polygon2 repeated{{0, 0}, {4, 0}, {4, 0}, {4, 4}, {0, 4}};
  BOOST_TEST(where(point_case(repeated, {4, 0})) == "on-vertex(1)");  // lowest index
  BOOST_TEST(where(point_case(repeated, {2, 2})) == "inside");
  BOOST_TEST(has(truth(point_case(repeated, {2, 2})).degeneracy, Degeneracy::zero_length_edge));

  const Polygon2 collinear{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}};
  BOOST_TEST(where(point_case(collinear, {3, 0})) == "on-edge(1)");
  BOOST_TEST(has(truth(point_case(collinear, {2, 2})).degeneracy, Degeneracy::collinear_edges));
  BOOST_TEST(!has(truth(point_case(collinear, {2, 2})).degeneracy, Degeneracy::self_intersecting));

  const Polygon2 bowtie{{0, 0}, {4, 4}, {4, 0}, {0, 4}};
  BOOST_TEST(where(point_case(bowtie, {2, 2})) == "on-edge(0)");
  BOOST_TEST(std::labs(truth(point_case(bowtie, {3, 2})).winding) == 1);
  BOOST_TEST(has(truth(point_case(bowtie, {3, 2})).degeneracy, Degeneracy::self_intersecting));
}

BOOST_AUTO_TEST_CASE(half_open_winding_follows_pnpoly) {
  // On the left edge, PNPOLY's rule counts the right edge's crossing: inside
  BOOST_TEST(truth(point_case(kSquare, {0, 2})).half_open_winding == 1);
  // On the right edge the crossing is not strictly right of q: outside
  BOOST_TEST(truth(point_case(kSquare, {4, 2})).half_open_winding == 0);
  // Bottom edge (y = 0) belongs, top edge (y = 4) does not
  BOOST_TEST(truth(point_case(kSquare, {2, 0})).half_open_winding == 1);
  BOOST_TEST(truth(point_case(kSquare, {2, 4})).half_open_winding == 0);
}

BOOST_AUTO_TEST_CASE(ray_locations) {
  const Point3 down{0, 0, -1};
  BOOST_TEST(where(ray_case(kTriangle, {1, 1, 5}, down)) == "hit-interior");
  BOOST_TEST(truth(ray_case(kTriangle, {1, 1, 5}, down)).t == mpq_class(5));
  BOOST_TEST(where(ray_case(kTriangle, {2, 0, 3}, down)) == "hit-edge(0)");
  BOOST_TEST(where(ray_case(kTriangle, {2, 2, 3}, down)) == "hit-edge(1)");
  BOOST_TEST(where(ray_case(kTriangle, {0, 0, 1}, down)) == "hit-vertex(0)");
  BOOST_TEST(where(ray_case(kTriangle, {3, 3, 1}, down)) == "miss");
  BOOST_TEST(where(ray_case(kTriangle, {1, 1, -2}, down)) == "behind");
  BOOST_TEST(truth(ray_case(kTriangle, {1, 1, -2}, down)).t == mpq_class(-2));
  BOOST_TEST(where(ray_case(kTriangle, {1, 1, 1}, {1, 0, 0})) == "parallel");
  BOOST_TEST(where(ray_case(kTriangle, {-1, 1, 0}, {1, 0, 0})) == "in-plane");
  BOOST_TEST(where(ray_case(kTriangle, {1, 1, 0}, {0, 0, 1})) == "origin-on-plane:inside");
  BOOST_TEST(exact_hit(truth(ray_case(kTriangle, {1, 1, 0}, {0, 0, 1})), FillRule::evenodd) == Hit::boundary);
  BOOST_TEST(truth(ray_case(kTriangle, {1, 1, 1}, {0, 0, -3})).t == mpq_class(1, 3));
  // a tilted plane z = x + y: the hit point is constructed exactly
  const Polygon3 tilted{{0, 0, 0}, {1, 0, 1}, {0, 1, 1}};
  const Truth t = truth(ray_case(tilted, {0.25, 0.25, 10}, down));
  BOOST_TEST(t.t == mpq_class(19, 2));
  BOOST_TEST(t.hit_point[2] == mpq_class(1, 2));
  BOOST_TEST(location_name(t, FillRule::evenodd) == "hit-interior");
  // a ray through the shared diagonal of two triangles hits an edge of each
  const Polygon3 quad_a{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}, quad_b{{0, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  BOOST_TEST(where(ray_case(quad_a, {1, 1, 1}, down)) == "hit-edge(2)");
  BOOST_TEST(where(ray_case(quad_b, {1, 1, 1}, down)) == "hit-edge(0)");
}

BOOST_AUTO_TEST_CASE(degenerate_planes) {
  const Truth nonplanar = truth(ray_case({{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}}, {0.5, 0.5, 5}, {0, 0, -1}));
  BOOST_TEST(has(nonplanar.degeneracy, Degeneracy::non_planar));
  BOOST_TEST(nonplanar.meet == PlaneMeet::undefined);
  const Truth flat = truth(ray_case({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {0, 0, 5}, {0, 0, -1}));
  BOOST_TEST(has(flat.degeneracy, Degeneracy::degenerate_polygon));
  // the first three vertices collinear, the polygon itself is not
  const Truth late = truth(ray_case({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}}, {1.5, 0.5, 1}, {0, 0, -1}));
  BOOST_TEST(location_name(late, FillRule::evenodd) == "hit-interior");
}

BOOST_AUTO_TEST_CASE(barycentric_coordinates) {
  Case c = point_case({{0, 0}, {4, 0}, {0, 4}}, {1, 1}, Kind::barycentric);
  Truth t = truth(c);
  BOOST_TEST((t.lambda == std::array<mpq_class, 3>{mpq_class(1, 2), mpq_class(1, 4), mpq_class(1, 4)}));
  c.query2 = {2, 0};
  BOOST_TEST(where(c) == "on-edge(0)");
  c.query2 = {0, 2};
  BOOST_TEST(where(c) == "on-edge(2)");
  c.query2 = {2, 2};
  BOOST_TEST(where(c) == "on-edge(1)");
  c.query2 = {0, 4};
  BOOST_TEST(where(c) == "on-vertex(2)");
  c.query2 = {5, 5};
  t = truth(c);
  BOOST_TEST(where(c) == "outside");
  BOOST_TEST(t.lambda[0] == mpq_class(-3, 2));
  c.polygon2 = {{0, 0}, {1, 1}, {2, 2}};
  BOOST_TEST(where(c) == "degenerate-triangle");
}

BOOST_AUTO_TEST_CASE(affine_maps_preserve_lambda_exactly) {
  Case c;
  c.kind = Kind::affine_barycentric;
  c.polygon3 = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
  c.query3 = {1, 1, 0};
  c.transform.m = {{{2, 1, 0, 7}, {0, 3, 0, -1}, {0, 0.5, 1, 1e6}}};
  Truth t = truth(c);
  BOOST_TEST(!t.image_degenerate);
  BOOST_TEST((t.image_lambda == t.lambda));
  // singular: everything onto the line x = y = z
  c.transform.m = {{{1, 1, 0, 0}, {1, 1, 0, 0}, {1, 1, 0, 0}}};
  t = truth(c);
  BOOST_TEST(t.image_degenerate);
}

BOOST_AUTO_TEST_SUITE_END()
