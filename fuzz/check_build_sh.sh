#!/usr/bin/env bash
# Runs .clusterfuzzlite/build.sh here with local values for ClusterFuzzLite's
# variables, then runs every built target for a bounded time, two at once.
#   check_build_sh.sh libfuzzer   clang, -fsanitize=fuzzer,address,undefined
#   check_build_sh.sh afl         afl-clang-fast++ and AFL++'s libFuzzer driver
# With POLYAUDIT_FUZZ_CONTINUE every target must run clean (a mismatch is
# logged, a crash or sanitizer report fails). Without it, a verified mismatch
# must abort, in a frame named after it.
# FUZZ_SECONDS sets the time per target (default 20).
set -euo pipefail
ENGINE="${1:-libfuzzer}"
SECONDS_PER_TARGET="${FUZZ_SECONDS:-20}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
WORKDIR="$(mktemp -d)"
trap 'rm -rf "$WORKDIR"' EXIT
case "$ENGINE" in
  libfuzzer)
    export CC=clang CXX=clang++
    export CFLAGS="-O1 -g -fsanitize=address,undefined -fsanitize=fuzzer-no-link"
    export LIB_FUZZING_ENGINE="-fsanitize=fuzzer" ;;
  afl)
    export CC=afl-clang-fast CXX=afl-clang-fast++
    export CFLAGS="-O1 -g -fsanitize=address,undefined"
    export LIB_FUZZING_ENGINE=/usr/lib/afl/libAFLDriver.a
    export AFL_QUIET=1 ;;
  *) echo "usage: $0 [libfuzzer|afl]" >&2; exit 2 ;;
esac
export CXXFLAGS="$CFLAGS"
export OUT="$WORKDIR/out" WORK="$WORKDIR" POLYAUDIT_SOURCE="$ROOT"
mkdir -p "$OUT"
"$ROOT/.clusterfuzzlite/build.sh"

# Runs one target over its corpus for the time budget; 0 when it ran clean.
run_target() {
  local target="$1" name="$2" corpus="$3"
  if [ "$ENGINE" = libfuzzer ]; then
    POLYAUDIT_FUZZ_CONTINUE=1 "$target" -max_total_time="$SECONDS_PER_TARGET" -dict="$OUT/$name.dict" "$corpus" \
      > "$WORKDIR/$name.log" 2>&1
    return
  fi
  # afl-fuzz wants at least one seed; the parser target's seeds are any case file
  [ -n "$(ls -A "$corpus")" ] || printf '{"kind":"point-in-triangle","polygon":[[0,0],[1,0],[0,1]],"query":[0,0]}' > "$corpus/seed"
  POLYAUDIT_FUZZ_CONTINUE=1 AFL_NO_UI=1 AFL_SKIP_CPUFREQ=1 AFL_NO_AFFINITY=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 \
    AFL_SKIP_CRASHES=1 AFL_IGNORE_SEED_PROBLEMS=1 \
    afl-fuzz -V "$SECONDS_PER_TARGET" -i "$corpus" -o "$WORKDIR/afl-$name" -x "$OUT/$name.dict" -- "$target" \
    > "$WORKDIR/$name.log" 2>&1 || return 1
  local stats="$WORKDIR/afl-$name/default/fuzzer_stats"
  [ -f "$stats" ] || return 1
  local execs crashes
  execs="$(awk -F' *: *' '$1 == "execs_done" {print $2}' "$stats")"
  crashes="$(awk -F' *: *' '$1 == "saved_crashes" || $1 == "unique_crashes" {print $2}' "$stats")"
  echo "execs=$execs crashes=$crashes" >> "$WORKDIR/$name.log"
  [ "${execs:-0}" -gt 0 ] && [ "${crashes:-1}" -eq 0 ]
}

# The targets two at a time, one core each
status=0
targets=()
for target in "$OUT"/fuzz_*; do [ -x "$target" ] && targets+=("$target"); done
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  running=()
  for target in "${targets[@]:i:2}"; do
    name="$(basename "$target")"
    corpus="$WORKDIR/corpus-$name"
    mkdir -p "$corpus"
    [ -f "$OUT/${name}_seed_corpus.zip" ] && unzip -q -o "$OUT/${name}_seed_corpus.zip" -d "$corpus"
    run_target "$target" "$name" "$corpus" &
    running+=("$!:$name")
  done
  for entry in "${running[@]}"; do
    name="${entry#*:}"
    if wait "${entry%%:*}"; then
      if [ "$ENGINE" = afl ]; then detail="$(tail -1 "$WORKDIR/$name.log")"
      else detail="$(grep -c '^mismatch:' "$WORKDIR/$name.log" || true) mismatches logged"; fi
      echo "fuzz ($ENGINE): $name ran clean for $SECONDS_PER_TARGET s ($detail)"
    else
      echo "FAIL fuzz ($ENGINE): $name"; tail -20 "$WORKDIR/$name.log"; status=1
    fi
  done
done

# Without POLYAUDIT_FUZZ_CONTINUE a verified mismatch aborts, in a frame named after it
abort_target="$OUT/fuzz_point_in_triangle"
abort_corpus="$WORKDIR/corpus-fuzz_point_in_triangle"
if [ "$ENGINE" = libfuzzer ]; then
  "$abort_target" -runs=100000 "$abort_corpus" > "$WORKDIR/abort.log" 2>&1 && aborted=no || aborted=yes
else
  # AFL++'s driver runs each file given on its command line once
  aborted=no
  for seed in "$abort_corpus"/*; do
    if ! ASAN_OPTIONS=handle_abort=1 "$abort_target" "$seed" > "$WORKDIR/abort.log" 2>&1; then aborted=yes; break; fi
  done
fi
if [ "$aborted" = no ]; then
  echo "FAIL fuzz ($ENGINE): no abort on a known mismatch"; status=1
elif grep -q 'polyaudit_mismatch' "$WORKDIR/abort.log"; then
  echo "fuzz ($ENGINE): a mismatch aborts in polyaudit_mismatch<...> (deduplicated by stack)"
else
  echo "FAIL fuzz ($ENGINE): the abort's stack has no polyaudit_mismatch frame"; tail -30 "$WORKDIR/abort.log"; status=1
fi
exit $status
