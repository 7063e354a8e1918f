#!/usr/bin/python3
"""Ghost particles per rank: scripts/estimate.py's model against the executable's counts.

  benchmarks/ghost_counts.py CASE.yaml [-section_key value ...] [--ranks 2 4 8 16] [--exe build/mpslosh]

For each rank count, `mpslosh CASE -dry_run` on that many ranks (oversubscribed beyond the cores:
the counts do not depend on speed) gives every rank's ghosts after set-up (the lattice at rest,
the METIS partition of the cell grid); estimate.py's ghosts_per_rank predicts the busiest rank's.
Prints a markdown table: ranks, owned particles per rank (mean), measured ghosts (max and mean over
the ranks), the model's, and the model's over the measured maximum. Not a test: a measurement for
docs/performance.md. Debian's /usr/bin/python3 with PyYAML.
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import estimate  # noqa: E402
from mpslosh_py.launch import mpi_env, mpirun_command  # noqa: E402


def dry_run(exe, case, overrides, ranks):
    cmd = mpirun_command(exe, ranks, [case, "-dry_run", *overrides], oversubscribe=True)
    result = subprocess.run(cmd, capture_output=True, text=True, env=mpi_env(), timeout=1800)
    if result.returncode != 0:
        raise SystemExit(f"ghost_counts.py: {' '.join(cmd)} failed: {result.stderr.strip()[-300:]}")
    return json.loads(result.stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case")
    parser.add_argument("--ranks", type=int, nargs="+", default=[2, 4, 8, 16])
    parser.add_argument("--exe", default=os.path.join(ROOT, "build", "mpslosh"))
    args, overrides = parser.parse_known_args()
    options = estimate.read_case(args.case, overrides)
    counts = estimate.count_particles(options)
    print(f"{os.path.basename(args.case)} {' '.join(overrides)}: {counts['fluid']} fluid, "
          f"{counts['wall'] + counts['dummy']} wall and dummy particles")
    print("")
    print("| ranks | owned per rank | ghosts, measured max (mean) | model | model / measured max |")
    print("|---|---|---|---|---|")
    for ranks in args.ranks:
        layout = dry_run(args.exe, args.case, overrides, ranks)
        ghosts = [r["ghosts"] for r in layout["per_rank"]]
        owned = sum(r["fluid"] + r["wall"] + r["dummy"] for r in layout["per_rank"]) / ranks
        model, blocks = estimate.ghosts_per_rank(options, counts, ranks)
        print(f"| {ranks} | {owned:.0f} | {max(ghosts)} ({sum(ghosts) / ranks:.0f}) | {model:.0f} "
              f"(blocks {'x'.join(map(str, blocks))}) | {model / max(ghosts):.2f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
