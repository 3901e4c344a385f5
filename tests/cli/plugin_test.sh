#!/usr/bin/env bash
# End-to-end plugin audits: the example plugins, isolation of crashes and
# hangs, clear errors, the report formats, and a custom audit binary.
# Usage: plugin_test.sh POLYAUDIT EXAMPLES_DIR MISBEHAVING_SO CUSTOM_AUDIT CONTRACTS_SO
set -u
HERE="$(cd "$(dirname "$0")" && pwd)"  # before enter_workdir: $0 may be relative
. "$HERE/lib.sh"
PA="$(abs "$1")"; EX="$(cd "$2" && pwd)"; BAD="$(abs "$3")"; CUSTOM="$(abs "$4")"; GOOD="$(abs "$5")"
enter_workdir
check() {  # check NAME COMMAND...: passes when the command succeeds
  if "${@:2}" > /dev/null 2>&1; then pass=$((pass + 1)); else echo "FAIL $1"; failures=$((failures + 1)); fi
}

# The three example plugins, one per signature, audited like built-ins
expect point-plugin 1 'plugin:crossing_test +point-in-polygon' -- "$PA" audit --plugin "$EX/libexample_point_crossing.so:crossing_test" \
  --test point-in-polygon --policy half-open --cases 1024 --report point.json --markdown point.md --sarif point.sarif --junit point.xml
check point-report grep -q '"impl": "plugin:crossing_test"' point.json
check point-markdown grep -q '| plugin:crossing_test | point-in-polygon |' point.md
check point-sarif grep -q '"version": "2.1.0"' point.sarif
check point-junit grep -q '<testsuites' point.xml
expect ray-plugin 1 'plugin:moller_trumbore +ray-triangle' -- "$PA" audit --plugin "$EX/libexample_ray_moller.so:moller_trumbore" \
  --test ray-triangle --policy closed --cases 512
expect bary-plugin 1 'plugin:barycentric +barycentric' -- "$PA" audit --plugin "$EX/libexample_bary_cramer.so:barycentric" \
  --test barycentric --cases 512

# The barycentric plugin under affine maps: drift and flips by cause
expect affine-plugin 1 'plugin:barycentric +rotation-rational' -- "$PA" audit --verbose --plugin "$EX/libexample_bary_cramer.so:barycentric" \
  --test affine-barycentric --cases 512 --report affine.json
check affine-report grep -q '"flips_transform_rounding"' affine.json

# Isolation: a segfault on a vertex hit is a `crash` with that case; a hang is a `timeout`
expect crash 1 '^mismatch: crash plugin:crash_on_vertex' -- "$PA" audit --verbose --plugin "$BAD:crash_on_vertex" --test point-in-triangle \
  --policy reports-boundary --cases 256 --log crash.jsonl --report crash.json
check crash-case-on-vertex grep -q '"classes":\["crash"\].*"degeneracy":\["on-vertex"' crash.jsonl
check crash-report-complete grep -q '"cases": 256' crash.json
# Every crash record says what happened: the signal, or the exit status.
# (Under a sanitizer its runtime catches the SIGSEGV and exits with status
# 66: make test-tsan sets CRASH_REASON to say so.)
CRASH_REASON="${CRASH_REASON:-killed by signal 11 \(SIGSEGV: }"
check crash-reason-signal grep -Eq "\"got\":\\{\"outcome\":\"crash\",\"reason\":\"$CRASH_REASON" crash.jsonl
expect exit-crash 1 '^mismatch: crash plugin:exits_on_vertex' -- "$PA" audit --verbose --plugin "$BAD:exits_on_vertex" \
  --test point-in-triangle --policy reports-boundary --cases 256 --log exit.jsonl
check crash-reason-exit grep -q '"got":{"outcome":"crash","reason":"exited with status 0"}' exit.jsonl
# Plugins answer whole blocks per round trip: a crash or hang must still be pinned on its own case, never a neighbour
only_on_vertex() { ! grep "\"classes\":\[\"$1\"\]" "$2" | grep -vq '"degeneracy":\[[^]]*"on-vertex"'; }
check crash-only-on-vertex only_on_vertex crash crash.jsonl
expect timeout 1 '^mismatch: timeout plugin:hang_on_vertex' -- "$PA" audit --verbose --plugin "$BAD:hang_on_vertex" --test point-in-triangle \
  --policy reports-boundary --cases 64 --timeout-ms 50 --minimize-seconds 0.5 --log hang.jsonl
check timeout-only-on-vertex only_on_vertex timeout hang.jsonl
check timeout-logged grep -q '"classes":\["timeout"\]' hang.jsonl
# Out-of-range answers on the trivial cases prove a wrong ABI: exit 2
expect out-of-range 2 'on a trivial point-in-polygon case it returned 7, outside the answer set\. Does the function have the point-in-polygon signature' \
  -- "$PA" audit --plugin "$BAD:returns_seven" --test point-in-polygon --cases 64
# Valid answers do not, even from a function of another signature: it is audited, and the
# console says it fails a trivial case (the probe checks the signature, not the code)
expect point-fn-as-ray 1 'polyaudit: plugin:pnpoly_quiet fails a trivial case: on the ray from' \
  -- "$PA" audit --plugin "$BAD:pnpoly_quiet" --test ray-triangle --cases 64

# More faults, each a crash whose record says what happened
fault() {  # fault NAME SYMBOL REASON_REGEX CASES [FLAGS...]
  expect "fault-$1" 1 "^mismatch: crash plugin:$2" -- "$PA" audit --verbose --plugin "$BAD:$2" --test point-in-triangle \
    --policy reports-boundary --cases "$4" --log "$1.jsonl" "${@:5}"
  check "fault-$1-reason" grep -Eq "\"outcome\":\"crash\",\"reason\":\"$3" "$1.jsonl"
}
if [ -z "${SANITIZED:-}" ]; then  # a sanitizer's runtime turns these signals into its own exit status
  fault abort aborts_on_vertex 'killed by signal 6 \(SIGABRT' 256
  fault stack overflows_stack_on_vertex 'killed by signal 11 \(SIGSEGV' 256
  fault sigterm raises_sigterm_on_vertex 'killed by signal 15 \(SIGTERM' 256
  # A leak of 1 MiB per call under --plugin-memory 128: a crash, restarted, recorded with its reason
  fault leak leaks 'killed by signal 11 \(SIGSEGV' 2048 --plugin-memory 128
fi
# A slow plugin (20 ms a call) under a time budget: audited, not judged a timeout
# (the run's wall clock against --seconds is measured by make bench, not asserted)
expect slow 0 'plugin:sleeps' -- "$PA" audit --plugin "$BAD:sleeps" --test point-in-polygon --policy half-open \
  --seconds 2 --timeout-ms 1000 --jobs 2

# Ordinary plugin behaviour does not break isolation: a plugin that prints on
# every call, writes raw bytes to descriptor 1, writes to stderr or closes
# 0, 1 and 2 gets exactly the findings of the same code without it (no
# crash, no invalid answer, nothing parsed out of its output); its output lands in its capture file, named in the report
by_class() { python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["results"][0]; print(json.dumps(r["by_class"], sort_keys=True), r["cases"])' "$1"; }
export POLYAUDIT_PLUGIN_OUTPUT_DIR="$PWD/captured"
mkdir -p captured
expect quiet-reference 1 'plugin:pnpoly_quiet' -- "$PA" audit --plugin "$BAD:pnpoly_quiet" --test point-in-polygon \
  --policy half-open --cases 2048 --jobs 2 --report quiet.json
for noisy in prints_to_stdout writes_fd1 writes_stderr closes_fds; do
  expect "noisy-$noisy" 1 "plugin:$noisy" -- "$PA" audit --plugin "$BAD:$noisy" --test point-in-polygon \
    --policy half-open --cases 2048 --jobs 2 --report "$noisy.json"
  check "noisy-$noisy-same-findings" [ "$(by_class "$noisy.json")" = "$(by_class quiet.json)" ]
  if [ "$noisy" = closes_fds ]; then  # nothing captured: the empty capture is removed, and not named
    check "noisy-$noisy-output-not-named" bash -c "! grep -q plugin_output $noisy.json"
  else
    check "noisy-$noisy-output-named" grep -q "\"plugin_output\": \"$PWD/captured/polyaudit-" "$noisy.json"
  fi
done
check stdout-captured grep -qs '^debug: n=' captured/*prints_to_stdout*.out
check stderr-captured grep -qs '^warning: called with' captured/*writes_stderr*.out
check capture-bounded [ "$(du -cb captured/*prints_to_stdout*.out | tail -1 | cut -f1)" -le $((2 * 1048576)) ]
expect noisy-timed 1 'plugin:prints_to_stdout' -- timeout 120 "$PA" audit --plugin "$BAD:prints_to_stdout" \
  --test point-in-polygon --seconds 2
unset POLYAUDIT_PLUGIN_OUTPUT_DIR

# --impl and --plugin combine: both are audited, never one silently
expect impl-and-plugin 1 'polyaudit: [0-9]+ cases, [0-9]+ mismatches in [0-9]+ distinct buckets, 2 targets' -- "$PA" audit --impl crossing-parity/double \
  --plugin "$BAD:pnpoly_quiet" --test point-in-polygon --policy half-open --cases 256 --quiet

# Clear errors, exit 2
expect missing-library 2 'cannot load library: .*nope.so' -- "$PA" audit --plugin ./nope.so:f --test point-in-polygon
expect missing-symbol 2 "no symbol or table entry 'not_there'" -- "$PA" audit --plugin "$BAD:not_there" --test point-in-polygon
expect wrong-kind 2 "unknown kind 'point-in-sphere'" -- "$PA" audit --plugin "$BAD:crash_on_vertex" --test point-in-sphere
expect no-kind 2 'no descriptor gives its kind: say it with --test KIND' -- "$PA" audit --plugin "$BAD:crash_on_vertex"
expect bad-policy 2 "--policy: cannot read 'sideways'" -- "$PA" audit --plugin "$BAD:crash_on_vertex" --test point-in-polygon --policy sideways

# Options that do not apply to the kind are errors
expect fill-rule-on-ray 2 "a fill rule applies to point-in-polygon and ray-polygon, not to 'ray-triangle'" -- \
  "$PA" audit --plugin "$EX/libexample_ray_moller.so:moller_trumbore" --test ray-triangle --fill-rule nonzero --cases 64
expect t-min-on-point 2 "a t range applies to ray kinds only" -- \
  "$PA" audit --plugin "$BAD:pnpoly_quiet" --test point-in-polygon --t-min 1 --cases 64
expect max-t-ulps-on-point 2 "--max-t-ulps applies to ray kinds" -- \
  "$PA" audit --plugin "$BAD:pnpoly_quiet" --test point-in-polygon --max-t-ulps 4 --cases 64
expect bad-domain 2 "domain item 'round'" -- "$PA" audit --plugin "$BAD:pnpoly_quiet" --test point-in-polygon --domain round

. "$HERE/plugin_contract_test.sh"
. "$HERE/plugin_cells_test.sh"

# A program on the C++ API (examples/custom_audit): its plugin audited in-process, the buckets read off the report
expect custom-binary 1 'plugin:mine-halfspace-eps on point-in-convex-polygon: 512 cases, [1-9][0-9]* mismatches' -- \
  "$CUSTOM" "$EX/libmine_halfspace.so" 512
expect custom-binary-buckets 1 '  bucket [0-9a-f]{16} x[0-9]+ .* witness g4:1:[0-9]+:point-in-convex-polygon' -- \
  "$CUSTOM" "$EX/libmine_halfspace.so" 512
expect custom-binary-input-error 2 'custom_audit: .*libnothing.so' -- "$CUSTOM" "$EX/libnothing.so" 512

echo "plugins: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
