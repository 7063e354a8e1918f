#!/usr/bin/python3
"""scripts/estimate.py's DEFAULTS against the key table's defaults (`mpslosh -print_case_keys json`).

  check_estimate_defaults.py --exe build/mpslosh

estimate.py plans a run without the executable, so it keeps a copy of the defaults it needs; each
must equal the key table's (src/config/case_key.cpp). Exit status 0 when all do, 1 naming each one
that differs. Debian's /usr/bin/python3 with PyYAML (estimate.py imports it).
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import estimate  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--exe", required=True)
    args = parser.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    result = subprocess.run([args.exe, "-print_case_keys", "json"], capture_output=True, text=True, env=env, timeout=60)
    if result.returncode != 0:
        sys.exit(f"check_estimate_defaults: {args.exe} -print_case_keys json failed: {result.stderr.strip()[-300:]}")
    table = {k["flat"]: k["default"] for k in json.loads(result.stdout)}
    wrong = [f"{name}: estimate.py {value!r}, key table {table.get(name, 'no such key')!r}"
             for name, value in estimate.DEFAULTS.items() if table.get(name) != value]
    for line in wrong:
        print(line)
    print(f"{len(estimate.DEFAULTS) - len(wrong)} of {len(estimate.DEFAULTS)} defaults of scripts/estimate.py "
          f"equal the key table's")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
