#pragma once
// Options and driver shared by `audit` and `fuzz`.
#include <memory>
#include <string>
#include <vector>

#include "campaign/campaign.h"
#include "commands.h"
#include "plugin_flags.h"

namespace polyaudit::cli {

struct CampaignFlags {
  std::vector<std::string> impls;
  std::string test;
  std::uint64_t seed = 1;
  double seconds = 30;
  CLI::Option *seed_option = nullptr, *seconds_option = nullptr;  ///< given on the command line?
  std::uint64_t cases = 0;
  int jobs = 0;
  double max_ulps = -1;  ///< -1: not given (8)
  std::string report, log, markdown, sarif, junit, html, baseline;
  bool log_all = false;
  std::size_t log_examples = 8;
  bool progress = true, no_progress = false, quiet = false, verbose = false;
  bool no_minimize = false, uniform = false;
  std::string range;
  double minimize_seconds = 2;
  double max_t_ulps = -1;  ///< -1: not given (8)
  PluginFlags plugin;      ///< users' plugins
  // fuzz only
  std::string shard = "0/1";
  std::string checkpoint;
  bool resume = false;
  bool dedup = false;
};

/// Registers the options common to audit and fuzz on `sub`.
void add_campaign_options(CLI::App* sub, CampaignFlags& f);

/// Runs a campaign from parsed flags: prints the table, writes log and report.
ExitCode run_campaign_command(const CampaignFlags& f, bool is_fuzz);

}  // namespace polyaudit::cli
