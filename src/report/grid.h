#pragma once
// Danger maps: a 2D grid of doubles around a degenerate configuration,
// each cell coloured by the floating-point answer against the exact one.
#include <array>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "impl/registry.h"
#include "oracle/truth.h"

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

/// The exact truths of maps' grid points, kept from one implementation's map
/// to the next: every implementation of a kind is mapped on the same points
/// (in its lane's ulps), so one truth per point serves them all.
class MapTruths {
 public:
  /// The truths of `cases`, the grid of (kind, near_vertex, float steps).
  const std::vector<Truth>& of(const std::vector<Case>& cases, bool near_vertex, bool float_steps);

 private:
  std::map<std::tuple<Kind, bool, bool, std::size_t>, std::vector<Truth>> truths_;
};

/// An implementation's map: the query (point kinds, barycentric) or the ray's
/// origin (ray kinds) stepped by ulps around a point exactly on an edge or
/// exactly on a vertex of a fixed configuration (in float ulps for the float
/// lane). A plugin is asked the whole grid in batches. `truths`, if given,
/// keeps the exact truths for the next map of the same grid.
DangerMap implementation_map(const Impl& impl, bool near_vertex, int size, MapTruths* truths = nullptr);

/// Writes the map as an 8-bit RGB PNG, 2 pixels per cell.
bool write_map_png(const DangerMap& m, const std::string& path, std::string* err);
/// The map as SVG (runs of equal cells merged), with the title and counts.
std::string map_svg(const DangerMap& m);
/// "correct=… false-zero=… wrong-side=… false-nonzero=…"
std::string map_counts(const DangerMap& m);

}  // namespace polyaudit
