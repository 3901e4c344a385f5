// The ray module. A ray against a planar polygon in 3D (ray-triangle, ray-polygon): polygon3 and ray, answered by a hit
// and t.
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

const KindModule& ray_module() {
  static const KindModule m{
      .name = "ray",
      .polygon_field = &case_layouts::one_ring_field,
      .write_polygon = &case_layouts::write_polygon3,
      .read_polygon = &case_layouts::read_polygon3,
      .write_query = &case_layouts::write_ray,
      .read_query = &case_layouts::read_ray,
      .query_fields = &case_layouts::kRayFields,
      .coordinates = &case_layouts::coordinates_ray,
      .vertices = &case_layouts::vertices3,
      .same_inputs = &case_layouts::same_ray,
      .defect = nullptr,
      .call_builtin = &builtin_calls::ray,
      .cgal_truth = &cgal_oracle::ray,
      .gmp_truth = &gmp_oracle::ray,
      .quick_truth = &lazy_oracle::ray,
      .truth_location = &answer_truths::hit_location,
      .truth_json = &answer_truths::hit_json,
      .truth_difference = &answer_truths::hit_difference,
      .generate = &kind_generators::ray,
      .generate_uniform = &kind_generators::uniform_ray,
      .generate_cells = &kind_generators::ray_cells,
      .trivial_case = &trivial::ray,
      .describe_trivial = &trivial::describe_ray,
      .decode_bytes = &kind_bytes::decode_ray,
      .encode_bytes = &kind_bytes::encode_ray,
      .call_double = &kind_calls::ray_double,
      .call_float = &kind_calls::ray_float,
      .answer_of_reply = &kind_calls::hit_answer,
      .out_of_range = &kind_calls::hit_out_of_range,
      .wrong_on_trivial = &kind_calls::hit_wrong_on_trivial,
      .compare = &kind_comparisons::hit,
      .compare_quick = &kind_comparisons::hit_quick,
      .answer_side = &kind_comparisons::hit_answer_side,
      .truth_side = &kind_comparisons::hit_truth_side,
      .answer_name = &kind_comparisons::hit_answer_name,
      .accepts_any_answer = &kind_comparisons::hit_accepts_any,
      .same_answer = &kind_comparisons::same_hit,
      .rewrite = &kind_rewrites::ray,
      .near_boundary = &kind_buckets::ray_near_boundary,
      .near_location = &kind_buckets::near_hit_point,
      .traits = &kind_buckets::ray,
      .in_domain = &kind_domains::spatial,
      .cells_premise = &kind_cells::surface,
      .coordinate_slots = &kind_passes::ray_slots,
      .erase_vertices = &kind_passes::erase_polygon3,
      .answer_json = &kind_reports::hit_answer_json,
      .answer_text = &kind_reports::hit_answer_text,
      .draw = &kind_reports::plane,
      .plane_view = &kind_reports::ray_view,
      .move_focus = &kind_reports::ray_moved,
      .map_case = &kind_reports::ray_map_case,
      .map_step = &kind_reports::ray_map_step,
  };
  return m;
}

}  // namespace polyaudit
