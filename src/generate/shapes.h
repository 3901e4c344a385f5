#pragma once
// Private to src/generate: exact polygons on an integer grid, exact queries on
// them, and the exact maps (powers of two, translations, ulp nudges) applied
// after. Every value built here is exactly representable by construction.
#include <cstdint>
#include <utility>
#include <vector>

#include "generate/case_class.h"
#include "generate/generators.h"
#include "generate/rng.h"
#include "geom/types.h"

namespace polyaudit::gen {

/// A point of the integer grid, and the exact sign of the turn o, a, b.
using IPoint = std::pair<std::int64_t, std::int64_t>;
inline std::int64_t icross(IPoint o, IPoint a, IPoint b) {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}

/// Andrew's monotone chain on exact integers; anticlockwise, no collinear points.
std::vector<IPoint> convex_hull(std::vector<IPoint> pts);
/// The same into *hull, reusing its storage; sorts pts (and drops its duplicates).
void convex_hull_of(std::vector<IPoint>& pts, std::vector<IPoint>& hull);

/// Which polygons a kind may use.
enum class ShapeFamily { triangle, convex, any };

/// A polygon on the integer grid (|coordinate| < 2^17), with its classes.
struct Shape {
  Polygon2 poly;
  CaseClasses classes = 0;
};

Shape make_shape(Rng& rng, ShapeFamily family);

/// A multipolygon on the integer grid (|coordinate| < 2^9): an outer ring
/// and holes, islands, touching or shared edges, or a zero-area ring; ring k
/// is xy[ring_start[k] .. ring_start[k+1]).
struct MultipolygonShape {
  Polygon2 xy;
  std::vector<std::size_t> ring_start;
  CaseClasses classes = 0;
};

MultipolygonShape make_multipolygon(Rng& rng);

/// Where to put the query, and whether to nudge it afterwards.
struct QueryPlan {
  Point2 point;        ///< exact, on the grid or a dyadic point of an edge
  bool nudge = false;  ///< nudge by ulps once the magnitude map is applied
};

/// An exact query on or near the shape's degeneracies, or a generic one.
QueryPlan make_query(Rng& rng, const Polygon2& poly, CaseClasses& classes);

/// An exact power-of-two scale per axis, then a translation.
struct Magnitude {
  int exp[3] = {0, 0, 0};
  double shift[3] = {0, 0, 0};
};

/// Picks a magnitude map and checks that it is exact on every coordinate in
/// `coords`; falls back towards the identity when it is not.
Magnitude make_magnitude(Rng& rng, const std::vector<double>* coords, int dims, bool float_inputs,
                         CaseClasses& classes);

/// Applies m to coordinate `axis` of a value (exact by make_magnitude's check).
double apply(const Magnitude& m, int axis, double v);

/// Moves v by k ulps (k in 1..256, small k most often), in float ulps if asked.
double nudge(Rng& rng, double v, bool float_inputs);

/// Replaces some +0.0 by -0.0; returns true when one was replaced.
bool sign_zeros(Rng& rng, double& v);

/// An exact integer map (x, y) -> M (x, y) + c of rank 2.
struct Embedding {
  double m[3][2];
  double c[3];
  Point3 operator()(Point2 p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + c[0], m[1][0] * p.x + m[1][1] * p.y + c[1],
            m[2][0] * p.x + m[2][1] * p.y + c[2]};
  }
  Point3 direction(double u, double v) const {
    return {m[0][0] * u + m[0][1] * v, m[1][0] * u + m[1][1] * v, m[2][0] * u + m[2][1] * v};
  }
  Point3 normal() const {
    const Vec3<double> a{m[0][0], m[1][0], m[2][0]}, b{m[0][1], m[1][1], m[2][1]};
    return cross(a, b);
  }
};

/// A random rank-2 integer embedding (an axis plane, a graph plane or a general one).
Embedding make_embedding(Rng& rng);

/// A small integer direction d with d . n != 0.
Point3 random_direction(Rng& rng, Point3 n);

/// A composition of one to three affine families (rotations, scales, shears,
/// translations, singular maps), rounded in double; *classes gets the families.
Affine3 make_transform(Rng& rng, bool float_inputs, CaseClasses& classes);

/// v rounded to float, through a volatile: GCC 12.2's SLP vectorizer drops
/// the rounding of double(float(x)) done on two coordinates side by side, at
/// -O2 and -O3 (the coordinates stay doubles, and the case changes with the
/// build type).
inline double float_rounded(double v) {
  const volatile float f = float(v);
  return f;
}

/// Tags a generated case's magnitude classes from its final coordinates,
/// after turning some zeros into -0.0 (signed_zero).
void finish(Rng& rng, Generated& g, bool float_inputs);

}  // namespace polyaudit::gen
