// The barycentric module. A 2D triangle's barycentric coordinates (barycentric): polygon2 and query2, answered by
// lambda.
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

const KindModule& barycentric_module() {
  static const KindModule m{
      .name = "barycentric",
      .polygon_field = &case_layouts::one_ring_field,
      .write_polygon = &case_layouts::write_polygon2,
      .read_polygon = &case_layouts::read_polygon2,
      .write_query = &case_layouts::write_point2,
      .read_query = &case_layouts::read_point2,
      .query_fields = &case_layouts::kPoint2Fields,
      .coordinates = &case_layouts::coordinates_point2,
      .vertices = &case_layouts::vertices2,
      .same_inputs = &case_layouts::same_point2,
      .defect = nullptr,
      .call_builtin = &builtin_calls::barycentric,
      .cgal_truth = &cgal_oracle::barycentric,
      .gmp_truth = &gmp_oracle::barycentric,
      .quick_truth = &lazy_oracle::barycentric,
      .truth_location = &answer_truths::lambda_location,
      .truth_json = &answer_truths::lambda_json,
      .truth_difference = &answer_truths::lambda_difference,
      .generate = &kind_generators::planar,
      .generate_uniform = &kind_generators::uniform_planar,
      .generate_cells = nullptr,
      .trivial_case = &trivial::polygon,
      .describe_trivial = &trivial::describe_polygon,
      .decode_bytes = &kind_bytes::decode_polygon2,
      .encode_bytes = &kind_bytes::encode_polygon2,
      .call_double = &kind_calls::barycentric_double,
      .call_float = &kind_calls::barycentric_float,
      .answer_of_reply = &kind_calls::lambda_answer,
      .out_of_range = &kind_calls::lambda_out_of_range,
      .wrong_on_trivial = &kind_calls::lambda_wrong_on_trivial,
      .compare = &kind_comparisons::lambda,
      .compare_quick = &kind_comparisons::lambda_quick,
      .answer_side = &kind_comparisons::lambda_answer_side,
      .truth_side = &kind_comparisons::side_truth_side,
      .answer_name = &kind_comparisons::lambda_answer_name,
      .accepts_any_answer = &kind_comparisons::side_accepts_any,
      .same_answer = &kind_comparisons::same_side,
      .rewrite = nullptr,
      .near_boundary = nullptr,
      .near_location = &kind_buckets::near_planar_query,
      .traits = &kind_buckets::planar,
      .in_domain = &kind_domains::planar,
      .cells_premise = nullptr,
      .coordinate_slots = &kind_passes::planar_slots,
      .erase_vertices = &kind_passes::erase_polygon2,
      .answer_json = &kind_reports::lambda_answer_json,
      .answer_text = &kind_reports::lambda_answer_text,
      .draw = &kind_reports::plane,
      .plane_view = &kind_reports::planar_view,
      .move_focus = &kind_reports::planar_moved,
      .map_case = &kind_reports::planar_map_case,
      .map_step = &kind_reports::planar_map_step,
  };
  return m;
}

}  // namespace polyaudit
