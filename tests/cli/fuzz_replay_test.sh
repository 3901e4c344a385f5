#!/usr/bin/env bash
# The fuzz targets built with g++ and the replay main: seeds from the corpus
# replay through every target, and reproduce the corpus' mismatches.
# Usage: fuzz_replay_test.sh POLYAUDIT FUZZ_DIR CORPUS_DIR
set -u
PA="$1"; FUZZ="$2"; CORPUS="$3"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
failures=0; pass=0
"$PA" corpus seeds --dir "$CORPUS" --out "$WORK/seeds" > /dev/null || { echo "FAIL seeds"; exit 1; }
for dir in "$WORK"/seeds/fuzz_*; do
  name="$(basename "$dir")"
  out="$(POLYAUDIT_FUZZ_CONTINUE=1 "$FUZZ/$name" "$dir" 2>&1)"
  if ! grep -q 'replay: [1-9][0-9]* inputs run' <<<"$out"; then echo "FAIL $name: $out" | head -5; failures=$((failures + 1)); continue; fi
  if [ "$name" != fuzz_case_parser ] && ! grep -q '^mismatch: ' <<<"$out"; then
    echo "FAIL $name: the corpus' mismatches did not reproduce"; failures=$((failures + 1)); continue
  fi
  pass=$((pass + 1))
done
# without POLYAUDIT_FUZZ_CONTINUE a verified mismatch aborts
"$FUZZ/fuzz_point_in_triangle" "$WORK/seeds/fuzz_point_in_triangle" > /dev/null 2>&1
rc=$?
if [ "$rc" -eq 134 ]; then pass=$((pass + 1)); else echo "FAIL abort: exit $rc"; failures=$((failures + 1)); fi
echo "fuzz-replay: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
