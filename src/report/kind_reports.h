#pragma once
// Each layout's part of the reports, as its kind module (kinds/kind_module.h)
// takes it: an answer in JSON; the picture (svg.h), whole, or for a polygon
// seen in 2D its view and the case with its focus moved by ulps (the
// inset's dots); and the danger map's case (grid.h) and its steps.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/case.h"
#include "oracle/truth.h"
#include "report/svg.h"

namespace polyaudit {

/// The case seen in 2D: the polygon, the point of interest, and where the
/// inset's grid of moved cases is centred.
struct PlaneView {
  Polygon2 poly;
  Point2 focus;
  Point2 grid_at;                       ///< the coordinates the inset moves by ulps
  int axis = 2;                         ///< a 3D polygon's dropped axis
  bool projected = false;               ///< poly is a 3D polygon dropped along axis
  bool ray_origins = false;             ///< the inset's dots are rays whose origins moved (no edges drawn)
  std::vector<std::size_t> ring_start;  ///< a multipolygon's rings (empty: one ring)
  std::vector<unsigned> labels;  ///< each point's vertex number (a mesh's faces repeat vertices); empty: its index

  /// The rings as [first, last) spans of poly.
  std::vector<std::pair<std::size_t, std::size_t>> rings() const;
};

namespace kind_reports {
/// The picture of a polygon seen in 2D (the module's plane_view and move_focus).
std::string plane(const Case& c, const SvgOptions& opt);
/// Before and after an affine map: the two triangles, the flipped point marked.
std::string affine(const Case& c, const SvgOptions& opt);

PlaneView planar_view(const Case& c, const Truth& t);  ///< a 2D polygon (its rings) and the query
PlaneView ray_view(const Case& c, const Truth& t);     ///< a 3D polygon projected, and the exact hit
/// A mesh seen along +x (along its face's normal axis for a query on a
/// face): the faces whose projection holds the query, each a ring.
PlaneView mesh_view(const Case& c, const Truth& t);
/// A box seen along the ray's dominant axis (a cells case: every nested
/// box and the triangle), the exact entry point, the dots moving the origin.
PlaneView box_view(const Case& c, const Truth& t);
/// A mesh seen along the ray's dominant axis: the faces the ray meets
/// (every face when it meets none; a spawn case's spawn face first), the exact nearest hit.
PlaneView ray_mesh_view(const Case& c, const Truth& t);
/// The case with its focus moved by (i, j) ulps: the query, or the ray's
/// origin in the plane's two axes.
Case planar_moved(const Case& c, const PlaneView& p, long i, long j, bool in_float);
Case ray_moved(const Case& c, const PlaneView& p, long i, long j, bool in_float);
Case mesh_moved(const Case& c, const PlaneView& p, long i, long j, bool in_float);  ///< the query, in the view's axes

/// An answer (never a non-answer) in a report's JSON: side; hit and t; lambda.
nlohmann::json side_answer_json(const ImplAnswer& a);
nlohmann::json hit_answer_json(const ImplAnswer& a);
nlohmann::json lambda_answer_json(const ImplAnswer& a);
nlohmann::json box_answer_json(const ImplAnswer& a);       ///< hit, t and t_exit
nlohmann::json mesh_hit_answer_json(const ImplAnswer& a);  ///< hit, t and face

/// An answer in words (eval's lines): "inside"; "hit t=0x1p+1 (2)"; "lambda=[...]".
std::string side_answer_text(const ImplAnswer& a);
std::string hit_answer_text(const ImplAnswer& a);
std::string lambda_answer_text(const ImplAnswer& a);
std::string box_answer_text(const ImplAnswer& a);       ///< "hit t=... .. t_exit"
std::string mesh_hit_answer_text(const ImplAnswer& a);  ///< "hit face 3 t=..."

/// The danger map's case (c.kind set): near an edge's midpoint, or near a
/// vertex; and it with the query (a ray: its origin) moved by (i, j) ulps.
void planar_map_case(bool near_vertex, Case& c);
void rings_map_case(bool near_vertex, Case& c);
void ray_map_case(bool near_vertex, Case& c);
void affine_map_case(bool near_vertex, Case& c);
void mesh_map_case(bool near_vertex, Case& c);      ///< a tetrahedron: at its vertex, or an edge's midpoint
void box_map_case(bool near_vertex, Case& c);       ///< the box [0, 4]^3, a ray at its corner or an edge's midpoint
void ray_mesh_map_case(bool near_vertex, Case& c);  ///< two triangles, a ray at their shared vertex or edge
Case planar_map_step(const Case& base, int i, int j, bool in_float);
Case ray_map_step(const Case& base, int i, int j, bool in_float);
Case affine_map_step(const Case& base, int i, int j, bool in_float);
Case mesh_map_step(const Case& base, int i, int j, bool in_float);  ///< the query moved in y and z
}  // namespace kind_reports

}  // namespace polyaudit
