// The primary oracle's point in polyhedron, on CGAL's filtered exact
// predicates (no constructions: the lazy truth is this same computation).
// Tie rules (shared with the GMP oracle, so the two compare field by field):
//  - a query equal to a vertex of some face is on the lowest such vertex;
//    else on the lowest edge 3 f + k (face f's from corner k to k + 1) whose
//    interior holds it; else on the lowest face whose interior holds it;
//  - half_open_winding is the signed crossing count along +x with q's yz
//    moved by (e, e^2), faces strictly beyond q in x, each counting the sign
//    of its normal's x (impl/point_in_polyhedron.h: the winding number at q
//    moved by (d, e, e^2)); off the surface it is the winding number, which
//    the GMP oracle counts along another ray.
#include "exact_kernel.h"
#include "oracle/kind_truths.h"

namespace polyaudit {
namespace {

using oracle::Epick;
using oracle::epick;

/// The yz-orientation of (u, v, q) with q moved by (0, e, e^2).
int perturbed_side(const Epick::Point_3& u, const Epick::Point_3& v, const Epick::Point_3& q) {
  const CGAL::Orientation o =
      CGAL::orientation(Epick::Point_2(u.y(), u.z()), Epick::Point_2(v.y(), v.z()), Epick::Point_2(q.y(), q.z()));
  if (o != CGAL::COLLINEAR) return o == CGAL::LEFT_TURN ? 1 : -1;
  if (v.z() != u.z()) return v.z() < u.z() ? 1 : -1;
  if (v.y() != u.y()) return v.y() > u.y() ? 1 : -1;
  return 0;
}

/// Where q lies on the surface (t.boundary, t.index), by the tie rules above.
void locate_on_surface(const std::vector<Epick::Point_3>& v, const std::vector<Face>& faces, const Epick::Point_3& q,
                       Truth& t) {
  int vertex = -1;
  for (const Face& f : faces)
    for (unsigned i : f)
      if (v[i] == q && (vertex < 0 || int(i) < vertex)) vertex = int(i);
  if (vertex >= 0) {
    t.boundary = Boundary::vertex, t.index = vertex;
    return;
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Epick::Point_3 &a = v[faces[f][k]], &b = v[faces[f][(k + 1) % 3]];
      if (a != b && CGAL::collinear(a, b, q) && CGAL::collinear_are_ordered_along_line(a, q, b)) {
        t.boundary = Boundary::edge, t.index = int(3 * f + k);
        return;
      }
    }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Epick::Point_3 &a = v[faces[f][0]], &b = v[faces[f][1]], &c = v[faces[f][2]];
    if (CGAL::collinear(a, b, c) || CGAL::orientation(a, b, c, q) != CGAL::COPLANAR) continue;
    if (CGAL::coplanar_orientation(a, b, c, q) == CGAL::POSITIVE &&
        CGAL::coplanar_orientation(b, c, a, q) == CGAL::POSITIVE &&
        CGAL::coplanar_orientation(c, a, b, q) == CGAL::POSITIVE) {
      t.boundary = Boundary::face, t.index = int(f);
      return;
    }
  }
}

}  // namespace

namespace cgal_oracle {

Truth polyhedron(const Case& c) {
  Truth t;
  t.kind = c.kind;
  std::vector<Epick::Point_3> v;
  v.reserve(c.polygon3.size());
  for (Point3 p : c.polygon3) v.push_back(epick(p));
  const Epick::Point_3 q = epick(c.query3);
  locate_on_surface(v, c.faces, q, t);
  long w = 0;
  for (const Face& f : c.faces) {
    const Epick::Point_3 &a = v[f[0]], &b = v[f[1]], &cc = v[f[2]];
    const int s = perturbed_side(a, b, q);
    if (s == 0 || perturbed_side(b, cc, q) != s || perturbed_side(cc, a, q) != s) continue;
    const CGAL::Orientation offset = CGAL::orientation(a, b, cc, q);  // the sign of n . (q - a)
    if (offset != CGAL::COPLANAR && (offset == CGAL::POSITIVE) != (s > 0)) w += s;
  }
  t.half_open_winding = w;
  t.winding = t.boundary == Boundary::none ? w : 0;
  if (t.boundary == Boundary::vertex) add(t.degeneracy, Degeneracy::on_vertex);
  if (t.boundary == Boundary::edge) add(t.degeneracy, Degeneracy::on_edge);
  if (t.boundary == Boundary::face) add(t.degeneracy, Degeneracy::on_face);
  for (const Face& f : c.faces)
    for (unsigned i : f)
      if (c.polygon3[i].y == c.query3.y && c.polygon3[i].z == c.query3.z)
        add(t.degeneracy, Degeneracy::ray_through_vertex);
  return t;
}

}  // namespace cgal_oracle

namespace lazy_oracle {

bool polyhedron(const Case& c, QuickTruth& q) {
  const Truth t = cgal_oracle::polyhedron(c);
  q.location.kind = t.kind;
  q.location.degeneracy = t.degeneracy;
  q.location.boundary = t.boundary;
  q.location.index = t.index;
  q.location.winding = t.winding;
  q.location.half_open_winding = t.half_open_winding;
  return true;
}

}  // namespace lazy_oracle

}  // namespace polyaudit
