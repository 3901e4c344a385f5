// The barycentric module. A 2D triangle's barycentric coordinates (barycentric): polygon2 and query2, answered by
// lambda.
#include "cases/case_layouts.h"
#include "generate/kind_generators.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "plugin_host/kind_calls.h"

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
      .cgal_truth = &cgal_oracle::barycentric,
      .gmp_truth = &gmp_oracle::barycentric,
      .quick_truth = &lazy_oracle::barycentric,
      .generate = &kind_generators::planar,
      .trivial_case = &trivial::polygon,
      .describe_trivial = &trivial::describe_polygon,
      .call_double = &kind_calls::barycentric_double,
      .call_float = &kind_calls::barycentric_float,
      .answer_of_reply = &kind_calls::lambda_answer,
      .out_of_range = &kind_calls::lambda_out_of_range,
      .wrong_on_trivial = &kind_calls::lambda_wrong_on_trivial,
  };
  return m;
}

}  // namespace polyaudit
