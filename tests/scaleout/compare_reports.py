#!/usr/bin/env python3
"""compare_reports.py IN_PROCESS COLLECTED: exit 0 when the collected report of a study's jobs
equals the in-process run's (README, "Scale-out"): results.csv apart from the timing columns,
summary.csv, results.json apart from the timings and where each reference was read from, the
same images bit for bit. Prints each difference otherwise."""
import csv
import filecmp
import json
import os
import sys

TIMING = {"raster_ms", "resolve_ms", "total_ms", "wall_ms"}
# Where a run found its reference (the cache folders differ; the jobs' run loaded it).
PROVENANCE = {"cache_file", "from_cache", "render_ms"}


def csv_rows(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if k not in TIMING} for row in csv.DictReader(f)]


def without_runs(results):
    results["options"].pop("cache", None)
    for row in results["rows"]:
        for key in TIMING:
            row.pop(key, None)
    for ref in results["references"]:
        for key in PROVENANCE:
            ref.pop(key, None)
    return results


def main(a, b):
    problems = []
    if csv_rows(os.path.join(a, "results.csv")) != csv_rows(os.path.join(b, "results.csv")):
        problems.append("results.csv differs apart from the timing columns")
    if not filecmp.cmp(os.path.join(a, "summary.csv"), os.path.join(b, "summary.csv"), shallow=False):
        problems.append("summary.csv differs")
    ja = without_runs(json.load(open(os.path.join(a, "results.json"))))
    jb = without_runs(json.load(open(os.path.join(b, "results.json"))))
    for key in sorted(set(ja) | set(jb)):
        if ja.get(key) != jb.get(key):
            problems.append(f"results.json differs in {key!r}")
    images_a = sorted(os.listdir(os.path.join(a, "images")))
    images_b = sorted(os.listdir(os.path.join(b, "images")))
    if images_a != images_b:
        problems.append(f"images/ lists differ: {sorted(set(images_a) ^ set(images_b))}")
    for name in sorted(set(images_a) & set(images_b)):
        if not filecmp.cmp(os.path.join(a, "images", name), os.path.join(b, "images", name), shallow=False):
            problems.append(f"images/{name} differs")
    rows = len(csv_rows(os.path.join(a, "results.csv")))
    if rows == 0:
        problems.append("the in-process run has no rows: nothing was compared")
    for p in problems:
        print(f"compare_reports: {p}", file=sys.stderr)
    if not problems:
        print(f"compare_reports: {b} equals {a}: {rows} rows, {len(images_a)} images bit for bit")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: compare_reports.py IN_PROCESS_DIR COLLECTED_DIR")
    sys.exit(main(sys.argv[1], sys.argv[2]))
