#pragma once
// The checkpoint of a long campaign: how many blocks per group are done, for
// one seed, shard and generator. Written atomically; docs/schema/ defines it.
#include <cstdint>
#include <string>

#include "polyaudit/campaign/campaign.h"

namespace polyaudit {

/// The blocks per group recorded in the checkpoint at `path` for the
/// campaign `opt`: *blocks is left unchanged when the file does not exist
/// yet. False and *err ("<path>:1: field '...': ...") for a corrupt file or
/// one written by another campaign (seed, shard or generator).
bool read_checkpoint(const std::string& path, const CampaignOptions& opt, std::uint64_t* blocks, std::string* err);

/// Records `blocks` done per group, through a temporary file and a rename.
bool write_checkpoint(const std::string& path, const CampaignOptions& opt, std::uint64_t blocks, std::string* err);

}  // namespace polyaudit
