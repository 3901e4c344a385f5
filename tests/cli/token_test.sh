#!/usr/bin/env bash
# Replay tokens name their case for good: `eval --token` regenerates, bit
# for bit, the case each log record keeps, for every source (generated
# case, rewrite, cells, transformed mesh, probe), lane and generator, on
# built-ins and on a plugin; a token of another generator version, or of
# none, is refused with exit 2.
# Usage: token_test.sh POLYAUDIT EXACT_SO
set -u
HERE="$(cd "$(dirname "$0")" && pwd)"
. "$HERE/lib.sh"
PA="$(abs "$1")"; LIB="$(abs "$2")"
enter_workdir
"$PA" audit --cases 4000 --seed 7 --no-minimize --log-all --log all.jsonl > /dev/null 2>&1
"$PA" audit --uniform --cases 2000 --seed 7 --no-minimize --log-all --log uniform.jsonl \
  --impl 'crossing-*' --impl 'ray-plane+crossing-parity*' > /dev/null 2>&1
"$PA" audit --plugin "$LIB:multipolygon-ignores-holes" --cases 500 --no-minimize --log-all --log plugin.jsonl \
  > /dev/null 2>&1
# replays LOG SOURCE...: one record of each SOURCE (and lane) in LOG replays to its own case through the token
replays() {
  python3 - "$PA" "$@" <<'PY'
import json, subprocess, sys
pa, log, want = sys.argv[1], sys.argv[2], set(sys.argv[3:])
seen = {}
for line in open(log):
    r = json.loads(line)
    if "token" not in r or "case" not in r: continue
    key = (r["source"], r["token"].endswith(":float") or ":float:" in r["token"])
    seen.setdefault(key, r)
missing = want - {s for s, _ in seen}
if missing: sys.exit(f"no record of source {sorted(missing)} in {log}")
for (source, _), r in sorted(seen.items()):
    out = subprocess.run([pa, "eval", "--token", r["token"]], capture_output=True, text=True)
    first = out.stdout.split("\n", 1)[0]
    got = json.loads(first.split(": ", 1)[1]) if ": " in first else None
    if out.returncode not in (0, 1) or got != r["case"]:
        sys.exit(f"{r['token']} ({source}): exit {out.returncode}, case {first[:200]} != {json.dumps(r['case'])[:200]}")
PY
}
if replays all.jsonl case rotate cells transformed-mesh > out 2>&1; then pass=$((pass + 1)); else
  echo "FAIL builtins-replay: $(cat out)"; failures=$((failures + 1)); fi
if replays uniform.jsonl case > out 2>&1 && grep -q ':uniform' uniform.jsonl; then pass=$((pass + 1)); else
  echo "FAIL uniform-replay: $(cat out)"; failures=$((failures + 1)); fi
if replays plugin.jsonl probe > out 2>&1; then pass=$((pass + 1)); else
  echo "FAIL plugin-replay: $(cat out)"; failures=$((failures + 1)); fi

# Tokens of no or another generator version are refused, never replayed as another case
expect no-version 2 "no generator version.*the case itself is kept with the finding" -- \
  "$PA" eval --token 7:12:point-in-polygon
expect old-version 2 "minted by generator version 1, and this polyaudit has version 4" -- \
  "$PA" eval --token g1:7:12:point-in-polygon
expect bad-kind 2 "unknown kind 'point-in-circle'" -- "$PA" eval --token g4:7:12:point-in-circle
expect bad-index 2 "INDEX 'x' is not" -- "$PA" eval --token g4:7:x:point-in-polygon
expect bad-source 2 "unknown field 'twice'" -- "$PA" eval --token g4:7:12:point-in-polygon:twice
expect no-cells 2 "no cells cases for barycentric" -- "$PA" eval --token g4:7:12:barycentric:cells
expect probe-range 2 "has 2 trivial cases" -- "$PA" eval --token g4:probe:2:ray-triangle
expect no-input 2 "give case files or --token" -- "$PA" eval
expect good 0 '^g4:7:12:point-in-polygon: \{"kind":"point-in-polygon"' -- "$PA" eval --token g4:7:12:point-in-polygon

echo "token: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
