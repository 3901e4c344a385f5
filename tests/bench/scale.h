#pragma once
// The exact checks at scale: the simplicity and validity sweeps and both
// oracles' truth of one large polygon, timed at 10^3, 10^4 and 10^5 vertices.
#include <nlohmann/json.hpp>

namespace polyaudit::bench {

/// Prints the table and returns its figures: seconds per check and the
/// growth of the time per vertex from 10^3 to 10^5 vertices (O(n log n):
/// about 1.7; quadratic: about 100).
nlohmann::json scale_figures();

}  // namespace polyaudit::bench
