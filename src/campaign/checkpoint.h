#pragma once
// The checkpoint of a long campaign: how many blocks per group are done, for
// one seed, shard and generator. Written atomically; docs/schema/ defines it.
#include <cstdint>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign/campaign.h"

namespace polyaudit {

/// What a checkpoint records: the blocks done per group, and how many
/// findings each bucket has in those blocks (so that a resumed run's counts
/// stay exact: the blocks after it are run again).
struct CheckpointState {
  std::uint64_t blocks = 0;
  std::map<std::string, std::uint64_t> bucket_counts;
};

/// What defines a campaign, so that a checkpoint resumes only its own: the
/// targets with their conventions, the seed, shard, case count, generator
/// and its version, and the thresholds.
nlohmann::json campaign_definition(const std::vector<Target>& targets, const CampaignOptions& opt);

/// The state recorded in the checkpoint at `path` for the campaign `opt` of
/// `targets`: *state is left unchanged when the file does not exist yet.
/// False and *err ("<path>:1: field '...': ...") for a corrupt file, one
/// written by another campaign (naming what differs), or counts no campaign
/// of this size can have (blocks beyond its cases, more findings than cases).
bool read_checkpoint(const std::string& path, const std::vector<Target>& targets, const CampaignOptions& opt,
                     CheckpointState* state, std::string* err);

/// Records `state` and the campaign's definition, through a temporary file and a rename.
bool write_checkpoint(const std::string& path, const nlohmann::json& definition, const CampaignOptions& opt,
                      const CheckpointState& state, std::string* err);

}  // namespace polyaudit
