#include "report/html.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "cases/case_json.h"
#include "cases/hexfloat.h"
#include "oracle/truth.h"
#include "polyaudit/build_info.h"
#include "report/buckets.h"
#include "report/bugs.h"
#include "report/each_target.h"
#include "report/formats.h"
#include "report/grid.h"
#include "report/report.h"
#include "report/svg.h"

namespace polyaudit {
namespace {

std::string escape(std::string_view s) { return xml_escape(std::string(s)); }

constexpr const char* kStyle = R"(
body{font:14px/1.4 system-ui,sans-serif;margin:1.5em;color:#222;max-width:1400px}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}
th{background:#eee;cursor:pointer}td.n{text-align:right}.new{color:#b00;font-weight:bold}td.zero{color:#bbb}
section.target{margin:1.5em 0;border-top:2px solid #888}nav#toc ol{columns:2}
svg{max-width:100%;height:auto;background:#fff}figure{margin:.5em 0;max-width:900px}
.bug{border:1px solid #ccc;border-radius:4px;padding:.5em 1em;margin:.8em 0}.bug h4{margin:.2em 0}
.maps{display:flex;flex-wrap:wrap;gap:1em}.maps figure{flex:1 1 420px}
pre{background:#f6f6f6;padding:.5em;overflow:auto;white-space:pre-wrap;word-break:break-all}
)";

// Filter by implementation and class, sort a table by a column's header, and
// measure every picture against its container (data-overflow on <body>).
constexpr const char* kScript = R"(
window.addEventListener('error',function(e){
  var p=document.getElementById('script-errors'); if(!p) return;
  p.textContent+=e.message+'\n'; p.dataset.errors=String(Number(p.dataset.errors)+1); p.style.display='';
});
function applyFilter(){
  var impl=document.getElementById('impl').value, cls=document.getElementById('cls').value;
  document.querySelectorAll('section.target,tr.overview').forEach(function(s){
    s.style.display=(!impl||s.dataset.impl===impl)?'':'none';
  });
  document.querySelectorAll('tr.bucket,div.bug').forEach(function(r){
    r.style.display=(!cls||r.dataset.classes.split(' ').indexOf(cls)>=0)?'':'none';
  });
}
function sortBy(th){
  var table=th.closest('table'), k=th.cellIndex, num=th.dataset.num==='1';
  var rows=Array.prototype.slice.call(table.tBodies[0].rows);
  var dir=th.dataset.dir==='asc'?-1:1; th.dataset.dir=dir>0?'asc':'desc';
  rows.sort(function(a,b){
    var x=a.cells[k].textContent, y=b.cells[k].textContent;
    return dir*(num?(parseFloat(x)-parseFloat(y)):x.localeCompare(y));
  });
  rows.forEach(function(r){table.tBodies[0].appendChild(r);});
}
function measure(){
  var over=0, drawn=0;
  document.querySelectorAll('svg').forEach(function(s){
    var w=s.getBoundingClientRect().width; if(!w) return;
    drawn++; if(w>s.parentElement.getBoundingClientRect().width+0.5) over++;
  });
  document.body.dataset.pictures=String(drawn); document.body.dataset.overflow=String(over);
}
document.addEventListener('DOMContentLoaded',function(){
  // A link may carry the filter: report.html#impl=NAME&class=CLASS
  var q=new URLSearchParams(location.hash.slice(1));
  if(q.get('impl')) document.getElementById('impl').value=q.get('impl');
  if(q.get('class')) document.getElementById('cls').value=q.get('class');
  measure();
  applyFilter();
  document.getElementById('impl').addEventListener('change',applyFilter);
  document.getElementById('cls').addEventListener('change',applyFilter);
  document.querySelectorAll('th').forEach(function(th){th.addEventListener('click',function(){sortBy(th);});});
  document.body.dataset.ready='1';
});
)";

std::string options(const std::set<std::string>& values, const char* all) {
  std::string out = fmt::format(R"(<option value="">{}</option>)", all);
  for (const std::string& v : values) out += fmt::format(R"(<option value="{0}">{0}</option>)", escape(v));
  return out;
}

std::string classes_attr(Mismatches m) { return escape(fmt::format("{}", fmt::join(mismatch_names(m), " "))); }

std::string bucket_row(const Target& t, const Bucket& b, std::string_view state) {
  return fmt::format(
      R"(<tr class="bucket" data-classes="{}"><td><code>{}</code></td><td class="n">{}</td><td>{}</td><td class="n">{}</td><td class="{}">{}</td><td><code>{}</code>{}</td></tr>)"
      "\n",
      classes_attr(b.key.classes), b.id, b.count, escape(b.label()), b.first_index, state == "new" ? "new" : "", state,
      escape(replay_token(b.witness, t)), b.witness.minimized ? "" : " (as found)");
}

/// The case's JSON with every hexfloat coordinate also as a decimal (17 digits).
nlohmann::json with_decimals(const nlohmann::json& j) {
  if (j.is_array() || j.is_object()) {
    nlohmann::json out = j;
    for (auto& v : out) v = with_decimals(v);
    return out;
  }
  if (!j.is_string()) return j;
  const std::string text = j.get<std::string>();
  double d = 0;
  std::string err;
  if (text.find("0x") == std::string::npos || !parse_double(text, &d, &err)) return j;
  return decimal17(d);
}

/// A bug: its label, bands and counts, its witness drawn, the exact and the
/// received answers, the coordinates as hexfloats and decimals, the token.
std::string bug_block(const Target& t, const Bug& bug, std::string_view state, bool picture) {
  const Finding& w = bug.witness->witness;
  std::string bands;
  for (const auto& [band, n] : bug.bands) bands += fmt::format("{}{} {}", bands.empty() ? "" : ", ", name(band), n);
  std::string out = fmt::format(
      "<div class=\"bug\" id=\"bug-{0}\" data-classes=\"{1}\"><h4><code>{0}</code> {2}</h4>\n"
      "<p>{3} findings in {4} bucket{5} ({6}){7}{8}{9}</p>\n",
      bug.id, classes_attr(bug.classes), escape(bug.label()), bug.count, bug.buckets.size(),
      bug.buckets.size() == 1 ? "" : "s", bands, bug.range_limit ? "; a range limit" : "",
      bug.echo_count ? fmt::format("; and {} inconsistencies of its rewrites", bug.echo_count) : "",
      state.empty() ? "" : fmt::format("; baseline: <span class=\"{}\">{}</span>", state == "new" ? "new" : "", state));
  out += fmt::format(
      "<table class=\"answers\"><tr><th>exact</th><td><code>{}</code></td></tr><tr><th>received</th><td><code>{}</code>"
      "</td></tr></table>\n",
      escape(truth_to_json(w.truth, t.impl->fill_rule).dump()), escape(answer_to_json(t.kind, w.got).dump()));
  const nlohmann::json c = case_to_json(w.value);
  out += fmt::format(
      "<p>Reproduce: <code>polyaudit eval --token {}</code>{}</p>\n<details class=\"coords\"><summary>coordinates "
      "(hexfloat, then decimal)</summary><pre>{}</pre><pre>{}</pre></details>\n",
      escape(replay_token(w, t)), w.minimized ? " (witness minimized)" : " (witness as found)", escape(c.dump()),
      escape(with_decimals(c).dump()));
  if (picture) {
    SvgOptions so;
    so.impl = t.impl;
    so.half_width = 4;
    out += "<figure class=\"witness\">" + case_svg(w.value, so) + "</figure>\n";
  }
  return out + "</div>\n";
}

/// Findings per magnitude band and location class, as an inline SVG heat table.
std::string findings_plot(const TargetStats& s) {
  constexpr MagnitudeBand kBands[] = {MagnitudeBand::subnormal, MagnitudeBand::tiny, MagnitudeBand::normal,
                                      MagnitudeBand::huge, MagnitudeBand::overflowing};
  constexpr LocationClass kLocations[] = {LocationClass::strict,  LocationClass::near_edge, LocationClass::near_vertex,
                                          LocationClass::on_edge, LocationClass::on_vertex, LocationClass::on_face};
  std::uint64_t counts[std::size(kLocations)][std::size(kBands)] = {}, most = 1;
  for (const auto& [id, b] : s.buckets)
    for (std::size_t l = 0; l < std::size(kLocations); ++l)
      for (std::size_t k = 0; k < std::size(kBands); ++k)
        if (b.key.location == kLocations[l] && b.key.band == kBands[k]) most = std::max(most, counts[l][k] += b.count);
  constexpr int left = 100, top = 34, cw = 96, ch = 24;
  const int width = left + cw * int(std::size(kBands)) + 10, height = top + ch * int(std::size(kLocations)) + 10;
  std::string svg = fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" class="plot" width="{0}" height="{1}" viewBox="0 0 {0} {1}" font-family="monospace" font-size="11"><text x="4" y="14">findings per magnitude band (columns) and location class (rows)</text>)",
      width, height);
  for (std::size_t k = 0; k < std::size(kBands); ++k)
    svg += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle">{}</text>)", left + cw * int(k) + cw / 2, top - 4,
                       name(kBands[k]));
  for (std::size_t l = 0; l < std::size(kLocations); ++l) {
    svg += fmt::format(R"(<text x="4" y="{}">{}</text>)", top + ch * int(l) + 16, name(kLocations[l]));
    for (std::size_t k = 0; k < std::size(kBands); ++k) {
      const std::uint64_t n = counts[l][k];
      // Shade by the logarithm of the count: one bucket of millions does not wash out the others
      const double share = n ? std::log1p(double(n)) / std::log1p(double(most)) : 0;
      const int shade = 255 - int(std::lround(180 * share));
      svg += fmt::format(
          R"~(<rect x="{}" y="{}" width="{}" height="{}" fill="rgb(255,{},{})" stroke="#ccc"/><text x="{}" y="{}" text-anchor="middle">{}</text>)~",
          left + cw * int(k), top + ch * int(l), cw, ch, shade, shade, left + cw * int(k) + cw / 2,
          top + ch * int(l) + 16, n ? std::to_string(n) : "");
    }
  }
  return svg + "</svg>\n";
}

std::string danger_maps(const Impl& impl, MapTruths& truths) {
  std::string out = R"(<div class="maps">)";
  for (bool near_vertex : {false, true})
    out +=
        "<figure class=\"map\">" + map_svg(implementation_map(impl, near_vertex, kHtmlMapSize, &truths)) + "</figure>";
  return out + "</div>\n";
}

/// The overview: a row per target, its figures and its findings per class, each cell a link to its section.
std::string overview(const std::vector<Target>& targets, const CampaignResult& r,
                     const std::vector<std::vector<Bug>>& bugs) {
  std::vector<std::size_t> shown;  // the classes any target found
  for (std::size_t c = 0; c < std::size(kAllMismatches); ++c)
    if (std::any_of(r.stats.begin(), r.stats.end(), [&](const TargetStats& s) { return s.by_class[c] > 0; }))
      shown.push_back(c);
  std::string out =
      "<section id=\"overview\"><h2>Overview</h2>\n<table id=\"overview-matrix\"><thead><tr><th>implementation</th>"
      "<th>test</th><th data-num=\"1\">cases</th><th data-num=\"1\">bugs</th><th data-num=\"1\">range limits</th>";
  for (std::size_t c : shown) out += fmt::format("<th data-num=\"1\">{}</th>", name(kAllMismatches[c]));
  out += "</tr></thead><tbody>\n";
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const auto limits = std::count_if(bugs[t].begin(), bugs[t].end(), [](const Bug& b) { return b.range_limit; });
    const auto cell = [&](std::uint64_t n) {
      return n ? fmt::format("<td class=\"n\"><a href=\"#t-{}\">{}</a></td>", t, n) : "<td class=\"n zero\">0</td>";
    };
    out += fmt::format(
        "<tr class=\"overview\" data-impl=\"{0}\"><td><a href=\"#t-{2}\">{0}</a></td><td>{1}</td>"
        "<td class=\"n\">{3}</td>",
        escape(targets[t].impl->name), name(targets[t].kind), t, r.stats[t].cases);
    out += cell(bugs[t].size() - std::size_t(limits)) + cell(std::size_t(limits));
    for (std::size_t c : shown) out += cell(r.stats[t].by_class[c]);
    out += "</tr>\n";
  }
  return out + "</tbody></table></section>\n";
}

/// A target's section: its figures, plot, bugs and buckets, and its implementation's danger maps when
/// `maps` is given (their exact truths kept there for the next implementation's).
std::string target_section(const Target& tg, std::size_t t, const TargetStats& s, const std::vector<Bug>& bugs_of,
                           const Baseline* baseline, bool every_picture, MapTruths* maps) {
  std::string out;
  const BucketDiff d = diff_buckets(tg, s, baseline);
  const BugDiff bd = diff_bugs(tg, s, bugs_of, baseline);
  out += fmt::format(
      "<section class=\"target\" id=\"t-{5}\" data-impl=\"{0}\" data-kind=\"{1}\">\n<h2>{0} &middot; "
      "{1}</h2>\n<p>{2} "
      "cases, {3} mismatches, {6} bugs in {4} distinct buckets</p>\n",
      escape(tg.impl->name), name(tg.kind), s.cases, s.mismatches, s.buckets.size(), t, bugs_of.size());
  if (!s.buckets.empty()) out += "<figure class=\"plot\">" + findings_plot(s) + "</figure>\n";
  for (std::size_t k = 0; k < bugs_of.size(); ++k)
    out += bug_block(tg, bugs_of[k], baseline ? bug_state(bd, bugs_of[k]) : "",
                     every_picture || k < kHtmlPicturesPerTarget);
  for (const nlohmann::json& gone : bd.absent)
    out += fmt::format(
        "<div class=\"bug\" data-classes=\"\"><h4><code>{}</code> {}</h4><p>fixed since the baseline (or not "
        "reached)</p></div>\n",
        escape(gone["id"].get<std::string>()), escape(gone.value("label", "")));
  out += fmt::format(
      "<details class=\"buckets\"><summary>{} buckets</summary><table "
      "class=\"buckets\"><thead><tr><th>bucket</th><th "
      "data-num=\"1\">count</th><th>label</th><th data-num=\"1\">first "
      "case</th><th>baseline</th><th>witness</th></tr>"
      "</thead><tbody>\n",
      s.buckets.size());
  for (const Bucket* b : buckets_by_count(s.buckets))
    out += bucket_row(tg, *b, baseline ? baseline_state(baseline, d, b) : "");
  for (const nlohmann::json& gone : d.absent)
    out += fmt::format(
        R"(<tr class="bucket" data-classes=""><td><code>{}</code></td><td class="n">0</td><td>{}</td><td class="n"></td><td>fixed</td><td></td></tr>)"
        "\n",
        escape(gone["id"].get<std::string>()), escape(gone.value("label", "")));
  out += "</tbody></table></details>\n";
  if (maps) out += danger_maps(*tg.impl, *maps);
  return out + "</section>\n";
}

}  // namespace

std::string report_html(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline,
                        std::size_t* maps_not_drawn) {
  std::size_t buckets = 0, bug_total = 0, mismatches = 0, cases = 0;
  std::set<std::string> impls, classes;
  std::vector<std::vector<Bug>> bugs(targets.size());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const TargetStats& s = r.stats[t];
    bugs[t] = target_bugs(targets[t], s);
    buckets += s.buckets.size(), bug_total += bugs[t].size(), mismatches += s.mismatches, cases += s.cases;
    impls.insert(targets[t].impl->name);
    for (const auto& [id, b] : s.buckets)
      for (const std::string& c : mismatch_names(b.key.classes)) classes.insert(c);
  }
  const bool every_picture = bug_total <= kHtmlAllPictures;
  std::string body = fmt::format(
      "<pre id=\"script-errors\" data-errors=\"0\" style=\"display:none\"></pre>\n<h1>polyaudit report</h1>\n<p "
      "id=\"summary\">polyaudit {}: {} cases, {} mismatches: <b>{} bugs</b> in {} distinct buckets{}, {} targets, "
      "a {:.1f} s campaign; oracle disagreements: {} (must be 0).</p>\n",
      build::version, cases, mismatches, bug_total, buckets,
      baseline
          ? fmt::format(", <b class=\"new\">{} new bugs since the baseline</b>", new_bug_count(targets, r, baseline))
          : "",
      targets.size(), r.seconds, r.oracle_disagreements);
  body += fmt::format(
      "<p>Each bug's witness is drawn{}; every bucket is listed under its target, with its replay token "
      "(<code>polyaudit show</code> draws any of them).</p>\n",
      every_picture
          ? ""
          : fmt::format(" for the first {} bugs of each target ({} bugs in all)", kHtmlPicturesPerTarget, bug_total));
  // The table of contents
  body += "<nav id=\"toc\"><h2>Contents</h2><ol><li><a href=\"#overview\">Overview</a></li>\n";
  for (std::size_t t = 0; t < targets.size(); ++t)
    body += fmt::format("<li><a href=\"#t-{}\">{} &middot; {}</a> ({} bugs)</li>\n", t, escape(targets[t].impl->name),
                        name(targets[t].kind), bugs[t].size());
  const std::string affine = affine_table(targets, r);
  if (!affine.empty()) body += "<li><a href=\"#affine\">Affine pipelines</a></li>\n";
  body += "</ol></nav>\n" + overview(targets, r, bugs);
  body += fmt::format(
      "<p>Implementation <select id=\"impl\">{}</select> class <select id=\"cls\">{}</select> (click a column "
      "header to sort)</p>\n",
      options(impls, "all"), options(classes, "all"));
  // One pair of danger maps per implementation, under its first target
  std::set<std::string> mapped;
  std::vector<bool> with_maps(targets.size());
  for (std::size_t t = 0; t < targets.size(); ++t) with_maps[t] = mapped.insert(targets[t].impl->name).second;
  // The sections on every core, each worker with its own kept map truths; joined in target order
  std::vector<std::string> sections(targets.size());
  std::atomic<std::size_t> left_out{0};
  for_each_target<MapTruths>(targets.size(), [&](MapTruths& truths, std::size_t t) {
    const bool in_time = std::chrono::steady_clock::now() < r.timing.deadline;
    sections[t] = target_section(targets[t], t, r.stats[t], bugs[t], baseline, every_picture,
                                 with_maps[t] && in_time ? &truths : nullptr);
    if (with_maps[t] && !in_time) {
      ++left_out;
      sections[t].insert(sections[t].size() - std::string_view("</section>\n").size(),
                         fmt::format("<p class=\"maps-left-out\">Danger maps left out: the --seconds budget had run "
                                     "out (<code>polyaudit grid --impl {} --near edge --svg map.svg</code> draws "
                                     "one).</p>\n",
                                     escape(targets[t].impl->name)));
    }
  });
  if (maps_not_drawn) *maps_not_drawn = left_out;
  for (const std::string& section : sections) body += section;
  if (!affine.empty())
    body += "<section id=\"affine\"><h2>Affine pipelines</h2><pre>" + escape(affine) + "</pre></section>\n";
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
      "content=\"width=device-width\"><title>polyaudit "
      "report</title>\n<style>{}</style>\n<script>{}</script></head>\n"
      "<body>\n{}</body></html>\n",
      kStyle, kScript, body);
}

}  // namespace polyaudit
