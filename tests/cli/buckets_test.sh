#!/bin/bash
# Buckets end to end, on plugins: planted bugs are named by their trigger;
# bounded logs keep a few records per bucket and count the rest; merge adds
# counts up; baselines tell new from known bugs in every format (SARIF
# baselineState, JUnit per bug with junit-10.xsd's attributes, Markdown);
# --shard auto reads schedulers' array indices; a file-size limit stops a run
# cleanly, and its resume loses nothing; a path that cannot be written is
# refused before the run; the scale-out examples parse.
# usage: buckets_test.sh POLYAUDIT LIBTEST_CONTRACTS EXAMPLES_DIR SOURCE_DIR
set -u
source "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
CONTRACTS="$(abs "$2")"
EXAMPLES="$(abs "$3")"
SRC="$(abs "$4")"
enter_workdir

# The largest bucket of a report's only plugin target: its label
largest_label() { plugin_figure "$1" label; }

# 1. A planted bug that only one trait or band triggers is named by it
for planted in clockwise:clockwise signed_zero:signed-zero huge:huge near_parallel:nearly-parallel; do
  symbol="planted_${planted%%:*}" trigger="${planted##*:}"
  "$PA" audit --plugin "$CONTRACTS:$symbol" --cases 100000 --no-minimize --quiet --report "$symbol.json" > /dev/null 2>&1
  expect "planted $symbol: the largest bucket names $trigger" 0 "(^|[ ;:])$trigger( |;|$)" -- largest_label "$symbol.json"
done

# 1b. Bugs above buckets (report/bugs.h): each planted plugin's buckets fold into at most 5 bugs in the
# normal band; the largest names its trigger (planted_huge's: its band); no bug is made only of
# inconsistent (each echo folds into the bug its originals, or its rewrites' wrong answers, belong to);
# every bug lists real buckets, and its counts add up to theirs
for planted in clockwise:clockwise signed_zero:signed-zero huge:huge near_parallel:nearly-parallel; do
  symbol="planted_${planted%%:*}" trigger="${planted##*:}"
  expect "planted $symbol: its bugs" 0 '^ok$' -- python3 - "$symbol.json" "$trigger" <<'PY'
import json, sys
result = json.load(open(sys.argv[1]))["results"][0]
bugs, buckets = result["bugs"], {b["id"]: b for b in result["buckets"]}
normal = [b for b in bugs if not b["range_limit"]]
problems = []
if not 1 <= len(normal) <= 5: problems.append(f"{len(normal)} normal-band bugs")
if sys.argv[2] not in normal[0]["label"]: problems.append("largest: " + normal[0]["label"])
if any(b["classes"] == ["inconsistent"] for b in bugs): problems.append("an inconsistent-only bug")
if len(bugs) >= len(buckets): problems.append(f"{len(bugs)} bugs for {len(buckets)} buckets")
for b in bugs:
    own = [buckets[i] for i in b["buckets"]]
    if sum(x["count"] for x in own) != b["count"] or sum(b["bands"].values()) != b["count"]:
        problems.append("counts of " + b["id"])
    if sum(buckets[i]["count"] for i in b["echoes"]) != b["echo_count"]: problems.append("echoes of " + b["id"])
    if any(buckets[i]["key"]["classes"] != ["inconsistent"] for i in b["echoes"]): problems.append("echo " + b["id"])
    if b["range_limit"] != ("normal" not in b["bands"]): problems.append("range limit " + b["id"])
    if sum(b["locations"].values()) != b["count"]: problems.append("locations of " + b["id"])
    if len({buckets[i]["key"]["classes"] == b["classes"] for i in b["buckets"]}) != 1: problems.append("classes of " + b["id"])
ranks = [(b["range_limit"], -b["bands"].get("normal", 0), -b["count"]) for b in bugs]
if ranks != sorted(ranks): problems.append("not ranked")
print("ok" if not problems else problems)
PY
done
# 1c. Every bug's witness is minimized, rays included (the minimizer asks a plugin a pass's candidates in
# one round trip, and reaches every bug's witness before the other buckets'); no median over no witness
"$PA" audit --plugin "$EXAMPLES/libexample_ray_moller.so:moller_trumbore" --test ray-triangle --policy closed \
  --cases 20000 --quiet --report ray.json > ray.txt 2>&1
expect "a ray plugin: every bug's witness minimized" 0 '^ok$' -- python3 - ray.json <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
bugs, summary = report["results"][0]["bugs"], report["minimize"]["bugs"]
problems = [b["id"] for b in bugs if not b["witness"]["minimized"]]
if summary["witnesses"] != len(bugs) or summary["verified"] != len(bugs): problems.append(f"summary {summary}")
if not bugs: problems.append("no bugs")
print("ok" if not problems else problems)
PY
expect "the summary line of the bug witnesses" 0 "^polyaudit: minimized ([0-9]+) of \1 bug witnesses: median" -- cat ray.txt
# 1d. corpus add REPORT: one entry per bug's witness; --classes-only: per class witness (a plugin's, with --plugin)
RAY=(--plugin "$EXAMPLES/libexample_ray_moller.so:moller_trumbore" --test ray-triangle --policy closed)
bugs_in() { python3 -c 'import json, sys; r = json.load(open(sys.argv[1]))["results"][0]; print(len(r[sys.argv[2]]))' "$@"; }
expect "corpus add: an entry per bug" 0 "^corpus: ([0-9]+) added, ([0-9]+) already present$" \
  -- "$PA" corpus add ray.json --dir bug-corpus "${RAY[@]}"
expect "corpus add: every bug's witness" 0 "^$(bugs_in ray.json bugs)\$" -- bash -c 'ls bug-corpus/ray-triangle | wc -l'
expect "corpus add --classes-only: an entry per class witness" 0 "^corpus: $(bugs_in ray.json witnesses) added" \
  -- "$PA" corpus add ray.json --classes-only --dir class-corpus "${RAY[@]}"
expect "replay: the bug corpus answers as recorded" 0 "replay: [0-9]+ entries, 0 differ" -- "$PA" replay bug-corpus "${RAY[@]}"
# 1e. --range is a report filter, not a domain: the same cases run; the findings outside are counted, not reported
PN=(--plugin "$EXAMPLES/libexample_point_crossing.so:crossing_test" --test point-in-polygon --policy half-open --cases 20000 --quiet)
"$PA" audit "${PN[@]}" --report whole.json > /dev/null 2>&1
expect "--range: the filtered findings are counted" 1 "findings outside --range 2\^-20..2\^20 counted, not reported" \
  -- "$PA" audit "${PN[@]}" --range '2^-20..2^20' --report ranged.json
expect "--range: a bad range is exit 2" 2 "^polyaudit: --range: expected LO..HI" -- "$PA" audit "${PN[@]}" --range 2^20..2^-20
expect "--range: the report says what was filtered" 0 '^ok$' -- python3 - whole.json ranged.json <<'PY'
import json, sys
whole, ranged = (json.load(open(p)) for p in sys.argv[1:3])
w, r = whole["results"][0], ranged["results"][0]
problems = []
if r["cases"] != w["cases"]: problems.append("the cases differ")
if r["mismatches"] + r.get("range_filtered", 0) != w["mismatches"] or not r.get("range_filtered"): problems.append("counts")
if ranged.get("range") != "2^-20..2^20": problems.append("no range in the report")
def coordinates(v):
    if isinstance(v, dict): return [x for y in v.values() for x in coordinates(y)]
    if isinstance(v, list): return [x for y in v for x in coordinates(y)]
    return [float.fromhex(v)] if isinstance(v, str) and "0x" in v else []
for b in r["buckets"]:
    if any(x and not 2**-20 <= abs(x) <= 2**20 for e in b["examples"] for x in coordinates(e["case"])): problems.append("a finding outside")
if len(r["bugs"]) >= len(w["bugs"]): problems.append("no bug filtered")
print("ok" if not problems else problems)
PY
expect "the console leads with the bugs" 1 '^bugs: [0-9]+ over 1 targets' -- "$PA" audit --plugin "$CONTRACTS:planted_clockwise" \
  --cases 2000 --no-minimize

# 2. Bounded logs: a few records per bucket, every bucket counted; --log-all keeps everything
MINE=(--plugin "$EXAMPLES/libexample_point_crossing.so:crossing_test=mine" --test point-in-polygon --policy any)
"$PA" audit "${MINE[@]}" --cases 8192 --no-minimize --quiet --log bounded.jsonl --report bounded.json > /dev/null 2>&1
"$PA" audit "${MINE[@]}" --cases 8192 --no-minimize --quiet --log all.jsonl --log-all > /dev/null 2>&1
python3 - bounded.jsonl all.jsonl bounded.json <<'PY' || failures=$((failures + 1))
import collections, json, sys
def read(path):
    rows = [json.loads(l) for l in open(path)]
    return [r for r in rows if r.get("record") != "bucket-count"], {r["bucket"]: r for r in rows if r.get("record") == "bucket-count"}
bounded, counts = read(sys.argv[1])
everything, all_counts = read(sys.argv[2])
report = json.load(open(sys.argv[3]))
result = report["results"][0]
per_bucket = collections.Counter(r["bucket"] for r in bounded)
bad = []
if max(per_bucket.values()) > 8: bad.append(f"a bucket has {max(per_bucket.values())} records (limit 8)")
if sum(c["count"] for c in counts.values()) != result["mismatches"]: bad.append("bucket counts do not add up to the mismatches")
if {b["id"]: b["count"] for b in result["buckets"]} != {k: v["count"] for k, v in counts.items()}: bad.append("log counts differ from the report's")
if len(everything) != result["mismatches"]: bad.append(f"--log-all kept {len(everything)} of {result['mismatches']}")
if all_counts.keys() != counts.keys(): bad.append("--log-all has other buckets")
if not all("bucket" in r and "band" in r and "traits" in r for r in everything): bad.append("a record without its bucket")
inconsistent = [r for r in everything if "inconsistent" in r["classes"]]
if not inconsistent or not all("case" in r.get("original", {}) and "got" in r["original"] for r in inconsistent):
    bad.append("an inconsistent record without both cases and both answers")
if len(bounded) >= len(everything) / 4: bad.append(f"bounded log kept {len(bounded)} of {len(everything)}")
for b in bad: print("FAIL bounded log:", b)
print(f"bounded log: {len(bounded)} of {len(everything)} findings in {len(counts)} buckets")
sys.exit(1 if bad else 0)
PY

# 3. merge: shards' counts add up to the unsharded run's; examples stay bounded
for k in 0 1; do
  "$PA" fuzz "${MINE[@]}" --cases 8192 --shard "$k/2" --no-minimize --quiet --log "shard$k.jsonl" --checkpoint "c$k.json" > /dev/null 2>&1
done
expect "merge adds shards' buckets" 0 "merge: [0-9]+ records" -- "$PA" merge shard0.jsonl shard1.jsonl --out merged.jsonl --summary summary.json
python3 - summary.json bounded.jsonl merged.jsonl <<'PY' || failures=$((failures + 1))
import collections, json, sys
merged = {b["bucket"]: b["count"] for b in json.load(open(sys.argv[1]))["buckets"]}
whole = {r["bucket"]: r["count"] for r in map(json.loads, open(sys.argv[2])) if r.get("record") == "bucket-count"}
records = collections.Counter(r["bucket"] for r in map(json.loads, open(sys.argv[3])) if r.get("record") != "bucket-count")
ok = merged == whole and max(records.values()) <= 8
print(("" if ok else "FAIL ") + f"merge: {len(merged)} buckets, counts {'equal' if merged == whole else 'differ from'} the unsharded run's")
sys.exit(0 if ok else 1)
PY

# 4. Baselines work on bugs: the same run knows every bug; a planted regression is a new bug, in every format
"$PA" audit "${MINE[@]}" --cases 8192 --quiet --report base.json > /dev/null 2>&1
expect "baseline: same seed, 0 new bugs, exit 0" 0 "0 new bugs \(0 new buckets\) since the baseline" \
  -- "$PA" audit "${MINE[@]}" --cases 8192 --quiet --baseline base.json --markdown same.md
expect "baseline markdown leads with new bugs" 0 "^\*\*0 new bugs since baseline\*\*" -- cat same.md
REGRESSED=(--plugin "$CONTRACTS:planted_clockwise=mine" --test point-in-polygon --policy any)
expect "baseline: a planted regression is new, exit 1" 1 "[1-9][0-9]* new bugs? \([0-9]+ new buckets?\) since the baseline" \
  -- "$PA" audit "${REGRESSED[@]}" --cases 8192 --quiet --baseline base.json --sarif s.json --junit j.xml \
  --markdown m.md --report regressed.json
expect "baseline: the console marks the new bug" 1 "NEW x[0-9]+ .*clockwise" \
  -- "$PA" audit "${REGRESSED[@]}" --cases 8192 --baseline base.json
expect "baseline: --verbose marks the new bucket" 1 "NEW .*always: clockwise" \
  -- "$PA" audit --verbose "${REGRESSED[@]}" --cases 8192 --baseline base.json
expect "baseline markdown" 0 "^\*\*[1-9][0-9]* new bugs since baseline\*\*" -- cat m.md
# A baseline written before bugs existed (no bugs[]): a bug is known when each of its buckets is
python3 -c 'import json, sys; r = json.load(open("base.json")); [e.pop("bugs") for e in r["results"]]; json.dump(r, open("old.json", "w"))'
expect "baseline without bugs: known by their buckets" 0 "0 new bugs \(0 new buckets\) since the baseline" \
  -- "$PA" audit "${MINE[@]}" --cases 8192 --quiet --baseline old.json
python3 - s.json j.xml regressed.json base.json <<'PY' || failures=$((failures + 1))
import json, sys, xml.etree.ElementTree as ET
sarif, report, base = json.load(open(sys.argv[1])), json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
bad = []
results = sarif["runs"][0]["results"]
states = [r.get("baselineState") for r in results]
if not {"new", "unchanged"} <= set(states) or not set(states) <= {"new", "unchanged", "absent"}:
    bad.append(f"SARIF baselineState {sorted(set(map(str, states)))}")
bugs = {b["id"]: b for r in report["results"] for b in r["bugs"]}
known = {b["id"] for r in base["results"] for b in r["bugs"]}
for b in bugs.values():
    if b["baseline"] != ("unchanged" if b["id"] in known else "new"): bad.append("a bug's baseline state"); break
if report["bugs"]["new"] != sum(b["baseline"] == "new" for b in bugs.values()): bad.append("report bugs.new")
absent = {a["id"] for r in report["results"] for a in r.get("bugs_absent", [])}
if absent != known - set(bugs): bad.append(f"bugs_absent {sorted(absent)}, expected {sorted(known - set(bugs))}")
# SARIF: one result per bug (and per absent bug), its buckets as related locations
present = [r for r in results if r.get("kind") != "pass"]
if sorted(r["partialFingerprints"]["polyauditBug/v1"] for r in present) != sorted(bugs): bad.append("SARIF results are not the bugs")
for res in present:
    b = bugs[res["partialFingerprints"]["polyauditBug/v1"]]
    if b["baseline"] != res.get("baselineState"): bad.append("a SARIF result's baselineState differs from the report's"); break
    if len(res.get("relatedLocations", [])) != len(b["buckets"]) + len(b["echoes"]): bad.append("SARIF related locations"); break
if len(results) - len(present) != len(absent): bad.append("SARIF absent results")
# JUnit: junit-10.xsd (Jenkins xUnit) requires testsuite name, tests, failures, errors;
# testcase name and classname; property name and value. Counts must match the children.
root = ET.parse(sys.argv[2]).getroot()
for attr in ("tests", "failures", "errors", "time"):
    if attr not in root.attrib: bad.append(f"testsuites lacks {attr}")
bug_cases = 0
for suite in root.iter("testsuite"):
    for attr in ("name", "tests", "failures", "errors", "skipped", "time", "timestamp", "hostname", "id", "package"):
        if attr not in suite.attrib: bad.append(f"testsuite lacks {attr}")
    cases = suite.findall("testcase")
    if int(suite.get("tests", -1)) != len(cases): bad.append("testsuite tests != testcases")
    if int(suite.get("failures", -1)) != sum(len(c.findall("failure")) for c in cases): bad.append("failures miscounted")
    if int(suite.get("skipped", -1)) != sum(len(c.findall("skipped")) for c in cases): bad.append("skipped miscounted")
    for p in suite.iter("property"):
        if "name" not in p.attrib or "value" not in p.attrib: bad.append("property without name or value")
    for c in cases:
        if "name" not in c.attrib or "classname" not in c.attrib: bad.append("testcase without name or classname")
        if c.get("name", "").startswith("bug "):
            bug_id = c.get("name").split()[1]
            if bug_id in absent: continue
            bug_cases += 1
            state = bugs[bug_id]["baseline"]
            if (c.find("failure") is not None) != (state == "new"): bad.append(f"bug testcase of a {state} bug")
    if [e.tag for e in suite][:1] != ["properties"] or [e.tag for e in suite][-2:] != ["system-out", "system-err"]:
        bad.append("testsuite children out of junit-10.xsd order")
if bug_cases != len(bugs): bad.append(f"{bug_cases} bug testcases for {len(bugs)} bugs")
for b in sorted(set(bad)): print("FAIL baseline formats:", b)
sys.exit(1 if bad else 0)
PY

# 5. --shard auto: schedulers' array indices
expect "shard auto: Slurm" 0 "shard 1/3 from Slurm" \
  -- env SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 "$PA" fuzz "${MINE[@]}" --cases 64 --shard auto --quiet --checkpoint a.json
expect "shard auto: Kubernetes" 0 "shard 2/4 from Kubernetes" \
  -- env JOB_COMPLETION_INDEX=2 "$PA" fuzz "${MINE[@]}" --cases 64 --shard auto/4 --quiet --checkpoint b.json
expect "shard auto: a workflow matrix" 1 "shard 0/2 from POLYAUDIT_SHARD_INDEX" \
  -- env POLYAUDIT_SHARD_INDEX=0 POLYAUDIT_SHARD_COUNT=2 "$PA" fuzz "${MINE[@]}" --cases 64 --shard auto --quiet --checkpoint c.json
expect "shard auto: no scheduler" 2 "none of POLYAUDIT_SHARD_INDEX" \
  -- env -u SLURM_ARRAY_TASK_ID -u JOB_COMPLETION_INDEX -u POLYAUDIT_SHARD_INDEX "$PA" fuzz "${MINE[@]}" --shard auto
expect "shard auto: no count" 2 "shard count is unknown" -- env JOB_COMPLETION_INDEX=1 "$PA" fuzz "${MINE[@]}" --shard auto

# 6. A path that cannot be written is refused before the run (not after its budget)
for flag in --report --html --sarif --junit --markdown --log --checkpoint; do
  expect "unwritable $flag: exit 2 at once" 2 "$flag: missing/out: cannot be written: its folder does not exist" \
    -- timeout 60 "$PA" fuzz "${MINE[@]}" --seconds 600 "$flag" missing/out
done

# 7. A file-size limit (RLIMIT_FSIZE) stops the run cleanly; the resume loses nothing
FULL=(fuzz "${MINE[@]}" --cases 20000 --seed 3 --no-minimize --quiet --log-all)
"$PA" "${FULL[@]}" --log whole.jsonl --checkpoint whole.json > /dev/null 2>&1
expect "file-size limit: exit 3 with what is safe" 3 "limited.jsonl: write failed: File too large; stopped at once. Safe: limited.jsonl holds [0-9]+ complete records; .*--resume" \
  -- bash -c "ulimit -f 48; exec \"$PA\" ${FULL[*]@Q} --log limited.jsonl --checkpoint limited.json"
expect "file-size limit: the log stays whole" 0 "merge: [0-9]+ records" -- "$PA" merge limited.jsonl --out check.jsonl
expect "file-size limit: resumed" 1 "cases" -- "$PA" "${FULL[@]}" --log limited.jsonl --checkpoint limited.json --resume
sigs() { grep -o '"signature":"[0-9a-f]*"' "$1" | sort; }
counts() { grep '"record":"bucket-count"' "$1" | python3 -c '
import json, sys
last = {}
for l in sys.stdin: r = json.loads(l); last[r["bucket"]] = r["count"]
print(sorted(last.items()))'; }
expect "file-size limit: no finding lost or twice" 0 "^$" -- diff <(sigs whole.jsonl) <(sigs limited.jsonl)
expect "file-size limit: the same bucket counts" 0 "^$" -- diff <(counts whole.jsonl) <(counts limited.jsonl)

# 8. The scale-out examples parse (none is run here)
python3 - "$SRC/examples/scale-out" <<'PY' || failures=$((failures + 1))
import sys, yaml, pathlib
d = pathlib.Path(sys.argv[1])
job = yaml.safe_load((d / "kubernetes-indexed-job.yaml").read_text())
wf = yaml.safe_load((d / "github-actions.yml").read_text())
bad = []
if job["kind"] != "Job" or job["spec"]["completionMode"] != "Indexed": bad.append("not an Indexed Job")
if "--shard auto/" not in " ".join(job["spec"]["template"]["spec"]["containers"][0]["args"]): bad.append("Job: no --shard auto")
fuzz, merge = wf["jobs"]["fuzz"], wf["jobs"]["merge"]
if "shard" not in fuzz["strategy"]["matrix"] or "POLYAUDIT_SHARD_INDEX" not in fuzz["env"]: bad.append("workflow: no shard matrix")
if merge["needs"] != "fuzz" or not any("polyaudit merge" in s.get("run", "") for s in merge["steps"]): bad.append("workflow: no merge job")
for b in bad: print("FAIL scale-out:", b)
sys.exit(1 if bad else 0)
PY
expect "slurm script: shell syntax" 0 "" -- bash -n "$SRC/examples/scale-out/slurm-array.sh"
expect "slurm script: an array with --shard auto" 0 "shard auto" -- grep -- "--shard auto" "$SRC/examples/scale-out/slurm-array.sh"

echo "buckets: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
