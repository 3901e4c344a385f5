// The polyhedron module. Point in a closed triangle mesh (point-in-polyhedron): polygon3 (the vertices), faces and
// query3, answered by a side.
#include "cases/case_layouts.h"
#include "check/kind_comparisons.h"
#include "generate/kind_generators.h"
#include "impl/builtin_calls.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "minimize/kind_passes.h"
#include "oracle/kind_truths.h"
#include "plugin_host/kind_calls.h"
#include "report/kind_reports.h"

namespace polyaudit {

const KindModule& polyhedron_module() {
  static const KindModule m{
      .name = "polyhedron",
      .polygon_field = &case_layouts::mesh_field,
      .write_polygon = &case_layouts::write_mesh,
      .read_polygon = &case_layouts::read_mesh,
      .write_query = &case_layouts::write_point3,
      .read_query = &case_layouts::read_point3,
      .query_fields = &case_layouts::kPoint3Fields,
      .coordinates = &case_layouts::coordinates_affine,
      .vertices = &case_layouts::vertices3,
      .same_inputs = &case_layouts::same_mesh,
      .defect = nullptr,
      .call_builtin = &builtin_calls::polyhedron,
      .cgal_truth = &cgal_oracle::polyhedron,
      .gmp_truth = &gmp_oracle::polyhedron,
      .quick_truth = &lazy_oracle::polyhedron,
      .truth_location = &answer_truths::side_location,
      .truth_json = &answer_truths::side_json,
      .truth_difference = &answer_truths::side_difference,
      .generate = &kind_generators::polyhedron,
      .generate_uniform = &kind_generators::uniform_polyhedron,
      .generate_cells = &kind_generators::mesh_cells,
      .trivial_case = &trivial::polyhedron,
      .describe_trivial = &trivial::describe_polyhedron,
      .decode_bytes = &kind_bytes::decode_mesh,
      .encode_bytes = &kind_bytes::encode_mesh,
      .call_double = &kind_calls::polyhedron_double,
      .call_float = &kind_calls::polyhedron_float,
      .answer_of_reply = &kind_calls::side_answer,
      .out_of_range = &kind_calls::side_out_of_range,
      .wrong_on_trivial = &kind_calls::side_wrong_on_trivial,
      .compare = &kind_comparisons::side,
      .compare_quick = &kind_comparisons::side_quick,
      .answer_side = &kind_comparisons::side_answer_side,
      .truth_side = &kind_comparisons::side_truth_side,
      .answer_name = &kind_comparisons::side_answer_name,
      .accepts_any_answer = &kind_comparisons::side_accepts_any,
      .same_answer = &kind_comparisons::same_side,
      .rewrite = &kind_rewrites::mesh,
      .near_boundary = nullptr,
      .near_location = &kind_buckets::near_mesh_query,
      .traits = &kind_buckets::mesh,
      .in_domain = &kind_domains::mesh,
      .cells_premise = &kind_cells::solids,
      .coordinate_slots = &kind_passes::mesh_slots,
      .erase_vertices = &kind_passes::collapse_mesh_vertices,
      .answer_json = &kind_reports::side_answer_json,
      .answer_text = &kind_reports::side_answer_text,
      .draw = &kind_reports::plane,
      .plane_view = &kind_reports::mesh_view,
      .move_focus = &kind_reports::mesh_moved,
      .map_case = &kind_reports::mesh_map_case,
      .map_step = &kind_reports::mesh_map_step,
  };
  return m;
}

}  // namespace polyaudit
