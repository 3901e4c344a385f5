#pragma once
// The minimizer: shrinks a failing case to a witness a person can read, by
// named passes, each accepted only when the same implementation still shows
// the same mismatch classes on the exact oracle.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "check/judge.h"

namespace polyaudit {

/// The size of a case: vertices, the largest significant-bit count of any
/// coordinate (what `bits=` prints), and sums used to order candidates.
struct CaseSize {
  std::size_t vertices = 0;
  int max_bits = 0;
  long total_bits = 0;
  long total_exponent = 0;  ///< sum of |binary exponent| over nonzero coordinates
  int degeneracies = 0;     ///< how many oracle degeneracy classes the case has
};
CaseSize case_size(const Case& c, Degeneracies degeneracy);
/// True when a is simpler than b: fewer vertices, then simpler degeneracy, bits, exponents.
bool simpler(const CaseSize& a, const CaseSize& b);

struct MinimizeOptions {
  double seconds = 2;  ///< wall-clock bound per finding
  /// No step after this moment, whatever `seconds` allows (the run's budget)
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::uint64_t max_evaluations = 20000;  ///< deterministic bound per finding
  CompareOptions compare;
  /// When set, a step is taken only if this also holds of it: a bucket's
  /// witness stays in its bucket (same location class and magnitude band).
  std::function<bool(const Case&, const Truth&)> keep;
};

/// One accepted step: `minimize: <pass> vertices=N bits=B`.
struct MinimizeStep {
  std::string pass;
  std::size_t vertices;
  int bits;
};

struct Minimized {
  Case value;
  Truth truth;
  Mismatches classes = 0;  ///< the classes the minimized case shows (a superset of the target)
  std::vector<MinimizeStep> steps;
  std::uint64_t evaluations = 0;
  bool verified = false;  ///< the second oracle agrees on the minimized case
};

/// Minimizes c for impl, keeping every class in `target`. Deterministic
/// unless the wall-clock bound is reached first. `scratch` (default: one of
/// its own) carries the connection to a plugin's child: a caller minimizing
/// many findings passes one, so that the child starts once.
Minimized minimize(const Impl& impl, const Case& c, Mismatches target, const MinimizeOptions& opt,
                   const std::function<void(const MinimizeStep&)>& on_step = nullptr, Scratch* scratch = nullptr);

}  // namespace polyaudit
