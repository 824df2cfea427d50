#!/usr/bin/env bash
# scaleout.slurm: a single-node Slurm cluster on localhost (slurm_cluster.sh, started here and
# always stopped, also on failure) runs the study's slurm.sbatch: the references as one array,
# the renders as a second with --dependency=afterok on the first; collected, it equals the
# in-process study, and each render recorded LP_NUM_THREADS = its --cpus-per-task. Skipped (77)
# only when Slurm or munge is not installed or the test is not root.
source "$(dirname "$0")/common.sh"
for tool in sbatch slurmctld slurmd munged mungekey; do
    command -v "$tool" >/dev/null || skip "$tool is not installed (tools/setup installs slurm-wlm and munge)"
done
[[ $(id -u) -eq 0 ]] || skip "a local Slurm cluster needs root (slurmd runs jobs as their users)"
work=$(mktemp -d /tmp/weave-scaleout-slurm.XXXXXX)
cluster=$work/cluster
finish() {
    local status=$?
    ((status == 0)) || bash "$HERE/slurm_cluster.sh" logs "$cluster" || true
    bash "$HERE/slurm_cluster.sh" stop "$cluster" || true
    rm -rf "$work"
    exit "$status"
}
trap finish EXIT

step "in-process study"
in_process "$work/in-process"
emit "$work/jobs"

step "start the cluster"
timeout 150 bash "$HERE/slurm_cluster.sh" start "$cluster" || fail "the cluster did not start"
source "$cluster/env.sh"

step "submit slurm.sbatch"
# Arrays of at most 4 tasks: the 6 renders are two arrays, each after the references.
submitted=$(WEAVE_ARRAY_MAX=4 timeout 60 bash "$work/jobs/slurm.sbatch" --cpus-per-task=1) || fail "slurm.sbatch did not submit"
echo "$submitted" >&2
references=$(sed -n 's/.*references as job \([0-9:]*\) and.*/\1/p' <<<"$submitted")
renders=$(sed -n 's/.*renders as job \([0-9:]*\) (after.*/\1/p' <<<"$submitted")
[[ -n $references && -n $renders ]] || fail "slurm.sbatch did not report its two arrays"
[[ $renders == *:* ]] || fail "6 renders in arrays of 4 are not two arrays: '$renders'"
for array in ${renders//:/ }; do
    dependency=$(scontrol -o show job "$array" | grep -o 'Dependency=[^ ]*' | head -1)
    [[ $dependency == "Dependency=afterok:${references}_*"* ]] ||
        fail "render array $array waits on '$dependency', not afterok:${references}_*"
done

step "wait for both arrays"
deadline=$((SECONDS + 300))
while [[ -n $(squeue -h 2>/dev/null) ]]; do
    ((SECONDS < deadline)) || { squeue >&2; fail "the arrays did not finish within 300 s"; }
    sleep 1
done
for log in "$work"/jobs/logs/slurm-*.out; do
    [[ -e $log ]] || fail "no Slurm output in $work/jobs/logs"
done
# afterok: every render task started after the last reference task ended (Slurm's record).
python3 - "$references" "$renders" <<'PY' || fail "a render task started before the references ended"
import subprocess, sys
def tasks(jobs):
    out = "".join(subprocess.run(["scontrol", "-o", "show", "job", job], capture_output=True,
                                 text=True, check=True).stdout for job in jobs.split(":"))
    return [dict(t.split("=", 1) for t in line.split() if "=" in t) for line in out.splitlines() if line]
refs, renders = tasks(sys.argv[1]), tasks(sys.argv[2])
assert len(refs) == 2 and len(renders) == 6, (len(refs), len(renders))
assert all(t["JobState"] == "COMPLETED" for t in refs + renders), [t["JobState"] for t in refs + renders]
assert min(t["StartTime"] for t in renders) >= max(t["EndTime"] for t in refs)
PY
collect "$work/jobs"
same_reports "$work/in-process" "$work/jobs"
threads=$(result_threads "$work/jobs" | sort -u)
[[ $threads == 1 ]] || fail "the renders recorded LP_NUM_THREADS '$threads', not 1 (--cpus-per-task=1)"
grep -q "LP_NUM_THREADS=1 (SLURM_CPUS_PER_TASK)" "$work/jobs/logs/render-0001.log" ||
    fail "render-0001's log does not say LP_NUM_THREADS came from SLURM_CPUS_PER_TASK"
echo "PASS: slurm" >&2
