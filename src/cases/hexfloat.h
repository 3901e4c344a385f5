#pragma once
// Doubles as C99 hexfloat text: every bit of every double survives a round trip.
#include <string>
#include <string_view>

namespace polyaudit {

/// Writes d as a C99 hexfloat ("0x1.8p+1", "-0x0p+0"); d must be finite.
std::string hexfloat(double d);

/// Writes d with %.17g, for people reading beside the hexfloat.
std::string decimal17(double d);

/// Parses a hexfloat or decimal number occupying all of `text`.
/// Rejects NaN, Inf, overflow, empty text and trailing characters.
/// Returns false and sets *err (without a field name) on failure.
bool parse_double(std::string_view text, double* out, std::string* err);

}  // namespace polyaudit
