#pragma once
// Degeneracy-targeted case generators. A case is a pure function of
// (kind, seed, index, options): the same bits on every machine.
#include <cstdint>

#include "cases/case.h"
#include "generate/case_class.h"

namespace polyaudit {

/// The version of the generators' output: a change to what (seed, index)
/// gives bumps it, so that a checkpoint of older cases is not resumed.
inline constexpr int kGeneratorVersion = 4;

/// The number of a kind's case stream, fixed by the kind's name for good:
/// adding or reordering kinds changes no case, so replay tokens and pinned
/// seeds last. The kinds that existed when it was frozen keep the number
/// their enum ordinal gave them; a new kind's is a hash of its name.
std::uint64_t kind_stream(Kind kind);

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
/// One case of the uniform baseline (used by generate when opt.uniform), into
/// *out, whose fields generate() has reset.
void generate_uniform(Kind kind, Rng& rng, bool float_inputs, Generated& out);

/// Case `index` of the campaign `seed` for `kind`.
Generated generate(Kind kind, std::uint64_t seed, std::uint64_t index, const GenOptions& opt = {});
/// The same case into *out, reusing its storage (the campaign's hot loop).
void generate(Kind kind, std::uint64_t seed, std::uint64_t index, const GenOptions& opt, Generated* out);

}  // namespace polyaudit

namespace polyaudit {

/// A generated cells case (Case::cells) and how it was built.
struct GeneratedCells {
  Case value;
  CaseClasses classes = 0;   ///< where the point is: exact_vertex, exact_edge, near_hit, ray_vertex, ray_edge
  bool transformed = false;  ///< a mesh corner under a rounded affine transform
};

/// Cells case `index` of campaign `seed` for a kind with has_cells_checks:
///  - point kinds: planar subdivisions the kind can be asked about (fans of
///    triangles, parallelograms or arrowheads around a vertex; sheared
///    grids of quads and triangles; convex polygons split by straight or
///    bent chords), every shared edge given once in each cell, with the
///    query on a shared vertex or a dyadic point of a shared edge (inside
///    the union), or a few ulps off it;
///  - ray kinds: the same embedded in 3D with a ray through the shared
///    point, or the faces around a vertex or edge of a closed mesh
///    (triangle meshes; for ray-polygon also a cube of quads and pentagonal
///    and hexagonal prisms) with a ray entering the solid exactly there.
///    Half of the triangle corners are transformed by a non-singular family,
///    rounded in double, with the ray through the point computed exactly.
GeneratedCells generate_cells(Kind kind, std::uint64_t seed, std::uint64_t index, bool float_inputs);

}  // namespace polyaudit
