# Shared by the scale-out tests (sourced): the tiny study, the in-process run, the checks.
# Every Vulkan run is under the validation layer (--validate): a job with a message fails.
set -euo pipefail

WEAVE=${1:?usage: $0 WEAVE_BINARY}
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Two flat scenes, two tables beside accum, 64x64, a cheap reference: 2 reference jobs and 6
# render jobs.
STUDY=(--scenes triangles,zoneplate --tables il-2x2-4,bluenoise:4x4:4:seed=3 --size 64x64
       --reference-spp 128 --repeat 1 --warmup 0 --validate --no-plot)

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*" >&2; exit 77; }
step() { echo "== $*" >&2; }

# in_process DIR: the study in one process (the baseline every collect must equal).
in_process() { "$WEAVE" compare "${STUDY[@]}" --out "$1" 2>"$1.log" || { cat "$1.log" >&2; fail "in-process study"; }; }

# emit DIR: the study's jobs; checks that jobs.txt is references.txt then renders.txt.
emit() {
    "$WEAVE" compare "${STUDY[@]}" --emit-jobs "$1" >&2 || fail "--emit-jobs"
    [[ $(wc -l <"$1/references.txt") -eq 2 && $(wc -l <"$1/renders.txt") -eq 6 ]] ||
        fail "expected 2 reference and 6 render jobs"
    cat "$1/references.txt" "$1/renders.txt" | cmp -s - "$1/jobs.txt" || fail "jobs.txt is not references.txt then renders.txt"
}

# with_parallel DIR: both phases under GNU parallel, two slots, each with its joblog.
with_parallel() {
    local phase
    for phase in references renders; do
        parallel -j2 --joblog "$1/logs/$phase.joblog" <"$1/$phase.txt" >&2 ||
            { cat "$1/logs/$phase.joblog" >&2; fail "parallel ran $phase.txt with failures"; }
    done
}

# collect DIR [expect-failure]: weave compare --collect; its stderr in DIR.collect.err.
collect() {
    if "$WEAVE" compare --collect "$1" 2>"$1.collect.err"; then return 0; fi
    [[ ${2:-} == expect-failure ]] && return 1
    cat "$1.collect.err" >&2
    fail "collect $1"
}

same_reports() { python3 "$HERE/compare_reports.py" "$1" "$2" >&2 || fail "$2 differs from $1"; }

# result_threads DIR: the LP_NUM_THREADS every render result records (one line each).
result_threads() {
    python3 -c 'import json,sys,glob
for f in sorted(glob.glob(sys.argv[1] + "/renders/*.json")):
    print(json.load(open(f))["runner"]["lp_num_threads"])' "$1"
}
