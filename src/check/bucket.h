#pragma once
// Buckets: findings grouped into distinct bugs. A bucket is a function of the
// finding alone (implementation, mismatch classes, where the point lies,
// magnitude band), so the same bug gets the same id in every run, on every
// shard, and on the minimized witness: a baseline compares ids, and the
// minimizer keeps a witness in its bucket. The degeneracy classes, traits and
// case classes that every finding of a bucket shares name its trigger in the
// label ("always: clockwise"), without splitting one bug into hundreds of
// buckets by whatever else its cases happen to have.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "check/compare.h"

namespace polyaudit {

/// Where the query (or the ray's exact hit point) lies. on-vertex and on-edge
/// are exact; near means within kNearUlps ulps (of the query's largest
/// coordinate, in the lane's precision) of a vertex or of an edge.
enum class LocationClass { on_vertex, on_edge, near_vertex, near_edge, strict, on_face };
inline constexpr double kNearUlps = 256;

/// The magnitudes of the case's coordinates, in the lane's precision:
/// overflowing (the largest >= 2^510 in double, 2^62 in float: products of
/// differences can overflow), subnormal (some nonzero one is subnormal),
/// huge (>= 2^40; float 2^20), tiny (the largest < 2^-500; float 2^-60), normal.
enum class MagnitudeBand { subnormal, tiny, normal, huge, overflowing };

/// Numeric and orientation traits read off the case itself (bit flags).
enum class Trait : std::uint32_t {
  clockwise = 1u << 0,         ///< the (outer) ring's signed area is negative (planar kinds)
  signed_zero = 1u << 1,       ///< some coordinate is -0.0
  mixed_exponent = 1u << 2,    ///< x and y magnitudes 2^32 or more apart (planar kinds)
  far_small_extent = 1u << 3,  ///< the largest coordinate >= 2^20 times the bounding box's extent
  large_n = 1u << 4,           ///< 64 vertices or more
  nearly_parallel = 1u << 5,   ///< ray kinds: |n . d| <= 2^-20 |n| |d|, not exactly parallel
  back_facing = 1u << 6,       ///< ray kinds: the ray meets the polygon's back (n . d > 0)
  behind = 1u << 7,            ///< ray kinds: the plane is behind the origin
};
using Traits = std::uint32_t;
inline constexpr Trait kAllTraits[] = {Trait::clockwise,        Trait::signed_zero, Trait::mixed_exponent,
                                       Trait::far_small_extent, Trait::large_n,     Trait::nearly_parallel,
                                       Trait::back_facing,      Trait::behind};

std::string_view name(LocationClass l);
std::string_view name(MagnitudeBand b);
std::string_view name(Trait t);
std::vector<std::string> trait_names(Traits set);

/// What a bucket is made of, besides its target (implementation, lane, kind).
struct BucketKey {
  Mismatches classes = 0;
  LocationClass location = LocationClass::strict;
  MagnitudeBand band = MagnitudeBand::normal;
  bool operator==(const BucketKey&) const = default;
};

/// The bucket of a finding of impl on c with exact truth t (a cells case: the
/// truth of the first cell the point touches).
BucketKey bucket_key(const Impl& impl, const Case& c, const Truth& t, Mismatches classes);

/// The traits of a case (t: its exact truth).
Traits case_traits(const Case& c, const Truth& t);

/// What every finding of a bucket had: the label names these as the trigger.
struct Shared {
  Degeneracies degeneracy = 0;  ///< without on-edge and on-vertex (the location says it)
  Traits traits = 0;
  std::uint64_t case_classes = 0;  ///< the generator's classes (generate/case_class.h)
};
/// The AND of a and b.
Shared common(const Shared& a, const Shared& b);

/// The bucket's stable id: 16 hex digits of a hash of the implementation's
/// name, lane and kind and of every part of the key, by name.
std::string bucket_id(const Impl& impl, Kind kind, const BucketKey& key);

/// How many findings of a bucket had each degeneracy class, trait and case class.
struct Prevalence {
  std::uint64_t findings = 0;
  std::uint64_t degeneracy[std::size(kAllDegeneracies)] = {};
  std::uint64_t traits[std::size(kAllTraits)] = {};
  std::uint64_t case_classes[64] = {};
  void add(const Shared& s);
  void add(const Prevalence& p);
  /// What at least `share` of the findings had.
  Shared at_least(double share) const;
};
/// A bucket's "mostly": what 90% of its findings had.
inline constexpr double kMostlyShare = 0.9;

/// A person's name for the bucket: "misclassified on-edge huge; always:
/// clockwise; mostly: collinear-edges" (mostly: in 90% of its findings, not all).
std::string bucket_label(const BucketKey& key, const Shared& always, const Shared& mostly = {});
/// The label's part after the key: "; always: ...; mostly: ..." (or "").
std::string shared_label(const BucketKey& key, const Shared& always, const Shared& mostly);

/// The key as JSON: classes, location, band (names).
nlohmann::json bucket_key_json(const BucketKey& key);
/// What is shared as JSON: degeneracy, traits, case_classes (names).
nlohmann::json shared_json(const Shared& s);

}  // namespace polyaudit
