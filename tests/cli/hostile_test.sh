#!/usr/bin/env bash
# Hostile input: each malformed input gets a clear error naming the file,
# line and field, exit code 2, and nothing is written to the corpus or log.
# Usage: hostile_test.sh POLYAUDIT
set -u
. "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
enter_workdir
mkdir corpus
SQ='"polygon":[[0,0],[4,0],[4,4],[0,4]]'
n=0
# bad NAME CONTENT REGEX: the case file is refused by eval, and by corpus add (which writes nothing)
bad() {
  n=$((n + 1))
  printf '%s' "$2" > "case$n.json"
  expect "$1 (eval)" 2 "$3" -- "$PA" eval "case$n.json"
  expect "$1 (corpus add)" 2 "$3" -- "$PA" corpus add "case$n.json" --dir corpus
}
bad truncated '{"kind":"point-in-polygon","polygon":[[0,0],[1' 'case1.json:1: invalid JSON'
bad nan-string "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[\"nan\",1]}" "field 'query\[0\]': 'nan' is not a number"
bad nan-literal "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[NaN,1]}" 'invalid JSON'
bad inf-string "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[\"-inf\",1]}" "field 'query\[0\]': '-inf'"
bad overflow "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[\"1e999\",1]}" 'overflows to infinity'
bad overflow-number "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[1e999,1]}" "field 'query\[0\]'|invalid JSON"
bad non-hex "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[\"0xZZ\",1]}" "field 'query\[0\]': '0xZZ' has trailing characters"
bad hex-trailing "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[\"0x1p+3q\",1]}" 'has trailing characters'
bad big-integer "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[18446744073709551615,1]}" 'integer 18446744073709551615 is not exactly representable'
bad wrong-type-query "{\"kind\":\"point-in-polygon\",$SQ,\"query\":\"origin\"}" "field 'query': expected an array of 2 numbers, got string"
bad wrong-type-vertex '{"kind":"point-in-polygon","polygon":[{"x":0},[4,0],[4,4]],"query":[1,1]}' "field 'polygon\[0\]': expected an array"
bad negative-n '{"kind":"point-in-polygon","polygon":-3,"query":[1,1]}' "field 'polygon': expected an array of vertices, got number"
bad two-vertices '{"kind":"point-in-polygon","polygon":[[0,0],[1,1]],"query":[1,1]}' 'need at least 3 vertices, got 2'
bad four-vertex-triangle '{"kind":"point-in-triangle","triangle":[[0,0],[1,0],[1,1],[0,1]],"query":[1,1]}' 'exactly 3 vertices, got 4'
bad three-coordinates "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[1,1,1]}" 'expected 2 coordinates, got 3'
bad duplicated-key "{\"kind\":\"point-in-polygon\",\"kind\":\"ray-polygon\",$SQ,\"query\":[1,1]}" "field 'kind': duplicated key"
bad unknown-kind "{\"kind\":\"point-in-sphere\",$SQ,\"query\":[1,1]}" "unknown kind 'point-in-sphere'"
bad kind-number "{\"kind\":3,$SQ,\"query\":[1,1]}" "field 'kind': expected a string"
bad missing-kind "{$SQ,\"query\":[1,1]}" "field 'kind': missing"
bad missing-query "{\"kind\":\"point-in-polygon\",$SQ}" "field 'query': missing"
bad wrong-kind-fields "{\"kind\":\"ray-triangle\",\"polygon\":[[0,0],[1,0],[0,1]],\"query\":[0,0]}" "unknown field for kind 'ray-triangle'"
bad unknown-field "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[1,1],\"colour\":1}" "field 'colour': unknown field"
bad ray-missing-direction '{"kind":"ray-triangle","triangle":[[0,0,0],[1,0,0],[0,1,0]],"ray":{"origin":[0,0,1]}}' "field 'ray.direction': missing"
bad ray-short-direction '{"kind":"ray-triangle","triangle":[[0,0,0],[1,0,0],[0,1,0]],"ray":{"origin":[0,0,1],"direction":[0,0]}}' "field 'ray.direction': expected 3 coordinates"
bad transform-rows '{"kind":"affine-barycentric","triangle":[[0,0,0],[1,0,0],[0,1,0]],"query":[0,0,0],"transform":[[1,0,0,0],[0,1,0,0]]}' "field 'transform': expected 3 rows"
bad transform-entries '{"kind":"affine-barycentric","triangle":[[0,0,0],[1,0,0],[0,1,0]],"query":[0,0,0],"transform":[[1,0,0],[0,1,0,0],[0,0,1,0]]}' "field 'transform\[0\]': expected 4 coordinates"
bad top-level-array '[1,2,3]' "field '\(case\)': expected an object"
bad empty '' 'no case in file'
bad blank-lines $'\n  \n' 'no case in file'
bad trailing-garbage "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[1,1]} trailing" 'invalid JSON'
bad second-line-bad "{\"kind\":\"point-in-polygon\",$SQ,\"query\":[1,1]}"$'\n'"{\"kind\":\"point-in-polygon\",$SQ,\"query\":[\"x\",1]}" "case$((n + 1)).json:2: field 'query\[0\]'"
bad binary-garbage "$(head -c 512 /dev/urandom | tr -d '\000' | tr -d '\n')" 'invalid JSON|field'
bad huge-n "{\"kind\":\"point-in-polygon\",\"polygon\":[$(printf '[0,0],%.0s' $(seq 1 100001))[1,1]],\"query\":[1,1]}" 'more than the limit of 100000'
bad huge-cells "{\"kind\":\"point-in-polygon\",\"cells\":[[$(printf '[0,0],%.0s' $(seq 1 60000))[1,1]],[$(printf '[0,0],%.0s' $(seq 1 60000))[1,1]]],\"query\":[1,1]}" "field 'cells\[1\]': more than the limit of 100000 vertices in all cells"
# a 10 MB line
n=$((n + 1)); { printf '{"kind":"point-in-polygon",%s,"query":[1,1],"note":"' "$SQ"; head -c 10000000 /dev/zero | tr '\0' 'a'; printf '"}\n{}\n'; } > "case$n.json"
expect ten-mb-line 2 "case$n.json:1: line longer than 8 MiB" -- "$PA" eval "case$n.json"
# corpus entries, logs and options
printf '{"signature":"x","case":{"kind":"point-in-polygon"},"expected":{},"answers":{}}' > corpus-bad.json
mkdir -p c2/point-in-polygon && cp corpus-bad.json c2/point-in-polygon/
expect corpus-entry 2 "field 'case': field 'polygon': missing" -- "$PA" replay c2
printf '{"implementation":"crossing-parity/double","classes":["wobbly"],"case":{"kind":"point-in-polygon",%s,"query":[1,1]}}\n' "$SQ" > log-bad.jsonl
expect log-classes 2 "log-bad.jsonl:1: field 'classes': unknown mismatch class \"wobbly\"" -- "$PA" minimize log-bad.jsonl
expect plugin-not-a-library 2 'cannot load library' -- "$PA" audit --plugin "$WORK/case2.json:f" --test point-in-polygon --log should-not-exist.jsonl
expect negative-cases 2 'cases' -- "$PA" audit --cases -5 --log should-not-exist.jsonl
expect bad-jobs 2 'jobs' -- "$PA" audit --jobs many --log should-not-exist.jsonl
expect bad-seed 2 'seed' -- "$PA" audit --seed 0xZZ --log should-not-exist.jsonl

# nothing written
if [ -z "$(find corpus -type f)" ] && [ ! -e should-not-exist.jsonl ]; then pass=$((pass + 1)); else
  echo "FAIL something was written: $(find corpus -type f) $(ls should-not-exist.jsonl 2>/dev/null)"; failures=$((failures + 1)); fi
echo "hostile: $pass passed, $failures failed ($n malformed case files)"
[ "$failures" -eq 0 ]
