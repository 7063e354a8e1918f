#!/usr/bin/env python3
"""`mpslosh CASE -help` lists every mpslosh option and ends without a step or a file (standard library only).

  check_help.py --exe build/mpslosh --case cases/hydrostatic_coarse.yaml --out DIR

Runs the case on one rank with -help and -output_dir DIR: exit status 0; every case key of
`mpslosh -print_case_keys json` as -section_key (a pattern key as -section_<name>), mpslosh's own
pressure-solver options (-ppe_mat_type, -ppe_amg_stencil, -ppe_setup_every) and the KSP's
(-ppe_ksp_rtol) in the listing; DIR neither created nor written. ctest `help-lists-options` runs it.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--exe", required=True)
    parser.add_argument("--case", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    keys = json.loads(subprocess.run([args.exe, "-print_case_keys", "json"], capture_output=True, text=True,
                                     env=ENV, timeout=60, check=True).stdout)
    result = subprocess.run([args.exe, args.case, "-help", "-output_dir", args.out], capture_output=True, text=True,
                            env=ENV, timeout=300)
    listing = result.stdout
    wanted = ["-" + k["flat"] + ("<name>" if k["key"].endswith(">") else "") for k in keys]
    wanted += ["-ppe_mat_type", "-ppe_amg_stencil", "-ppe_setup_every", "-ppe_ksp_rtol"]
    missing = [w for w in wanted if w + " " not in listing and w + "<" not in listing]
    checks = [("exits 0", result.returncode == 0, result.stderr[-300:]),
              (f"lists all {len(wanted)} options", not missing, f"missing: {missing[:8]}"),
              ("takes no step and writes nothing", "no step taken" in listing and not os.path.exists(args.out),
               f"{args.out} exists" if os.path.exists(args.out) else listing[-200:])]
    failed = 0
    for name, ok, detail in checks:
        print(("PASS: " if ok else "FAIL: ") + name + ("" if ok else f" ({detail})"))
        failed += not ok
    print(f"{len(checks) - failed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


main()
