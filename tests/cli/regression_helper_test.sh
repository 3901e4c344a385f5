#!/usr/bin/env bash
# The README's CI recipe, verbatim but for the paths, on the example of
# examples/regression: build the plugin with its own CMake, audit it, put the
# witnesses into a corpus, replay them through ctest by the CMake helper;
# then a changed plugin makes that ctest fail, naming the cases. Then the
# same project against an installed polyaudit, by find_package alone.
# Usage: regression_helper_test.sh POLYAUDIT SOURCE_DIR BUILD_DIR
set -u
. "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"; SRC="$(cd "$2" && pwd)"; BUILT="$(cd "$3" && pwd)"
enter_workdir
cp -r "$SRC/examples/regression" regression
check() {
  if "${@:2}" > /dev/null 2>&1; then pass=$((pass + 1)); else echo "FAIL $1"; failures=$((failures + 1)); fi
}
check configure cmake -S regression -B build/regression -DPOLYAUDIT_DIR="$SRC" -DPOLYAUDIT_EXECUTABLE="$PA"
check build cmake --build build/regression
expect audit 1 'polyaudit: [0-9]+ cases, [0-9]+ mismatches in [0-9]+ distinct buckets, 2 targets' -- \
  "$PA" audit --plugin build/regression/libmine.so --seconds 10 --report mine.json
expect corpus-add 0 'corpus: [1-9][0-9]* added' -- \
  "$PA" corpus add mine.json --dir regression/corpus --plugin build/regression/libmine.so
expect ctest-passes 0 '100% tests passed' -- ctest --test-dir build/regression --output-on-failure
check rebuild-changed cmake -S regression -B build/changed -DPOLYAUDIT_DIR="$SRC" -DPOLYAUDIT_EXECUTABLE="$PA" -DMINE_CHANGED=ON
check build-changed cmake --build build/changed
# The changed build's replay names each changed case (the corpus is the same folder)
expect ctest-fails 8 'replay: .*/regression/corpus/point-in-triangle/[0-9a-f]+\.json: answers\.plugin:edge-closed: expected' -- \
  ctest --test-dir build/changed --output-on-failure
# Installed into a prefix: the package gives the plugin's include directory,
# the command and the helper; nothing else is named on the command line
check install cmake --install "$BUILT" --prefix "$PWD/prefix"
expect installed-files 0 'polyauditConfig.cmake' -- ls prefix/lib/cmake/polyaudit prefix/bin/polyaudit prefix/include/polyaudit/plugin.h \
  prefix/include/polyaudit/audit.h prefix/lib/libpolyaudit.so
# include/ holds only what is installed: the C ABI and the C++ API
expect installed-headers 0 '^2$' -- sh -c 'find prefix/include -type f | wc -l'
# The C++ API from the prefix alone: examples/custom_audit audits its plugin in-process
cp -r "$SRC/examples/custom_audit" custom_audit
check custom-configure cmake -S custom_audit -B build/custom -DCMAKE_PREFIX_PATH="$PWD/prefix"
check custom-build cmake --build build/custom
expect custom-audit 1 'plugin:mine-halfspace-eps on point-in-convex-polygon: 2000 cases, [1-9][0-9]* mismatches' -- \
  build/custom/custom_audit build/custom/libmine_halfspace.so 2000
expect custom-audit-server 1 'witness g4:1:[0-9]+:point-in-convex-polygon' -- \
  env PATH=/nonexistent build/custom/custom_audit build/custom/libmine_halfspace.so 2000
expect find-package 0 'polyaudit: the installed package in .*/prefix/lib/cmake/polyaudit' -- \
  cmake -S regression -B build/installed -DCMAKE_PREFIX_PATH="$PWD/prefix"
check build-installed cmake --build build/installed
expect installed-command 0 'Test command: .*/prefix/bin/polyaudit "replay"' -- ctest --test-dir build/installed -N -V
expect installed-ctest-passes 0 '100% tests passed' -- ctest --test-dir build/installed --output-on-failure
mkdir -p too-new && printf 'cmake_minimum_required(VERSION 3.16)\nproject(too_new NONE)\nfind_package(polyaudit 9 CONFIG REQUIRED)\n' > too-new/CMakeLists.txt
expect version-too-new 1 'compatible with requested version "9"' -- cmake -S too-new -B build/too-new -DCMAKE_PREFIX_PATH="$PWD/prefix"
echo "regression helper: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
