// polyaudit audit: every registered implementation on its kinds, for a budget.
// polyaudit fuzz: the same for long campaigns, sharded, resumable, deduplicated.
#include "campaign_cli.h"

namespace polyaudit::cli {

std::function<ExitCode()> setup_audit(CLI::App* sub) {
  auto f = std::make_shared<CampaignFlags>();
  add_campaign_options(sub, *f);
  return [f] { return run_campaign_command(*f, false); };
}

std::function<ExitCode()> setup_fuzz(CLI::App* sub) {
  auto f = std::make_shared<CampaignFlags>();
  f->seconds = 600;
  f->dedup = true;
  f->checkpoint = "polyaudit.checkpoint.json";
  add_campaign_options(sub, *f);
  sub->add_option("--shard", f->shard,
                  "this machine's share K/N of the case index space; auto[/N]: from a Kubernetes Indexed Job, a Slurm "
                  "job array, or POLYAUDIT_SHARD_INDEX/POLYAUDIT_SHARD_COUNT (e.g. a GitHub Actions matrix)");
  sub->add_option("--checkpoint", f->checkpoint, "checkpoint file (written atomically)");
  sub->add_flag("--resume", f->resume, "continue after the blocks recorded in the checkpoint");
  return [f] { return run_campaign_command(*f, true); };
}

}  // namespace polyaudit::cli
