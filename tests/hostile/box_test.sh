#!/usr/bin/env bash
# Hostile plugins, files and paths (issue [2/7]): a plugin cannot kill the
# audit, escape its memory limit or outlive it; a hostile name is refused,
# and escaped where C++ code registers one; writes never follow symlinks nor
# replace devices; one file has one role; one run per log and checkpoint.
# Usage: box_test.sh POLYAUDIT LIBHOSTILE LIBHANGS HOSTILE_REPORT
set -u
HERE="$(cd "$(dirname "$0")" && pwd)"
. "$HERE/../cli/lib.sh"
PA="$(abs "$1")"; LIB="$(abs "$2")"; HANGS="$(abs "$3")"; HOSTILE="$(abs "$4")"
enter_workdir
check() {  # check NAME COMMAND...: passes when the command succeeds
  if "${@:2}" > /dev/null 2>&1; then pass=$((pass + 1)); else echo "FAIL $1"; failures=$((failures + 1)); fi
}
PNPOLY=(--test point-in-polygon --policy half-open --cases 1024)
report_ok() { python3 -c "import json,sys; r=json.load(open('$1'))['results'][0]; sys.exit(not (r['cases'] > 0))"; }

# Names: a descriptor's name is [A-Za-z0-9._+-]{1,64}, or exit 2; the message shows it without its escapes
expect script-name 2 "descriptor field 'name': '<img src=x onerror=alert\(1\)>' must be 1 to 64" -- \
  "$PA" audit --plugin "$LIB:script_name" --cases 64
"$PA" audit --plugin "$LIB:escape_name" --cases 64 > esc.out 2>&1
check escape-name-refused grep -q "'\\\\x1b\[31mred' must be" esc.out
check escape-name-no-raw-escape bash -c "! grep -q $'\x1b' esc.out"

# kill(0, SIGTERM) in a plugin reaches its own process group only: the audit goes on, with crashes
expect kill-group 1 "mismatch: crash plugin:kills_its_group" -- "$PA" audit --verbose --plugin "$LIB:kills_its_group" "${PNPOLY[@]}" \
  --log kill.jsonl
check kill-group-reason grep -q 'killed by signal 15 (SIGTERM' kill.jsonl

# A plugin's own children die with the audit
export HOSTILE_PID_FILE="$PWD/sleepers"
"$PA" audit --plugin "$LIB:forks_a_sleeper" "${PNPOLY[@]}" --jobs 2 > /dev/null 2>&1
unset HOSTILE_PID_FILE
check sleepers-started [ -s sleepers ]
alive=0
# (a killed sleeper may stay a zombie of this container's init: dead all the same)
while read -r pid; do
  state="$(ps -o stat= -p "$pid" 2> /dev/null)"
  [ -n "$state" ] && [ "${state#Z}" = "$state" ] && alive=$((alive + 1)) && kill -9 "$pid"
done < sleepers
check sleepers-killed [ "$alive" -eq 0 ]

# Root cannot raise its memory limit again: the capability is dropped before the library loads
if [ "$(id -u)" = 0 ]; then
  "$PA" audit --plugin "$LIB:raises_its_limit" "${PNPOLY[@]}" --plugin-memory 512 --report limit.json > /dev/null 2>&1
  check limit-held python3 -c 'import json; r=json.load(open("limit.json"))["results"][0]; exit(r["by_class"].get("false-boundary", 0) != 0)'
else
  echo "note: not root, the RLIMIT_AS escape is not tried (an unprivileged child cannot raise a hard limit anyway)"
fi

# A library whose constructor hangs: a clear exit 2 within the load bound, not a hung audit
expect hangs-on-load 2 'did not load within [0-9]+ ms' -- timeout 60 "$PA" audit --plugin "$HANGS:pnpoly_never_loaded" \
  --test point-in-polygon --cases 64 --timeout-ms 100

# Out of descriptors on polyaudit's side (a hard limit it cannot raise): an internal error that says so,
# never invented plugin crashes
bash -c "ulimit -n 10; exec \"$PA\" audit --plugin \"$LIB:plain_pnpoly\" --test point-in-polygon --policy half-open \
  --cases 4096 --jobs 2 --report fd.json" > fd.out 2>&1
rc=$?
check fd-exhaustion-exit-3 [ "$rc" -eq 3 ]
check fd-exhaustion-says-so grep -q "polyaudit cannot open pipes to a plugin child" fd.out
check fd-exhaustion-no-invented-crashes python3 -c 'import json; r=json.load(open("fd.json"))["results"][0]; exit(r["by_class"].get("crash", 0) != 0)' 

# Safe writes: the temporary file is fresh (a planted symlink is not followed), devices and FIFOs are refused
echo precious > victim
ln -s victim r.json.tmp
"$PA" audit --impl crossing-parity/double --test point-in-polygon --cases 64 --report r.json > /dev/null 2>&1
check symlink-not-followed [ "$(cat victim)" = precious ]
check report-written grep -q '"tool": "polyaudit"' r.json
expect device-refused 2 "--report: /dev/null: is not a regular file \(a character device\)" -- \
  "$PA" audit --impl crossing-parity/double --cases 64 --report /dev/null
mkfifo fifo
expect fifo-refused 2 "--html: fifo: is not a regular file \(a FIFO\)" -- "$PA" audit --impl crossing-parity/double --cases 64 --html fifo
check device-intact [ -c /dev/null ]

# One file, one role: two outputs, an output over an input, a hard link or a symlink to one
expect same-output 2 "--report and --log name one file" -- "$PA" audit --impl crossing-parity/double --cases 64 --report x --log x
expect log-is-checkpoint 2 "--log and --checkpoint name one file" -- "$PA" fuzz --impl crossing-parity/double --cases 64 \
  --log cp --checkpoint cp
expect output-over-baseline 2 "--log and --baseline name one file" -- "$PA" audit --impl crossing-parity/double --cases 64 \
  --baseline r.json --log r.json
ln r.json hard.json
ln -s r.json soft.json
expect hard-link 2 "--report and --baseline name one file" -- "$PA" audit --impl crossing-parity/double --cases 64 \
  --baseline r.json --report hard.json
expect symlink 2 "--report and --baseline name one file" -- "$PA" audit --impl crossing-parity/double --cases 64 \
  --baseline r.json --report soft.json
check baseline-intact grep -q '"tool": "polyaudit"' r.json

# One run per log, and per checkpoint
"$PA" fuzz --impl crossing-parity/double --seconds 120 --log busy.jsonl --checkpoint busy.cp --quiet > /dev/null 2>&1 &
first=$!
# the first run holds both locks once its log exists (a busy machine may take a while to start it)
for _ in $(seq 1 1200); do [ -e busy.jsonl ] && [ -e busy.cp.lock ] && break; sleep 0.05; done
sleep 0.2
expect log-in-use 2 "busy.jsonl: in use by another polyaudit run" -- "$PA" fuzz --impl crossing-parity/double --seconds 1 \
  --log busy.jsonl --checkpoint other.cp
expect checkpoint-in-use 2 "busy.cp.lock: in use by another polyaudit run" -- "$PA" fuzz --impl crossing-parity/double \
  --seconds 1 --log other.jsonl --checkpoint busy.cp
kill -INT "$first"; wait "$first"
check lock-file-removed [ ! -e busy.cp.lock ]

# No false green: a checkpoint is tied to its campaign, its counts are checked, a finished campaign resumed
# gets its true outputs back, and a log holds one set of count records
FUZZ=(fuzz --impl crossing-parity/double --test point-in-polygon --seed 3 --no-minimize --quiet)
"$PA" "${FUZZ[@]}" --cases 640 --checkpoint cp.json --log cp.jsonl --report first.json > /dev/null 2>&1
check finished-first report_ok first.json
expect other-impl 2 "cp.json:1: field 'campaign.targets': checkpoint is for another campaign" -- \
  "$PA" fuzz --impl winding-angles-nonzero/double --test point-in-polygon --seed 3 --cases 640 --checkpoint cp.json --resume
expect fewer-cases 2 "cp.json:1: field 'blocks_done': 10 blocks, more than this campaign of 128 cases has" -- \
  "$PA" "${FUZZ[@]}" --cases 128 --checkpoint cp.json --resume
expect other-seed 2 "cp.json:1: field 'seed'/'shard'/'generator': checkpoint is for another campaign" -- \
  "$PA" fuzz --impl crossing-parity/double --test point-in-polygon --seed 4 --cases 640 --checkpoint cp.json --resume
python3 -c 'import json; c=json.load(open("cp.json")); c["blocks_done"]=2**64-1; json.dump(c, open("huge.json","w"))'
expect tampered-blocks 2 "huge.json:1: field 'blocks_done': 18446744073709551615 blocks, more than this campaign" -- \
  "$PA" "${FUZZ[@]}" --cases 640 --checkpoint huge.json --resume
python3 -c 'import json; c=json.load(open("cp.json")); c["bucket_counts"]={k: v*10**6 for k, v in c["bucket_counts"].items()}; json.dump(c, open("inflated.json","w"))'
expect tampered-counts 2 "inflated.json:1: field 'bucket_counts\.[0-9a-f]+': [0-9]+ findings in 10 blocks is more than they can give" -- \
  "$PA" "${FUZZ[@]}" --cases 640 --checkpoint inflated.json --resume
python3 -c 'import json; c=json.load(open("cp.json")); c["bucket_counts"]["00000000deadbeef"]=1; json.dump(c, open("foreign.json","w"))'
cp cp.jsonl foreign.jsonl
expect counts-not-in-log 2 "foreign.json: field 'bucket_counts.00000000deadbeef': 1 findings, and the log foreign.jsonl holds none" -- \
  "$PA" "${FUZZ[@]}" --cases 640 --checkpoint foreign.json --log foreign.jsonl --resume
# the report was lost (ENOSPC, a kill): --resume rebuilds it with the true counts and exit code, twice over
for leg in 1 2; do
  expect "finished-resume-$leg" 1 "records a finished campaign: running it again" -- "$PA" "${FUZZ[@]}" --cases 640 \
    --checkpoint cp.json --log cp.jsonl --report again.json --resume
  check "finished-resume-$leg-true-counts" python3 -c '
import json; a=json.load(open("first.json"))["results"][0]; b=json.load(open("again.json"))["results"][0]
exit(not (a["cases"] == b["cases"] > 0 and a["mismatches"] == b["mismatches"] > 0 and a["by_class"] == b["by_class"]))'
done
check one-set-of-counts python3 -c '
import collections, json
counts = collections.Counter(r["bucket"] for r in map(json.loads, open("cp.jsonl")) if r.get("record") == "bucket-count")
exit(not counts or max(counts.values()) != 1)'
check no-record-twice python3 -c '
import json
sigs = [r["signature"] for r in map(json.loads, open("cp.jsonl")) if "record" not in r]
exit(len(sigs) != len(set(sigs)))'

# A malformed baseline is refused before the run, with its file, line and field
python3 -c 'import json; r=json.load(open("first.json")); r["results"][0]["buckets"][0]["label"]=5; json.dump(r, open("label5.json","w"))'
expect baseline-label-number 2 "label5.json:1: field 'results\[0\]\.buckets\[0\]': field 'label': expected a string" -- \
  "$PA" audit --impl crossing-parity/double --test point-in-polygon --cases 64 --baseline label5.json --report out5.json
check baseline-nothing-written [ ! -e out5.json ]
head -c 300 first.json > truncated.json
expect baseline-truncated 2 "truncated.json:[0-9]+: invalid JSON" -- "$PA" audit --impl crossing-parity/double --cases 64 \
  --baseline truncated.json
truncate -s 65M huge-baseline.json
expect baseline-too-large 2 "huge-baseline.json: 68157440 bytes, more than a baseline may have \(64 MiB" -- \
  "$PA" audit --impl crossing-parity/double --cases 64 --baseline huge-baseline.json
rm -f huge-baseline.json

# Shard numbers are whole numbers below 2^32, never wrapped
expect shard-negative 2 "--shard: expected K/N" -- "$PA" fuzz --impl crossing-parity/double --cases 64 --shard 0/-1
expect shard-huge 2 "--shard: expected K/N" -- "$PA" fuzz --impl crossing-parity/double --cases 64 --shard 4294967297/4
expect shard-env-negative 2 "POLYAUDIT_SHARD_COUNT='-1' is not a whole number" -- env POLYAUDIT_SHARD_INDEX=0 \
  POLYAUDIT_SHARD_COUNT=-1 "$PA" fuzz --impl crossing-parity/double --cases 64 --shard auto

# merge --summary on a log cut off before its count records
grep -v '"record":"bucket-count"' cp.jsonl > killed.jsonl
expect merge-summary-killed 0 "merge: [0-9]+ records" -- "$PA" merge killed.jsonl --out merged.jsonl --summary summary.json
check merge-summary-unknown-counts python3 -c 'import json; s=json.load(open("summary.json")); exit(not all(b["count_known"] is False for b in s["buckets"]))'

# A hostile name registered by C++ code is escaped in every medium: HTML and SVG (checked in a browser), XML
expect hostile-report 1 "wrote HTML report h.html" -- "$HOSTILE" audit --impl '<img*' --test point-in-polygon --cases 2048 \
  --html h.html --junit h.xml --sarif h.sarif --report h.json --quiet
check junit-well-formed python3 -c 'import xml.etree.ElementTree as e; e.parse("h.xml")'
check json-parses python3 -c 'import json; json.load(open("h.json")); json.load(open("h.sarif"))'
BROWSER="$(command -v chromium-headless-shell || command -v chromium || true)"
if [ -n "$BROWSER" ]; then
  timeout 120 "$BROWSER" --headless --no-sandbox --disable-gpu --user-data-dir="$WORK/profile" --dump-dom "file://$WORK/h.html" \
    > dom.html 2> browser.err
  check dom-rendered grep -q 'data-ready="1"' dom.html
  check no-injected-title bash -c "! grep -q '<title>pwned' dom.html"
  check no-injected-element python3 -c '
import html.parser, sys
class P(html.parser.HTMLParser):
    bad = []
    def handle_starttag(self, tag, attrs):
        if tag == "img" or any(k == "onerror" for k, _ in attrs): self.bad.append(tag)
        if tag == "script" and self.seen_script: self.bad.append("second script")
        if tag == "script": self.seen_script = True
    seen_script = False
p = P(); p.feed(open("dom.html").read()); sys.exit(1 if p.bad else 0)'
else
  echo "FAIL: no chromium-headless-shell or chromium (run make deps)"; failures=$((failures + 1))
fi

echo "hostile box: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
