#pragma once
// Which cases an implementation promises to answer: its kind, its declared
// domain (simple, convex, non-degenerate, finite, a magnitude range) and, for
// a float plugin, values that are exactly floats. A case outside is not asked
// at all, so a library's documented preconditions are never reported as bugs.
#include <vector>

#include "cases/case.h"
#include "impl/registry.h"

namespace polyaudit {

/// No repeated vertex, and edges meet only where consecutive edges share their vertex (exact).
bool simple_polygon(const Polygon2& p);

/// True when every coordinate of c is exactly a float.
bool float_exact(const Case& c);

/// True when c satisfies every item of d (exact predicates; 3D polygons are
/// judged in their projection along the dominant axis of their normal; a
/// multipolygon's rings each on their own).
bool in_domain(const Domain& d, const Case& c);

/// True when impl is asked c: it answers c's kind, c is in its domain, and a
/// float plugin gets c only when c is float-exact (its truth is then that of
/// the float values the plugin sees).
bool in_contract(const Impl& impl, const Case& c);

}  // namespace polyaudit
