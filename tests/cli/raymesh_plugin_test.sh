#!/usr/bin/env bash
# ray-mesh on plugins (tests/plugins/raymesh.c), end to end: exact controls in
# double and float (told the spawn face) have no finding; the last-hit-wins
# bug is wrong-face, its bucket named so; the spawn check: an exact function
# not told the spawn face is self-hit only, one asking t > 0.001 loses thin
# layers (skipped-surface), each bucket naming its spawn case; the corpus records it and replays it; eval and show take a
# mesh-and-ray case; a face index out of range and a policy other than closed
# are refused with their field named.
# usage: raymesh_plugin_test.sh POLYAUDIT LIBTEST_RAYMESH
set -u
source "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
LIB="$(abs "$2")"
enter_workdir

# 1. Exact controls: every finding would be a false report
for entry in exact-nearest exact-nearest-f32; do
  expect "$entry has no finding" 0 "plugin:$entry +ray-mesh" -- "$PA" audit --plugin "$LIB:$entry" --cases 3000 \
    --report "$entry.json"
  expect "$entry: 0 mismatches in the report" 0 '^0$' -- plugin_figure "$entry.json" mismatches
done

# 2. The last face hit wins: wrong-face, and only that
"$PA" audit --plugin "$LIB:planted-last-hit" --cases 3000 --quiet --report last.json --log last.jsonl > /dev/null 2>&1
# (In a spawn case a farther face is also skipped-surface: the secondary ray went through the nearer one)
expect "planted-last-hit: its class is wrong-face" 0 '^(skipped-surface )?wrong-face$' -- plugin_figure last.json classes
expect "... and its largest bucket says so" 0 '^wrong-face' -- plugin_figure last.json label

# 2b. The spawn check, on exact functions with the plain signature
"$PA" audit --plugin "$LIB:planted-not-told" --cases 3000 --quiet --report told.json > /dev/null 2>&1
expect "planted-not-told: its only class is self-hit" 0 '^self-hit$' -- plugin_figure told.json classes
expect "... its bucket names the spawn case" 0 '^self-hit .*always: .*spawn' -- plugin_figure told.json label
"$PA" audit --plugin "$LIB:planted-epsilon" --cases 3000 --quiet --report eps.json > /dev/null 2>&1
expect "planted-epsilon: thin layers are lost" 0 'skipped-surface' -- plugin_figure eps.json classes
expect "... and hits its face again only where rounding the origin moves it by more than 0.001 (huge)" 0 '^ok$' -- \
  python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
b = [x["label"] for x in r["results"][0]["buckets"] if x["label"].startswith("self-hit")]
print("ok" if all(" huge" in l for l in b) else b)' eps.json
expect "... its bucket names the thin layer" 0 '^skipped-surface .*always: .*thin-layer' -- plugin_figure eps.json label
expect "the spawn signature is ray-mesh's only" 2 "the spawn signature \\(spawn_face\\) is ray-mesh's, not 'ray-triangle'" -- \
  "$PA" audit --plugin "$LIB:undescribed_triangle" --test ray-triangle --spawn-face --cases 10

# 3. The corpus: a finding recorded, then replayed (same answers: exit 0; the exact control differs: exit 1)
expect "corpus add" 0 'added|wrote|[1-9][0-9]* entr' -- "$PA" corpus add --dir corpus --plugin "$LIB:planted-last-hit" \
  --minimize-seconds 2 last.jsonl
expect "corpus entries are ray-mesh cases" 0 'ray-mesh' -- ls corpus
expect "replay: the planted plugin answers as recorded" 0 '' -- "$PA" replay corpus --plugin "$LIB:planted-last-hit"
expect "replay: a fixed plugin differs" 1 'differ|changed' -- "$PA" replay corpus \
  --plugin "$LIB:exact-nearest=planted-last-hit"

# 3b. A spawn case in a file: the exact control passes over the face it leaves, the plain one hits it again
cat > spawn.json <<'EOF'
{"kind": "ray-mesh", "mesh": {"vertices": [[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 3], [4, 0, 3], [0, 4, 3]],
 "faces": [[0, 1, 2], [3, 4, 5]]}, "ray": {"origin": [1, 1, "-0x1p-60"], "direction": [0, 0, 1], "spawn_face": 0}}
EOF
expect "eval: a spawn case's truth passes over its face" 0 'hit\(faces 1\)' -- "$PA" eval spawn.json
expect "eval: told the face, the exact control hits face 1" 0 'plugin:exact-nearest +hit face 1' -- \
  "$PA" eval --plugin "$LIB:exact-nearest" spawn.json
expect "eval: not told, the exact function hits face 0 again (self-hit)" 0 'plugin:planted-not-told +hit face 0' -- \
  "$PA" eval --plugin "$LIB:planted-not-told" spawn.json
sed 's/"spawn_face": 0/"spawn_face": 2/' spawn.json > badspawn.json
expect "a spawn face out of range is refused" 2 'badspawn.json.*ray.spawn_face.*below 2' -- "$PA" eval badspawn.json

# 4. eval and show: two triangles sharing an edge, a ray through the edge's midpoint, and a face behind them
cat > edge.json <<'EOF'
{"kind": "ray-mesh", "mesh": {"vertices": [[0, 0, 0], [4, 0, 0], [0, 4, 0], [4, 4, 0], [0, 0, -2], [8, 0, -2], [0, 8, -2]],
 "faces": [[0, 1, 2], [1, 3, 2], [4, 5, 6]]}, "ray": {"origin": [2, 2, 4], "direction": [0, 0, -1]}}
EOF
expect "eval: the nearest hit is both faces of the edge" 0 'hit-edge\(faces 0,1\)' -- "$PA" eval edge.json
expect "eval: the last-hit mutant names the face behind" 0 'mesh-last-hit-moller-trumbore/double +hit face 2' -- \
  "$PA" eval edge.json
expect "eval: a plugin's answer" 0 'plugin:exact-nearest.*face 0' -- "$PA" eval --plugin "$LIB:exact-nearest" edge.json
expect "show: a ray-mesh case as SVG" 0 '' -- "$PA" show edge.json --svg edge.svg
expect "show: the picture names the hit" 0 'hit-edge' -- cat edge.svg

# 5. Bad input, named by its field, exit 2
sed 's/\[4, 5, 6\]/[4, 5, 9]/' edge.json > bad.json
expect "a face index out of range is refused" 2 "bad.json.*mesh.faces\[2\]\[2\].*below 7" -- "$PA" eval bad.json
expect "a policy other than closed is refused" 2 "policy 'open' is not judged for 'ray-mesh': say closed$" -- "$PA" audit \
  --plugin "$LIB:exact-nearest" --policy open --cases 10

echo "raymesh plugins: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
