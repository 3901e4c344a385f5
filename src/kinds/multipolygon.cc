// The multipolygon module. Point in several rings (point-in-multipolygon): polygon2 with ring_start, query2, answered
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

const KindModule& multipolygon_module() {
  static const KindModule m{
      .name = "multipolygon",
      .polygon_field = &case_layouts::rings_field,
      .write_polygon = &case_layouts::write_rings,
      .read_polygon = &case_layouts::read_rings,
      .write_query = &case_layouts::write_point2,
      .read_query = &case_layouts::read_point2,
      .query_fields = &case_layouts::kPoint2Fields,
      .coordinates = &case_layouts::coordinates_point2,
      .vertices = &case_layouts::vertices2,
      .same_inputs = &case_layouts::same_point2,
      .defect = nullptr,
      .call_builtin = &builtin_calls::multipolygon,
      .cgal_truth = &cgal_oracle::multipolygon,
      .gmp_truth = &gmp_oracle::multipolygon,
      .quick_truth = &lazy_oracle::polygon,
      .truth_location = &answer_truths::side_location,
      .truth_json = &answer_truths::side_json,
      .truth_difference = &answer_truths::side_difference,
      .generate = &kind_generators::multipolygon,
      .generate_uniform = &kind_generators::uniform_rings,
      .generate_cells = &kind_generators::planar_cells,
      .trivial_case = &trivial::multipolygon,
      .describe_trivial = &trivial::describe_multipolygon,
      .decode_bytes = &kind_bytes::decode_rings,
      .encode_bytes = &kind_bytes::encode_rings,
      .call_double = &kind_calls::multipolygon_double,
      .call_float = &kind_calls::multipolygon_float,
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
      .rewrite = &kind_rewrites::rings,
      .near_boundary = &kind_buckets::planar_near_boundary,
      .near_location = &kind_buckets::near_planar_query,
      .traits = &kind_buckets::planar,
      .in_domain = &kind_domains::rings,
      .cells_premise = &kind_cells::surface,
      .coordinate_slots = &kind_passes::planar_slots,
      .erase_vertices = &kind_passes::erase_in_ring,
      .answer_json = &kind_reports::side_answer_json,
      .answer_text = &kind_reports::side_answer_text,
      .draw = &kind_reports::plane,
      .plane_view = &kind_reports::planar_view,
      .move_focus = &kind_reports::planar_moved,
      .map_case = &kind_reports::rings_map_case,
      .map_step = &kind_reports::planar_map_step,
  };
  return m;
}

}  // namespace polyaudit
