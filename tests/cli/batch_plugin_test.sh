#!/bin/bash
# Batch forms of C plugins (plugin.h: SYMBOL_batch beside SYMBOL): the same
# code as a scalar function and as a batch form finds the same (point and ray
# kinds, double and float), so the batch is asked every case; a batch that
# aborts is pinned on the cases at fault alone (polyaudit asks again alone).
# usage: batch_plugin_test.sh POLYAUDIT LIBTEST_BATCH
set -u
source "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
LIB="$(abs "$2")"
enter_workdir

"$PA" audit --plugin "$LIB:pnpoly" --plugin "$LIB:pnpoly_soa" --test point-in-polygon --policy any --cases 4000 \
  --no-minimize --quiet --report point.json > /dev/null 2>&1
"$PA" audit --plugin "$LIB:pnpoly_f32" --plugin "$LIB:pnpoly_f32_soa" --test point-in-triangle --scalar float \
  --policy any --cases 4000 --no-minimize --quiet --report float.json > /dev/null 2>&1
"$PA" audit --plugin "$LIB:moller_trumbore" --plugin "$LIB:moller_trumbore_soa" --test ray-triangle --policy any \
  --cases 4000 --no-minimize --quiet --report ray.json > /dev/null 2>&1
expect "batch forms find what their scalar forms find" 0 '^ok$' -- python3 - <<'PY'
import json
problems = []
for report, scalar in (("point.json", "pnpoly"), ("float.json", "pnpoly_f32"), ("ray.json", "moller_trumbore")):
    r = {x["impl"]: x for x in json.load(open(report))["results"]}
    s, b = r["plugin:" + scalar], r["plugin:" + scalar + "_soa"]
    if b["cases"] != 4000 or b["by_class"] != s["by_class"] or not b["mismatches"]:
        problems.append(f"{scalar}: {b['by_class']} against {s['by_class']}")
print("ok" if not problems else problems)
PY

timeout 300 "$PA" audit --plugin "$LIB:pnpoly_aborts" --test point-in-polygon --policy any --cases 300 --no-minimize \
  --quiet --report aborts.json --log aborts.jsonl --log-all > /dev/null 2>&1
expect "a batch that aborts: every crash on a case at fault" 0 '^ok$' -- python3 - <<'PY'
import json
result = json.load(open("aborts.json"))["results"][0]
crashes = [json.loads(l) for l in open("aborts.jsonl") if '"crash"' in l and '"case"' in l]
wrong = [c for c in crashes if not float.fromhex(c["case"]["query"][0]) < 0]
ok = result["cases"] == 300 and crashes and not wrong and len(crashes) == result["by_class"].get("crash")
print("ok" if ok else f"{len(crashes)} crashes, {len(wrong)} on a case not at fault, {result['by_class']}")
PY
echo "batch plugins: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
