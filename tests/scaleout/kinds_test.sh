#!/usr/bin/env bash
# scaleout.kinds: the scene kinds whose units differ from a flat scene's, their jobs run in
# order by bash (jobs.txt: an engine that runs a list in order), collected, equal the
# in-process sweep: a moving scene (random renders a fresh xyt table per seed into DIR/tables,
# the reference is the exact time integral) and a volume (a reference per xys table, random
# skipped with its reason in every run).
source "$(dirname "$0")/common.sh"
work=$(mktemp -d /tmp/weave-scaleout-kinds.XXXXXX)
trap 'rm -rf "$work"' EXIT

check_kind() { # NAME REFERENCES RENDERS OPTIONS...
    local name=$1 references=$2 renders=$3
    shift 3
    step "$name: in process, then jobs.txt under bash"
    "$WEAVE" compare "$@" --out "$work/$name-in-process" 2>"$work/$name.log" || { cat "$work/$name.log" >&2; fail "$name in process"; }
    "$WEAVE" compare "$@" --emit-jobs "$work/$name" >&2 || fail "$name --emit-jobs"
    [[ $(wc -l <"$work/$name/references.txt") -eq $references && $(wc -l <"$work/$name/renders.txt") -eq $renders ]] ||
        fail "$name: expected $references reference and $renders render jobs"
    bash "$work/$name/jobs.txt" >&2 || fail "$name: a job of jobs.txt failed"
    collect "$work/$name"
    same_reports "$work/$name-in-process" "$work/$name"
}

# wheel: accum, interleaved, random through grids and multipass at 16 spp; one exact reference.
check_kind moving 1 6 --scene wheel --size 32x32 --seeds 2 --repeat 1 --warmup 0 --no-plot --validate
[[ $(ls "$work/moving/tables" | wc -l) -eq 2 ]] || fail "moving: random's two seed tables are not in DIR/tables"
# marschner-lobb: accum-1x1-1-xys and il-4x4-1-xys through grids, a ray-integral reference each.
check_kind volume 2 2 --scene marschner-lobb --size 24x24 --planes 20 --framebuffer rgba8 --repeat 1 --warmup 0 --no-plot --validate
grep -q '"reason": "random needs a per-pixel random slice offset' "$work/volume/results.json" ||
    fail "volume: the collected results.json lacks random's skip reason"
echo "PASS: kinds" >&2
