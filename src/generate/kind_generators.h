#pragma once
// Each layout's generators, as its kind module (kinds/kind_module.h) takes
// them: the targeted case, and the trivial cases of the probe. The stage's
// entry points (generators.h, trivial.h) call them through the module.
#include <string>

#include "cases/case.h"
#include "generate/generators.h"

namespace polyaudit {

class Rng;

/// One targeted case of the kind into g, whose fields generate() has reset.
namespace kind_generators {
void planar(Kind kind, Rng& rng, const GenOptions& opt, Generated& g);  ///< one ring or several, or a 2D triangle
void ray(Kind kind, Rng& rng, const GenOptions& opt, Generated& g);     ///< a planar polygon in 3D and a ray
void affine(Kind kind, Rng& rng, const GenOptions& opt, Generated& g);  ///< a 3D triangle and an affine map
}  // namespace kind_generators

/// A trivial case of the layout into c (c.kind set): inside (at (1, 1)),
/// or outside (at (9, 1); a multipolygon's in its hole); and it in words.
namespace trivial {
void polygon(bool inside, const RayRange& range, Case& c);
void multipolygon(bool inside, const RayRange& range, Case& c);
void ray(bool inside, const RayRange& range, Case& c);
void affine(bool inside, const RayRange& range, Case& c);
std::string describe_polygon(const Case& c);
std::string describe_multipolygon(const Case& c);
std::string describe_ray(const Case& c);
std::string describe_affine(const Case& c);
}  // namespace trivial

}  // namespace polyaudit
