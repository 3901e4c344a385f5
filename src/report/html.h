#pragma once
// The HTML report: one self-contained page (no external assets, works
// offline) with the buckets of every implementation, each bucket's witness
// drawn inline, the danger maps and the affine table, filtered and sorted by
// a few lines of plain JavaScript.
#include <string>
#include <vector>

#include "campaign/campaign.h"

namespace polyaudit {

struct Baseline;

/// Pictures are drawn for every bucket up to this many buckets in all; past
/// it, for the largest kHtmlPicturesPerTarget of each target (the page says so).
inline constexpr std::size_t kHtmlAllPictures = 400;
inline constexpr std::size_t kHtmlPicturesPerTarget = 8;

std::string report_html(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline);

}  // namespace polyaudit
