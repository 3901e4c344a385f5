#!/usr/bin/env bash
# Runs .clusterfuzzlite/build.sh here with local values for ClusterFuzzLite's
# variables, then runs every built target for a few seconds. A run that
# aborts on a verified mismatch is the expected outcome without
# POLYAUDIT_FUZZ_CONTINUE; with it, every target must run clean.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
WORKDIR="$(mktemp -d)"
trap 'rm -rf "$WORKDIR"' EXIT
export CC=clang CXX=clang++
export CFLAGS="-O1 -g -fsanitize=address,undefined -fsanitize=fuzzer-no-link"
export CXXFLAGS="$CFLAGS"
export LIB_FUZZING_ENGINE="-fsanitize=fuzzer"
export OUT="$WORKDIR/out" WORK="$WORKDIR" POLYAUDIT_SOURCE="$ROOT"
mkdir -p "$OUT"
"$ROOT/.clusterfuzzlite/build.sh"
status=0
for target in "$OUT"/fuzz_*; do
  [ -x "$target" ] || continue
  name="$(basename "$target")"
  corpus="$WORKDIR/corpus-$name"
  mkdir -p "$corpus"
  [ -f "$OUT/${name}_seed_corpus.zip" ] && unzip -q -o "$OUT/${name}_seed_corpus.zip" -d "$corpus"
  if POLYAUDIT_FUZZ_CONTINUE=1 "$target" -max_total_time=4 -dict="$OUT/$name.dict" "$corpus" > "$WORKDIR/$name.log" 2>&1; then
    echo "fuzz: $name ran clean for 4 s ($(grep -c '^mismatch:' "$WORKDIR/$name.log" || true) mismatches logged)"
  else
    echo "FAIL fuzz: $name"; tail -20 "$WORKDIR/$name.log"; status=1
  fi
done
# Without POLYAUDIT_FUZZ_CONTINUE a verified mismatch aborts, in a frame named after it
if "$OUT/fuzz_point_in_triangle" -runs=100000 "$WORKDIR/corpus-fuzz_point_in_triangle" > "$WORKDIR/abort.log" 2>&1; then
  echo "FAIL fuzz: no abort on a known mismatch"; status=1
elif grep -q 'polyaudit_mismatch' "$WORKDIR/abort.log"; then
  echo "fuzz: a mismatch aborts in polyaudit_mismatch<...> (deduplicated by stack)"
else
  echo "FAIL fuzz: the abort's stack has no polyaudit_mismatch frame"; tail -30 "$WORKDIR/abort.log"; status=1
fi
exit $status
