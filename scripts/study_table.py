#!/usr/bin/env python3
"""One markdown table of validated runs of one family, a row a run, for refinement studies.

Each RUN must have been through `scripts/validate.py RUN` (RUN/validation.json) and holds
summary.json and case_resolved.yaml. A row gives the run's dimensions, l0, fluid particles,
steps, wall time and us per fluid particle-step (summary.json: upper bounds on a shared
machine), then the family's errors against its reference:

  roll_spheric10         peaks 1-4 (%), times 1-4 (s), mean |impulse error| raw and against the
                         experiment less its dry offset (%), RMS of the 5 ms upper envelopes (Pa)
  surge_faltinsen2000    RMS at the digitised points (m), lag (s), correlation, crests (%)
  shallow_bouscasse2013  the same
  surge_linear_small     amplitude error at the forcing frequency (%) and phase error (deg), each signal
  free_decay             period error (%) and log decrement, each signal

With --order NAME the observed order of convergence of that column between successive rows
(sorted by l0, coarsest first) follows: p = log(|e_coarse| / |e_fine|) / log(l0_coarse / l0_fine).

  scripts/study_table.py RUN ... [--order mean_impulse_corrected]
"""
import argparse
import json
import os

from mpslosh_py import convergence, readers


def spacing_of(run):
    """particles.spacing from the run's case_resolved.yaml."""
    spacing = readers.read_resolved(os.path.join(run, "case_resolved.yaml")).get("particles", {}).get("spacing")
    if spacing is None:
        raise SystemExit(f"{run}: no particles.spacing in case_resolved.yaml")
    return float(spacing)


def percent(values):
    return ", ".join("-" if v is None else f"{100 * v:+.0f}" for v in values)


def spheric_columns(metrics):
    impacts = metrics["Sensor1"]["reference"]["impacts"]
    raw = [abs(i["impulse_error_rel"]) for i in impacts]
    corrected = [abs(i["impulse_error_rel_offset_corrected"]) for i in impacts]
    values = {"mean_impulse_raw": sum(raw) / len(raw) if raw else None,
              "mean_impulse_corrected": sum(corrected) / len(corrected) if corrected else None,
              "envelope_rms_Pa": metrics["Sensor1"]["upper_envelope"]["rms_difference"]}
    cells = {"peaks 1-4 (%)": percent([i["peak_error_rel"] for i in impacts]),
             "times 1-4 (s)": ", ".join(f"{i['time_error_s']:+.3f}" for i in impacts),
             "impulses 1-4 raw (%)": percent([i["impulse_error_rel"] for i in impacts]),
             "impulses 1-4 corrected (%)": percent([i["impulse_error_rel_offset_corrected"] for i in impacts]),
             "mean \\|impulse error\\| raw, corrected (%)":
                 f"{100 * values['mean_impulse_raw']:.1f}, {100 * values['mean_impulse_corrected']:.1f}" if raw else "-",
             "RMS of 5 ms envelopes (Pa)": f"{values['envelope_rms_Pa']:.0f}"}
    return cells, values


def elevation_columns(metrics):
    ref = metrics["gauge_left_m"]["reference"]
    crests = [c["relative_error"] for c in ref.get("crests", [])]
    values = {"rms_m": ref["rms_difference"], "lag_s": ref["lag"]["lag_s"],
              "mean_crest": sum(abs(c) for c in crests if c is not None) / len(crests) if crests else None}
    cells = {"RMS (mm)": f"{1000 * ref['rms_difference']:.1f}", "lag (s)": f"{ref['lag']['lag_s']:+.3f}",
             "correlation": f"{ref['lag']['correlation']:.3f}", "crests (%)": percent(crests),
             "mean \\|crest error\\| (%)": f"{100 * values['mean_crest']:.1f}" if crests else "-"}
    return cells, values


def linear_columns(metrics):
    cells, values = {}, {}
    for name, m in metrics.items():
        r = m["reference"]
        cells[f"{name}: amplitude (%), phase (deg)"] = f"{100 * r['amplitude_error_rel']:+.1f}, {r['phase_error_deg']:+.1f}"
        values[f"{name}_amplitude"] = r["amplitude_error_rel"]
    return cells, values


def decay_columns(metrics):
    cells, values = {}, {}
    for name, m in metrics.items():
        if name == "theory":
            continue
        err, dec = m["period_error_rel"], m.get("log_decrement")
        cells[f"{name}: period (%), log decrement"] = (f"{100 * err:+.2f}" if err is not None else "-") + \
            (f", {dec:.3f}" if dec is not None else ", -")
        values[f"{name}_period"] = err
    return cells, values


FAMILIES = {"roll_spheric10": spheric_columns, "surge_faltinsen2000": elevation_columns,
            "shallow_bouscasse2013": elevation_columns, "surge_linear_small": linear_columns,
            "free_decay": decay_columns}


def row_of(run):
    validation = json.load(open(os.path.join(run, "validation.json")))
    summary = json.load(open(os.path.join(run, "summary.json")))
    family = validation["family"]
    if family not in FAMILIES:
        raise SystemExit(f"{run}: family {family} has no columns here (one of {', '.join(FAMILIES)})")
    cells, values = FAMILIES[family](validation["metrics"])
    head = {"run": os.path.basename(os.path.normpath(run)), "D": str(summary.get("dimensions", 3)),
            "l0 (m)": f"{spacing_of(run):g}", "fluid": f"{summary['fluid_particles']:,}".replace(",", " "),
            "steps": str(summary["steps"]), "wall time (s)": f"{summary['wall_time_s']:.0f}",
            "us/particle-step": f"{summary['us_per_particle_step']:.2f}"}
    return family, spacing_of(run), {**head, **cells}, values


def observed_orders(rows, column):
    """(l0, next l0, p) between successive rows (coarsest first) of the named value."""
    h = [spacing for spacing, _ in rows]
    p = convergence.successive_orders(h, [values.get(column) for _, values in rows])
    return list(zip(h, h[1:], p))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--order", help="a value's name (e.g. mean_impulse_corrected, rms_m, mean_crest)")
    args = parser.parse_args()
    rows = [row_of(run) for run in args.runs]
    families = {r[0] for r in rows}
    if len(families) > 1:
        raise SystemExit(f"the runs are of several families ({', '.join(sorted(families))}): one table a family")
    columns = list(rows[0][2])
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * len(columns))
    for _, _, cells, _ in rows:
        print("| " + " | ".join(cells.get(c, "-") for c in columns) + " |")
    if args.order:
        by_spacing = sorted(((h, v) for _, h, _, v in rows), key=lambda r: -r[0])
        if args.order not in by_spacing[0][1]:
            raise SystemExit(f"--order {args.order}: not a value of this family ({', '.join(by_spacing[0][1])})")
        print()
        for h1, h2, p in observed_orders(by_spacing, args.order):
            print(f"{args.order}: l0 {h1:g} -> {h2:g} m: observed order " + ("-" if p is None else f"{p:.2f}"))


if __name__ == "__main__":
    main()
