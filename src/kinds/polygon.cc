// The polygon module. Point in one ring (point-in-polygon, -convex-polygon, -triangle): polygon2 and query2, answered
// by a side.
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

const KindModule& polygon_module() {
  static const KindModule m{
      .name = "polygon",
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
      .call_builtin = &builtin_calls::polygon,
      .cgal_truth = &cgal_oracle::polygon,
      .gmp_truth = &gmp_oracle::polygon,
      .quick_truth = &lazy_oracle::polygon,
      .truth_location = &answer_truths::side_location,
      .truth_json = &answer_truths::side_json,
      .truth_difference = &answer_truths::side_difference,
      .generate = &kind_generators::planar,
      .generate_uniform = &kind_generators::uniform_planar,
      .generate_cells = &kind_generators::planar_cells,
      .trivial_case = &trivial::polygon,
      .describe_trivial = &trivial::describe_polygon,
      .decode_bytes = &kind_bytes::decode_polygon2,
      .encode_bytes = &kind_bytes::encode_polygon2,
      .call_double = &kind_calls::polygon_double,
      .call_float = &kind_calls::polygon_float,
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
      .rewrite = &kind_rewrites::polygon2,
      .near_boundary = &kind_buckets::planar_near_boundary,
      .near_location = &kind_buckets::near_planar_query,
      .traits = &kind_buckets::planar,
      .in_domain = &kind_domains::planar,
      .cells_premise = &kind_cells::surface,
      .coordinate_slots = &kind_passes::planar_slots,
      .erase_vertices = &kind_passes::erase_polygon2,
      .answer_json = &kind_reports::side_answer_json,
      .answer_text = &kind_reports::side_answer_text,
      .draw = &kind_reports::plane,
      .plane_view = &kind_reports::planar_view,
      .move_focus = &kind_reports::planar_moved,
      .map_case = &kind_reports::planar_map_case,
      .map_step = &kind_reports::planar_map_step,
  };
  return m;
}

}  // namespace polyaudit
