#!/usr/bin/env python3
"""Rewrites the README's generated blocks from an audit report and map counts.

usage: readme_figures.py README REPORT_JSON MAP_COUNTS_TXT
Each block sits between <!-- generated:NAME --> and <!-- /generated:NAME -->.
"""
import json
import re
import sys

# The rows the README shows: the double lane of each algorithm, and one FMA row
ROWS = [
    ("winding-angles-nonzero/double", "point-in-polygon"),
    ("crossing-parity/double", "point-in-polygon"),
    ("halfspace-convex/double", "point-in-convex-polygon"),
    ("barycentric-inside/double", "point-in-triangle"),
    ("crossing-parity/double", "point-in-multipolygon"),
    ("winding-angles-nonzero/double", "point-in-multipolygon"),
    ("ray-plane+crossing-parity/double", "ray-polygon"),
    ("ray-plane+crossing-parity/double", "ray-triangle"),
    ("ray-plane+winding-angles/double", "ray-triangle"),
    ("moller-trumbore/double", "ray-triangle"),
    ("woop-watertight/double", "ray-triangle"),
    ("woop-watertight/double/fma", "ray-triangle"),
    ("barycentric-cramer/double", "barycentric"),
    ("affine+barycentric-3d/double", "affine-barycentric"),
    ("mesh-crossing-parity/double", "point-in-polyhedron"),
    ("mesh-crossing-signed/double", "point-in-polyhedron"),
    ("mesh-solid-angle/double", "point-in-polyhedron"),
    ("mesh-generalized-winding/double", "point-in-polyhedron"),
    ("slab-divide/double", "ray-box"),
    ("slab-williams/double", "ray-box"),
    ("slab-williams-2ulp/double", "ray-box"),
    ("slab-pbrt/double", "ray-box"),
    ("mesh-nearest-moller-trumbore/double", "ray-mesh"),
    ("mesh-nearest-woop/double", "ray-mesh"),
    ("mesh-last-hit-moller-trumbore/double", "ray-mesh"),
    ("mesh-spawn-epsilon-moller-trumbore/double", "ray-mesh"),
    ("mesh-spawn-offset-moller-trumbore/double", "ray-mesh"),
]
CLASSES = ["misclassified", "false-boundary", "boundary-policy", "partition", "watertight", "inconsistent",
           "affine-flip", "barycentric-error", "invalid-answer", "t-error", "false-miss", "false-hit", "leak",
           "wrong-face", "self-hit", "skipped-surface"]


def spaced(n):
    return f"{n:,}".replace(",", " ")


def audit_block(report):
    results = report["results"]
    cases = sum(r["cases"] for r in results)
    mismatches = sum(r["mismatches"] for r in results)
    m = report["minimize"]["bugs"]  # the minimizer takes the bugs' witnesses first
    campaign = report["timing"]["campaign"]  # report["seconds"] is the whole command's
    per_row = round(sum(r["cases"] for r in results) / max(1, len(results)))
    lines = [
        f"`make audit` ({campaign:.0f} s of campaign, seed {report['seed']}) on this machine: {spaced(cases)} cases over {len(results)}",
        f"(implementation, kind) targets, {spaced(mismatches)} mismatches in {spaced(report['buckets']['distinct'])} "
        f"distinct buckets, {report['oracle_disagreements']} oracle",
        f"disagreements, {m['verified']} of {m['witnesses']} bug witnesses minimized (median {m['median_vertices']:g} "
        f"vertices, {m['median_bits']:g} significant",
        f"bits). Counts are mismatches per class out of about {spaced(per_row)} cases per row; – marks a class",
        "that cannot arise for that row (partition, watertight and leak are checked on the cells cases: fans,",
        "subdivisions, mesh corners, solids sharing faces, nested boxes). false-hit is a conservative box test's cost,",
        "not a mismatch: it is not among the bucketed findings.",
        "",
        "| implementation | test | cases | buckets | misclassified | false-bnd | bnd-policy | partition | watertight | "
        "inconsistent | affine-flip | bary-error | invalid | t-error | false-miss | false-hit | leak | wrong-face | self-hit | skipped |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for impl, test in ROWS:
        row = next((r for r in results if r["impl"] == impl and r["test"] == test), None)
        if row is None:
            continue
        label = impl if impl.endswith("/fma") else impl.removesuffix("/double")
        counts = ["–" if c in row["not_applicable"] else str(row["by_class"].get(c, 0)) for c in CLASSES]
        lines.append(f"| {label} | {test} | {row['cases']} | {row['bucket_count']} | " + " | ".join(counts) + " |")
    return "\n".join(lines)


def maps_block(text):
    counts = dict(re.findall(r"^grid: (.*?): (correct=.*)$", text, re.M))
    lines = []
    for title, c in counts.items():
        lines.append(f"- {title}: {c.replace('=', ' ').replace('-', ' ')}")
    return "\n".join(lines)


def replace(readme, name, body):
    pattern = re.compile(rf"(<!-- generated:{name} -->\n)(.*?\n)?(<!-- /generated:{name} -->)", re.S)
    if not pattern.search(readme):
        sys.exit(f"readme_figures.py: no block '{name}' in the README")
    return pattern.sub(lambda m: m.group(1) + body + "\n" + m.group(3), readme)


def main(argv):
    if len(argv) != 4:
        sys.exit(__doc__)
    readme = open(argv[1]).read()
    readme = replace(readme, "audit-table", audit_block(json.load(open(argv[2]))))
    readme = replace(readme, "map-counts", maps_block(open(argv[3]).read()))
    open(argv[1], "w").write(readme)


if __name__ == "__main__":
    main(sys.argv)
