#!/usr/bin/python3
"""Prints one figure of a run's summary.json as JSON (a number, true or false; nothing when the key
is absent, null or not a figure, or when the file is missing or not strict JSON).

  scripts/summary_value.py OUTPUT_DIR KEY        (mpslosh-post summary OUTPUT_DIR KEY)

Reads with mpslosh_py.readers.read_summary, as every script does; the SLURM scripts ask it for
`steps` (slurm/site.sh's mpslosh_summary_value). Exit status 0 either way.
"""
import argparse
import json
import sys

from mpslosh_py.readers import read_summary


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="an output folder holding summary.json")
    ap.add_argument("key", help="a summary.json key, e.g. steps")
    args = ap.parse_args(argv)
    try:
        value = read_summary(args.run).get(args.key)
    except (OSError, ValueError):
        return
    if value is not None and not isinstance(value, (dict, list)):
        print(json.dumps(value))


if __name__ == "__main__":
    main(sys.argv[1:])
