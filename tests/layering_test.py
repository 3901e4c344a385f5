#!/usr/bin/python3
"""The tree's one-way imports, checked: each stage of src/ (headers beside
their sources) includes only the stages before it (ARCHITECTURE.md),
nothing outside src/cli includes a cli header, only src/oracle includes
CGAL, include/polyaudit/ holds only the installed headers (the C ABI
plugin.h, the C++ API audit.h), and they include nothing of ours. Exits 1
naming each file that breaks a rule."""
import pathlib
import re
import sys

ORDER = ["io", "geom", "kinds", "cases", "generate", "impl", "oracle", "plugin_host", "check", "campaign", "report",
         "minimize", "corpus", "kind_modules", "pipeline", "cli"]
# src/kinds/ holds the kind table, which every stage asks (rank "kinds"), and
# the kind modules, which take each stage's functions (rank "kind_modules").
KIND_TABLE = ["kind_table.h", "kind_table.cc", "kind_module.h"]
ROOT = pathlib.Path(__file__).resolve().parents[1]
PUBLIC = ["plugin.h", "audit.h"]  # include/polyaudit/: installed, standalone


def area_of(path):
    parts = path.relative_to(ROOT).parts
    if parts[0] == "include":
        return None
    return "kind_modules" if parts[1] == "kinds" and path.name not in KIND_TABLE else parts[1]


def stage_of_include(used):
    """The stage of an included "stage/file.h"."""
    folder, _, name = used.partition("/")
    return "kind_modules" if folder == "kinds" and name not in KIND_TABLE else folder


def main():
    bad = []
    files = [p for p in (ROOT / "src").rglob("*") if p.suffix in (".cc", ".h")]
    installed = [p for p in (ROOT / "include").rglob("*") if p.is_file()]
    for path in installed:
        if path.relative_to(ROOT / "include").as_posix() not in [f"polyaudit/{name}" for name in PUBLIC]:
            bad.append(f"{path.relative_to(ROOT)}: include/ holds only the installed headers; put it beside its sources")
    files += installed
    for path in files:
        area = area_of(path)
        text = path.read_text()
        if area is None and re.search(r'^#include ("|<polyaudit/)', text, re.M):
            bad.append(f"{path.relative_to(ROOT)}: an installed header includes one of ours")
        if area is None or path.name == "build_info.h.in":
            continue
        rank = ORDER.index(area)
        for included in re.findall(r'#include "([a-z_]+/[^"]*)"', text):
            used = stage_of_include(included)
            if used == "polyaudit":  # the installed headers, and the generated build_info.h
                continue
            if used not in ORDER:
                bad.append(f"{path.relative_to(ROOT)}: includes '{used}/', which is no stage")
            elif ORDER.index(used) > rank:
                bad.append(f"{path.relative_to(ROOT)}: stage '{area}' includes the later stage '{used}'")
        if area != "cli" and re.search(r'#include "(commands|campaign_cli)\.h"', text):
            bad.append(f"{path.relative_to(ROOT)}: includes a cli header outside src/cli")
        if area != "oracle" and "#include <CGAL/" in text:
            bad.append(f"{path.relative_to(ROOT)}: includes CGAL outside src/oracle")
    for b in bad:
        print(b)
    print(f"layering: {len(files)} files, {len(bad)} violations")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
