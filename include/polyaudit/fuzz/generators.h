#pragma once
// Degeneracy-targeted case generators. A case is a pure function of
// (kind, seed, index, options): the same bits on every machine.
#include <cstdint>

#include "polyaudit/cases/case.h"
#include "polyaudit/fuzz/case_class.h"

namespace polyaudit {

struct GenOptions {
  /// Every coordinate a float, ulp nudges in float ulps, magnitudes in float
  /// range: the inputs of the float lanes, which then lose nothing on entry.
  bool float_inputs = false;
};

/// A generated case with the classes it was built for.
struct Generated {
  Case value;
  CaseClasses classes = 0;
};

/// Case `index` of the campaign `seed` for `kind`.
Generated generate(Kind kind, std::uint64_t seed, std::uint64_t index, const GenOptions& opt = {});

}  // namespace polyaudit
