#pragma once
// Degeneracy-targeted case generators. A case is a pure function of
// (kind, seed, index, options): the same bits on every machine.
#include <cstdint>

#include "polyaudit/cases/case.h"
#include "polyaudit/generate/case_class.h"

namespace polyaudit {

struct GenOptions {
  /// Every coordinate a float, ulp nudges in float ulps, magnitudes in float
  /// range: the inputs of the float lanes, which then lose nothing on entry.
  bool float_inputs = false;
  /// The baseline: uniform random inputs on a fine grid, no targeted degeneracy.
  bool uniform = false;
};

/// A generated case with the classes it was built for.
struct Generated {
  Case value;
  CaseClasses classes = 0;
};

class Rng;
/// One case of the uniform baseline (used by generate when opt.uniform).
Generated generate_uniform(Kind kind, Rng& rng, bool float_inputs);

/// Case `index` of the campaign `seed` for `kind`.
Generated generate(Kind kind, std::uint64_t seed, std::uint64_t index, const GenOptions& opt = {});

}  // namespace polyaudit

namespace polyaudit {

/// Cells sharing one exact point: a fan of triangles around a centre vertex,
/// covering a full turn, with the query at the centre or on a spoke. Every
/// neighbourhood of the query is covered, so exactly one cell owns it under
/// a half-open rule, and a ray through it must hit some triangle.
struct Fan {
  std::vector<Polygon2> cells2;  ///< the fan in the plane (point kinds)
  std::vector<Polygon3> cells3;  ///< the same fan embedded in 3D (ray kinds)
  Point2 query;                  ///< on the shared vertex or a shared edge
  Ray3 ray;                      ///< through the embedded query, not parallel
  bool at_vertex = false;        ///< query on the centre vertex (else on a spoke)
  bool transformed = false;      ///< a mesh corner under a rounded affine transform
};

/// Fan `index` of campaign `seed`; float_inputs keeps every value a float.
Fan generate_fan(std::uint64_t seed, std::uint64_t index, bool float_inputs);

/// A corner of a small closed mesh (tetrahedron, octahedron, triangulated
/// cube, subdivided sphere, each under an exact integer map): the faces around one vertex, or
/// the two faces of one edge, with a ray that enters the solid exactly
/// through that vertex or a dyadic point of that edge. Only cells3 and ray
/// are set: a watertight test must hit at least one of the faces. Half of
/// them are transformed by a non-singular transform family, rounded in
/// double, with the ray through the point computed exactly on the rounded mesh.
Fan generate_mesh_corner(std::uint64_t seed, std::uint64_t index, bool float_inputs);

}  // namespace polyaudit
