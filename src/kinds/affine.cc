// The affine module. A 3D triangle under an affine map (affine-barycentric): polygon3, query3 and transform, answered
// by lambda.
#include "generate/kind_generators.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "plugin_host/kind_calls.h"

namespace polyaudit {

const KindModule& affine_module() {
  static const KindModule m{
      .name = "affine",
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
