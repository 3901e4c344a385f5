#pragma once
// A Case is a test kind plus its inputs, in doubles, exactly as replayed.
#include <string>
#include <utility>
#include <vector>

#include "geom/answer.h"
#include "geom/contract.h"
#include "geom/types.h"
#include "kinds/kind_table.h"

namespace polyaudit {

/// One input to one test kind. Only the fields of `kind` are meaningful:
///  - point kinds, barycentric: polygon2 (a triangle has 3 vertices), query2;
///  - point-in-multipolygon: polygon2 holds every ring's vertices, ring after
///    ring; ring k is vertices ring_start[k] .. ring_start[k+1]-1 (rings + 1
///    entries, as in the plugin ABI). Even-odd counts crossings over all
///    rings; non-zero sums the winding numbers of all rings, so that rings
///    oriented as in GeoJSON (RFC 7946: exteriors anticlockwise, holes
///    clockwise) have winding 1 inside and 0 in holes;
///  - ray kinds: polygon3, ray;
///  - affine-barycentric: polygon3 (3 vertices), query3, transform;
///  - point-in-polyhedron: polygon3 holds the mesh's vertices, faces its
///    triangles, query3 the point. The mesh is closed: every edge is used as
///    often in one direction as in the other (case_json checks it), so the
///    winding number around a point off it is an integer;
///  - ray-box: box, ray, and t_range, the closed range [min, max] of t the
///    ray is asked in (min_inclusive always; max may be +inf). The hit is
///    exact when some t in it puts the ray in the closed box. A cells case
///    (the conservative check) has nested boxes as cells, and in polygon3
///    the triangle inside them that the ray hits;
///  - ray-mesh: polygon3 holds the mesh's vertices, faces its triangles (open
///    or closed, any index triples below the vertex count), ray the ray; the
///    answer is the nearest hit within the implementation's t range. A
///    spawn case (the spawn check) has spawn_face, the face its secondary
///    ray leaves: its origin is a point of that face as a lane rounds it,
///    and its answer is the nearest hit beyond the origin on another face.
/// A cells case (a fan or mesh, for partition and watertight) has `cells`
/// instead of a polygon: every cell around the one query or ray it shares.
struct Case {
  Kind kind = Kind::point_in_polygon;
  Polygon2 polygon2;
  Point2 query2;
  Polygon3 polygon3;
  Ray3 ray;
  Point3 query3;
  Affine3 transform;
  std::vector<std::size_t> ring_start;  ///< point-in-multipolygon only
  std::vector<Face> faces;              ///< point-in-polyhedron and ray-mesh
  Box3 box;                             ///< ray-box only
  RayRange t_range{0, true};            ///< ray-box only: [min, max], both ends included
  std::int64_t spawn_face = -1;         ///< ray-mesh only: the face a secondary ray leaves; -1: a primary ray
  /// A cells case: each cell's polygon (its query and ray are unused);
  /// cell_case() makes cell k a case of its own.
  std::vector<Case> cells;
};

/// The rings of a polygon: a multipolygon's, or the one ring of any other kind.
std::size_t ring_count(const Case& c);
/// Ring k's vertices [first, last) in polygon2 (or polygon3).
std::pair<std::size_t, std::size_t> ring_span(const Case& c, std::size_t k);
/// The vertex after i in its ring (cyclically), and the one before.
std::size_t ring_next(const Case& c, std::size_t i);
std::size_t ring_prev(const Case& c, std::size_t i);
/// Ring k of a multipolygon as a point-in-polygon case with the same query.
Case ring_case(const Case& c, std::size_t k);

/// Why faces do not make a closed mesh over `vertices` vertices: an index
/// out of range, a face with a repeated vertex, an edge used more often one
/// way than the other; "" when they do.
std::string mesh_defect(const std::vector<Face>& faces, std::size_t vertices);

/// True for a fan or mesh case.
inline bool is_cells_case(const Case& c) { return !c.cells.empty(); }
/// Cell k of a cells case, with the shared query or ray.
Case cell_case(const Case& c, std::size_t k);

/// Every coordinate of the case, in a fixed order: the polygon (every cell's,
/// in order), then the query point or the ray's origin and direction (not an
/// affine transform).
std::vector<double> case_coordinates(const Case& c);
/// The same appended to *out (which keeps its storage: hot paths reuse one).
void append_coordinates(const Case& c, std::vector<double>& out);

/// Significant bits of a double's mantissa (0 for zero, 1 for powers of two).
int significant_bits(double d);

/// The vertices of a case's polygon, or of every cell of a cells case.
std::size_t vertex_count(const Case& c);

/// How big a case is to a reader: the one measure behind a bucket's
/// smallest example, the size a witness is printed with, and the
/// minimizer's "simpler".
struct CaseMeasure {
  std::size_t vertices = 0;  ///< vertex_count
  long bits = 0;             ///< significant bits, summed over case_coordinates
  int max_bits = 0;          ///< the most of any of them
  long transform_bits = 0;   ///< summed over an affine transform's entries (a transform kind's)
  int transform_max_bits = 0;
  long total_exponent = 0;  ///< |binary exponent|, summed over every nonzero coordinate and entry
  /// A bucket's smallest example: fewest vertices, then fewest bits.
  std::pair<std::size_t, long> weight() const { return {vertices, bits}; }
};
CaseMeasure measure_case(const Case& c);

/// Bitwise equality (distinguishes -0.0 from +0.0), used by round-trip checks.
bool bitwise_equal(const Case& a, const Case& b);

}  // namespace polyaudit
