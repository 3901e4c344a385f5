#!/usr/bin/env bash
# Trust, on exact controls (tests/plugins/exact.c): every finding on a
# correct plugin would be a false report. Non-answers are never compared,
# declared t ranges hold everywhere, the probe refuses only a wrong ABI,
# refusals are counted, baselines rerun like for like, table entries are
# named every way polyaudit prints them.
# Usage: trust_test.sh POLYAUDIT EXACT_SO EXAMPLES_DIR
set -u
HERE="$(cd "$(dirname "$0")" && pwd)"
. "$HERE/lib.sh"
PA="$(abs "$1")"; LIB="$(abs "$2")"; EX="$(cd "$3" && pwd)"
enter_workdir
check() {  # check NAME COMMAND...: passes when the command succeeds
  if "${@:2}" > /dev/null 2>&1; then pass=$((pass + 1)); else echo "FAIL $1"; failures=$((failures + 1)); fi
}
# report REPORT EXPR: EXPR on the report's first result (r) and the whole report (j)
report() { python3 -c "import json,sys; j=json.load(open('$1')); r=j['results'][0]; sys.exit(not ($2))"; }
only() {  # only REPORT CLASS...: every class count outside CLASS... is 0
  local allowed; allowed="$(printf '"%s",' "${@:2}")"
  report "$1" "all(n == 0 for c, n in r['by_class'].items() if c not in [$allowed])"
}

# 1. A timed-out call is never compared: an exact plugin slow on 1 call in 16 has only timeouts,
#    in the per-case check, the rewrites (inconsistent) and the cells checks (watertight, partition)
expect slow-ray 1 'mismatch: timeout plugin:exact-ray-slow' -- "$PA" audit --verbose --plugin "$LIB:exact-ray-slow" \
  --timeout-ms 100 --cases 512 --report slow-ray.json --log slow-ray.jsonl --no-minimize
check slow-ray-only-timeouts only slow-ray.json timeout
check slow-ray-timeouts report slow-ray.json 'r["by_class"].get("timeout", 0) > 0'
check slow-ray-cells-unanswered report slow-ray.json 'r["cells_unanswered"] > 0 and r["cells_checked"] > 0'
check slow-ray-log-no-pairs python3 -c '
import json, sys
for line in open("slow-ray.jsonl"):
    r = json.loads(line)
    if r.get("record") == "bucket-count": continue
    sys.exit(r["classes"] != ["timeout"])'
expect slow-point 1 'mismatch: timeout plugin:exact-point-slow' -- "$PA" audit --verbose --plugin "$LIB:exact-point-slow" \
  --timeout-ms 100 --cases 512 --report slow-point.json --no-minimize
check slow-point-only-timeouts only slow-point.json timeout
check slow-point-cells-unanswered report slow-point.json 'r["cells_unanswered"] > 0'
expect slow-barycentric 1 'mismatch: timeout plugin:exact-barycentric-slow' -- "$PA" audit --verbose \
  --plugin "$LIB:exact-barycentric-slow" --timeout-ms 100 --cases 512 --report slow-bary.json --no-minimize
check slow-barycentric-only-timeouts only slow-bary.json timeout

# 2. Declared t ranges everywhere: exact controls with t in (1e-4, 4], double and float, over 10^5 cases
for entry in exact-ray-eps exact-ray-eps-f32; do
  expect "$entry" 0 'oracle disagreements: 0' -- "$PA" audit --plugin "$LIB:$entry" --cases 100000 --report "$entry.json"
  check "$entry-clean" report "$entry.json" 'r["mismatches"] == 0 and j["oracle_disagreements"] == 0 and r["cells_checked"] > 0'
done
# A shadow ray or segment test (t in (0, 1]): the probe's hit lies inside its range
expect segment 0 'plugin:exact-segment' -- "$PA" audit --plugin "$LIB:exact-segment" --cases 20000 --report segment.json
check segment-clean report segment.json 'r["mismatches"] == 0 and r["t_range"]["max"] == "0x1p+0"'
# An exact t = 0 answered 2^-1000: within an ulp of the ray's extent, no t-error
expect t0-tiny 0 'plugin:exact-ray-t0-tiny' -- "$PA" audit --plugin "$LIB:exact-ray-t0-tiny" --cases 20000 --report t0.json
check t0-no-t-error report t0.json 'r["by_class"].get("t-error", 0) == 0'

# 3. The probe checks the signature, not the code: holes ignored is a finding, with one console line
expect holes-ignored 1 'polyaudit: plugin:multipolygon-ignores-holes fails a trivial case: on the point \(4, 4\)' -- \
  "$PA" audit --plugin "$LIB:multipolygon-ignores-holes" --cases 2048 --report holes.json --log holes.jsonl
check holes-misclassified report holes.json 'r["by_class"].get("misclassified", 0) > 0'
# ... and the trivial case itself is its first witness, token g4:probe:1 (the point in the hole)
check holes-probe-witness grep -q '"token":"g4:probe:1:point-in-multipolygon"' holes.jsonl
check holes-probe-first report holes.json 'any(w["token"] == "g4:probe:1:point-in-multipolygon" for w in r["witnesses"])'
# replay reports a deliberately changed plugin, never refuses it: record exact-segment's answers, replay always-misses
printf '%s\n' '{"kind":"ray-triangle","triangle":[[0,0,0],[4,0,0],[0,4,0]],"ray":{"origin":[1,1,0.5],"direction":[0,0,-1]}}' > hit.json
expect corpus-of-plugin 0 'corpus: 1 added' -- "$PA" corpus add hit.json --dir corpus --no-minimize --plugin "$EX/libexample_ray_moller.so:moller_trumbore=ray" --test ray-triangle
expect replay-changed 1 'answers\.plugin:ray: expected .*received \{"hit":"miss"\}' -- \
  "$PA" replay corpus --plugin "$LIB:always-misses=ray" --policy closed
# a plugin entry requires only the plugins' answers: a built-in's changed answer is informative
python3 - corpus <<'PY'
import glob, json, sys
path = glob.glob(sys.argv[1] + "/ray-triangle/*.json")[0]
e = json.load(open(path))
e["answers"]["moller-trumbore/double"] = {"hit": "miss"}
json.dump(e, open(path, "w"), indent=1)
PY
expect replay-builtin-informative 0 'informative: a built-in beside the plugins' -- \
  "$PA" replay corpus --plugin "$EX/libexample_ray_moller.so:moller_trumbore=ray" --test ray-triangle

# 8. Refusals: counted, never compared; a finding only inside a declared domain
expect refusals-counted 0 'polyaudit: plugin:exact-point-refuses-repeats refused [1-9][0-9]* of [0-9]+ point-in-polygon cases \(no declared domain' -- "$PA" audit --plugin "$LIB:exact-point-refuses-repeats" \
  --cases 8192 --report refuse.json
check refusals-no-findings report refuse.json 'r["refusals"] > 0 and r["mismatches"] == 0'
expect refusals-outside-domain 0 'plugin:exact-point-refuses-repeats' -- "$PA" audit --plugin "$LIB:exact-point-refuses-repeats" \
  --domain simple --cases 8192 --report refuse-simple.json
check refusals-none-when-simple report refuse-simple.json 'r["refusals"] == 0 and r["mismatches"] == 0'
expect refused-inside-domain 1 'mismatch: refused plugin:exact-point-refuses-repeats' -- "$PA" audit --verbose \
  --plugin "$LIB:exact-point-refuses-repeats" --domain finite --cases 8192 --report refuse-finite.json
check refused-only only refuse-finite.json refused
# the OGC domain `valid`, decided exactly: an exact multipolygon plugin in it has nothing to report
expect valid-domain 0 'plugin:exact-multipolygon' -- "$PA" audit --plugin "$LIB:exact-multipolygon" --domain valid \
  --cases 8192 --report valid.json
check valid-skips report valid.json 'r["domain"]["skipped"] > 0 and r["cases"] > 0 and r["mismatches"] == 0'
# the multipolygon generators emit repeated rings and GeoJSON-closed rings
expect mp-classes 1 'point-in-multipolygon' -- "$PA" audit --impl crossing-parity/double --test point-in-multipolygon \
  --cases 4096 --report mp.json
check repeated-and-closed-rings report mp.json 'r["cases_by_class"]["repeated-ring"] > 0 and r["cases_by_class"]["closed-ring"] > 0'

# 5. Reproducible baselines: without --seconds a baseline reruns its seed and case count
"$PA" audit --plugin "$EX/libexample_point_crossing.so:crossing_test" --test point-in-polygon --policy half-open \
  --cases 3000 --seed 7 --report base.json > /dev/null 2>&1
expect baseline-rerun 0 'polyaudit: 0 new bugs \(0 new buckets\) since the baseline' -- "$PA" audit --plugin \
  "$EX/libexample_point_crossing.so:crossing_test" --test point-in-polygon --policy half-open --baseline base.json --report rerun.json
check baseline-same-run python3 -c 'import json; a=json.load(open("base.json")); b=json.load(open("rerun.json")); exit(not (a["seed"]==b["seed"]==7 and a["results"][0]["cases"]==b["results"][0]["cases"]))'
expect baseline-timed-warns 1 'new. buckets may be rarer ones, not regressions' -- "$PA" audit --plugin \
  "$EX/libexample_point_crossing.so:crossing_test" --test point-in-polygon --policy half-open --baseline base.json --seconds 1

# 6. Naming: a table entry by descriptor name, by index, by its function's symbol; --impl plugin:NAME; list --plugin
expect list-plugin 0 'plugin:exact-ray-eps +double +reports-boundary .*t in \(0.0001, 4\]' -- "$PA" list --plugin "$LIB"
expect by-name 0 'plugin:exact-ray-eps .*t in \(0.0001, 4\]' -- "$PA" list --plugin "$LIB:exact-ray-eps"
expect by-index 0 'plugin:exact-ray-eps .*polyaudit_plugins\[0\]' -- "$PA" list --plugin "$LIB:polyaudit_plugins[0]"
expect by-symbol 0 'plugin:exact-ray-eps .*t in \(0.0001, 4\]' -- "$PA" list --plugin "$LIB:exact_ray_eps"
expect unknown-entry 2 "no symbol or table entry 'exact-ray-epsilon'.*exact-ray-eps" -- "$PA" list --plugin "$LIB:exact-ray-epsilon"
expect impl-plugin-filters 0 '1 targets' -- "$PA" audit --plugin "$LIB" --impl plugin:exact-segment --cases 256 --quiet
expect impl-without-lane 1 'polyaudit: [0-9]+ cases, .* 3 targets' -- "$PA" audit --impl crossing-parity \
  --test point-in-polygon --cases 64
expect impl-nearest 2 '--impl crosing-parity: no implementation matches; nearest: crossing-parity' -- \
  "$PA" audit --impl crosing-parity --cases 64

# 7. Capture files are removed at exit unless they hold output
mkdir -p tmp
TMPDIR="$PWD/tmp" "$PA" audit --plugin "$LIB:exact-segment" --cases 256 --quiet > /dev/null 2>&1
check no-empty-capture-left [ -z "$(ls tmp)" ]

echo "trust: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
