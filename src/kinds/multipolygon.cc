// The multipolygon module. Point in several rings (point-in-multipolygon): polygon2 with ring_start, query2, answered
// by a side.
#include "cases/case_layouts.h"
#include "generate/kind_generators.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "plugin_host/kind_calls.h"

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
      .cgal_truth = &cgal_oracle::multipolygon,
      .gmp_truth = &gmp_oracle::multipolygon,
      .quick_truth = &lazy_oracle::polygon,
      .generate = &kind_generators::planar,
      .trivial_case = &trivial::multipolygon,
      .describe_trivial = &trivial::describe_multipolygon,
      .call_double = &kind_calls::multipolygon_double,
      .call_float = &kind_calls::multipolygon_float,
      .answer_of_reply = &kind_calls::side_answer,
      .out_of_range = &kind_calls::side_out_of_range,
      .wrong_on_trivial = &kind_calls::side_wrong_on_trivial,
  };
  return m;
}

}  // namespace polyaudit
