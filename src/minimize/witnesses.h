#pragma once
// The minimizing stage of a campaign: every per-case witness it kept,
// minimized in place over threads, within the run's deadline.
#include "campaign/campaign.h"
#include "minimize/minimize.h"

namespace polyaudit {

/// Minimizes every witness of a campaign in place (a cells witness over its
/// cells, with every cell's answer and truth taken again), over `jobs` threads, and
/// records the figures in result.minimized, minimized_bugs and
/// minimized_buckets. The order is the deadline's priority: every bug's
/// witness (the first bug of every target before any second; report/bugs.h),
/// then the class witnesses, then the other buckets' witnesses, the largest first. A witness whose minimized form
/// the second oracle does not confirm keeps its original case and counts as
/// unverified; one not reached before opt.deadline is kept as found.
void minimize_witnesses(const std::vector<Target>& targets, CampaignResult& result, const MinimizeOptions& opt,
                        int jobs);

}  // namespace polyaudit
