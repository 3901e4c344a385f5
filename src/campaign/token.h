#pragma once
// Replay tokens: a short name for one case of a campaign, which gives back
// the same bits for as long as the generators' version stays.
//   g2:SEED:INDEX:KIND[:float][:uniform][:SOURCE]   a generated case
//   g2:probe:K:KIND[:float]                          trivial case K of the kind
// SOURCE is rotate, reverse or scale (the case's rewrite, salted by INDEX),
// cells or transformed-mesh (cells case INDEX); none names the case itself.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "campaign/campaign.h"

namespace polyaudit {

struct ReplayToken {
  int generator_version = kGeneratorVersion;
  FindingSource source = FindingSource::generated_case;
  std::uint64_t seed = 0;   ///< unused for a probe
  std::uint64_t index = 0;  ///< the case's index, or the probe's in trivial_cases
  Kind kind = Kind::point_in_polygon;
  bool float_inputs = false;  ///< a float lane's campaign (every input a float)
  bool uniform = false;       ///< the baseline generator (--uniform)
};

std::string to_string(const ReplayToken& t);

/// Parses a token; nullopt and *err when it is malformed, or was minted by
/// another generator version (then it would name another case: *err says
/// so and points to the case kept with the finding).
std::optional<ReplayToken> parse_token(std::string_view text, std::string* err);

/// The case a token names; nullopt and *err when the token names no case
/// (a rewrite that does not apply, a cells case of a kind without cells, a
/// probe index past the trivial cases, a transformed mesh that is not).
/// A probe of a ray kind has its ray at trivial_t(range).
std::optional<Case> token_case(const ReplayToken& t, const RayRange& range, std::string* err);

}  // namespace polyaudit
