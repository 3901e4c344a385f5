#!/bin/bash
# Process plugins (docs/protocol.md): the Python and Node.js adapters, their
# handshakes validated against the protocol's schema; real libraries audited
# through them with their findings asserted (PNPOLY in Python, shapely's
# predicates on GEOS, npm's point-in-polygon and turf); every command that
# takes --plugin takes --plugin-exec (eval, minimize, corpus add, replay, grid);
# hostile children each get a clear error or a crash or timeout finding,
# and none hangs the audit or has an answer invented for it.
# usage: exec_plugin_test.sh POLYAUDIT SOURCE_DIR
set -u
source "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
SRC="$(abs "$2")"
enter_workdir
PY=/usr/bin/python3  # Debian's, with python3-shapely (make deps)
PNPOLY=(--plugin-exec "$PY $SRC/examples/python/pnpoly.py")
SHAPELY=(--plugin-exec "$PY $SRC/examples/python/shapely_predicates.py")
NODE=(--plugin-exec "node $SRC/examples/node/pip_libraries.mjs")
HOSTILE="$PY $SRC/tests/hostile/hostile_child.py"

# The handshake of a real adapter, as the child sends it, against the schema
describe() { "$PA" serve-plugin exec describe 0 - - - - -- "$@" 3</dev/null 4>describe.bin >/dev/null 2>&1; }
valid_handshake() {
  python3 - "$SRC/docs/schema/protocol-describe.schema.json" describe.bin <<'PY'
import json, struct, sys, jsonschema
data = open(sys.argv[2], "rb").read()
status, length = struct.unpack("<ii", data[:8])
entries = json.loads(data[8:8 + length])
jsonschema.validate(entries, json.load(open(sys.argv[1])))
print("ok" if status == 0 and len(data) == 8 + length else f"status {status}, {len(data)} bytes")
PY
}

# 1. Python: the handshake; PNPOLY and Moller-Trumbore in Python, audited like C plugins
describe "$PY" "$SRC/examples/python/pnpoly.py"
expect "python: the handshake matches the schema" 0 '^ok$' -- valid_handshake
expect "python: list" 0 'plugin:py-pnpoly +double +any .*point-in-polygon' -- "$PA" list "${PNPOLY[@]}"
expect "python: audit" 1 'plugin:py-pnpoly point-in-polygon' -- "$PA" audit "${PNPOLY[@]}" --cases 3000 --report py.json
expect "python: its findings" 0 '^ok$' -- python3 - py.json <<'PY'
import json, sys
results = {r["impl"]: r for r in json.load(open(sys.argv[1]))["results"]}
pnpoly, mt = results["plugin:py-pnpoly"], results["plugin:py-moller-trumbore"]
problems = []
if pnpoly["cases"] != 3000 or not pnpoly["by_class"].get("misclassified", 0): problems.append("PNPOLY misclassifies")
if not any(not b["range_limit"] and "misclassified" in b["classes"] for b in pnpoly["bugs"]): problems.append("a normal-band bug")
if not mt["by_class"].get("boundary-policy", 0): problems.append("Moller-Trumbore misses closed edges")
if any(r["by_class"].get(c, 0) for r in results.values() for c in ("crash", "timeout")): problems.append("a crash")
if "this line goes to the capture file" not in open(pnpoly["plugin_output"]).read(): problems.append("print() captured")
print("ok" if not problems else problems)
PY

# 2. Every command: eval, minimize, corpus add, replay
expect "python: eval" 0 'plugin:py-pnpoly' -- "$PA" eval --token g4:1:5:point-in-polygon "${PNPOLY[@]}"
expect "python: minimize" 0 'minimized: ' -- "$PA" minimize py.json "${PNPOLY[@]}"
expect "python: corpus add" 0 'corpus: [1-9][0-9]* added' -- "$PA" corpus add py.json --dir py-corpus "${PNPOLY[@]}"
expect "python: replay" 0 'replay: [0-9]+ entries, 0 differ' -- "$PA" replay py-corpus "${PNPOLY[@]}"
expect "python: grid (a danger map)" 0 'plugin:py-pnpoly on point-in-polygon, near an edge: correct=[0-9]+ .*wrong-side=[1-9]' \
  -- "$PA" grid "${PNPOLY[@]}" --impl plugin:py-pnpoly --near edge --size 32 --svg grid.svg

# 3. shapely (GEOS): exact in the normal band; its failures are range limits only
describe "$PY" "$SRC/examples/python/shapely_predicates.py"
expect "shapely: the handshake matches the schema" 0 '^ok$' -- valid_handshake
"$PA" audit "${SHAPELY[@]}" --cases 1500 --no-minimize --quiet --report shapely.json > /dev/null 2>&1
expect "shapely: contains, covers and touches have no normal-band bug" 0 '^ok$' -- python3 - shapely.json <<'PY'
import json, sys
results = {r["impl"]: r for r in json.load(open(sys.argv[1]))["results"]}
problems = []
if len(results) != 4: problems.append(sorted(results))
for name in ("plugin:shapely-contains", "plugin:shapely-covers", "plugin:shapely-touches"):
    r = results[name]
    if r["cases"] + r["domain"]["skipped"] != 1500 or r["domain"]["declared"] != "simple,nondegenerate,finite":
        problems.append(name + " ran")
    problems += [f"{name}: {b['label']}" for b in r["bugs"] if not b["range_limit"] and "crash" not in b["classes"]]
print("ok" if not problems else problems)
PY

# 4. Node.js: npm's point-in-polygon and turf's booleanPointInPolygon (both conventions)
if [ ! -d "$SRC/examples/node/node_modules/@turf/boolean-point-in-polygon" ]; then
  (cd "$SRC/examples/node" && npm ci --no-audit --no-fund > /dev/null 2>&1) || echo "FAIL npm ci in examples/node"
fi
describe node "$SRC/examples/node/pip_libraries.mjs"
expect "node: the handshake matches the schema" 0 '^ok$' -- valid_handshake
expect "node: audit" 1 'plugin:turf-ignore-boundary point-in-polygon' -- "$PA" audit "${NODE[@]}" --cases 4000 --report node.json
expect "node: their findings" 0 '^ok$' -- python3 - node.json <<'PY'
import json, sys
results = {r["impl"]: r for r in json.load(open(sys.argv[1]))["results"]}
problems = []
pip, turf, ignore = (results["plugin:" + n] for n in ("npm-point-in-polygon", "turf-boolean-point-in-polygon", "turf-ignore-boundary"))
if (turf["policy"], ignore["policy"], pip["policy"]) != ("closed", "open", "any"): problems.append("conventions")
if not any(not b["range_limit"] and "misclassified" in b["classes"] for b in pip["bugs"]): problems.append("point-in-polygon near-boundary bug")
if not turf["by_class"].get("misclassified", 0): problems.append("turf misclassifies")
if any(r["by_class"].get(c, 0) for r in results.values() for c in ("crash", "timeout")): problems.append("a crash")
print("ok" if not problems else problems)
PY
expect "node: corpus add and replay" 0 'replay: [0-9]+ entries, 0 differ' -- bash -c \
  "\"$PA\" corpus add node.json --dir node-corpus ${NODE[*]@Q} > /dev/null && \"$PA\" replay node-corpus ${NODE[*]@Q}"

expect "node: a baseline of the same run knows every bug" 0 '0 new bugs \(0 new buckets\) since the baseline' \
  -- "$PA" audit "${NODE[@]}" --baseline node.json --quiet

# 5. Hostile children: a clear error (exit 2), or findings for the case at fault; never a hang
for bad in "hang-handshake:did not load within" "oversized-handshake:died while loading" \
  "not-json:its handshake: expected a JSON array" "bad-field:field '\\[0\\].descriptor.name': expected a string" \
  "closes-fds:died while loading"; do
  expect "hostile ${bad%%:*}: exit 2" 2 "${bad#*:}" -- timeout 60 "$PA" list --plugin-exec "$HOSTILE ${bad%%:*}"
done
expect "hostile nan-code: refused by the probe" 2 "returned 2146959360, outside the answer set" \
  -- timeout 60 "$PA" audit --plugin-exec "$HOSTILE nan-code" --cases 100
for mode in prints exits hangs extra-reply; do
  timeout 300 "$PA" audit --plugin-exec "$HOSTILE $mode" --cases 300 --timeout-ms 300 --no-minimize --quiet \
    --report "$mode.json" > /dev/null 2>&1
done
expect "hostile children: findings, not invented answers" 0 '^ok$' -- python3 - <<'PY'
import json
r = {m: json.load(open(m + ".json"))["results"][0] for m in ("prints", "exits", "hangs", "extra-reply")}
problems = [m for m in r if r[m]["cases"] != 300]
if r["prints"]["by_class"].get("crash", 0) or "noise" not in open(r["prints"]["plugin_output"]).read(): problems.append("prints")
def reasons(result, cls):
    return {str(b["witness"]["got"].get("reason", b["witness"]["got"].get("outcome"))) for b in result["buckets"] if cls in b["key"]["classes"]}
if not r["exits"]["by_class"].get("crash", 0) or reasons(r["exits"], "crash") != {"exited with status 3"}: problems.append("exits")
if not r["hangs"]["by_class"].get("timeout", 0): problems.append("hangs")
if not r["extra-reply"]["by_class"].get("crash", 0) or not all("broke the protocol" in x for x in reasons(r["extra-reply"], "crash")):
    problems.append(f"extra-reply {reasons(r['extra-reply'], 'crash')}")
print("ok" if not problems else problems)
PY
# The same in Node.js: output captured, a thrown exception a crash, a spin a timeout
for mode in prints throws spins; do
  timeout 300 "$PA" audit --plugin-exec "node $SRC/tests/hostile/hostile_child.mjs $mode" --cases 300 --timeout-ms 300 \
    --no-minimize --quiet --report "node-$mode.json" > /dev/null 2>&1
done
expect "hostile node children: findings, not invented answers" 0 '^ok$' -- python3 - <<'PY'
import json
r = {m: json.load(open(f"node-{m}.json"))["results"][0] for m in ("prints", "throws", "spins")}
problems = [m for m in r if r[m]["cases"] != 300]
if r["prints"]["by_class"].get("crash", 0) or "noise" not in open(r["prints"]["plugin_output"]).read(): problems.append("prints")
if not r["throws"]["by_class"].get("crash", 0): problems.append("throws")
if not r["spins"]["by_class"].get("timeout", 0): problems.append("spins")
if "a polygon too long" not in open(r["throws"]["plugin_output"]).read(): problems.append("the exception's message")
print("ok" if not problems else problems)
PY

# 5b. Batch forms: NumPy PNPOLY and npm's flat point-in-polygon answer exactly as their scalar forms;
# a batch that raises, throws or exits is bisected (adapter) or asked again case by case (polyaudit),
# so every crash finding is a case at fault (a query with x < 0), none another
"$PA" audit --plugin-exec "$PY $SRC/examples/python/pnpoly_numpy.py" "${PNPOLY[@]}" --impl '*pnpoly*' \
  --cases 4000 --no-minimize --quiet --report batch-py.json > /dev/null 2>&1
"$PA" audit --plugin-exec "node $SRC/examples/node/pip_flat_batch.mjs" "${NODE[@]}" --impl '*npm-point-in-polygon*' \
  --cases 4000 --no-minimize --quiet --report batch-node.json > /dev/null 2>&1
for mode in batch-raises batch-exits; do
  timeout 300 "$PA" audit --plugin-exec "$HOSTILE $mode" --cases 300 --timeout-ms 300 --no-minimize --quiet \
    --report "$mode.json" --log "$mode.jsonl" --log-all > /dev/null 2>&1
done
for mode in batch-throws batch-exits; do
  timeout 300 "$PA" audit --plugin-exec "node $SRC/tests/hostile/hostile_child.mjs $mode" --cases 300 --timeout-ms 300 \
    --no-minimize --quiet --report "node-$mode.json" --log "node-$mode.jsonl" --log-all > /dev/null 2>&1
done
expect "batch forms: the scalar forms' findings; faults named on their own cases" 0 '^ok$' -- python3 - <<'PY'
import json
problems = []
for report, batch, scalar in (("batch-py.json", "numpy-pnpoly", "py-pnpoly"),
                              ("batch-node.json", "npm-point-in-polygon-flat", "npm-point-in-polygon")):
    r = {x["impl"]: x for x in json.load(open(report))["results"]}
    b, s = r["plugin:" + batch], r["plugin:" + scalar]
    if b["cases"] != 4000 or b["by_class"] != s["by_class"] or not b["by_class"].get("misclassified"):
        problems.append(f"{batch} {b['by_class']} against {s['by_class']}")
for name in ("batch-raises", "batch-exits", "node-batch-throws", "node-batch-exits"):
    result = json.load(open(name + ".json"))["results"][0]
    crashes = [json.loads(l) for l in open(name + ".jsonl") if '"crash"' in l and '"case"' in l]
    wrong = [c for c in crashes if not float.fromhex(c["case"]["query"][0]) < 0]
    if result["cases"] != 300 or not crashes or wrong or len(crashes) != result["by_class"].get("crash"):
        problems.append(f"{name}: {len(crashes)} crashes, {len(wrong)} on a case not at fault")
print("ok" if not problems else problems)
PY

# 6. The CMake regression helper replays a Node plugin's corpus (PLUGIN_EXECS)
mkdir -p helper
cat > helper/CMakeLists.txt <<CMAKE
cmake_minimum_required(VERSION 3.16)
project(node_regression NONE)
enable_testing()
list(APPEND CMAKE_MODULE_PATH "$SRC/cmake")
include(PolyauditRegression)
polyaudit_add_regression(NAME node-corpus CORPUS "$WORK/node-corpus" POLYAUDIT "$PA"
                         PLUGIN_EXECS "node $SRC/examples/node/pip_libraries.mjs")
CMAKE
expect "the CMake helper: a Node plugin's corpus replays" 0 '100% tests passed' -- bash -c \
  "cmake -S helper -B helper/build > /dev/null && ctest --test-dir helper/build --output-on-failure"
echo "exec plugins: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
