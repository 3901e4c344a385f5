// The second oracle's point in polyhedron, on GMP rationals alone. Off the
// surface it counts signed crossings along a ray of its own, one checked
// exactly to meet no edge (nor so any vertex): the primary oracle's +x with
// its tie rule is not used there, so a bug in either shows as a disagreement.
// Same tie rules for the location and the half-open winding (polyhedron_cgal.cc).
// Every coordinate is scaled by one power of two into an integer (the
// configuration is the same), so that no product needs a gcd.
#ifdef __FAST_MATH__
#error "the exact oracle must not be compiled with -ffast-math"
#endif

#include <cmath>
#include <cstdint>

#include <gmpxx.h>

#include "oracle/kind_truths.h"
#include "oracle/rational.h"

namespace polyaudit {
namespace {

using exact::cross;
using exact::dot;
using exact::is_zero;
using exact::sub;
using exact::Z3;

/// The vertices and the query, all scaled by 2^-(the lowest unit) into integers.
std::vector<Z3> as_integers(const Polygon3& vertices, Point3 q) {
  exact::Grid grid;
  for (Point3 p : vertices) grid.add(p);
  grid.add(q);
  std::vector<Z3> out;
  out.reserve(vertices.size() + 1);
  for (Point3 p : vertices) out.push_back(grid.integers(p));
  out.push_back(grid.integers(q));
  return out;
}

/// q on the open segment (u, v).
bool on_open_segment(const Z3& u, const Z3& v, const Z3& q) {
  const Z3 w = sub(v, u), r = sub(q, u);
  if (is_zero(w) || !is_zero(cross(w, r))) return false;
  const mpz_class along = dot(r, w);
  return sgn(along) > 0 && along < dot(w, w);
}

/// q in the open triangle (a, b, c), which has the non-zero normal n.
bool in_open_triangle(const Z3& a, const Z3& b, const Z3& c, const Z3& n, const Z3& q) {
  if (sgn(dot(n, sub(q, a))) != 0) return false;
  return sgn(dot(n, cross(sub(b, a), sub(q, a)))) > 0 && sgn(dot(n, cross(sub(c, b), sub(q, b)))) > 0 &&
         sgn(dot(n, cross(sub(a, c), sub(q, c)))) > 0;
}

void locate(const std::vector<Z3>& v, const std::vector<Face>& faces, const Z3& q, Truth& t) {
  for (std::size_t i = 0; i < v.size() && t.boundary == Boundary::none; ++i) {
    if (!(v[i] == q)) continue;
    for (const Face& f : faces)
      if (f[0] == i || f[1] == i || f[2] == i) t.boundary = Boundary::vertex, t.index = int(i);
  }
  for (std::size_t f = 0; f < faces.size() && t.boundary == Boundary::none; ++f)
    for (int k = 0; k < 3 && t.boundary == Boundary::none; ++k)
      if (on_open_segment(v[faces[f][k]], v[faces[f][(k + 1) % 3]], q))
        t.boundary = Boundary::edge, t.index = int(3 * f + k);
  for (std::size_t f = 0; f < faces.size() && t.boundary == Boundary::none; ++f) {
    const Z3 &a = v[faces[f][0]], &b = v[faces[f][1]], &c = v[faces[f][2]];
    const Z3 n = cross(sub(b, a), sub(c, a));
    if (!is_zero(n) && in_open_triangle(a, b, c, n, q)) t.boundary = Boundary::face, t.index = int(f);
  }
}

/// The half-line q + t d, t >= 0, meets the closed segment [u, v] (or runs
/// along its line: conservatively "meets").
bool half_line_meets(const Z3& q, const Z3& d, const Z3& u, const Z3& v) {
  const Z3 w = sub(v, u), r = sub(u, q), dw = cross(d, w);
  if (is_zero(dw)) return is_zero(cross(r, d));  // parallel: collinear, or apart
  if (sgn(dot(r, dw)) != 0) return false;        // skew lines
  // q + t d = u + s w: t = (r x w).(d x w) / |d x w|^2, s = (r x d).(d x w) / |d x w|^2
  const mpz_class t = dot(cross(r, w), dw), s = dot(cross(r, d), dw);
  return sgn(t) >= 0 && sgn(s) >= 0 && s <= dot(dw, dw);
}

/// The signed crossings of the half-line from q along d, which meets no
/// edge: each face whose interior it passes through at t > 0 counts the
/// sign of n . d (+1 leaving through an outward face).
long crossings(const std::vector<Z3>& v, const std::vector<Face>& faces, const Z3& q, const Z3& d) {
  long w = 0;
  for (const Face& f : faces) {
    const Z3 a = sub(v[f[0]], q), b = sub(v[f[1]], q), c = sub(v[f[2]], q);
    const Z3 n = cross(sub(b, a), sub(c, a));
    const int nd = sgn(dot(n, d));
    if (nd == 0 || sgn(dot(n, a)) != nd) continue;  // parallel, or the plane behind q (t = n.a / n.d)
    const int s = sgn(dot(d, cross(a, b)));         // the line's side of each edge (Plucker)
    if (s != 0 && sgn(dot(d, cross(b, c))) == s && sgn(dot(d, cross(c, a))) == s) w += nd;
  }
  return w;
}

/// The k-th direction tried: scattered integer directions, from an LCG.
Z3 direction(int k) {
  std::uint64_t x = 0x9e3779b97f4a7c15ull * std::uint64_t(k + 1);
  auto next = [&x] {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    return long(x >> 48) - 32768;  // in [-2^15, 2^15)
  };
  const long dx = next(), dy = next(), dz = next();
  return {mpz_class(dx == 0 ? 1 : dx), mpz_class(dy), mpz_class(dz)};
}

/// The yz-orientation of (u, v, q) with q moved by (0, e, e^2).
int perturbed_side(const Z3& u, const Z3& v, const Z3& q) {
  const int o = sgn((v.y - u.y) * (q.z - u.z) - (v.z - u.z) * (q.y - u.y));
  if (o != 0) return o;
  if (v.z != u.z) return v.z < u.z ? 1 : -1;
  if (v.y != u.y) return v.y > u.y ? 1 : -1;
  return 0;
}

/// The half-open rule (polyhedron_cgal.cc), for a point on the surface.
long half_open(const std::vector<Z3>& v, const std::vector<Face>& faces, const Z3& q) {
  long w = 0;
  for (const Face& f : faces) {
    const Z3 &a = v[f[0]], &b = v[f[1]], &c = v[f[2]];
    const int s = perturbed_side(a, b, q);
    if (s == 0 || perturbed_side(b, c, q) != s || perturbed_side(c, a, q) != s) continue;
    const int offset = sgn(dot(cross(sub(b, a), sub(c, a)), sub(q, a)));
    if (offset != 0 && (offset > 0) != (s > 0)) w += s;
  }
  return w;
}

}  // namespace

namespace gmp_oracle {

Truth polyhedron(const Case& c) {
  Truth t;
  t.kind = c.kind;
  std::vector<Z3> v = as_integers(c.polygon3, c.query3);
  const Z3 q = v.back();
  v.pop_back();
  locate(v, c.faces, q, t);
  if (t.boundary != Boundary::none) {
    t.half_open_winding = half_open(v, c.faces, q);
  } else {
    constexpr int kTries = 256;
    int k = 0;
    for (; k < kTries; ++k) {
      const Z3 d = direction(k);
      bool clear = true;
      for (std::size_t f = 0; f < c.faces.size() && clear; ++f)
        for (int e = 0; e < 3 && clear; ++e)
          clear = !half_line_meets(q, d, v[c.faces[f][e]], v[c.faces[f][(e + 1) % 3]]);
      if (!clear) continue;
      t.winding = t.half_open_winding = crossings(v, c.faces, q, d);
      break;
    }
    if (k == kTries) t.internal_error = "point-in-polyhedron: no ray of 256 tried avoids every edge";
  }
  if (t.boundary == Boundary::vertex) add(t.degeneracy, Degeneracy::on_vertex);
  if (t.boundary == Boundary::edge) add(t.degeneracy, Degeneracy::on_edge);
  if (t.boundary == Boundary::face) add(t.degeneracy, Degeneracy::on_face);
  for (const Face& f : c.faces)
    for (unsigned i : f)
      if (v[i].y == q.y && v[i].z == q.z) add(t.degeneracy, Degeneracy::ray_through_vertex);
  return t;
}

}  // namespace gmp_oracle

}  // namespace polyaudit
