// The ray module. A ray against a planar polygon in 3D (ray-triangle, ray-polygon): polygon3 and ray, answered by a hit
// and t.
#include "cases/case_layouts.h"
#include "generate/kind_generators.h"
#include "kinds/builtin.h"
#include "kinds/kind_module.h"
#include "oracle/kind_truths.h"
#include "plugin_host/kind_calls.h"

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
      .cgal_truth = &cgal_oracle::ray,
      .gmp_truth = &gmp_oracle::ray,
      .quick_truth = &lazy_oracle::ray,
      .generate = &kind_generators::ray,
      .trivial_case = &trivial::ray,
      .describe_trivial = &trivial::describe_ray,
      .call_double = &kind_calls::ray_double,
      .call_float = &kind_calls::ray_float,
      .answer_of_reply = &kind_calls::hit_answer,
      .out_of_range = &kind_calls::hit_out_of_range,
      .wrong_on_trivial = &kind_calls::hit_wrong_on_trivial,
  };
  return m;
}

}  // namespace polyaudit
