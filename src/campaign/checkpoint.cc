#include "campaign/checkpoint.h"

#include <unistd.h>

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cases/json_text.h"
#include "generate/generators.h"
#include "io/text_file.h"

namespace polyaudit {
namespace {

std::string generator_name(const CampaignOptions& opt) { return opt.uniform_inputs ? "uniform" : "targeted"; }
std::string shard_name(const CampaignOptions& opt) { return fmt::format("{}/{}", opt.shard, opt.shards); }

/// The most findings one block can give a campaign of `targets` targets: each
/// case, its three rewrites and its cells case, per target; and the trivial cases.
std::uint64_t max_findings(std::uint64_t blocks, std::size_t targets) {
  constexpr std::uint64_t kPerCase = 5, kLimit = std::uint64_t(1) << 60;
  if (blocks > kLimit / (kBlockSize * kPerCase * (targets + 1))) return kLimit;
  return blocks * kBlockSize * kPerCase * targets + 2 * targets;
}

/// The first field in which two campaign definitions differ, described; "" when none.
/// The case count may change: more cases continue the campaign (cases are
/// functions of (seed, index)); fewer than its blocks done are refused below.
std::string definition_difference(const nlohmann::json& recorded, const nlohmann::json& now) {
  for (const auto& [key, value] : now.items()) {
    if (key == "cases" || (recorded.contains(key) && recorded[key] == value)) continue;
    const std::string was = recorded.contains(key) ? recorded[key].dump() : "nothing";
    return fmt::format("field 'campaign.{}': checkpoint is for another campaign ({} there, {} in this run)", key,
                       was.size() > 200 ? was.substr(0, 200) + "..." : was,
                       value.dump().size() > 200 ? value.dump().substr(0, 200) + "..." : value.dump());
  }
  return "";
}

}  // namespace

nlohmann::json campaign_definition(const std::vector<Target>& targets, const CampaignOptions& opt) {
  nlohmann::json t = nlohmann::json::array();
  for (const Target& target : targets) {
    const Impl& i = *target.impl;
    t.push_back(fmt::format("{} {} {} {} {}{}", i.name, name(target.kind), name(i.policy), name(i.fill_rule),
                            is_ray_kind(target.kind) ? describe(i.t_range) : "-",
                            i.domain.everything() ? "" : " domain " + i.domain.text));
  }
  return {{"targets", t},
          {"seed", opt.seed},
          {"shard", shard_name(opt)},
          {"cases", opt.cases},
          {"generator", generator_name(opt)},
          {"generator_version", kGeneratorVersion},
          {"max_ulps", opt.compare.max_ulps},
          {"max_t_ulps", opt.compare.max_t_ulps}};
}

bool read_checkpoint(const std::string& path, const std::vector<Target>& targets, const CampaignOptions& opt,
                     CheckpointState* state, std::string* err) {
  if (::access(path.c_str(), F_OK) != 0) return true;  // nothing to resume yet
  std::string text;
  if (!read_text_file(path, &text, err)) return false;
  nlohmann::json j;
  std::string why;
  if (!parse_json_document(text, path, &j, &why) || !j.is_object() || !j.contains("blocks_done") ||
      !j["blocks_done"].is_number_unsigned()) {
    *err = fmt::format("{}:1: field 'blocks_done': missing or not a count (corrupt checkpoint)", path);
    return false;
  }
  const auto text_field = [&](const char* key, const std::string& fallback) {
    return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : fallback;
  };
  const bool same_seed =
      j.contains("seed") && j["seed"].is_number_unsigned() && j["seed"].get<std::uint64_t>() == opt.seed;
  if (!same_seed || text_field("shard", "") != shard_name(opt) ||
      text_field("generator", "targeted") != generator_name(opt)) {
    *err = fmt::format("{}:1: field 'seed'/'shard'/'generator': checkpoint is for another campaign", path);
    return false;
  }
  // The whole definition: targets, conventions, case count, generator version, thresholds
  if (!j.contains("campaign") || !j["campaign"].is_object()) {
    *err = fmt::format("{}:1: field 'campaign': missing (a checkpoint of an older polyaudit, whose cases may differ)",
                       path);
    return false;
  }
  if (const std::string diff = definition_difference(j["campaign"], campaign_definition(targets, opt)); !diff.empty()) {
    *err = fmt::format("{}:1: {}", path, diff);
    return false;
  }
  CheckpointState read;
  read.blocks = j["blocks_done"].get<std::uint64_t>();
  // No campaign of this size has more blocks, nor more findings than its cases can give
  const std::uint64_t shards = std::max<std::uint32_t>(1, opt.shards);
  const std::uint64_t all_blocks = opt.cases ? (opt.cases + kBlockSize - 1) / kBlockSize : (std::uint64_t(1) << 48);
  if (read.blocks > (all_blocks + shards - 1) / shards) {
    *err = fmt::format(
        "{}:1: field 'blocks_done': {} blocks, more than this campaign of {} has (a campaign of more "
        "cases, or tampered)",
        path, read.blocks, opt.cases ? fmt::format("{} cases", opt.cases) : std::string("any size"));
    return false;
  }
  if (j.contains("bucket_counts")) {
    if (!j["bucket_counts"].is_object()) {
      *err = fmt::format("{}:1: field 'bucket_counts': not an object (corrupt checkpoint)", path);
      return false;
    }
    for (const auto& [id, count] : j["bucket_counts"].items()) {
      if (!count.is_number_unsigned()) {
        *err = fmt::format("{}:1: field 'bucket_counts.{}': not a count (corrupt checkpoint)", path, id);
        return false;
      }
      read.bucket_counts[id] = count.get<std::uint64_t>();
      if (read.bucket_counts[id] > max_findings(read.blocks, targets.size())) {
        *err = fmt::format(
            "{}:1: field 'bucket_counts.{}': {} findings in {} blocks is more than they can give "
            "(tampered or corrupt)",
            path, id, read.bucket_counts[id], read.blocks);
        return false;
      }
    }
  }
  *state = std::move(read);
  return true;
}

bool write_checkpoint(const std::string& path, const nlohmann::json& definition, const CampaignOptions& opt,
                      const CheckpointState& state, std::string* err) {
  const nlohmann::json cp{
      {"seed", opt.seed},       {"shard", shard_name(opt)},    {"generator", generator_name(opt)},
      {"campaign", definition}, {"blocks_done", state.blocks}, {"bucket_counts", state.bucket_counts}};
  return write_file_atomically(path, cp.dump() + "\n", err);
}

}  // namespace polyaudit
