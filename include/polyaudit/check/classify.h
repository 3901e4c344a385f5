#pragma once
// Every per-case class of one implementation on one case: the comparator's,
// plus `inconsistent` when an exact rewrite changes the answer. What the
// minimizer keeps, and what `minimize` and `corpus add` ask of a bare case.
#include "polyaudit/check/compare.h"

namespace polyaudit {

/// The per-case classes of impl on c (none outside its contract, see
/// domain.h); *truth receives the exact truth.
Mismatches classify_case(const Impl& impl, const Case& c, const CompareOptions& opt, Scratch& s, Truth* truth);

}  // namespace polyaudit
