#pragma once
// The HTML report: one self-contained page (no external assets, works
// offline), for a person: the run's figures, a table of contents, an
// overview (a row per implementation and test: its bugs and its findings per
// class, each a link to its section); then per target a plot of its findings
// per magnitude band and location class, its bugs (each with its witness
// drawn inline, the exact and received answers, the coordinates as hexfloats
// and decimals, the token), its buckets, and the implementation's danger
// maps; then the affine table. Filtered and sorted by a few lines of plain
// JavaScript; every picture scales to its container (viewBox).
#include <string>
#include <vector>

#include "campaign/campaign.h"

namespace polyaudit {

struct Baseline;

/// Witnesses are drawn for every bug up to this many bugs in all; past it,
/// for the first kHtmlPicturesPerTarget bugs of each target (the page says so).
inline constexpr std::size_t kHtmlAllPictures = 400;
inline constexpr std::size_t kHtmlPicturesPerTarget = 3;
/// The danger maps' doubles per side (drawn 4 px each: 200 px).
inline constexpr int kHtmlMapSize = 50;

/// The page. Danger maps are drawn only until r.timing.deadline (--seconds):
/// past it an implementation's section says its maps were left out, and
/// *maps_not_drawn (if given) counts those implementations.
std::string report_html(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline,
                        std::size_t* maps_not_drawn = nullptr);

}  // namespace polyaudit
