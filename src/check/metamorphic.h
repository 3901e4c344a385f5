#pragma once
// Exact rewrites of a case that preserve its exact answer and every boundary
// convention; an answer that changes under one is `inconsistent`.
#include <array>
#include <cstdint>
#include <string_view>

#include <vector>

#include "cases/case.h"
#include "impl/registry.h"
#include "oracle/lazy_truth.h"
#include "oracle/truth.h"

namespace polyaudit {

/// repeat: the same case asked again (a mesh's determinism; the kinds of
/// before the mesh have no repeat, so their audits are unchanged).
enum class Rewrite { rotate, reverse, scale, repeat };
inline constexpr Rewrite kAllRewrites[] = {Rewrite::rotate, Rewrite::reverse, Rewrite::scale, Rewrite::repeat};

std::string_view name(Rewrite r);

/// Writes into *out the rewrite of c: a cyclic rotation of the vertex list,
/// its reversal, or a scale of every coordinate by 2^k (a ray's direction
/// too, so its exact t, and the answer under any declared t range, stay).
/// `salt` picks the rotation and k. Returns false when the rewrite does not
/// apply to the kind or would not be exact (overflow, underflow).
bool rewrite_case(const Case& c, Rewrite r, std::uint64_t salt, Case* out);

/// The rewrites of one case, built once and asked of every target (a
/// worker's buffer: the rewritten cases keep their storage from case to case).
struct CaseRewrites {
  const Case* original = nullptr;
  std::array<Case, std::size(kAllRewrites)> value;
  std::array<bool, std::size(kAllRewrites)> built{};  ///< the rewrite applies and is exact
  /// Builds every rewrite of c (salted), which must outlive the use.
  void build(const Case& c, std::uint64_t salt);
};

/// The campaign's sample of cases asked under their rewrites: every fourth
/// case (by index) that is near a boundary (KindModule::near_boundary:
/// within 2^-10 of its scale, in doubles), where a rewrite may change a
/// rounded answer, and every 32nd case wherever it lies. An answer far from
/// every boundary that a rewrite changes is wrong for the original or the
/// rewrite, so the case itself is a finding of its own class there.
bool asks_rewrites(const Case& c, std::uint64_t index);
inline constexpr std::uint64_t kRewriteEvery = 4, kRewriteSampleEvery = 32;
inline constexpr std::string_view kRewriteSample =
    "every 4th case within 2^-10 of its scale of a boundary (in doubles), and every 32nd case";

/// A rewrite under which an implementation changed its answer.
struct Inconsistency {
  Rewrite rewrite;
  Case value;      ///< the rewritten case
  Truth truth;     ///< its exact truth (the same answer as the original's)
  ImplAnswer got;  ///< the implementation's answer to it
};

/// Runs each rewrite of c (salted) that must not change impl's answer and
/// returns those that did. A rewrite that changed the exact answer itself is
/// a bug in the rewrites: it goes to *broken (if given; with its own truth
/// and the implementation's answer), not into the result.
/// The truth of c is asked of `truth` only when an answer changed.
std::vector<Inconsistency> find_inconsistencies(const Impl& impl, const Case& c, LazyTruth& truth,
                                                const ImplAnswer& got, std::uint64_t salt, Scratch& s,
                                                std::vector<Inconsistency>* broken);
/// The same on rewrites already built (of truth's case).
std::vector<Inconsistency> find_inconsistencies(const Impl& impl, const CaseRewrites& rewrites, LazyTruth& truth,
                                                const ImplAnswer& got, Scratch& s, std::vector<Inconsistency>* broken);

}  // namespace polyaudit
