# The cells checks on plugins (sourced by plugin_test.sh, in its working
# directory): partition for a point plugin, watertight for ray-triangle and
# ray-polygon plugins, and a cells witness through eval, show, corpus and replay.
py() { python3 -c "$@"; }
result() {  # result REPORT EXPR: evaluates EXPR on the report's first result (r) and fails when it is false
  py "import json,sys; r=json.load(open('$1'))['results'][0]; sys.exit(not ($2))"
}

# A half-open point plugin that claims every vertex it is asked: each cell sharing one claims it
# (a case count, not seconds: minimizing its witnesses then has its own bound, even under a sanitizer)
expect cells-partition 1 'partition plugin:pnpoly-claims-vertices' -- "$PA" audit --verbose \
  --plugin "$GOOD:pnpoly_claims_vertices" --cases 4096 --report part.json --log part.jsonl
check cells-partition-early result part.json 'r["first_detection"]["partition"]["case_index"] < 512'
check cells-partition-found result part.json 'r["by_class"]["partition"] > 0 and r["cells_checked"] > 0'
check cells-partition-na result part.json '"watertight" in r["not_applicable"] and "partition" not in r["not_applicable"]'
# Its witness is the whole cells case, minimized, with every cell's answer and exact answer
py 'import json
r=json.load(open("part.json"))["results"][0]
w=next(w for w in r["witnesses"] if w["class"]==["partition"])
assert w["minimized"] and len(w["case"]["cells"]) >= 2 and len(w["cells"]["got"]) == len(w["case"]["cells"])
assert w["cells"]["claims"] >= 2
json.dump(w["case"], open("part-case.json", "w"))' > /dev/null 2>&1
check cells-partition-witness test -s part-case.json
expect cells-eval 0 'plugin:pnpoly-claims-vertices +\[.*\] partition \([0-9]+ claims\)' -- \
  "$PA" eval part-case.json --plugin "$GOOD:pnpoly_claims_vertices"
expect cells-eval-builtin 0 'crossing-parity/double +\[.*\] ok \(1 claims\)' -- "$PA" eval part-case.json
expect cells-show 0 'wrote' -- "$PA" show part-case.json --plugin "$GOOD:pnpoly_claims_vertices" \
  --impl plugin:pnpoly-claims-vertices --svg part.svg
check cells-show-cells grep -q 'breaks partition' part.svg
# Into the corpus: every cell's answer recorded; replay passes with the plugin, and says so without it
expect cells-corpus-add 0 'corpus: [1-9][0-9]* added' -- "$PA" corpus add part.json --dir cells-corpus \
  --plugin "$GOOD:pnpoly_claims_vertices"
check cells-corpus-answers py 'import glob,json,sys
es=[json.load(open(f)) for f in glob.glob("cells-corpus/point-in-polygon/*.json")]
e=next(e for e in es if "cells" in e["case"])
a=e["answers"]["plugin:pnpoly-claims-vertices"]
sys.exit(not (isinstance(a,list) and len(a)==len(e["case"]["cells"]) and isinstance(e["expected"]["evenodd"],list)
              and "crossing-parity/double" in e["answers"]))'
expect cells-replay 0 'replay: [0-9]+ entries, 0 differ' -- "$PA" replay cells-corpus --plugin "$GOOD:pnpoly_claims_vertices"
expect cells-replay-missing 1 'received \(no such implementation\)' -- "$PA" replay cells-corpus

# Moller-Trumbore with the paper's epsilon (the example plugin): its parallel test leaks on small meshes
expect cells-moller 1 'plugin:moller_trumbore' -- "$PA" audit --plugin "$EX/libexample_ray_moller.so:moller_trumbore" \
  --test ray-triangle --policy closed --seconds 4 --report moller.json
check cells-moller-leaks result moller.json 'r["by_class"]["watertight"] > 0'
# Woop et al. in double, as a plugin: no leak on exact meshes. Its only leaks are on corners whose
# vertices were rounded by a transform (its double lane has no higher-precision fallback)
"$PA" audit --plugin "$GOOD:woop_double" --cases 60000 --report woop.json > /dev/null 2>&1
check cells-woop-exact result woop.json 'r["cells_checked"] > 5000 and r["by_class"]["watertight"] == r.get("transformed_meshes",{}).get("watertight",0)'
# A ray-polygon plugin that misses exactly on edges: the quads, pentagons and hexagons of closed meshes leak
expect cells-ray-polygon 1 'watertight plugin:ray-polygon-strict' -- "$PA" audit --verbose --plugin "$GOOD:ray_polygon_strict" \
  --seconds 4 --report rp.json
check cells-ray-polygon-leaks py 'import json,sys
r=json.load(open("rp.json"))["results"][0]
w=[w for w in r["witnesses"] if w["class"]==["watertight"]]
sys.exit(not (r["by_class"]["watertight"] > 0 and w and len(w[0]["case"]["cells"]) >= 2))'

# point-in-multipolygon plugins: the example (exterior minus holes) differs from the rings' sum on islands
expect multipolygon-plugin 1 'plugin:exterior-minus-holes +point-in-multipolygon' -- "$PA" audit \
  --plugin "$EX/libexample_multipolygon.so:exterior_minus_holes" --cases 8192 --report mp.json --log mp.jsonl
check multipolygon-islands py 'import json,sys
recs=[r for r in map(json.loads, open("mp.jsonl")) if r.get("record") != "bucket-count"]
sys.exit(not any("misclassified" in r["classes"] and "island" in r["case_classes"] for r in recs))'
check multipolygon-rings-logged py 'import json,sys
recs=[r for r in map(json.loads, open("mp.jsonl")) if r.get("record") != "bucket-count"]
sys.exit(not all("rings" in r["case"] or "cells" in r["case"] for r in recs))'
check multipolygon-partition-applies result mp.json '"partition" not in r["not_applicable"] and r["cells_checked"] > 0'
# A float multipolygon plugin: float-exact cases, rings and all
expect multipolygon-f32 1 'plugin:multipolygon-parity-f32 +point-in-multipolygon' -- "$PA" audit \
  --plugin "$GOOD:multipolygon_parity_f32" --cases 8192 --report mpf.json --log mpf.jsonl
check multipolygon-f32-lane result mpf.json 'r["lane"] == "float" and r["fill_rule"] == "evenodd" and r["mismatches"] > 0'
check multipolygon-f32-exact float_exact mpf.jsonl
# Into the corpus and back, rings and all
expect multipolygon-corpus 0 'corpus: [1-9][0-9]* added' -- "$PA" corpus add mp.json --dir mp-corpus \
  --plugin "$EX/libexample_multipolygon.so:exterior_minus_holes"
expect multipolygon-replay 0 'replay: [0-9]+ entries, 0 differ' -- "$PA" replay mp-corpus \
  --plugin "$EX/libexample_multipolygon.so:exterior_minus_holes"
