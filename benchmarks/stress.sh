#!/usr/bin/env bash
# Stability under stress (issue 13): the coarse stress cases, each with the time step pushed up,
# and a table of how far each run got (docs/stability.md).
#   benchmarks/stress.sh [SCALE=1] [RANKS=1] [BINARY=build/mpslosh] [OUT=runs/stress] [PARALLEL=2]
#                        [VARIANTS="case dt2x dt4x courant0.5"]
# SCALE multiplies the simulated times (1: Case A at resonance 5 s, a 15 deg pitch near resonance
# 5 s, Case D 5 s, a dam break 2 s; the issue asks for 30 s of Case A and 20 s of Case D: SCALE 6
# and 4). Variants of each case: its own dt (time.dt and time.courant as the case has them), a
# fixed dt of 2x and 4x the case's (time.courant 0), and time.courant 0.1, 0.3 or 0.5 with dt up
# to 4x (courant0.1, courant0.3, courant0.5; 0.5 is refused when it is beyond the halo's reach).
# Runs PARALLEL at a time; run times are upper bounds when they share the machine (not a timing).
# CASES (environment) picks cases by name, for example CASES="caseA_resonance caseD"; all by default.
# TABLE_ONLY=1 prints the table of runs already in OUT without running them again.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
scale="${1:-1}"; ranks="${2:-1}"; binary="${3:-$root/build/mpslosh}"; out="${4:-$root/runs/stress}"; parallel="${5:-2}"
variants="${6:-case dt2x dt4x courant0.5}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
end() { /usr/bin/python3 -c "print($1 * $scale)"; }
# name | case file | options | the case's dt
cases=(
  "caseA_resonance|cases/multidof_A_coarse.yaml|-motion_omega 5.389 -time_end $(end 5)|0.002"
  "pitch15_resonance|cases/multidof_A_coarse.yaml|-motion_surge_amplitude 0 -motion_pitch_amplitude 15 -motion_omega 5.0 -time_end $(end 5)|0.002"
  "caseD|cases/multidof_D_coarse.yaml|-time_end $(end 5)|0.002"
  "dam_break|cases/dam_break_coarse.yaml|-time_end $(end 2)|0.001"
)
jobs_file="$out/jobs.txt"; : > "$jobs_file"
for spec in "${cases[@]}"; do
  IFS='|' read -r name file opts dt <<< "$spec"
  [[ -n "${CASES:-}" && " $CASES " != *" $name "* ]] && continue
  d2=$(/usr/bin/python3 -c "print(2 * $dt)"); d4=$(/usr/bin/python3 -c "print(4 * $dt)")
  for v in $variants; do
    case "$v" in
      case) echo "${name}__case|$file|$opts" ;;
      dt2x) echo "${name}__dt2x|$file|$opts -time_dt $d2 -time_courant 0" ;;
      dt4x) echo "${name}__dt4x|$file|$opts -time_dt $d4 -time_courant 0" ;;
      courant0.1|courant0.3|courant0.5) echo "${name}__$v|$file|$opts -time_dt $d4 -time_courant ${v#courant}" ;;
    esac
  done >> "$jobs_file"
done
run_one() {
  IFS='|' read -r name file opts <<< "$1"
  dir="$out/$name"
  /usr/bin/time -f "%e" -o "$dir.time" mpirun --oversubscribe -np "$ranks" "$binary" "$root/$file" $opts \
    -output_every 0 -output_dir "$dir" -force > "$dir.log" 2>&1
  echo "$?" > "$dir.status"
}
export -f run_one; export out ranks binary root
[[ -n "${TABLE_ONLY:-}" ]] || xargs -P "$parallel" -I{} bash -c 'run_one "$@"' _ {} < "$jobs_file"
/usr/bin/python3 - "$out" "$jobs_file" <<'PY'
import json, os, re, sys
out, jobs = sys.argv[1], sys.argv[2]
print("| run | options | status | reached (s) | steps | retries | particles lost | max speed (m/s) | max Courant | n/n0 min, max | volume drift | KSP mean (max) | wall clamps a step | collisions a step | reason |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for line in open(jobs):
    name, _, opts = line.strip().split("|")
    d = os.path.join(out, name)
    status = open(d + ".status").read().strip() if os.path.exists(d + ".status") else "?"
    log = open(d + ".log").read() if os.path.exists(d + ".log") else ""
    err = [l for l in log.splitlines() if l.startswith("mpslosh: error:")]
    steps = re.findall(r"step +(\d+)/\d+ +t = +([\d.]+) s", log)
    reached = steps[-1][1] if steps else "-"
    s = json.load(open(os.path.join(d, "summary.json"))) if os.path.exists(os.path.join(d, "summary.json")) else None
    extra = " ".join(o for o in opts.split() if o not in ())
    if s:
        steps_ = max(1, s["steps"])
        first, last = s.get("mean_number_density_ratio_first_step"), s.get("mean_number_density_ratio_last_step")
        drift = f"{100 * (last / first - 1):+.2f} %" if first else "-"  # summary.json of before 9c27d8d lacks it
        row = [name, "`" + extra + "`", "completed" if s.get("completed") and status == "0" else f"exit {status}",
               f"{s['simulated_time']:.3f}", str(s["steps"]), str(s.get("step_retries", "-")), str(s["particles_lost"]),
               f"{s['max_velocity']:.2f}", f"{s['max_courant']:.2f}",
               f"{s['min_number_density_ratio']:.3f}, {s['max_number_density_ratio']:.3f}", drift,
               f"{s['ksp_iterations_mean']:.1f} ({s['ksp_iterations_max']})", f"{s['wall_clamps'] / steps_:.1f}",
               f"{s['collisions'] / steps_:.1f}" if "collisions" in s else "-",
               err[0][len('mpslosh: error: '):] if err else ""]
    else:
        row = [name, "`" + extra + "`", f"exit {status}", reached, "-", "-", "-", "-", "-", "-", "-", "-", "-", "-",
               err[0][len('mpslosh: error: '):] if err else log.strip().splitlines()[-1][:200] if log.strip() else ""]
    print("| " + " | ".join(row) + " |")
PY
