#!/usr/bin/env bash
# point-in-polyhedron on plugins (tests/plugins/mesh.c), end to end: exact
# controls in double and float have no finding; a half-open one breaks no
# partition, and a closed one declared half-open does; a planted bug's bucket names
# its trigger; a nondeterministic answer is found by asking again; the
# corpus records a finding and replays it; eval and show take a mesh case;
# a mesh that is not closed is refused with its field named.
# usage: mesh_plugin_test.sh POLYAUDIT LIBTEST_MESH
set -u
source "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
LIB="$(abs "$2")"
enter_workdir

findings() { python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
print(sum(x["mismatches"] for x in r["results"] if x["impl"].startswith("plugin:")))' "$1"; }

# 1. Exact controls: every finding would be a false report (the half-open one is judged on partitions too)
for entry in exact-mesh exact-mesh-f32 exact-mesh-half-open; do
  expect "$entry has no finding" 0 "plugin:$entry +point-in-polyhedron" -- "$PA" audit --plugin "$LIB:$entry" \
    --cases 6000 --report "$entry.json"
  expect "$entry: 0 mismatches in the report" 0 '^0$' -- findings "$entry.json"
done

# 2. A planted bug on mirrored meshes: its largest bucket is named by the trait
"$PA" audit --plugin "$LIB:planted-mirrored" --cases 6000 --quiet --report planted.json --log planted.jsonl \
  > /dev/null 2>&1
expect "planted-mirrored: the largest bucket names clockwise" 0 '(^|[ ;:])clockwise( |;|$)' -- python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
res = [x for x in r["results"] if x["impl"].startswith("plugin:")][0]
print(res["buckets"][0]["label"])' planted.json

# The partition check: solids sharing a face, a point on it claimed by both under half-open
expect "closed-declared-half-open breaks the partition" 1 'mismatch: partition plugin:closed-declared-half-open g4:[0-9]+:[0-9]+:point-in-polyhedron(:float)?:cells' \
  -- "$PA" audit --verbose --plugin "$LIB:closed-declared-half-open" --cases 6000 --report partition.json
expect "... and only it" 0 '^partition$' -- python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
res = [x for x in r["results"] if x["impl"].startswith("plugin:")][0]
print(" ".join(k for k, v in res["by_class"].items() if v))' partition.json

# 3. Determinism: asked again, the answer changed (the repeat rewrite), where any answer would do
expect "alternating answers on the surface are inconsistent under repeat" 1 \
  'mismatch: inconsistent plugin:alternates-on-surface g4:[0-9]+:[0-9]+:point-in-polyhedron(:float)?:repeat' \
  -- "$PA" audit --verbose --plugin "$LIB:alternates-on-surface" --cases 6000 --report alternates.json
expect "... and it is its only class" 0 '^inconsistent$' -- python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
res = [x for x in r["results"] if x["impl"].startswith("plugin:")][0]
print(" ".join(k for k, v in res["by_class"].items() if v))' alternates.json

# 4. The corpus: a finding recorded, then replayed (same answers: exit 0; the exact control differs: exit 1)
expect "corpus add" 0 'added|wrote|[1-9][0-9]* entr' -- "$PA" corpus add --dir corpus --plugin "$LIB:planted-mirrored" \
  --minimize-seconds 2 planted.jsonl
expect "corpus entries are meshes" 0 'point-in-polyhedron' -- ls corpus
expect "replay: the planted plugin answers as recorded" 0 '' -- "$PA" replay corpus --plugin "$LIB:planted-mirrored"
expect "replay: a fixed plugin differs" 1 'differ|changed' -- "$PA" replay corpus --plugin "$LIB:exact-mesh=planted-mirrored"

# 5. eval and show on a mesh case
cat > tetra.json <<'EOF'
{"kind": "point-in-polyhedron", "mesh": {"vertices": [[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 4]],
 "faces": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}, "query": [1, 1, 2]}
EOF
expect "eval: the exact truth of a mesh case" 0 'on-face\(3\)' -- "$PA" eval tetra.json
expect "eval: a plugin's answer" 0 'plugin:exact-mesh.*boundary' -- "$PA" eval --plugin "$LIB:exact-mesh" tetra.json
expect "show: a mesh case as SVG" 0 '' -- "$PA" show tetra.json --svg tetra.svg
expect "show: the picture names the face" 0 'on-face\(3\)' -- cat tetra.svg

# 6. Bad input: a mesh that is not closed, named by its field, exit 2
cat > open.json <<'EOF'
{"kind": "point-in-polyhedron", "mesh": {"vertices": [[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 4]],
 "faces": [[0, 2, 1], [0, 1, 3], [0, 3, 2]]}, "query": [1, 1, 1]}
EOF
expect "an open mesh is refused" 2 "open.json.*mesh.faces.*not closed" -- "$PA" eval open.json

echo "mesh plugins: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
