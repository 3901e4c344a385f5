#!/usr/bin/env bash
# End-to-end checks of the polyaudit binary: exit codes, messages, files.
# Usage: cli_test.sh PATH/TO/polyaudit
set -u
. "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
enter_workdir
expect list 0 'woop-watertight/double/fma' -- "$PA" list
expect list-lanes 0 'lanes: float double double/fma' -- "$PA" list

printf '%s\n' '{"kind":"point-in-polygon","polygon":[[0,0],[4,0],[4,4],[0,4]],"query":[4,2]}' > edge.json
expect eval-edge 0 'exact \(evenodd\): .*"location":"on-edge\(1\)"' -- "$PA" eval edge.json
printf '%s\n%s\n' '{"kind":"point-in-polygon","polygon":[[0,0],[4,0],[4,4],[0,4]],"query":[1,1]}' \
  '{"kind":"point-in-polygon","polygon":[[0,0],[4,0],[4,4]],"query":["nan",1]}' > bad.jsonl
expect eval-bad-input 2 "bad.jsonl:2: field 'query\[0\]': 'nan' is not a number" -- "$PA" eval bad.jsonl
expect eval-missing-file 2 'nope.json: cannot open' -- "$PA" eval nope.json

expect audit-unknown-kind 2 "--test: unknown kind 'point-in-circle'" -- "$PA" audit --test point-in-circle
expect audit-no-impl 2 'no implementation matches' -- "$PA" audit --impl 'no-such-*'
expect audit-bad-option 2 'not-an-option' -- "$PA" audit --not-an-option
expect fuzz-bad-shard 2 "--shard: expected K/N" -- "$PA" fuzz --shard 3/2 --cases 64

# An audit that finds mismatches exits 1, writes the log and the report
expect audit-mismatches 1 '^mismatch: [a-z-]+ crossing-parity/double g4:5:[0-9]+:point-in-polygon' -- \
  "$PA" audit --verbose --impl crossing-parity/double --test point-in-polygon --cases 512 --seed 5 --log log.jsonl --report report.json
expect audit-table 1 'oracle disagreements: 0' -- \
  "$PA" audit --impl crossing-parity/double --test point-in-polygon --cases 512 --seed 5
# The built-ins' console fits a screen: at most 45 lines (bugs per kind, the largest ones; --verbose: the rest)
"$PA" audit --cases 300 --no-minimize > builtins.txt 2>&1
expect builtins-console 0 '^ok$' -- bash -c '[ "$(wc -l < builtins.txt)" -le 45 ] && grep -q "^bugs: " builtins.txt && echo ok'
[ -s report.json ] && grep -q '"oracle_disagreements": 0' report.json && pass=$((pass + 1)) || { echo "FAIL report.json"; failures=$((failures + 1)); }
# the log's records replay as cases through eval, bit for bit
expect log-replays 0 'exact \(evenodd\)' -- "$PA" eval log.jsonl

# fuzz: a checkpoint written atomically, then resumed
expect fuzz-checkpoint 1 'polyaudit: [0-9]+ cases' -- "$PA" fuzz --impl 'crossing-parity/double' --cases 640 --checkpoint cp.json --jobs 1
grep -q '"blocks_done":10' cp.json && pass=$((pass + 1)) || { echo "FAIL checkpoint: $(cat cp.json)"; failures=$((failures + 1)); }
printf 'garbage' > broken.json
expect fuzz-corrupt-checkpoint 2 "broken.json:1: field 'blocks_done'" -- "$PA" fuzz --resume --checkpoint broken.json --cases 64
expect fuzz-checkpoint-other-generator 2 "cp.json:1: field 'seed'/'shard'/'generator': checkpoint is for another campaign" -- \
  "$PA" fuzz --impl 'crossing-parity/double' --cases 640 --checkpoint cp.json --resume --uniform

# Ctrl-C stops the run, flushes, and writes the partial report
"$PA" audit --seconds 60 --report partial.json --log partial.jsonl --quiet > /dev/null 2>&1 &
pid=$!
sleep 2
kill -INT "$pid"
wait "$pid"
rc=$?
if [ "$rc" -eq 1 ] && grep -q '"interrupted": true' partial.json; then pass=$((pass + 1)); else
  echo "FAIL interrupt: exit $rc"; failures=$((failures + 1)); fi

# minimize: one line per accepted step, then the witness
expect minimize-steps 0 '^minimize: [a-z_]+ vertices=[0-9]+ bits=[0-9]+' -- "$PA" minimize log.jsonl --minimize-seconds 1
expect minimize-needs-impl 2 'use --impl NAME' -- "$PA" minimize edge.json

# corpus add, replay (clean: exit 0), a tampered entry (exit 1), update
expect corpus-add 0 'corpus: [1-9][0-9]* added' -- "$PA" corpus add report.json --dir corpus
expect replay-clean 0 'replay: [0-9]+ entries, 0 differ' -- "$PA" replay corpus
entry="$(find corpus -name '*.json' | head -1)"
sed -i 's/"side": "inside"/"side": "SWAPPED"/; s/"side": "outside"/"side": "inside"/; s/"side": "SWAPPED"/"side": "outside"/' "$entry"
expect replay-differs 1 'replay: .*: answers\..*: expected .*, received ' -- "$PA" replay corpus
expect corpus-update 0 'corpus: 1 of [0-9]+ entries re-recorded' -- "$PA" corpus update --dir corpus
expect replay-after-update 0 '0 differ' -- "$PA" replay corpus
printf '{"signature":"x"}' > corpus/point-in-polygon/bad.json
expect replay-bad-entry 2 "bad.json:1: field 'case': missing" -- "$PA" replay corpus
expect replay-nothing 2 'no corpus files' -- "$PA" replay empty-dir-that-does-not-exist

# show: an SVG of a case, with the implementation's wrong doubles ringed
expect show-svg 0 'show: wrote case.svg' -- "$PA" show edge.json --impl crossing-parity/double --svg case.svg
grep -q '<svg' case.svg && grep -q 'red rings: crossing-parity/double' case.svg && pass=$((pass + 1)) || { echo "FAIL case.svg"; failures=$((failures + 1)); }
expect show-bad-impl 2 "--impl: no implementation 'nope'" -- "$PA" show edge.json --impl nope --svg x.svg

# shards on two "machines", merged: every signature once
"$PA" fuzz --impl crossing-parity/double --cases 1024 --shard 0/2 --log shard0.jsonl --checkpoint cp0.json --no-minimize > /dev/null
"$PA" fuzz --impl crossing-parity/double --cases 1024 --shard 1/2 --log shard1.jsonl --checkpoint cp1.json --no-minimize > /dev/null
expect merge 0 'merge: [0-9]+ records, [0-9]+ distinct signatures' -- "$PA" merge shard0.jsonl shard1.jsonl --out merged.jsonl
# overlapping logs would count every bucket twice: one log given twice, or a copy of it, is refused
expect merge-same-log-twice 2 'log 1 and log 3 name one file' -- "$PA" merge shard0.jsonl shard1.jsonl shard0.jsonl --out twice.jsonl
cp shard0.jsonl copy0.jsonl
expect merge-copy 2 'copy0.jsonl:1: the same record as in shard0.jsonl .*the logs overlap' -- \
  "$PA" merge shard0.jsonl copy0.jsonl --out twice.jsonl
findings() { grep -vc '"record":"bucket-count"' "$@" | awk -F: '{ n += $NF } END { print n }'; }
[ "$(findings merged.jsonl)" -eq "$(findings shard0.jsonl shard1.jsonl)" ] && pass=$((pass + 1)) || { echo "FAIL merge count"; failures=$((failures + 1)); }
printf '{"a":1}\n' > nosig.jsonl
expect merge-bad 2 "nosig.jsonl:1: field 'signature'" -- "$PA" merge nosig.jsonl --out x.jsonl

# A timed audit of every built-in runs its minimizer and writes its report.
# How long the run takes against --seconds is measured by `make bench`
# ("whole runs against their budget"), never asserted here: make test must
# pass on a busy machine.
expect budget-run 1 'polyaudit: minimized' -- "$PA" audit --seconds 4 --quiet --report budget.json
[ -s budget.json ] && pass=$((pass + 1)) || { echo "FAIL budget.json"; failures=$((failures + 1)); }

echo "cli: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
