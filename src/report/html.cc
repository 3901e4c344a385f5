#include "report/html.h"

#include <set>

#include <fmt/format.h>

#include "polyaudit/build_info.h"
#include "report/buckets.h"
#include "report/formats.h"
#include "report/grid.h"
#include "report/report.h"
#include "report/svg.h"

namespace polyaudit {
namespace {

std::string escape(std::string_view s) { return xml_escape(std::string(s)); }

constexpr const char* kStyle = R"(
body{font:14px/1.4 system-ui,sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}
th{background:#eee;cursor:pointer}td.n{text-align:right}.new{color:#b00;font-weight:bold}
section.target{margin:1.5em 0;border-top:2px solid #888}details svg{max-width:100%;height:auto;background:#fff}
.maps svg{width:320px;height:auto;margin-right:1em}pre{background:#f6f6f6;padding:.5em;overflow:auto}
)";

// Filter by implementation and class, sort a bucket table by a column's header.
constexpr const char* kScript = R"(
window.addEventListener('error',function(e){
  var p=document.getElementById('script-errors'); if(!p) return;
  p.textContent+=e.message+'\n'; p.dataset.errors=String(Number(p.dataset.errors)+1); p.style.display='';
});
function applyFilter(){
  var impl=document.getElementById('impl').value, cls=document.getElementById('cls').value;
  document.querySelectorAll('section.target').forEach(function(s){
    s.style.display=(!impl||s.dataset.impl===impl)?'':'none';
  });
  document.querySelectorAll('tr.bucket').forEach(function(r){
    r.style.display=(!cls||r.dataset.classes.split(' ').indexOf(cls)>=0)?'':'none';
  });
}
function sortBy(th){
  var table=th.closest('table'), k=th.cellIndex, num=th.dataset.num==='1';
  var rows=Array.prototype.slice.call(table.querySelectorAll('tr.bucket'));
  var dir=th.dataset.dir==='asc'?-1:1; th.dataset.dir=dir>0?'asc':'desc';
  rows.sort(function(a,b){
    var x=a.cells[k].textContent, y=b.cells[k].textContent;
    return dir*(num?(parseFloat(x)-parseFloat(y)):x.localeCompare(y));
  });
  rows.forEach(function(r){table.tBodies[0].appendChild(r);});
}
document.addEventListener('DOMContentLoaded',function(){
  // A link may carry the filter: report.html#impl=NAME&class=CLASS
  var q=new URLSearchParams(location.hash.slice(1));
  if(q.get('impl')) document.getElementById('impl').value=q.get('impl');
  if(q.get('class')) document.getElementById('cls').value=q.get('class');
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

std::string bucket_row(const Target& t, const Bucket& b, std::string_view state, bool picture) {
  std::string witness = escape(replay_token(b.witness, t));
  if (picture) {
    SvgOptions so;
    so.impl = t.impl;
    so.half_width = 4;
    witness = fmt::format("<details><summary>{}{}</summary>{}</details>", witness,
                          b.witness.minimized ? "" : " (as found)", case_svg(b.witness.value, so));
  }
  return fmt::format(
      R"(<tr class="bucket" data-classes="{}"><td><code>{}</code></td><td class="n">{}</td><td>{}</td><td class="n">{}</td><td class="{}">{}</td><td>{}</td></tr>)"
      "\n",
      escape(fmt::format("{}", fmt::join(mismatch_names(b.key.classes), " "))), b.id, b.count, escape(b.label()),
      b.first_index, state == "new" ? "new" : "", state, witness);
}

std::string danger_maps(const Impl& impl) {
  std::string out = R"(<div class="maps">)";
  for (bool near_vertex : {false, true}) out += map_svg(implementation_map(impl, near_vertex, 40));
  return out + "</div>\n";
}

}  // namespace

std::string report_html(const std::vector<Target>& targets, const CampaignResult& r, const Baseline* baseline) {
  std::size_t total = 0, mismatches = 0, cases = 0;
  std::set<std::string> impls, classes;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const TargetStats& s = r.stats[t];
    total += s.buckets.size(), mismatches += s.mismatches, cases += s.cases;
    impls.insert(targets[t].impl->name);
    for (const auto& [id, b] : s.buckets)
      for (const std::string& c : mismatch_names(b.key.classes)) classes.insert(c);
  }
  const bool every_picture = total <= kHtmlAllPictures;
  std::string body = fmt::format(
      "<pre id=\"script-errors\" data-errors=\"0\" style=\"display:none\"></pre>\n<h1>polyaudit report</h1>\n<p "
      "id=\"summary\">polyaudit {}: {} cases, {} mismatches in <b>{} distinct "
      "buckets</b>{}, {} targets, {:.1f} s; oracle disagreements: {}.</p>\n",
      build::version, cases, mismatches, total,
      baseline ? fmt::format(", <b class=\"new\">{} new since the baseline</b>", new_bucket_count(targets, r, baseline))
               : "",
      targets.size(), r.seconds, r.oracle_disagreements);
  if (!every_picture)
    body += fmt::format(
        "<p>{} buckets: witnesses are drawn for the largest {} of each target (`polyaudit show` draws "
        "any other).</p>\n",
        total, kHtmlPicturesPerTarget);
  body += fmt::format(
      "<p>Implementation <select id=\"impl\">{}</select> class <select id=\"cls\">{}</select> (click a column "
      "header to sort)</p>\n",
      options(impls, "all"), options(classes, "all"));
  std::set<std::string> mapped;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const Target& tg = targets[t];
    const TargetStats& s = r.stats[t];
    const BucketDiff d = diff_buckets(tg, s, baseline);
    body += fmt::format(
        "<section class=\"target\" data-impl=\"{0}\" data-kind=\"{1}\">\n<h2>{0} &middot; {1}</h2>\n<p>{2} cases, {3} "
        "mismatches, {4} distinct buckets</p>\n",
        escape(tg.impl->name), name(tg.kind), s.cases, s.mismatches, s.buckets.size());
    body +=
        "<table class=\"buckets\"><thead><tr><th>bucket</th><th data-num=\"1\">count</th><th>label</th><th "
        "data-num=\"1\">first case</th><th>baseline</th><th>witness</th></tr></thead><tbody>\n";
    std::size_t drawn = 0;
    for (const Bucket* b : buckets_by_count(s.buckets))
      body += bucket_row(tg, *b, baseline ? baseline_state(baseline, d, b) : "",
                         every_picture || drawn++ < kHtmlPicturesPerTarget);
    for (const nlohmann::json& gone : d.absent)
      body += fmt::format(
          R"(<tr class="bucket" data-classes=""><td><code>{}</code></td><td class="n">0</td><td>{}</td><td class="n"></td><td>fixed</td><td></td></tr>)"
          "\n",
          escape(gone["id"].get<std::string>()), escape(gone.value("label", "")));
    body += "</tbody></table>\n";
    // One pair of danger maps per implementation, under its first target
    if (mapped.insert(tg.impl->name).second) body += danger_maps(*tg.impl);
    body += "</section>\n";
  }
  const std::string affine = affine_table(targets, r);
  if (!affine.empty())
    body += "<section id=\"affine\"><h2>Affine pipelines</h2><pre>" + escape(affine) + "</pre></section>\n";
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>polyaudit report</title>\n"
      "<style>{}</style>\n<script>{}</script></head>\n<body>\n{}</body></html>\n",
      kStyle, kScript, body);
}

}  // namespace polyaudit
