#pragma once
// Errors in ulps, counted in a log-scale histogram: bounded memory however
// long a campaign runs (a list of every case's error grew without bound).
// Quantiles are exact to a sixteenth of an octave (4.4 %); the maximum is exact.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace polyaudit {

class UlpHistogram {
 public:
  /// Adds one finite error >= 0.
  void add(double ulps) {
    if (bins_.empty()) bins_.assign(kBins, 0);
    ++bins_[bin(ulps)];
    ++count_;
    max_ = std::max(max_, ulps);
  }
  void merge(const UlpHistogram& o) {
    if (o.bins_.empty()) return;
    if (bins_.empty()) bins_.assign(kBins, 0);
    for (std::size_t i = 0; i < kBins; ++i) bins_[i] += o.bins_[i];
    count_ += o.count_;
    max_ = std::max(max_, o.max_);
  }
  /// Every error in [lo, hi] would be added alike: one bin, and none above
  /// the maximum so far (so the error itself need not be known).
  bool adds_alike(double lo, double hi) const { return !bins_.empty() && lo >= 0 && hi <= max_ && bin(lo) == bin(hi); }
  std::uint64_t count() const { return count_; }
  double max() const { return max_; }
  /// The error of rank round(q (count - 1)) in sorted order: its bin's
  /// geometric middle, at most the maximum; 0 when empty.
  double quantile(double q) const {
    if (count_ == 0) return 0;
    const auto rank = std::uint64_t(std::llround(q * double(count_ - 1)));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen > rank) return i == 0 ? 0.0 : std::min(max_, std::exp2(kLowest + (double(i) - 0.5) / kPerOctave));
    }
    return max_;
  }

 private:
  static constexpr int kPerOctave = 16, kLowest = -60, kHighest = 68;
  static constexpr std::size_t kBins = std::size_t(kHighest - kLowest) * kPerOctave + 1;  ///< bin 0: exactly 0
  static std::size_t bin(double ulps) {
    if (!(ulps > 0)) return 0;
    const double at = std::floor((std::log2(ulps) - kLowest) * kPerOctave) + 1;
    return std::size_t(std::clamp(at, 1.0, double(kBins - 1)));
  }
  std::vector<std::uint64_t> bins_;  ///< allocated on the first add: most targets have none
  std::uint64_t count_ = 0;
  double max_ = 0;
};

}  // namespace polyaudit
