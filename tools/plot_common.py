"""What weave's plot scripts share: their command line and reading a CSV of weave's with the
columns a plot needs (one clear line naming the file and the missing columns otherwise)."""
import argparse
import csv
import os
import sys


def parse_args(doc):
    """--csv FILE --out PNG [--title TEXT], described by the first line of the script's doc."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--csv", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--title", default="")
    return parser.parse_args()


def read_rows(path, needed):
    """The rows of `path` as dicts; exits naming the script, the file and what it lacks."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if rows and not needed.issubset(rows[0]):
        missing = ", ".join(sorted(needed - set(rows[0])))
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path} lacks the columns {missing}")
    return rows
