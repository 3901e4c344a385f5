#!/usr/bin/env bash
# Durability: a real fuzz campaign killed with SIGKILL at random moments,
# several times, then resumed each time. After every kill the log must hold
# only complete records (at most a partial last line, which the next resume
# detects, reports and cuts), and the checkpoint must be intact. At the end
# the log must hold exactly the findings of an uninterrupted run: none lost,
# none twice (--log-all), and every bucket's count must be that of the
# uninterrupted run (the checkpoint carries the counts of the blocks it covers).
# Usage: durability_test.sh PATH/TO/polyaudit
set -u
. "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
enter_workdir
# DURABILITY_CASES: fewer under a sanitizer, whose slowness leaves as much time between kills
CAMPAIGN=(fuzz --cases "${DURABILITY_CASES:-14000}" --seed 5 --jobs 2 --no-minimize --quiet --log-all)
signatures() { grep -o '"signature":"[0-9a-f]*"' "$1" | sort; }

"$PA" "${CAMPAIGN[@]}" --log reference.jsonl --checkpoint reference.json > /dev/null
[ $? -le 1 ] || { echo "FAIL durability: the reference campaign failed"; exit 1; }

kills=0
for leg in $(seq 1 30); do
  "$PA" "${CAMPAIGN[@]}" --log killed.jsonl --checkpoint killed.json --resume > /dev/null 2> "leg$leg.err" &
  pid=$!
  # a random moment after the leg's first checkpoint: it has read the log back
  # (a large log takes a while) and made progress
  before="$(cat killed.json 2> /dev/null)"
  for _ in $(seq 1 300); do
    [ "$(cat killed.json 2> /dev/null)" != "$before" ] && break
    kill -0 "$pid" 2> /dev/null || break
    sleep 0.1
  done
  sleep "0.$((RANDOM % 10))"
  if [ "$kills" -ge 4 ] || ! kill -KILL "$pid" 2> /dev/null; then
    wait "$pid"; rc=$?
    [ "$rc" -le 1 ] && pass=$((pass + 1)) || { echo "FAIL durability: the last leg exited $rc"; cat "leg$leg.err"; failures=$((failures + 1)); }
    break
  fi
  wait "$pid" 2> /dev/null
  kills=$((kills + 1))
  # the log's end, where a kill lands, parses: only a last, unterminated line
  # may be partial (records never change once written; the whole log is
  # checked at the end)
  tail -n 3000 killed.jsonl > recent.jsonl
  expect "log-after-kill-$kills" 0 'merge: [0-9]+ records' -- "$PA" merge recent.jsonl --out check.jsonl
  expect "checkpoint-after-kill-$kills" 0 '"blocks_done":[0-9]+' -- cat killed.json
  # once, a kill in the middle of a record: what the log holds if SIGKILL lands inside write(2)
  if [ "$kills" -eq 2 ]; then
    head -1 reference.jsonl | head -c 150 >> killed.jsonl
    partial_leg=$((leg + 1))
  fi
done
[ "$kills" -ge 4 ] && pass=$((pass + 1)) || { echo "FAIL durability: only $kills kills before the campaign ended"; failures=$((failures + 1)); }
if grep -q 'dropped a partial last record' "leg${partial_leg:-0}.err" 2> /dev/null; then pass=$((pass + 1)); else
  echo "FAIL durability: the resume after a partial record did not report it"; failures=$((failures + 1)); fi
expect merge-after-resume 0 'merge: [0-9]+ records' -- "$PA" merge killed.jsonl --out check.jsonl

signatures reference.jsonl > reference.sigs
signatures killed.jsonl > killed.sigs
lost=$(comm -23 <(sort -u reference.sigs) <(sort -u killed.sigs) | wc -l)
extra=$(comm -13 <(sort -u reference.sigs) <(sort -u killed.sigs) | wc -l)
twice=$(uniq -d killed.sigs | wc -l)
if [ -s reference.sigs ] && [ "$lost" -eq 0 ] && [ "$extra" -eq 0 ] && [ "$twice" -eq 0 ]; then pass=$((pass + 1)); else
  echo "FAIL durability: after $kills kills: $lost findings lost, $extra not in the reference, $twice logged twice"
  failures=$((failures + 1))
fi
# Every bucket's last count record: the same counts as the uninterrupted run
bucket_counts() { python3 -c '
import json, sys
last = {}
for line in open(sys.argv[1]):
    r = json.loads(line)
    if r.get("record") == "bucket-count": last[r["bucket"]] = r["count"]
for b in sorted(last): print(b, last[b])' "$1"; }
bucket_counts reference.jsonl > reference.counts
bucket_counts killed.jsonl > killed.counts
if [ -s reference.counts ] && cmp -s reference.counts killed.counts; then pass=$((pass + 1)); else
  echo "FAIL durability: bucket counts after $kills kills differ from the uninterrupted run:"
  diff reference.counts killed.counts | head -5
  failures=$((failures + 1))
fi
echo "durability: $kills kills, $(wc -l < killed.sigs) findings; $pass passed, $failures failed"
[ "$failures" -eq 0 ]
