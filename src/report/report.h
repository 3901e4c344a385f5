#pragma once
// Reports of a campaign: the JSONL record of a finding, the JSON report with
// its fixed fields, and the text table.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign/campaign.h"
#include "io/text_file.h"

namespace polyaudit {

/// What a crashed plugin's wait status says: "killed by signal 11 (SIGSEGV:
/// Segmentation fault)", "exited with status 0", or that it stopped answering.
std::string crash_reason(int wait_status);

/// The answer an implementation gave, as JSON (doubles as hexfloats); a crash
/// or timeout as {"outcome": ..., "reason": ...}.
nlohmann::json answer_to_json(Kind kind, const ImplAnswer& a);

/// What the truth requires of `impl`: the exact location plus the policy.
nlohmann::json expected_to_json(const Impl& impl, const Truth& t);

/// A ray test's declared t range, bounds as hexfloats ("inf": no upper bound).
nlohmann::json ray_range_json(const RayRange& r);
/// An implementation's contract: kind, scalar, policy, and where they apply
/// fill rule, t range and domain. A corpus records it beside a plugin's name.
nlohmann::json contract_json(const Impl& impl);

/// The finding's deduplication signature: a hash of (implementation, lane,
/// kind, classes, degeneracy, case bits), as 16 hex digits.
std::string finding_signature(const Finding& f, const Target& target);

/// The replay token printed with every finding (campaign/token.h).
std::string replay_token(const Finding& f, const Target& target);

/// One JSONL record: seed, index, implementation, lane, kind, policy, classes,
/// degeneracy classes, the case as hexfloat, expected and got.
nlohmann::json finding_record(const Finding& f, const Target& target);

/// A log record of an oracle disagreement: {"record": "oracle-disagreement",
/// "what", "case", "primary", "secondary"}, both truths under even-odd.
nlohmann::json disagreement_record(const Disagreement& d);

/// The JSON report (fields fixed by the spec, plus case and degeneracy tables).
/// With a baseline, every bucket says whether it is new, and the baseline's buckets not found are listed as absent.
struct Baseline;
nlohmann::json report_json(const std::vector<Target>& targets, const CampaignResult& r, const CampaignOptions& opt,
                           const Baseline* baseline = nullptr);
/// report_json(...).dump(1) + "\n", the same text, built and written on every core.
std::string report_json_text(const std::vector<Target>& targets, const CampaignResult& r, const CampaignOptions& opt,
                             const Baseline* baseline = nullptr);

/// The robustness table printed by `polyaudit audit`.
std::string report_table(const std::vector<Target>& targets, const CampaignResult& r);

/// The affine drift and flip table: per affine target and transform family,
/// cases, lambda error median/p99/max in ulps, flips by cause (empty if none).
std::string affine_table(const std::vector<Target>& targets, const CampaignResult& r);

}  // namespace polyaudit
