#pragma once
// Each layout's part of the minimizer's passes (minimize.h), as its kind
// module (kinds/kind_module.h) takes it: where its coordinates are, and how
// to erase a run of vertices.
#include <cstddef>
#include <vector>

#include "cases/case.h"

namespace polyaudit {

/// Where a case's coordinates are: positions (translated and scaled
/// together), directions (scaled on their own) and transform entries.
struct CoordinateSlots {
  std::vector<double*> positions, directions, transform;
};

namespace kind_passes {
/// Appends the slots of the case's own polygon and query (not its cells').
void planar_slots(Case& c, CoordinateSlots& k);  ///< polygon2, query2
void ray_slots(Case& c, CoordinateSlots& k);     ///< polygon3, the ray's origin; its direction
void affine_slots(Case& c, CoordinateSlots& k);  ///< polygon3, query3; the transform
void mesh_slots(Case& c, CoordinateSlots& k);    ///< a mesh's vertices, query3
/// A box (a cells case's boxes), a cells case's triangle, the ray's origin;
/// its direction. The t range stays as found.
void box_slots(Case& c, CoordinateSlots& k);
/// Erases vertices [start, start + chunk); false when the layout cannot
/// (a multipolygon's run must lie in one ring and leave it 3 vertices).
bool erase_polygon2(Case& c, std::size_t start, std::size_t chunk);
bool erase_polygon3(Case& c, std::size_t start, std::size_t chunk);
bool erase_in_ring(Case& c, std::size_t start, std::size_t chunk);
/// A mesh: each vertex collapsed onto a neighbour, the faces that lose an
/// edge dropped (the mesh stays closed); false below 4 faces.
bool collapse_mesh_vertices(Case& c, std::size_t start, std::size_t chunk);
/// A mesh's faces [start, start + chunk) dropped, with the vertices only they used (one face always
/// stays, and a spawn case's spawn face: its index follows the renumbering).
bool erase_faces(Case& c, std::size_t start, std::size_t chunk);
/// A box has no vertices to erase: always false.
bool erase_nothing(Case& c, std::size_t start, std::size_t chunk);
}  // namespace kind_passes

}  // namespace polyaudit
