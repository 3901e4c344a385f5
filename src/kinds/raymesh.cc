// The ray-mesh module. The nearest hit of a ray on a triangle mesh, open or closed (ray-mesh): polygon3 (the
// vertices), faces and ray, answered by a hit, its t and its face, within the implementation's t range.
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

const KindModule& raymesh_module() {
  static const KindModule m{
      .name = "raymesh",
      .polygon_field = &case_layouts::mesh_field,
      .write_polygon = &case_layouts::write_mesh,
      .read_polygon = &case_layouts::read_triangles,
      .write_query = &case_layouts::write_mesh_ray,
      .read_query = &case_layouts::read_mesh_ray,
      .query_fields = &case_layouts::kRayFields,
      .coordinates = &case_layouts::coordinates_ray,
      .vertices = &case_layouts::vertices3,
      .same_inputs = &case_layouts::same_ray_mesh,
      .defect = nullptr,
      .call_builtin = &builtin_calls::ray_mesh,
      .cgal_truth = &cgal_oracle::ray_mesh,
      .gmp_truth = &gmp_oracle::ray_mesh,
      .quick_truth = &lazy_oracle::ray_mesh,
      .truth_location = &answer_truths::mesh_hit_location,
      .truth_json = &answer_truths::mesh_hit_json,
      .truth_difference = &answer_truths::mesh_hit_difference,
      .generate = &kind_generators::ray_mesh,
      .generate_uniform = &kind_generators::uniform_ray_mesh,
      .generate_cells = nullptr,
      .trivial_case = &trivial::ray_mesh,
      .describe_trivial = &trivial::describe_ray_mesh,
      .decode_bytes = &kind_bytes::decode_triangles,
      .encode_bytes = &kind_bytes::encode_triangles,
      .call_double = &kind_calls::ray_mesh_double,
      .call_float = &kind_calls::ray_mesh_float,
      .answer_of_reply = &kind_calls::mesh_hit_answer,
      .out_of_range = &kind_calls::hit_out_of_range,
      .wrong_on_trivial = &kind_calls::mesh_hit_wrong_on_trivial,
      .compare = &kind_comparisons::mesh_hit,
      .compare_quick = &kind_comparisons::mesh_hit_quick,
      .answer_side = &kind_comparisons::hit_answer_side,
      .truth_side = &kind_comparisons::mesh_hit_truth_side,
      .answer_name = &kind_comparisons::hit_answer_name,
      .accepts_any_answer = &kind_comparisons::side_accepts_any,
      .same_answer = &kind_comparisons::same_hit,
      .rewrite = &kind_rewrites::ray_mesh,
      .near_boundary = nullptr,
      .near_location = &kind_buckets::near_mesh_hit,
      .traits = &kind_buckets::none,
      .in_domain = &kind_domains::mesh,
      .cells_premise = nullptr,
      .coordinate_slots = &kind_passes::ray_slots,
      .erase_vertices = &kind_passes::erase_faces,
      .answer_json = &kind_reports::mesh_hit_answer_json,
      .answer_text = &kind_reports::mesh_hit_answer_text,
      .draw = &kind_reports::plane,
      .plane_view = &kind_reports::ray_mesh_view,
      .move_focus = &kind_reports::ray_moved,
      .map_case = &kind_reports::ray_mesh_map_case,
      .map_step = &kind_reports::ray_map_step,
  };
  return m;
}

}  // namespace polyaudit
