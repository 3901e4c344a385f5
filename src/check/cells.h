#pragma once
// The checks that need several answers, on a cells case (Case::cells): a
// partition of the plane around a shared point, and the watertightness of a
// fan or mesh under a ray. They hold for every implementation whose kind has
// cells (built-in or plugin), each under its own policy and t range.
#include <vector>

#include "check/compare.h"

namespace polyaudit {

/// Whether a cells case's premise holds, by the exact truths of its cells.
enum class Premise { holds, fails, oracles_disagree };

/// What the cells' exact truths say together.
struct CellsTruth {
  std::vector<Truth> cells;  ///< each cell's truth (the primary oracle's)
  Premise premise = Premise::fails;
  /// The point (or the ray's hit) is on the boundary of two or more cells and
  /// inside the union; false: it is in exactly one cell's interior.
  bool shared = false;
};

/// The premise:
///  - every cell's truth is defined (a ray crosses every cell's plane, all
///    the same way); planar cells have simple rings;
///  - the cells are consistently oriented pieces of one surface: every cell
///    has a seam with another, each seam's edge given once each way, no edge
///    twice the same way;
///  - the point is in the interior of exactly one cell, or shared: on the
///    boundary of >= 2 cells and in no cell's interior, on no edge that only
///    one cell has, each sharing cell with one corner there, and the corners
///    turning around it exactly once (seen along the ray, in 3D).
/// Which truths of the cells the premise is decided on.
enum class CellsOracles {
  lazy,     ///< the lazy truth's exact locations (no rationals, no classes) where they decide; the
            ///< primary's for a ray case's first cell (its t) and its cells on their boundary (the hit point)
  primary,  ///< the primary oracle's full truths
  both,     ///< the primary's, each also agreeing with the GMP oracle's
};
CellsTruth cells_truth(const Case& c, CellsOracles oracles);

/// True when an answer claims the point for its cell: inside or boundary, or a hit.
bool claims(Kind kind, const ImplAnswer& a);

/// The class a cells check reports for a kind: partition (point kinds) or
/// watertight (ray kinds); 0 for kinds without cells.
Mismatches cells_class(Kind k);

/// What one implementation answered on a cells case, and whether that breaks
/// what its policy promises:
///  - a point in one cell's interior: exactly one cell claims it (any policy);
///  - a shared point: half-open, exactly one cell; closed, at least one;
///    open, none; reports-boundary, every cell sharing it says "boundary" and
///    no other claims it; any, no promise;
///  - a ray through a shared edge or vertex, with its exact t in the
///    implementation's range: half-open, exactly one hit; closed,
///    reports-boundary and any, at least one; open, no promise.
struct CellsVerdict {
  std::vector<ImplAnswer> answers;  ///< each cell's answer
  int claims = 0;                   ///< cells answering inside, boundary, hit
  bool judged = false;              ///< the policy promises something here, and every cell answered
  bool unanswered = false;          ///< a cell crashed, timed out or refused: nothing is judged
  Mismatches mismatch = 0;          ///< cells_class(kind) or 0
};

/// Asks impl every cell (each must be in its contract: see domain.h).
CellsVerdict check_cells(const Impl& impl, const Case& c, const CellsTruth& truth, Scratch& s);

}  // namespace polyaudit
