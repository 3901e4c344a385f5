// The multipolygon module. Point in several rings (point-in-multipolygon): polygon2 with ring_start, query2, answered
// by a side.
#include "generate/kind_generators.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "plugin_host/kind_calls.h"

namespace polyaudit {

const KindModule& multipolygon_module() {
  static const KindModule m{
      .name = "multipolygon",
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
