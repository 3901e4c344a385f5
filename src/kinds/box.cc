// The box module. A ray against an axis-aligned box, the BVH node test (ray-box): box, ray and t_range (a cells case:
// nested boxes and the triangle they hold), answered by a hit and the entry and exit t.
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

const KindModule& box_module() {
  static const KindModule m{
      .name = "box",
      .polygon_field = &case_layouts::box_field,
      .write_polygon = &case_layouts::write_box,
      .read_polygon = &case_layouts::read_box,
      .write_query = &case_layouts::write_box_ray,
      .read_query = &case_layouts::read_box_ray,
      .query_fields = &case_layouts::kBoxRayFields,
      .coordinates = &case_layouts::coordinates_box,
      .vertices = &case_layouts::vertices_box,
      .same_inputs = &case_layouts::same_box_ray,
      .defect = &case_layouts::box_defect,
      .call_builtin = &builtin_calls::ray_box,
      .cgal_truth = &cgal_oracle::ray_box,
      .gmp_truth = &gmp_oracle::ray_box,
      .quick_truth = &lazy_oracle::ray_box,
      .truth_location = &answer_truths::box_location,
      .truth_json = &answer_truths::box_json,
      .truth_difference = &answer_truths::box_difference,
      .generate = &kind_generators::ray_box,
      .generate_uniform = &kind_generators::uniform_ray_box,
      .generate_cells = &kind_generators::box_cells,
      .trivial_case = &trivial::ray_box,
      .describe_trivial = &trivial::describe_ray_box,
      .decode_bytes = &kind_bytes::decode_box,
      .encode_bytes = &kind_bytes::encode_box,
      .call_double = &kind_calls::box_double,
      .call_float = &kind_calls::box_float,
      .answer_of_reply = &kind_calls::box_answer,
      .out_of_range = &kind_calls::hit_out_of_range,
      .wrong_on_trivial = &kind_calls::box_wrong_on_trivial,
      .compare = &kind_comparisons::box,
      .compare_quick = &kind_comparisons::box_quick,
      .answer_side = &kind_comparisons::hit_answer_side,
      .truth_side = &kind_comparisons::side_truth_side,
      .answer_name = &kind_comparisons::hit_answer_name,
      .accepts_any_answer = &kind_comparisons::side_accepts_any,
      .same_answer = &kind_comparisons::same_hit,
      .rewrite = &kind_rewrites::box,
      .near_boundary = nullptr,
      .near_location = &kind_buckets::near_box_entry,
      .traits = &kind_buckets::box,
      .in_domain = &kind_domains::box,
      .cells_premise = &kind_cells::boxes,
      .coordinate_slots = &kind_passes::box_slots,
      .erase_vertices = &kind_passes::erase_nothing,
      .answer_json = &kind_reports::box_answer_json,
      .answer_text = &kind_reports::box_answer_text,
      .draw = &kind_reports::plane,
      .plane_view = &kind_reports::box_view,
      .move_focus = &kind_reports::ray_moved,
      .map_case = &kind_reports::box_map_case,
      .map_step = &kind_reports::ray_map_step,
  };
  return m;
}

}  // namespace polyaudit
