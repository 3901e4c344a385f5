#include "generate/case_class.h"

namespace polyaudit {

std::string_view name(CaseClass c) {
  switch (c) {
    case CaseClass::exact_vertex: return "exact-vertex";
    case CaseClass::exact_edge: return "exact-edge";
    case CaseClass::through_vertex: return "through-vertex";
    case CaseClass::tangent_vertex: return "tangent-vertex";
    case CaseClass::near_hit: return "near-hit";
    case CaseClass::generic: return "generic";
    case CaseClass::convex: return "convex";
    case CaseClass::star_shaped: return "star-shaped";
    case CaseClass::non_simple: return "non-simple";
    case CaseClass::repeated_vertex: return "repeated-vertex";
    case CaseClass::collinear_run: return "collinear-run";
    case CaseClass::zero_area: return "zero-area";
    case CaseClass::clockwise: return "clockwise";
    case CaseClass::large_n: return "large-n";
    case CaseClass::huge: return "huge";
    case CaseClass::tiny: return "tiny";
    case CaseClass::subnormal: return "subnormal";
    case CaseClass::signed_zero: return "signed-zero";
    case CaseClass::far_small_extent: return "far-small-extent";
    case CaseClass::mixed_exponent: return "mixed-exponent";
    case CaseClass::ray_edge: return "ray-edge";
    case CaseClass::ray_vertex: return "ray-vertex";
    case CaseClass::nearly_parallel: return "nearly-parallel";
    case CaseClass::in_plane: return "in-plane";
    case CaseClass::origin_on_plane: return "origin-on-plane";
    case CaseClass::origin_near_plane: return "origin-near-plane";
    case CaseClass::front_facing: return "front-facing";
    case CaseClass::back_facing: return "back-facing";
    case CaseClass::behind: return "behind";
    case CaseClass::float_representable: return "float-representable";
    case CaseClass::degenerate_transform: return "degenerate-transform";
    case CaseClass::rotation_rational: return "rotation-rational";
    case CaseClass::rotation_angle: return "rotation-angle";
    case CaseClass::scale: return "scale";
    case CaseClass::shear: return "shear";
    case CaseClass::translation: return "translation";
    case CaseClass::composition: return "composition";
    case CaseClass::hole_touching: return "hole-touching";
    case CaseClass::hole_on_outer: return "hole-on-outer";
    case CaseClass::island: return "island";
    case CaseClass::zero_area_ring: return "zero-area-ring";
    case CaseClass::repeated_ring: return "repeated-ring";
    case CaseClass::closed_ring: return "closed-ring";
    case CaseClass::exact_face: return "exact-face";
    case CaseClass::non_convex: return "non-convex";
    case CaseClass::zero_direction: return "zero-direction";
    case CaseClass::bvh_node: return "bvh-node";
    case CaseClass::range_end: return "range-end";
    case CaseClass::spawn: return "spawn";
    case CaseClass::thin_layer: return "thin-layer";
  }
  return "?";
}

std::vector<std::string> case_class_names(CaseClasses set) {
  std::vector<std::string> out;
  for (int b = 0; b < kCaseClassCount; ++b)
    if (set & (std::uint64_t(1) << b)) out.emplace_back(name(CaseClass(std::uint64_t(1) << b)));
  return out;
}

}  // namespace polyaudit
