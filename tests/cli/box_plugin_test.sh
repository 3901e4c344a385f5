#!/usr/bin/env bash
# ray-box on plugins (tests/plugins/box.c), end to end: exact controls in
# double and float, closed (touches answered 2) and open, have no finding; a
# conservative test's false hits are counted as cost, never as findings; a
# planted -0 bug's bucket names its trigger, and the conservative (leak) check
# shows it on nested boxes; a shrunk exit t is a t-error; the corpus records a
# finding and replays it; eval and show take a box case; bad boxes and ranges
# are refused with their field named.
# usage: box_plugin_test.sh POLYAUDIT LIBTEST_BOX LIBTEST_MESH
set -u
source "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
LIB="$(abs "$2")"
MESH_LIB="$(abs "$3")"
enter_workdir

# 1. Exact controls: every finding would be a false report
for entry in exact-box exact-box-f32 exact-box-open; do
  expect "$entry has no finding" 0 "plugin:$entry +ray-box" -- "$PA" audit --plugin "$LIB:$entry" --cases 8000 \
    --report "$entry.json"
  expect "$entry: 0 mismatches in the report" 0 '^0$' -- plugin_figure "$entry.json" mismatches
done

# 2. A conservative test's false hits: counted apart, never a finding (exit 0)
expect "always-hit has no finding" 0 "plugin:always-hit +ray-box" -- "$PA" audit --plugin "$LIB:always-hit" \
  --cases 8000 --report always.json
expect "... and 0 mismatches" 0 '^0$' -- plugin_figure always.json mismatches
expect "... but its false hits are counted" 0 '^[1-9][0-9]*$' -- plugin_figure always.json false-hit
expect "... as its only class" 0 '^false-hit$' -- plugin_figure always.json classes

# 3. A planted -0 bug: false misses whose bucket names signed-zero, and leaks through nested boxes
"$PA" audit --plugin "$LIB:planted-negative-zero" --cases 8000 --quiet --report planted.json --log planted.jsonl \
  > /dev/null 2>&1
expect "planted-negative-zero: the largest bucket is a false miss naming signed-zero" 0 \
  'false-miss.*signed-zero' -- plugin_figure planted.json label
expect "... its classes: false-miss, inconsistent (a mirror turns +0 into -0) and leak (nested boxes)" 0 \
  '^false-miss inconsistent leak$' -- plugin_figure planted.json classes

# 4. A conservative test that shrinks the exit: t-error (widening would be allowed)
expect "planted-shrunk has t-errors only" 1 'mismatch: t-error plugin:planted-shrunk' -- "$PA" audit --verbose \
  --plugin "$LIB:planted-shrunk" --cases 4000 --report shrunk.json
expect "... and no other class" 0 '^t-error$' -- plugin_figure shrunk.json classes

# 5. The corpus: a finding recorded, then replayed (same answers: exit 0; the exact control differs: exit 1)
expect "corpus add" 0 'added|wrote|[1-9][0-9]* entr' -- "$PA" corpus add --dir corpus \
  --plugin "$LIB:planted-negative-zero" --minimize-seconds 2 planted.jsonl
expect "corpus entries are boxes" 0 'ray-box' -- ls corpus
expect "replay: the planted plugin answers as recorded" 0 '' -- "$PA" replay corpus \
  --plugin "$LIB:planted-negative-zero"
expect "replay: a fixed plugin differs" 1 'differ|changed' -- "$PA" replay corpus \
  --plugin "$LIB:exact-box=planted-negative-zero"

# 6. eval and show on a box case: a ray along an edge of the box, with a -0 component
cat > edge.json <<'EOF'
{"kind": "ray-box", "box": {"min": [0, 0, 0], "max": [4, 4, 4]},
 "ray": {"origin": [-2, 0, 4], "direction": [1, "-0x0p+0", 0], "t_range": [0, "inf"]}}
EOF
expect "eval: the exact truth of a box case" 0 'touch-' -- "$PA" eval edge.json
expect "eval: a built-in misses it (d >= 0 takes -0 for +0)" 0 'slab-divide/double +miss' -- "$PA" eval edge.json
expect "eval: a plugin's answer" 0 'plugin:exact-box.*boundary' -- "$PA" eval --plugin "$LIB:exact-box" edge.json
expect "show: a box case as SVG" 0 '' -- "$PA" show edge.json --svg edge.svg
expect "show: the picture names the touch" 0 'touch-' -- cat edge.svg

# 7. Bad input, named by its field, exit 2
printf '%s\n' '{"kind": "ray-box", "box": {"min": [0, 5, 0], "max": [4, 4, 4]},' \
  '"ray": {"origin": [-2, 1, 1], "direction": [1, 0, 0], "t_range": [0, "inf"]}}' > inverted.json
expect "a box with max below min is refused" 2 "inverted.json.*box.max\[1\].*below min" -- "$PA" eval inverted.json
printf '%s\n' '{"kind": "ray-box", "box": {"min": [0, 0, 0], "max": [4, 4, 4]},' \
  '"ray": {"origin": [-2, 1, 1], "direction": [0, 0, 0], "t_range": [0, "inf"]}}' > still.json
expect "a ray without direction is refused" 2 "still.json.*ray.direction.*zero" -- "$PA" eval still.json
printf '%s\n' '{"kind": "ray-box", "box": {"min": [0, 0, 0], "max": [4, 4, 4]},' \
  '"ray": {"origin": [-2, 1, 1], "direction": [1, 0, 0], "t_range": [3, 1]}}' > empty.json
expect "an empty t range is refused" 2 "empty.json.*ray.t_range\[1\].*not above t_min" -- "$PA" eval empty.json
expect "policy half-open has no meaning for a box" 2 "policy 'half-open' is not judged for 'ray-box': say closed, open, reports-boundary, any, conservative" -- "$PA" audit \
  --plugin "$LIB:exact-box" --policy half-open --cases 10
expect "policy conservative is for ray-box only" 2 "policy 'conservative' is not judged for 'point-in-polyhedron'" -- "$PA" audit \
  --plugin "$MESH_LIB:exact-mesh" --policy conservative --cases 10

echo "box plugins: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
