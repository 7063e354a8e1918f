#!/usr/bin/env bash
# Peak memory per rank and strong scaling, 1 against 2 ranks, on still water with about 207k
# fluid particles (l0 = 0.0069 m): STEPS steps each (default 5). Prints the summary figures.
# Not a test: the figures go to docs/performance.md.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
steps="${1:-5}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work="$(mktemp -d)"
end=$(/usr/bin/python3 -c "print($steps * 1e-3)")
for ranks in 1 2; do
  mpirun -np "$ranks" "$root/build/mpslosh" "$root/cases/hydrostatic.yaml" -particles_spacing 0.0069 \
    -time_end "$end" -output_dir "$work/np$ranks" -force > "$work/np$ranks.log" 2>&1
done
/usr/bin/python3 - "$work" <<'PY'
import json, sys
runs = {r: json.load(open(f"{sys.argv[1]}/np{r}/summary.json")) for r in (1, 2)}
for r, s in runs.items():
    st = s["stage_seconds_max_rank"]
    loop = sum(st.values())
    print(f"np{r}: fluid {s['fluid_particles']}, steps {s['steps']}, wall {s['wall_time_s']:.1f} s, "
          f"peak RSS/rank {s['peak_rss_mb_max_rank']:.0f} MB, ghosts/rank {s['ghost_particles_mean']:.0f}, "
          f"stages {loop:.1f} s (Halo {st['Halo']:.2f}, Migrate {st['Migrate']:.2f}, Pressure {st['Pressure']:.1f}, "
          f"Neighbors {st['Neighbors']:.1f}), imbalance {s['imbalance_max_over_mean']:.3f}")
t1, t2 = runs[1]["wall_time_s"], runs[2]["wall_time_s"]
print(f"speed-up of the whole run 1 -> 2 ranks: {t1 / t2:.2f}")
st2 = runs[2]["stage_seconds_max_rank"]
print(f"np2 share of halo exchange + migration in the stages: {(st2['Halo'] + st2['Migrate']) / sum(st2.values()) * 100:.1f} %")
PY
