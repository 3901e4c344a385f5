// The affine module. A 3D triangle under an affine map (affine-barycentric): polygon3, query3 and transform, answered
// by lambda.
#include "cases/case_layouts.h"
#include "generate/kind_generators.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "plugin_host/kind_calls.h"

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
      .cgal_truth = &cgal_oracle::affine,
      .gmp_truth = &gmp_oracle::affine,
      .quick_truth = &lazy_oracle::affine,
      .generate = &kind_generators::affine,
      .trivial_case = &trivial::affine,
      .describe_trivial = &trivial::describe_affine,
      .call_double = &kind_calls::barycentric_double,
      .call_float = &kind_calls::barycentric_float,
      .answer_of_reply = &kind_calls::lambda_answer,
      .out_of_range = &kind_calls::lambda_out_of_range,
      .wrong_on_trivial = &kind_calls::lambda_wrong_on_trivial,
  };
  return m;
}

}  // namespace polyaudit
