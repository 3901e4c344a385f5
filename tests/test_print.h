#pragma once
// Lets Boost.Test print polyaudit's enums in failure messages.
#include <ostream>

#include "check/bucket.h"
#include "geom/answer.h"
#include "geom/contract.h"
#include "oracle/truth.h"

namespace polyaudit {
inline std::ostream& operator<<(std::ostream& o, Side s) { return o << name(s); }
inline std::ostream& operator<<(std::ostream& o, Hit h) { return o << name(h); }
inline std::ostream& operator<<(std::ostream& o, Kind k) { return o << name(k); }
inline std::ostream& operator<<(std::ostream& o, Boundary b) {
  return o << (b == Boundary::none ? "none" : b == Boundary::vertex ? "vertex" : "edge");
}
inline std::ostream& operator<<(std::ostream& o, PlaneMeet m) {
  static const char* const kNames[] = {"crosses", "parallel", "in-plane", "behind", "origin-on-plane", "undefined"};
  return o << kNames[int(m)];
}
inline std::ostream& operator<<(std::ostream& o, LocationClass l) { return o << name(l); }
inline std::ostream& operator<<(std::ostream& o, MagnitudeBand b) { return o << name(b); }
inline std::ostream& operator<<(std::ostream& o, const BucketKey& k) { return o << bucket_label(k, {}); }
}  // namespace polyaudit
