#!/usr/bin/env bash
# make docs: regenerates docs/witnesses/*.svg, docs/maps/*.png and the
# README's measured figures (between <!-- generated:NAME --> markers) from
# this machine's build. Not run by CI: the figures depend on the machine.
# Usage: docs/regenerate.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
PA="$BUILD/polyaudit"
W=docs/witnesses
M=docs/maps

# Witness pictures, from the cases kept beside them and one corpus entry
"$PA" show $W/crossing-parity-near-vertex.json --impl crossing-parity/double --svg $W/crossing-parity-near-vertex.svg
"$PA" show $W/halfspace-ulp-grid.json --impl halfspace-convex/double --ulps 12 --svg $W/halfspace-ulp-grid.svg
"$PA" show $W/moller-trumbore-edge.json --impl moller-trumbore/double --svg $W/moller-trumbore-edge.svg
"$PA" show tests/corpus/affine-barycentric/d4611a71cde45428.json --impl affine+barycentric-3d/double --svg $W/affine-flip.svg
"$PA" show $W/crossing-parity-multipolygon.json --impl crossing-parity/double --svg $W/crossing-parity-multipolygon.svg
"$PA" show tests/corpus/point-in-multipolygon/c9435e0f5f2d17b0.json --impl crossing-parity/double \
  --svg $W/crossing-parity-cells.svg
"$PA" show tests/corpus/ray-polygon/63e9b7e39b881d26.json --impl ray-plane+crossing-parity/double \
  --svg $W/ray-polygon-watertight.svg
"$PA" show $W/slab-divide-negative-zero.json --impl slab-divide/double --svg $W/slab-divide-negative-zero.svg
"$PA" show tests/corpus/ray-mesh/de1bd5c6ba2581cb.json --impl mesh-nearest-moller-trumbore/float \
  --svg $W/mesh-self-hit.svg

# Danger maps, with their counts for the README
: > "$BUILD/docs-maps.txt"
for k in 1 2 3; do "$PA" grid --classroom $k --png $M/classroom-$k.png >> "$BUILD/docs-maps.txt"; done
"$PA" grid --impl crossing-parity/double --near vertex --png $M/crossing-parity-double-vertex.png >> "$BUILD/docs-maps.txt"
"$PA" grid --impl moller-trumbore/double --near edge --png $M/moller-trumbore-double-edge.png >> "$BUILD/docs-maps.txt"
if "$PA" list | grep -q 'FMA available'; then
  "$PA" grid --impl woop-watertight/double/fma --near edge --png $M/woop-watertight-fma-edge.png >> "$BUILD/docs-maps.txt"
fi

# The audit of `make audit`, and the README's figures from its report
rc=0
"$PA" audit --quiet --report "$BUILD/docs-audit.json" > "$BUILD/docs-audit.txt" || rc=$?
[ "$rc" -le 1 ] || exit "$rc"
python3 docs/readme_figures.py README.md "$BUILD/docs-audit.json" "$BUILD/docs-maps.txt"
echo "docs: regenerated $W, $M and the README's figures"
