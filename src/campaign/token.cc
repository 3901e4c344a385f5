#include "campaign/token.h"

#include <charconv>
#include <vector>

#include <fmt/format.h>

#include "generate/trivial.h"

namespace polyaudit {
namespace {

constexpr std::string_view kGuidance =
    "the case itself is kept with the finding (the log record's \"case\", the corpus entry, the report's "
    "witness): evaluate that instead";

std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> out;
  for (std::size_t at = 0;;) {
    const std::size_t colon = s.find(':', at);
    out.push_back(s.substr(at, colon == std::string_view::npos ? std::string_view::npos : colon - at));
    if (colon == std::string_view::npos) return out;
    at = colon + 1;
  }
}

std::optional<std::uint64_t> number(std::string_view s) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<FindingSource> parse_source(std::string_view s) {
  for (FindingSource f : kAllFindingSources)
    if (f != FindingSource::generated_case && f != FindingSource::probe && name(f) == s) return f;
  return std::nullopt;
}

std::optional<Rewrite> rewrite_of(FindingSource s) {
  for (Rewrite r : kAllRewrites)
    if (source_of(r) == s) return r;
  return std::nullopt;
}

}  // namespace

std::string to_string(const ReplayToken& t) {
  const bool probe = t.source == FindingSource::probe;
  std::string out = fmt::format("g{}:{}:{}:{}", t.generator_version,
                                probe ? std::string("probe") : std::to_string(t.seed), t.index, name(t.kind));
  if (t.float_inputs) out += ":float";
  if (t.uniform && !probe) out += ":uniform";
  if (!probe && t.source != FindingSource::generated_case) out += fmt::format(":{}", name(t.source));
  return out;
}

std::optional<ReplayToken> parse_token(std::string_view text, std::string* err) {
  const std::vector<std::string_view> f = split(text);
  const auto fail = [&](const std::string& why) {
    *err = fmt::format("replay token '{}': {}", text, why);
    return std::nullopt;
  };
  if (f.empty() || f[0].size() < 2 || f[0][0] != 'g' || !number(f[0].substr(1)))
    return fail(
        fmt::format("no generator version ('g{}:' first): it was minted before tokens carried one, by a "
                    "generator that may give another case; {}",
                    kGeneratorVersion, kGuidance));
  ReplayToken t;
  t.generator_version = int(*number(f[0].substr(1)));
  if (t.generator_version != kGeneratorVersion)
    return fail(
        fmt::format("minted by generator version {}, and this polyaudit has version {}: the same token "
                    "names another case here; {}",
                    t.generator_version, kGeneratorVersion, kGuidance));
  if (f.size() < 4) return fail("expected gVERSION:SEED:INDEX:KIND[:float][:uniform][:SOURCE]");
  const bool probe = f[1] == "probe";
  const std::optional<std::uint64_t> seed = probe ? std::optional<std::uint64_t>(0) : number(f[1]);
  const std::optional<std::uint64_t> index = number(f[2]);
  const std::optional<Kind> kind = parse_kind(f[3]);
  if (!seed) return fail(fmt::format("SEED '{}' is not a non-negative integer", f[1]));
  if (!index) return fail(fmt::format("INDEX '{}' is not a non-negative integer", f[2]));
  if (!kind) return fail(fmt::format("unknown kind '{}'", f[3]));
  t.seed = *seed, t.index = *index, t.kind = *kind;
  if (probe) t.source = FindingSource::probe;
  std::size_t at = 4;
  if (at < f.size() && f[at] == "float") t.float_inputs = true, ++at;
  if (!probe && at < f.size() && f[at] == "uniform") t.uniform = true, ++at;
  if (!probe && at < f.size()) {
    const std::optional<FindingSource> s = parse_source(f[at]);
    if (!s)
      return fail(
          fmt::format("unknown field '{}' (float, uniform, or a source: rotate, reverse, scale, cells, "
                      "transformed-mesh, repeat)",
                      f[at]));
    t.source = *s, ++at;
  }
  if (at < f.size()) return fail(fmt::format("unexpected field '{}'", f[at]));
  return t;
}

std::optional<Case> token_case(const ReplayToken& t, const RayRange& range, std::string* err) {
  const std::string token = to_string(t);
  if (t.source == FindingSource::probe) {
    std::vector<Case> trivial = trivial_cases(t.kind, range);
    if (t.index >= trivial.size()) {
      *err = fmt::format("replay token '{}': {} has {} trivial cases", token, name(t.kind), trivial.size());
      return std::nullopt;
    }
    return trivial[t.index];
  }
  if (t.source == FindingSource::cells || t.source == FindingSource::transformed_mesh) {
    if (!has_cells_checks(t.kind) || t.uniform) {
      *err = fmt::format("replay token '{}': no cells cases for {}{}", token, name(t.kind),
                         t.uniform ? " under the uniform generator" : "");
      return std::nullopt;
    }
    GeneratedCells g = generate_cells(t.kind, t.seed, t.index, t.float_inputs);
    if (g.transformed != (t.source == FindingSource::transformed_mesh)) {
      *err = fmt::format("replay token '{}': cells case {} is {}a transformed mesh", token, t.index,
                         g.transformed ? "" : "not ");
      return std::nullopt;
    }
    return std::move(g.value);
  }
  Generated g = generate(t.kind, t.seed, t.index, GenOptions{t.float_inputs, t.uniform});
  const std::optional<Rewrite> r = rewrite_of(t.source);
  if (!r) return std::move(g.value);
  Case rewritten;
  if (!rewrite_case(g.value, *r, t.index, &rewritten)) {
    *err = fmt::format("replay token '{}': the {} rewrite does not apply to this case", token, name(*r));
    return std::nullopt;
  }
  return rewritten;
}

}  // namespace polyaudit
