#pragma once
// Each answer type's comparison (compare.h), as a kind module
// (kinds/kind_module.h) takes it: on the full truth, and on the lazy
// truth's bounds (nullopt where they cannot decide). Only answers reach
// them: compare() and compare_quick() class a non-answer themselves.
#include <optional>
#include <string_view>

#include "check/bucket.h"
#include "check/compare.h"
#include "check/domain.h"
#include "check/metamorphic.h"

namespace polyaudit::kind_comparisons {

/// A side (the point kinds), under the policy and fill rule.
Mismatches side(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got, const CompareOptions& opt);
/// A ray's hit and t: the declared t range, the policy, the t-error.
Mismatches hit(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got, const CompareOptions& opt);
/// A box's hit, its entry and exit t: false miss, false hit (a cost when
/// conservative), the touch's policy, the t-error.
Mismatches box(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got, const CompareOptions& opt);
std::optional<Mismatches> box_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                    const CompareOptions& opt);
/// A mesh's nearest hit: false miss, wrong-face, a hit where none is met, t-error.
Mismatches mesh_hit(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                    const CompareOptions& opt);
std::optional<Mismatches> mesh_hit_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                         const CompareOptions& opt);
/// A 2D triangle's lambda: its side and its error.
Mismatches lambda(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                  const CompareOptions& opt);
/// The lambda of a 3D triangle's image, against the untransformed truth (affine-flip).
Mismatches affine_lambda(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                         const CompareOptions& opt);

std::optional<Mismatches> side_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                     const CompareOptions& opt);
std::optional<Mismatches> hit_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                    const CompareOptions& opt);
std::optional<Mismatches> lambda_quick(const Impl& impl, const Case& c, const QuickTruth& q, const ImplAnswer& got,
                                       const CompareOptions& opt);
std::optional<Mismatches> affine_lambda_quick(const Impl& impl, const Case& c, const QuickTruth& q,
                                              const ImplAnswer& got, const CompareOptions& opt);

/// An answer as a side (a hit as inside, a miss as outside; lambda under
/// the closed convention), the truth's side likewise, and the answer's name.
Side side_answer_side(const ImplAnswer& a);
Side hit_answer_side(const ImplAnswer& a);
Side lambda_answer_side(const ImplAnswer& a);
Side side_truth_side(const Truth& t, FillRule rule, const RayRange& range);
Side hit_truth_side(const Truth& t, FillRule rule, const RayRange& range);
Side mesh_hit_truth_side(const Truth& t, FillRule rule, const RayRange& range);  ///< a face met within the range
std::string_view side_answer_name(const ImplAnswer& a);
std::string_view hit_answer_name(const ImplAnswer& a);
std::string_view lambda_answer_name(const ImplAnswer& a);

/// True when the truth accepts any answer (a ray in the polygon's plane, or
/// a degenerate polygon: nothing to compare, not even two answers).
bool side_accepts_any(const Truth& t);
/// True when two answers are the same (the same value, in the answer set or not).
bool same_side(const ImplAnswer& a, const ImplAnswer& b);
bool same_hit(const ImplAnswer& a, const ImplAnswer& b);
bool hit_accepts_any(const Truth& t);

}  // namespace polyaudit::kind_comparisons

/// Whether a case lies in a declared domain (domain.h: in_domain), per
/// layout: the polygon as given, projected into its plane, or ring by ring.
namespace polyaudit::kind_domains {
bool planar(const Domain& d, const Case& c);
bool spatial(const Domain& d, const Case& c);
bool rings(const Domain& d, const Case& c);
/// A mesh: finite, magnitude, nondegenerate (no collinear face) are decided;
/// simple, convex and valid are polygons' and no mesh is in them.
bool mesh(const Domain& d, const Case& c);
/// A box: its corners and the ray (not the t range) against finite and
/// magnitude; nondegenerate means not flat; simple, convex and valid hold.
bool box(const Domain& d, const Case& c);
}  // namespace polyaudit::kind_domains

/// A cells case's premise per layout (cells.h: cells_truth), past the truths
/// of its cells:
///  - surface: pieces of a plane, or faces of a mesh crossed by a ray: every
///    ring simple (planar), every face crossed the same way (rays), the seams
///    consistent, and a shared point inside the union, turned around once;
///  - solids: closed meshes sharing faces: each convex and outward, and a
///    shared point inside their union (the meshes summed, each shared face
///    cancelled against its reverse), where the union's winding is 1.
namespace polyaudit::kind_cells {
bool surface(const Case& c, const std::vector<Truth>& cells, int sharing, int covering, bool* shared);
bool solids(const Case& c, const std::vector<Truth>& cells, int sharing, int covering, bool* shared);
/// nested boxes: every box holds the case's triangle, which the ray hits
/// exactly (an edge or vertex too) within its t range; then every box must
/// be hit (CellsCheck::conservative).
bool boxes(const Case& c, const std::vector<Truth>& cells, int sharing, int covering, bool* shared);
}  // namespace polyaudit::kind_cells

/// A bucket's location class near the boundary (bucket.h), for a case that
/// is on no vertex or edge: by the query, the exact hit point, or a 3D query;
/// and the layout's traits of a case (not a cells case).
namespace polyaudit::kind_buckets {
LocationClass near_planar_query(const Case& c, const Truth& t, bool in_float);
LocationClass near_hit_point(const Case& c, const Truth& t, bool in_float);
LocationClass near_spatial_query(const Case& c, const Truth& t, bool in_float);
LocationClass near_mesh_query(const Case& c, const Truth& t, bool in_float);  ///< near a face's vertex or edge
Traits planar(const Case& c, const Truth& t);                                 ///< clockwise, mixed exponents
Traits ray(const Case& c, const Truth& t);                                    ///< nearly parallel, back-facing, behind
Traits mesh(const Case& c, const Truth& t);  ///< clockwise (negative signed volume: a mirrored mesh)
/// A box: near a corner or edge by the exact entry point; nearly parallel
/// (a direction component nonzero but 2^-20 or less of the largest).
LocationClass near_box_entry(const Case& c, const Truth& t, bool in_float);
Traits box(const Case& c, const Truth& t);
/// A mesh's nearest hit: near a vertex or an edge of the nearest face, by its exact hit point.
LocationClass near_mesh_hit(const Case& c, const Truth& t, bool in_float);
/// Whether a case lies within 2^-10 of its scale of a boundary, in doubles
/// and without its truth (metamorphic.h's sample: where a rewrite may
/// change a rounded answer): a planar query near a vertex or an edge; a ray
/// nearly parallel to its plane, with its origin near the plane, or with its
/// rounded hit point near a vertex or an edge.
bool planar_near_boundary(const Case& c);
bool ray_near_boundary(const Case& c);
Traits none(const Case& c, const Truth& t);
}  // namespace polyaudit::kind_buckets

/// The exact rewrites of a case that keep its answer (metamorphic.h) per
/// layout: rotate or reverse each ring, scale by a power of two. False when
/// the rewrite is not exact (a scale that overflows or underflows).
namespace polyaudit::kind_rewrites {
bool polygon2(const Case& c, Rewrite r, std::uint64_t salt, Case* out);
bool rings(const Case& c, Rewrite r, std::uint64_t salt, Case* out);
bool ray(const Case& c, Rewrite r, std::uint64_t salt, Case* out);
/// A mesh: its faces' corners and order rotated, every face reversed, the
/// scale; and the case itself again (repeat: an answer must not change).
bool mesh(const Case& c, Rewrite r, std::uint64_t salt, Case* out);
/// A box and its ray: the axes turned (rotate), one axis mirrored (reverse:
/// a +0 direction component becomes -0), the scale (the direction too).
bool box(const Case& c, Rewrite r, std::uint64_t salt, Case* out);
/// A mesh and its ray: the faces turned or reversed as for a solid, the scale (the ray too).
bool ray_mesh(const Case& c, Rewrite r, std::uint64_t salt, Case* out);
}  // namespace polyaudit::kind_rewrites
