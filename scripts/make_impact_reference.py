#!/usr/bin/env python3
"""Regenerates the stored figures of regression-np2-spheric10-impact
(tests/data/roll_spheric10_coarse_impact.json) from runs that differ only by round-off.

Make the runs first, each to the window's end (4.3 s), for instance 1 and 2 ranks at
-ppe_ksp_rtol 1e-8 and 1e-11 and 2 ranks with -parallel_partitioner slabs:

  mpirun -np N build/mpslosh cases/roll_spheric10_coarse.yaml -time_end 4.3 -output_every 0 -output_dir DIR [...]
  scripts/make_impact_reference.py DIR1 DIR2 ... [--update --commit REV]

It prints each run's impulse, 5 ms envelope maximum, centroid and largest sample in the stored
window (mpslosh_py.metrics.impact_figures, the test's own), their medians and spread; with
--update it writes the medians, the spread and the commit into the .json. The bands and the
"command" and "why" texts are edited by hand.
"""
import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_run  # noqa: E402
from mpslosh_py.metrics import impact_figures  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(ROOT, "tests", "data", "roll_spheric10_coarse_impact.json")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--reference", default=REFERENCE)
    parser.add_argument("--update", action="store_true")
    parser.add_argument("--commit", help="the build's commit, recorded with --update")
    args = parser.parse_args()
    meta = json.load(open(args.reference))
    figures = []
    for run in args.runs:
        times, p = check_run.read_probe(os.path.join(run, "probes.csv"), meta["probe"])
        f = impact_figures(times, p, *meta["window"], meta["envelope_bin_s"])
        figures.append(f)
        print(f"{run}: impulse {f['impulse']:.1f} Pa s, envelope {f['envelope']:.0f} Pa, "
              f"centroid {f['centroid']:.4f} s, largest sample {f['peak']:.0f} Pa")
    med = {k: statistics.median(f[k] for f in figures) for k in ("impulse", "envelope", "centroid", "peak")}
    low = {k: min(f[k] for f in figures) for k in med}
    high = {k: max(f[k] for f in figures) for k in med}
    pct = lambda k: f"{100 * (low[k] / med[k] - 1):+.1f} to {100 * (high[k] / med[k] - 1):+.1f} %"
    spread = (f"impulse {low['impulse']:.1f}-{high['impulse']:.1f} Pa s ({pct('impulse')}), envelope maximum "
              f"{low['envelope']:.0f}-{high['envelope']:.0f} Pa ({pct('envelope')}), centroid "
              f"{low['centroid']:.3f}-{high['centroid']:.3f} s")
    print(f"medians: impulse {med['impulse']:.1f} Pa s, envelope {med['envelope']:.1f} Pa, "
          f"centroid {med['centroid']:.4f} s; spread: {spread}")
    if args.update:
        if not args.commit:
            parser.error("--update needs --commit")
        meta.update({"impulse_pa_s": round(med["impulse"], 1), "envelope_max_pa": round(med["envelope"], 1),
                     "centroid_time_s": round(med["centroid"], 4), "commit": args.commit, "spread": spread})
        with open(args.reference, "w") as f:
            json.dump(meta, f, indent=2)
            f.write("\n")
        print(f"updated {args.reference}")


if __name__ == "__main__":
    main()
