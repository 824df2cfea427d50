#!/usr/bin/env bash
# scaleout.parallel: the study's jobs under GNU parallel -j2 for real, collected, equal the
# in-process study; each job recorded LP_NUM_THREADS = cores / 2 slots; a rerun renders
# nothing; two collects give the same files. Skipped (77) only when parallel is missing.
source "$(dirname "$0")/common.sh"
command -v parallel >/dev/null || skip "GNU parallel is not installed (tools/setup installs it)"
work=$(mktemp -d /tmp/weave-scaleout-parallel.XXXXXX)
trap 'rm -rf "$work"' EXIT

step "in-process study"
in_process "$work/in-process"
step "emit and run the jobs under parallel -j2"
emit "$work/jobs"
with_parallel "$work/jobs"
collect "$work/jobs"
same_reports "$work/in-process" "$work/jobs"

cores=$(nproc)
expected=$(( cores / 2 > 0 ? cores / 2 : 1 ))
threads=$(result_threads "$work/jobs" | sort -u)
[[ $threads == "$expected" ]] || fail "the renders recorded LP_NUM_THREADS '$threads', not $expected ($cores cores / 2 slots)"
grep -q "LP_NUM_THREADS=$expected (GNU parallel: $cores cores / 2 job slots)" "$work/jobs/logs/render-0001.log" ||
    fail "render-0001's log does not say where LP_NUM_THREADS came from"

step "rerun: every job finds its result and renders nothing"
before=$(cd "$work/jobs" && sha1sum renders/*.json .cache/reference-*.bin)
with_parallel "$work/jobs"
after=$(cd "$work/jobs" && sha1sum renders/*.json .cache/reference-*.bin)
[[ $before == "$after" ]] || fail "a rerun rewrote results"
for log in "$work"/jobs/logs/render-*.log; do
    grep -q "present and valid: nothing to do" "$log" || fail "$log: the rerun rendered again"
done
parallel -j2 --joblog "$work/jobs/logs/renders.joblog" --resume <"$work/jobs/renders.txt" >&2 || fail "parallel --resume"

step "two collects give the same files"
mkdir "$work/first"
cp "$work"/jobs/{results.csv,summary.csv,results.json,index.html} "$work/first/"
collect "$work/jobs"
for f in results.csv summary.csv results.json index.html; do
    cmp "$work/first/$f" "$work/jobs/$f" || fail "a second collect changed $f"
done
echo "PASS: parallel" >&2
