#!/usr/bin/env bash
# Start every case in cases/ through scripts/run.sh for a few steps and tabulate the outcome.
# usage: scripts/smoke_cases.sh [OUT_DIR] [TIME_END]     (defaults runs/smoke, 0.002 s)
# Each case runs to TIME_END (1 step of a coarse case, 4 of a paper-resolution one) with no field
# output. The table gives the exit status, the particle counts from summary.json (fluid; wall and
# dummy together; the dummies alone), the steps, and the wall time including set-up. It checks
# that every case file is accepted and starts, not its results, so it is not part of ctest: the
# paper-resolution cases set up 0.4-1.7 million particles (surge_faltinsen2000 needs about 10 GB
# per rank on 2 ranks). Ranks: MPSLOSH_NP, as in run.sh.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/runs/smoke}"
time_end="${2:-0.002}"
mkdir -p "$out"
table="$out/smoke.tsv"
printf "case\texit\tfluid\twall_and_dummy\tof_which_dummy\tsteps\twall_s\n" > "$table"
failed=0
for case_file in "$root"/cases/*.yaml; do
  name="$(basename "$case_file" .yaml)"
  start_ms=$(($(date +%s%N) / 1000000))
  "$root/scripts/run.sh" "$case_file" -time_end "$time_end" -output_every 0 \
      -output_dir "$out/$name" -force > "$out/$name.log" 2>&1
  status=$?
  elapsed_ms=$(($(date +%s%N) / 1000000 - start_ms))
  summary="$out/$name/summary.json"
  if [ -f "$summary" ]; then
    counts=$(/usr/bin/python3 -c 'import json,sys; s=json.load(open(sys.argv[1]));
print("\t".join(str(s[k]) for k in ("fluid_particles","wall_particles","dummy_particles","steps")))' "$summary")
  else
    counts=$'-\t-\t-\t-'
  fi
  [ "$status" -eq 0 ] || failed=$((failed + 1))
  printf "%s\t%s\t%s\t%d.%01d\n" "$name" "$status" "$counts" $((elapsed_ms / 1000)) $((elapsed_ms % 1000 / 100)) | tee -a "$table"
done
echo "smoke_cases.sh: $failed failed; table in $table"
[ "$failed" -eq 0 ]
