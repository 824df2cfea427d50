#!/usr/bin/env bash
# scaleout.optimize: weave pattern optimize's restarts as jobs under GNU parallel -j2 for real:
# the references phase, then three restarts; each restart's table equals the in-process search
# with its seed byte for byte; collect keeps the one with the lowest training objective and
# judges it on the held-out scene; a rerun runs nothing; a restart that is missing or damaged
# is refused by seed with its command and log. Skipped (77) only when parallel is missing.
source "$(dirname "$0")/common.sh"
command -v parallel >/dev/null || skip "GNU parallel is not installed (tools/setup installs it)"
work=$(mktemp -d /tmp/weave-scaleout-optimize.XXXXXX)
trap 'rm -rf "$work"' EXIT
SEARCH=(--train fence,triangles --size 48x48 --reference-spp 256 --budget 16 --validate)

step "emit: 3 reference jobs (2 training scenes and the held-out one), 3 restarts"
"$WEAVE" pattern optimize "${SEARCH[@]}" --holdout checker-horizon --restarts 3 --seed 5 \
    --no-plot --emit-jobs "$work/jobs" >&2 || fail "--emit-jobs"
[[ $(wc -l <"$work/jobs/references.txt") -eq 3 && $(wc -l <"$work/jobs/renders.txt") -eq 3 ]] ||
    fail "expected 3 reference jobs and 3 restarts"
with_parallel "$work/jobs"
grep -q "LP_NUM_THREADS=" "$work/jobs/logs/seed-5.log" || fail "seed-5's log does not say its threads"
if grep -l "validation message" "$work"/jobs/logs/*.log; then fail "validation messages in a job"; fi

step "each restart is the in-process search with its seed"
for seed in 5 6 7; do
    "$WEAVE" pattern optimize "${SEARCH[@]}" --seed $seed --cache "$work/jobs/cache" \
        -o "$work/in-process-$seed.json" 2>"$work/in-process-$seed.log" ||
        { cat "$work/in-process-$seed.log" >&2; fail "in-process seed $seed"; }
    cmp "$work/in-process-$seed.json" "$work/jobs/restarts/seed-$seed.json" ||
        fail "restart seed $seed differs from the in-process search"
done

step "collect: the best restart by training objective, judged on the held-out scene"
collect_optimize() { "$WEAVE" pattern optimize --collect "$1" >"$1.collect.out" 2>"$1.collect.err"; }
collect_optimize "$work/jobs" || { cat "$work/jobs.collect.err" >&2; fail "collect"; }
best=$(python3 -c 'import json,sys
scores = {}
for seed in (5, 6, 7):
    t = json.load(open(sys.argv[1] + "/restarts/seed-%d.json" % seed))["generator"]["parameters"]["train_result"]
    scores[seed] = t["lowpass_ratio"]
print(min(scores, key=lambda s: (scores[s], s)))' "$work/jobs")
cmp "$work/jobs/best.json" "$work/jobs/restarts/seed-$best.json" || fail "best.json is not seed $best's table"
grep -q "the best of 3 restarts is seed $best" "$work/jobs.collect.err" || fail "collect does not name seed $best"
grep -q "held-out scenes: il-4x4-4-opt-s$best against il-4x4-4" "$work/jobs.collect.out" ||
    fail "collect did not judge on the held-out scene"
grep -q "^il-4x4-4-opt-s$best,mask,box,4," "$work/jobs/best-holdout/summary.csv" || fail "no summary row"

step "rerun: every restart finds its table and runs nothing"
before=$(sha1sum "$work"/jobs/restarts/*.json)
parallel -j2 <"$work/jobs/renders.txt" >&2 || fail "rerun"
[[ $before == "$(sha1sum "$work"/jobs/restarts/*.json)" ]] || fail "a rerun rewrote a restart"

step "a missing and a damaged restart are refused by seed, with command and log"
rm "$work/jobs/restarts/seed-6.json"
head -c 100 "$work/jobs/restarts/seed-7.json" >"$work/cut" && mv "$work/cut" "$work/jobs/restarts/seed-7.json"
if collect_optimize "$work/jobs"; then fail "collect accepted missing restarts"; fi
grep -q "2 of 3 restarts have no valid table" "$work/jobs.collect.err" || fail "no count"
grep -q "seed 6: no table yet" "$work/jobs.collect.err" || fail "seed 6 not named"
grep -q "seed 7: " "$work/jobs.collect.err" || fail "seed 7 not named"
grep -q "command: test -e .*seed-6.json" "$work/jobs.collect.err" || fail "no command for seed 6"
rm "$work/jobs/restarts/seed-7.json"
parallel -j2 <"$work/jobs/renders.txt" >&2 || fail "running the lists again"
collect_optimize "$work/jobs" || { cat "$work/jobs.collect.err" >&2; fail "collect after the rerun"; }
cmp "$work/in-process-6.json" "$work/jobs/restarts/seed-6.json" || fail "seed 6 again differs"
echo "PASS" >&2
