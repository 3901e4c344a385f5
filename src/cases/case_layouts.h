#pragma once
// Each layout's case fields in JSON, as its kind module (kinds/kind_module.h)
// takes them: the polygon (its vertices, or its rings) and the query (a
// point, a ray, or a point and an affine map). case_json.cc writes and
// reads the rest (the kind, a note, a cells case's cells) through them.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/case.h"
#include "cases/case_reader.h"

namespace polyaudit::case_layouts {

/// The polygon's field: "triangle" or "polygon" by the kind's layout; "rings".
std::string_view one_ring_field(Kind kind);
std::string_view rings_field(Kind kind);
std::string_view mesh_field(Kind kind);  ///< "mesh"

/// The polygon as written: its vertices, 2D or 3D; a multipolygon's rings.
nlohmann::json write_polygon2(const Case& c);
nlohmann::json write_polygon3(const Case& c);
nlohmann::json write_rings(const Case& c);
nlohmann::json write_mesh(const Case& c);  ///< {"vertices": [[x, y, z], ...], "faces": [[i, j, k], ...]}

/// The polygon at j (the value of `field`) into c (c->kind set).
bool read_polygon2(const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* c);
bool read_polygon3(const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* c);
bool read_rings(const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* c);
/// A mesh must be closed: every edge used as often in each direction.
bool read_mesh(const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* c);

/// The query's fields, written into j; read from the case object j.
void write_point2(const Case& c, nlohmann::json& j);  ///< "query": [x, y]
void write_ray(const Case& c, nlohmann::json& j);     ///< "ray": {"origin", "direction"}
void write_affine(const Case& c, nlohmann::json& j);  ///< "query": [x, y, z], "transform": [A | d]
void write_point3(const Case& c, nlohmann::json& j);  ///< "query": [x, y, z]
/// ray-mesh: "ray" as write_ray, with "spawn_face" in a spawn case.
void write_mesh_ray(const Case& c, nlohmann::json& j);
bool read_point2(const CaseReader& r, const nlohmann::json& j, Case* c);
bool read_ray(const CaseReader& r, const nlohmann::json& j, Case* c);
bool read_affine(const CaseReader& r, const nlohmann::json& j, Case* c);
bool read_point3(const CaseReader& r, const nlohmann::json& j, Case* c);
/// After the mesh's faces: a spawn_face must name one of them.
bool read_mesh_ray(const CaseReader& r, const nlohmann::json& j, Case* c);

/// Every coordinate of the polygon, then of the query (a point, or a ray's
/// origin and direction; not an affine transform), appended to v.
void coordinates_point2(const Case& c, std::vector<double>& v);
void coordinates_ray(const Case& c, std::vector<double>& v);
void coordinates_affine(const Case& c, std::vector<double>& v);  ///< polygon3 (a mesh's vertices), then query3
/// The polygon's vertices (of every ring).
std::size_t vertices2(const Case& c);
std::size_t vertices3(const Case& c);
/// Bitwise equality of the polygon and the query (and a transform), not of cells.
bool same_point2(const Case& a, const Case& b);
bool same_ray(const Case& a, const Case& b);
bool same_affine(const Case& a, const Case& b);
bool same_mesh(const Case& a, const Case& b);  ///< vertices, faces and query3

/// ray-box: the box {"min": [x, y, z], "max": [x, y, z]} (min <= max in
/// every axis; a cell of a cells case likewise); the ray with its t range,
/// "ray": {"origin", "direction", "t_range": [t_min, t_max]} ("inf" for no
/// end), and a cells case's "triangle"; the coordinates (the boxes, the
/// triangle, the ray, t_min and t_max); the two corners (and the triangle);
/// bitwise equality.
std::string_view box_field(Kind kind);
nlohmann::json write_box(const Case& c);
bool read_box(const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* c);
void write_box_ray(const Case& c, nlohmann::json& j);
bool read_box_ray(const CaseReader& r, const nlohmann::json& j, Case* c);
void coordinates_box(const Case& c, std::vector<double>& v);
std::size_t vertices_box(const Case& c);
bool same_box(const Box3& a, const Box3& b);
bool same_box_ray(const Case& a, const Case& b);
/// What the reader would refuse in a ray-box case (its boxes, direction, t range, values); "" if nothing.
std::string box_defect(const Case& c);
extern const std::vector<std::string> kBoxRayFields;

/// ray-mesh: the "mesh" {"vertices", "faces"} open or closed (any index
/// triples below the vertex count), and the ray as for the ray kinds.
bool read_triangles(const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* c);
bool same_ray_mesh(const Case& a, const Case& b);

/// Bitwise equality of two polygons (tells -0.0 from +0.0).
bool same_polygon(const Polygon2& a, const Polygon2& b);
bool same_polygon(const Polygon3& a, const Polygon3& b);

/// The names of the query's fields, for the check that a case has no others.
extern const std::vector<std::string> kPoint2Fields, kRayFields, kAffineFields, kPoint3Fields;

}  // namespace polyaudit::case_layouts
