#!/usr/bin/env bash
# A real library as a plugin (examples/plugins/embree_ray.c): Embree 3's
# ray/triangle test and its nearest hit on a mesh, default and robust,
# audited as float ray-triangle and ray-mesh plugins. RTC_SCENE_FLAG_ROBUST
# promises watertightness: no ray through a shared edge or vertex of a mesh
# may miss every face there. The spawn check: told the face a secondary ray
# leaves, the filtered entry never hits it again; not told, Embree does.
# usage: embree_test.sh POLYAUDIT LIBEXAMPLE_EMBREE_RAY
set -u
source "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
LIB="$(abs "$2")"
enter_workdir

expect "embree is audited (findings: exit 1)" 1 'plugin:embree +ray-triangle' -- "$PA" audit --plugin "$LIB" \
  --cases 8000 --report embree.json
count() {  # count IMPL CLASS: the class's mismatches of a plugin in the report
  python3 -c '
import json, sys
r = json.load(open("embree.json"))
print(next(x for x in r["results"] if x["impl"] == sys.argv[1])["by_class"].get(sys.argv[2], 0))' "$1" "$2"
}
expect "both modes audited on every case of the domain" 0 '^[1-9][0-9]* [1-9][0-9]*$' -- python3 -c '
import json
r = json.load(open("embree.json"))
print(*(x["cases"] for x in r["results"] if x["impl"] in ("plugin:embree", "plugin:embree-robust")))'
expect "robust mode is watertight" 0 '^0$' -- count plugin:embree-robust watertight
expect "no crash inside the declared domain" 0 '^0$' -- count plugin:embree crash
expect "the nearest hit on a mesh is audited in both modes" 0 '^[1-9][0-9]* [1-9][0-9]*$' -- python3 -c '
import json
r = json.load(open("embree.json"))
print(*(x["cases"] for x in r["results"] if x["impl"] in ("plugin:embree-mesh", "plugin:embree-mesh-robust")))'
expect "... and no mesh call crashes" 0 '^0$' -- count plugin:embree-mesh-robust crash
expect "told the spawn face, the filter passes over it: no self-hit" 0 '^0$' -- count plugin:embree-mesh-spawn self-hit
expect "not told, a secondary ray hits its face again" 0 '^[1-9][0-9]*$' -- count plugin:embree-mesh self-hit

echo "embree: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
