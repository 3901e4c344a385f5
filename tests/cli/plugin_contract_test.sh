# Plugin contract v2 (sourced by plugin_test.sh, in its working directory):
# descriptors and tables, float signatures, per-plugin conventions, domains,
# t-error, and the CI path (eval, show, minimize, corpus, replay) for plugins.
py() { python3 -c "$@"; }
MINE="$EX/libexample_mine.so"  # the README's worked example: a table of two, and pnpoly_f32 with its own descriptor

# A float plugin with a descriptor: float-exact cases, so no witness needs rounding to reproduce
expect float-plugin 1 'plugin:pnpoly-f32 +point-in-polygon' -- "$PA" audit --plugin "$MINE:pnpoly_f32" --cases 4096 \
  --report f32.json --log f32.jsonl
check float-plugin-lane py 'import json,sys; r=json.load(open("f32.json"))["results"][0]; sys.exit(not (r["lane"]=="float" and r["policy"]=="half-open" and r["mismatches"]>0))'
float_exact() {  # every number of every case in a report or log is exactly a float
  py 'import json,struct,sys
def nums(v):
    if isinstance(v,str):
        try: yield float.fromhex(v)
        except ValueError: pass
    elif isinstance(v,list):
        for x in v: yield from nums(x)
    elif isinstance(v,dict):
        for x in v.values(): yield from nums(x)
def cases(path):
    if path.endswith(".jsonl"):
        for line in open(path):
            r = json.loads(line)
            if r.get("record") != "bucket-count": yield r["case"]
    else:
        for r in json.load(open(path))["results"]:
            for w in r["witnesses"]: yield w["case"]
bad=[x for c in cases(sys.argv[1]) for x in nums(c) if struct.unpack("f",struct.pack("f",x))[0]!=x]
sys.exit(1 if bad else 0)' "$1"
}
check float-witnesses-exact float_exact f32.json
check float-log-exact float_exact f32.jsonl

# A table of two entries with different conventions, audited in one run
expect table 1 'polyaudit: [0-9]+ cases, [0-9]+ mismatches in [0-9]+ distinct buckets, 2 targets' -- "$PA" audit --plugin "$MINE" --cases 1024 \
  --report table.json --quiet
check table-conventions py 'import json,sys
r={x["impl"]:x for x in json.load(open("table.json"))["results"]}
a,b=r["plugin:pnpoly-f32"],r["plugin:edge-closed"]
sys.exit(not (a["policy"]=="half-open" and a["lane"]=="float" and a["test"]=="point-in-polygon" and
              b["policy"]=="reports-boundary" and b["lane"]=="double" and b["test"]=="point-in-triangle" and
              b["domain"]["declared"]=="nondegenerate" and b["domain"]["skipped"]>0))'

# A descriptor that contradicts --test or --scalar stops the run
expect contradicts-test 2 "its descriptor says kind 'point-in-polygon', --test says 'ray-triangle'" -- \
  "$PA" audit --plugin "$MINE:pnpoly_f32" --test ray-triangle --cases 64
expect contradicts-test-2 2 "its descriptor says kind 'ray-triangle', --test says 'point-in-polygon'" -- \
  "$PA" audit --plugin "$GOOD:pnpoly_wrong_kind" --test point-in-polygon --cases 64
expect contradicts-scalar 2 "its descriptor says scalar 'float', --scalar says 'double'" -- \
  "$PA" audit --plugin "$MINE:pnpoly_f32" --scalar double --cases 64
expect name-one-of-table 2 '=NAME names one function; the table has 2' -- "$PA" audit --plugin "$MINE=mine" --cases 64

# =NAME names a plugin without a descriptor; a float signature without one is --scalar float
expect named 1 'plugin:mine' -- "$PA" audit --plugin "$BAD:pnpoly_quiet=mine" --test point-in-polygon --policy any \
  --cases 256
expect scalar-flag 1 'polyaudit: 256 cases' -- "$PA" audit --plugin "$MINE:pnpoly_f32" --scalar float --cases 256 --quiet

# The declared domain: self-intersecting cases are not asked, and counted
"$PA" audit --plugin "$BAD:pnpoly_quiet" --test point-in-polygon --policy half-open --domain simple --cases 2048 \
  --report domain.json --log domain.jsonl > /dev/null 2>&1
check domain-skips py 'import json,sys; r=json.load(open("domain.json"))["results"][0]; sys.exit(not (r["domain"]["skipped"]>0 and r["cases"]+r["domain"]["skipped"]==2048))'
check domain-nothing-outside sh -c '! grep -q self-intersecting domain.jsonl'

# t-error: the same hits and misses, a t scaled by 1 + 2^-12
for fn in moller_trumbore moller_scaled_t; do  # the example's t, and the same code with its t scaled
  "$PA" audit --plugin "$GOOD:$fn" --test ray-triangle --t-min-inclusive --cases 4096 --report "$fn.json" > /dev/null 2>&1
done
t_errors() { py 'import json,sys; print(json.load(open(sys.argv[1]))["results"][0]["by_class"].get("t-error",0))' "$1"; }
check t-error-caught [ "$(t_errors moller_scaled_t.json)" -gt 1000 ]
check t-error-from-scaling [ $(( $(t_errors moller_trumbore.json) * 20 )) -lt "$(t_errors moller_scaled_t.json)" ]
check t-range-in-report grep -q '"min_inclusive": true' moller_trumbore.json
# t = 0 follows t_min_inclusive: a renderer's default (0, inf) rejects a hit at t = 0
"$PA" audit --plugin "$GOOD:moller_trumbore" --test ray-triangle --cases 4096 --log t0.jsonl > /dev/null 2>&1
check t-min-exclusive grep -q '"classes":\["boundary-policy"\].*origin-on-plane' t0.jsonl

# The CI path: eval, show, minimize, corpus add, replay, all with --plugin
check eval-plugin sh -c "\"$PA\" eval --plugin \"$MINE:pnpoly_f32\" f32.jsonl | grep -q 'plugin:pnpoly-f32'"
check show-plugin "$PA" show --plugin "$MINE:pnpoly_f32" f32.jsonl --svg f32.svg
check minimize-plugin sh -c "head -1 f32.jsonl > one.jsonl && \"$PA\" minimize --plugin \"$MINE:pnpoly_f32\" one.jsonl | grep -q '^minimized:'"
"$PA" audit --plugin "$GOOD:moller_trumbore=mt" --test ray-triangle --cases 1024 --report mt.json > /dev/null 2>&1
check corpus-add-plugin "$PA" corpus add mt.json --dir mycorpus --plugin "$GOOD:moller_trumbore=mt" --test ray-triangle
check corpus-no-path sh -c "! grep -rq '$GOOD' mycorpus && grep -rq '\"plugin:mt\"' mycorpus"
check corpus-contract grep -rq '"contracts"' mycorpus
expect replay-plugin 0 'replay: [1-9][0-9]* entries, 0 differ' -- "$PA" replay mycorpus --plugin "$GOOD:moller_trumbore=mt" --test ray-triangle
expect replay-without-plugin 1 'answers.plugin:mt: .*no such implementation' -- "$PA" replay mycorpus
expect replay-changed 1 'replay: .*answers.plugin:mt: expected' -- "$PA" replay mycorpus --plugin "$GOOD:moller_scaled_t=mt" --test ray-triangle
expect replay-contract-changed 1 'contracts.plugin:mt' -- "$PA" replay mycorpus --plugin "$GOOD:moller_trumbore=mt" --test ray-triangle \
  --t-min-inclusive
