#!/usr/bin/env bash
# scaleout.faults: what a killed or failed job leaves is never collected. A result whose writer
# was killed mid-write (its temporary left, no result), a damaged image, a job SIGKILLed while
# it runs and a job that fails (its reference missing) are each refused by collect, naming the
# job with its command and log; rerunning the job lists completes the study, equal to the
# in-process run. Skipped (77) only when GNU parallel is missing.
source "$(dirname "$0")/common.sh"
command -v parallel >/dev/null || skip "GNU parallel is not installed (tools/setup installs it)"
work=$(mktemp -d /tmp/weave-scaleout-faults.XXXXXX)
trap 'rm -rf "$work"' EXIT
jobs=$work/jobs

in_process "$work/in-process"
emit "$jobs"
with_parallel "$jobs"
collect "$jobs"

# result_of JOB: its result file, as its log says.
result_of() {
    local file
    file=$(sed -n 's/^result: //p' "$jobs/logs/$1.log")
    [[ -f $file ]] || fail "$1's log names no result file"
    echo "$file"
}

step "a writer killed mid-write: its temporary is left, no result"
victim=$(result_of render-0002)
head -c 100 "$victim" >"$victim.partial-99999"
rm "$victim"
step "a damaged image"
damaged=$(result_of render-0003)
image=$jobs/$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["row"]["image"])' "$damaged")
printf 'X' | dd of="$image" bs=1 seek=200 conv=notrunc status=none
step "a job SIGKILLed while it runs"
killed=$(result_of render-0001)
rm "$killed"
timeout -s KILL 0.3 "$WEAVE" compare --job "$jobs" render-0001 2>/dev/null && killedRan=0 || killedRan=$?
step "a job that fails: its reference is gone"
rm "$(result_of ref-0002)" "$(result_of render-0006)"
if "$WEAVE" compare --job "$jobs" render-0006 2>"$work/failed.err"; then fail "render-0006 ran without its reference"; fi
grep -q "failed (log $jobs/logs/render-0006.log)" "$work/failed.err" || { cat "$work/failed.err" >&2; fail "the failed job does not name its log"; }

if collect "$jobs" expect-failure; then fail "collect accepted a study with missing and damaged results"; fi
err=$(cat "$jobs.collect.err")
echo "$err" >&2
for job in render-0002 render-0003; do
    [[ $err == *"job $job ("*"): no valid result $jobs/renders/"* ]] || fail "collect does not refuse $job's result"
done
[[ $killedRan -ne 137 || $err == *"job render-0001 ("*"): no valid result"* ]] || fail "collect does not name the killed render-0001"
[[ $err == *"job ref-0002"*"the reference cache"*"is missing"* ]] || fail "collect does not name the reference job whose result is gone"
[[ $err == *"job render-0006"*"command: '$WEAVE' compare --job '$jobs' render-0006"* ]] || fail "collect does not give render-0006's command"
[[ $err == *"FAILED"*"has no result"* ]] || fail "collect does not show the failed job's log"
[[ $(tail -1 "$jobs.collect.err") == "weave: --collect $jobs: "*"job(s) have no valid result: "* ]] || fail "collect's last line is not its one-line verdict"
[[ ! -e $jobs/results.csv ]] || fail "a refused collect left a results.csv"

step "rerunning the job lists completes the study"
with_parallel "$jobs"
collect "$jobs"
same_reports "$work/in-process" "$jobs"
echo "PASS: faults" >&2
