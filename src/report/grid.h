#pragma once
// Danger maps: a 2D grid of doubles around a degenerate configuration,
// each cell coloured by the floating-point answer against the exact one.
#include <array>
#include <string>
#include <vector>

#include "impl/registry.h"

namespace polyaudit {

/// What one grid point shows.
enum class Cell {
  correct_positive,  ///< right, and exactly inside / positive
  correct_negative,  ///< right, and exactly outside / negative
  correct_zero,      ///< right, and exactly on the boundary / zero
  false_zero,        ///< exactly nonzero (strict), answered zero (boundary)
  wrong_side,        ///< exactly one side, answered the other
  false_nonzero,     ///< exactly zero (boundary), answered a side the policy does not allow
};
inline constexpr int kCellKinds = 6;

struct DangerMap {
  std::string title;
  int size = 256;
  std::vector<Cell> cells;  ///< row-major, row 0 at the bottom (j = 0)
  std::array<long, kCellKinds> counts{};
};

/// The classroom configurations of Kettner, Mehlhorn, Pion, Schirra and Yap
/// (1, 2 or 3): orientation (qx-px)(ry-py) - (qy-py)(rx-px) in double, with p
/// stepped by i, j ulps of its coordinates, against the exact sign.
DangerMap orientation_map(int config, int size);

/// An implementation's map: the query (point kinds, barycentric) or the ray's
/// origin (ray kinds) stepped by ulps around a point exactly on an edge or
/// exactly on a vertex of a fixed configuration (in float ulps for the float lane).
DangerMap implementation_map(const Impl& impl, bool near_vertex, int size);

/// Writes the map as an 8-bit RGB PNG, 2 pixels per cell.
bool write_map_png(const DangerMap& m, const std::string& path, std::string* err);
/// The map as SVG (runs of equal cells merged), with the title and counts.
std::string map_svg(const DangerMap& m);
/// "correct=… false-zero=… wrong-side=… false-nonzero=…"
std::string map_counts(const DangerMap& m);

}  // namespace polyaudit
