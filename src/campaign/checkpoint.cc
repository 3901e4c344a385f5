#include "polyaudit/campaign/checkpoint.h"

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "polyaudit/cases/json_text.h"
#include "polyaudit/io/text_file.h"

namespace polyaudit {
namespace {

std::string generator_name(const CampaignOptions& opt) { return opt.uniform_inputs ? "uniform" : "targeted"; }
std::string shard_name(const CampaignOptions& opt) { return fmt::format("{}/{}", opt.shard, opt.shards); }

}  // namespace

bool read_checkpoint(const std::string& path, const CampaignOptions& opt, CheckpointState* state, std::string* err) {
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
  CheckpointState read;
  read.blocks = j["blocks_done"].get<std::uint64_t>();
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
    }
  }
  *state = std::move(read);
  return true;
}

bool write_checkpoint(const std::string& path, const CampaignOptions& opt, const CheckpointState& state,
                      std::string* err) {
  const nlohmann::json cp{{"seed", opt.seed},
                          {"shard", shard_name(opt)},
                          {"generator", generator_name(opt)},
                          {"blocks_done", state.blocks},
                          {"bucket_counts", state.bucket_counts}};
  return write_file_atomically(path, cp.dump() + "\n", err);
}

}  // namespace polyaudit
