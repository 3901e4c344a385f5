// The affine module. A 3D triangle under an affine map (affine-barycentric): polygon3, query3 and transform, answered
// by lambda.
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

const KindModule& affine_module() {
  static const KindModule m{
      .name = "affine",
      .polygon_field = &case_layouts::one_ring_field,
      .write_polygon = &case_layouts::write_polygon3,
      .read_polygon = &case_layouts::read_polygon3,
      .write_query = &case_layouts::write_affine,
      .read_query = &case_layouts::read_affine,
      .query_fields = &case_layouts::kAffineFields,
      .coordinates = &case_layouts::coordinates_affine,
      .vertices = &case_layouts::vertices3,
      .same_inputs = &case_layouts::same_affine,
      .defect = nullptr,
      .call_builtin = &builtin_calls::affine,
      .cgal_truth = &cgal_oracle::affine,
      .gmp_truth = &gmp_oracle::affine,
      .quick_truth = &lazy_oracle::affine,
      .truth_location = &answer_truths::lambda_location,
      .truth_json = &answer_truths::affine_json,
      .truth_difference = &answer_truths::lambda_difference,
      .generate = &kind_generators::affine,
      .generate_uniform = &kind_generators::uniform_affine,
      .generate_cells = nullptr,
      .trivial_case = &trivial::affine,
      .describe_trivial = &trivial::describe_affine,
      .decode_bytes = &kind_bytes::decode_affine,
      .encode_bytes = &kind_bytes::encode_affine,
      .call_double = &kind_calls::barycentric_double,
      .call_float = &kind_calls::barycentric_float,
      .answer_of_reply = &kind_calls::lambda_answer,
      .out_of_range = &kind_calls::lambda_out_of_range,
      .wrong_on_trivial = &kind_calls::lambda_wrong_on_trivial,
      .compare = &kind_comparisons::affine_lambda,
      .compare_quick = &kind_comparisons::affine_lambda_quick,
      .answer_side = &kind_comparisons::lambda_answer_side,
      .truth_side = &kind_comparisons::side_truth_side,
      .answer_name = &kind_comparisons::lambda_answer_name,
      .accepts_any_answer = &kind_comparisons::side_accepts_any,
      .same_answer = &kind_comparisons::same_side,
      .rewrite = nullptr,
      .near_boundary = nullptr,
      .near_location = &kind_buckets::near_spatial_query,
      .traits = &kind_buckets::none,
      .in_domain = &kind_domains::spatial,
      .cells_premise = nullptr,
      .coordinate_slots = &kind_passes::affine_slots,
      .erase_vertices = &kind_passes::erase_polygon3,
      .answer_json = &kind_reports::lambda_answer_json,
      .answer_text = &kind_reports::lambda_answer_text,
      .draw = &kind_reports::affine,
      .plane_view = nullptr,  // drawn whole: no plane view
      .move_focus = nullptr,
      .map_case = &kind_reports::affine_map_case,
      .map_step = &kind_reports::affine_map_step,
  };
  return m;
}

}  // namespace polyaudit
