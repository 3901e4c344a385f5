#!/usr/bin/env bash
# Every JSON format polyaudit writes, validated against docs/schema/ on real
# outputs of every command that writes it: audit and fuzz (report, log,
# checkpoint), on built-ins and on a plugin; merge; corpus add and seeds;
# minimize and eval (the cases they print); and the committed corpus.
# Usage: schema_test.sh PATH/TO/polyaudit EXAMPLES_DIR CORPUS_DIR
set -u
. "$(dirname "$0")/lib.sh"
PA="$(abs "$1")"
EXAMPLES="$(abs "$2")"
CORPUS="$(abs "$3")"
VALIDATE="$(abs "$(dirname "$0")/../schema/validate.py")"
enter_workdir
valid() {  # valid SCHEMA FILE...: every record of every file is valid
  local schema="$1"
  shift
  expect "schema-$schema-$(basename "$1")" 0 "schema $schema: [1-9][0-9]* records, 0 errors" -- "$VALIDATE" "$schema" "$@"
}

# audit on built-ins of every kind, with every output
expect audit 1 'polyaudit: [0-9]+ cases' -- "$PA" audit --cases 256 --jobs 2 --report report.json --log log.jsonl \
  --sarif s.json --junit j.xml --markdown m.md
valid report report.json
valid log-record log.jsonl
# audit on a plugin
expect audit-plugin 1 'polyaudit: [0-9]+ cases' -- "$PA" audit --plugin "$EXAMPLES/libexample_ray_moller.so:moller_trumbore" \
  --test ray-triangle --cases 512 --report plugin-report.json --log plugin-log.jsonl
valid report plugin-report.json
valid log-record plugin-log.jsonl
# fuzz: checkpoint, log and report, and a resumed run's
expect fuzz 1 'polyaudit: [0-9]+ cases' -- "$PA" fuzz --impl 'crossing-parity/*' --cases 1280 --checkpoint cp.json \
  --log fuzz.jsonl --report fuzz.json
expect fuzz-resume 1 'polyaudit: [0-9]+ cases' -- "$PA" fuzz --impl 'crossing-parity/*' --cases 2560 --checkpoint cp.json \
  --log fuzz.jsonl --report fuzz.json --resume
valid checkpoint cp.json
valid log-record fuzz.jsonl
valid report fuzz.json
# merge
expect merge 0 'distinct signatures' -- "$PA" merge log.jsonl plugin-log.jsonl --out merged.jsonl
valid log-record merged.jsonl
# corpus add (from a log and from a report) and seeds
head -5 log.jsonl > few.jsonl
expect corpus-add 0 'corpus: [1-9][0-9]* added' -- "$PA" corpus add few.jsonl fuzz.json --dir corpus --minimize-seconds 0.2
valid corpus-entry $(find corpus -name '*.json')
expect corpus-seeds 0 'seeds written' -- "$PA" corpus seeds --dir corpus --out seeds
valid case seeds/fuzz_case_parser/*
# the cases minimize and eval print
"$PA" minimize few.jsonl --minimize-seconds 0.2 | sed -n 's/^minimized: [^{]*//p' > minimized.jsonl
valid case minimized.jsonl
"$PA" eval few.jsonl | grep -v '^ ' | sed 's/^[^{]*//' > evaluated.jsonl
valid case evaluated.jsonl
# the committed corpus
valid corpus-entry $(find "$CORPUS" -name '*.json')

echo "schema: $pass passed, $failures failed"
[ "$failures" -eq 0 ]
