#!/usr/bin/python3
"""Compare a run with its reference: plot probe pressure (and gauge elevation) against time with the
reference curve, and write metrics.

usage: scripts/validate.py RUN_DIR [--png FILE] [--json FILE] [--compare OTHER_RUN_DIR]
                                   [--reference-dir DIR]

RUN_DIR holds probes.csv, summary.json and case_resolved.yaml. The case (summary.json "case", without
a `_coarse` suffix) picks the reference:
  roll_spheric10        SPHERIC Test 10 Sensor 1 (measured), impact peaks 2.375/4.067/5.672/7.303 s
  surge_faltinsen2000   Faltinsen et al. (2000) Fig. 7 wave elevation 0.05 m from the wall (digitised)
  shallow_bouscasse2013 Bouscasse et al. (2013) Fig. 19, Series 5: wave elevation 0.05 m from the left
                        wall over t/T 8.55-11.0 (digitised; 2D shallow-water sloshing, bores)
  surge_linear_small    linear potential theory (Faltinsen & Timokha 2009): forced surge from rest
  free_decay            linear natural period 2 pi / omega_1, omega_1^2 = g k tanh(k d), k = pi / L
  anything else         no reference curve: peaks per excitation period only
Writes RUN_DIR/validation.png and RUN_DIR/validation.json unless told otherwise, and prints the JSON
without its per-period lists.
--compare OTHER_RUN_DIR adds the ratio of mean period peaks and the time lag of this run's probe
against the other run's (e.g. multidof_B against multidof_A: the paper finds about 0.2 and a shift).

Metrics (JSON), per signal: the peak of every excitation period [k T, (k+1) T) and their mean (also
without the first period, the start-up); with a reference: the reference peaks, the error of each
peak, the lag of the best cross-correlation within half a period (positive: the run is late), and
the RMS difference over the compared window (both series averaged into 5 ms bins first, so that
the SPHERIC min/max envelope and the particle noise do not dominate; for the sparse digitised
gauges of Faltinsen and Bouscasse the run minus the reference at the reference's points). For
Faltinsen's and Bouscasse's gauges also each measured crest (the largest value within half a
period either side; for Bouscasse's 2.45 periods of record also the crests whose window the
record's ends cut) against the run's largest value within a quarter period of it; for Faltinsen's
also the same for linear potential theory started as the run is (from rest, the case's surge
phase). Bouscasse's reference is over t/T, at the run's forcing period T. For the linear case also the
amplitude and phase of the response at the forcing frequency (least-squares fit of a constant plus
sine and cosine at omega and at omega_1, from 2 forcing periods on; it separates the two only over
several beat periods, 2 pi / (omega_1 - omega) = 3.9 s for surge_linear_small) against the steady-state
theory.
Uses Debian's /usr/bin/python3 with numpy and matplotlib.
"""
import argparse
import json
import math
import os

import numpy as np
from mpslosh_py import plots
from mpslosh_py.metrics import (DRY_WINDOW_S, best_lag, crests_against, envelope_rms_difference, fit_harmonics,
                                gridded_running_mean, impact_figures, offset_before, peak_summary, period_peaks,
                                rms_at_points, rms_difference, running_mean, trapezoid, upward_crossing_period)
from mpslosh_py.readers import (SPHERIC_IMPACTS, VALIDATION_DIR, bouscasse_reference, excitation_omega, read_run,
                                spheric_reference)
from mpslosh_py.theory import linear_surge, linear_surge_steady_amplitude, natural_frequency

SPHERIC_PERIOD = 1.6366  # s, steady cycles of the measured roll angle (reference README)
SMOOTHING_S = 0.2  # s, the running mean of the free decay's crossings
HYSTERESIS = 0.1  # of the largest excursion: a free-decay crossing must swing beyond 10 % of it


# ---------------------------------------------------------------- reference comparison

def reference_comparison(t, y, t_ref, y_ref, period, peaks_ref, t0, t1):
    out = {"window_s": [t0, t1], "rms_difference": rms_difference(t, y, t_ref, y_ref, t0, t1),
           "lag": best_lag(t, y, t_ref, y_ref, t0, t1, 0.5 * period)}
    if peaks_ref is not None:
        out["reference_peaks"] = peaks_ref
    return out


# ---------------------------------------------------------------- cases

# An impact's load has arrived when the 5 ms running mean of the pressure passes this.
ONSET_THRESHOLD_PA = 500.0


def impact_load(t, p, ref, t_imp, before=0.1, after=0.2):
    """An impact's load, steadier than its single largest sample (which moves by a factor of 2 with
    round-off at the coarse spacing: tests/data/roll_spheric10_coarse_impact.json): the impulse over
    [t_imp - before, t_imp + after] and the largest 5 ms mean, of the run and of the measurement
    (the mean of its 5 ms upper and lower envelopes; `ref` as readers.spheric_reference gives it)."""
    run = impact_figures(t, p, t_imp - before, t_imp + after, 0.005)
    tr, mid = ref["midline"][:, 0], ref["midline"][:, 1]
    mr = (tr >= t_imp - before) & (tr <= t_imp + after)
    impulse, impulse_ref = run["impulse"], trapezoid(mid[mr], tr[mr])
    # The sensor's zero drifts: dry before each impact (DRY_WINDOW_S; the run reads 0 there) it reads +26, -61,
    # -104 and -167 Pa before impacts 1-4. Taken as an offset over the impulse window, it is 10-30 %
    # of impacts 2-4's measured impulses; the corrected error is given beside the raw one.
    offset = offset_before(tr, mid, t_imp, DRY_WINDOW_S)
    md = (t >= t_imp - DRY_WINDOW_S[0]) & (t <= t_imp - DRY_WINDOW_S[1])
    impulse_ref_corrected = impulse_ref - offset * (before + after)
    return {"impulse_window_s": [t_imp - before, t_imp + after], "impulse_Pa_s": impulse,
            "reference_impulse_Pa_s": impulse_ref, "impulse_error_rel": impulse / impulse_ref - 1,
            "max_5ms_mean_Pa": run["envelope"], "reference_max_5ms_midline_Pa": float(mid[mr].max()),
            "reference_dry_offset_Pa": offset, "dry_window_s": [t_imp - DRY_WINDOW_S[0], t_imp - DRY_WINDOW_S[1]],
            "run_largest_in_dry_window_Pa": float(np.abs(p[md]).max()) if md.any() else None,
            "reference_impulse_offset_corrected_Pa_s": impulse_ref_corrected,
            "impulse_error_rel_offset_corrected": impulse / impulse_ref_corrected - 1,
            **impact_onset(t, p, ref["upper"][:, 0], ref["upper"][:, 1], t_imp)}


def impact_onset(t, p, t_ref, p_ref, t_imp, threshold=ONSET_THRESHOLD_PA):
    """When the load arrives: the first time in [t_imp - 0.1, t_imp + 0.05] s that the 5 ms running
    mean passes `threshold`, of the run and of the experiment's upper envelope, less t_imp."""
    def onset(tt, pp):
        grid, mean = gridded_running_mean(tt, pp, t_imp - 0.1, t_imp + 0.05, 0.005)
        above = np.nonzero(mean > threshold)[0]
        return float(grid[above[0]] - t_imp) if len(above) else None
    run, ref = onset(t, p), onset(t_ref, p_ref)
    return {"onset_threshold_Pa": threshold, "onset_s": run, "reference_onset_s": ref,
            "onset_error_s": run - ref if run is not None and ref is not None else None}


def spheric(data, config, ref_dir):
    t, p = data["time"], data["Sensor1"]
    ref = spheric_reference(ref_dir)
    t_ref, p_ref = ref["rows"][:, 0], ref["rows"][:, 1]
    impacts = []
    for t_imp, p_imp in SPHERIC_IMPACTS:
        m = (t >= t_imp - 0.3) & (t <= t_imp + 0.3)
        if not m.any() or t[-1] < t_imp + 0.1:  # the run must pass the impact by 0.1 s at least
            continue
        k = int(np.argmax(p[m]))
        impacts.append({"reference_time_s": t_imp, "reference_peak_Pa": p_imp, "time_s": float(t[m][k]),
                        "peak_Pa": float(p[m][k]), "time_error_s": float(t[m][k] - t_imp),
                        "peak_error_Pa": float(p[m][k] - p_imp), "peak_error_rel": float(p[m][k] / p_imp - 1),
                        **impact_load(t, p, ref, t_imp)})
    t1 = min(t[-1], t_ref[-1])
    upper = ref["upper"]  # even rows: the upper envelope (window maxima)
    envelope = {"window_s": [0.5, t1], "what": "RMS of run minus measured upper envelopes (5 ms bin maxima)",
                "rms_difference": envelope_rms_difference(t, p, upper[:, 0], upper[:, 1], 0.5, t1)}
    metrics = {"Sensor1": {**peak_summary(t, p, SPHERIC_PERIOD), "upper_envelope": envelope,
                           "reference": {**reference_comparison(t, p, t_ref, p_ref, SPHERIC_PERIOD,
                                                                peak_summary(t_ref, p_ref, SPHERIC_PERIOD)["peaks"],
                                                                0.5, t1),
                                         "impacts": impacts,
                                         "first_peak_over_100_runs_Pa": [3710.0, 732.0]}}}
    curves = [("Sensor1", "pressure (Pa)", t, p, (t_ref, p_ref, "SPHERIC Test 10, measured"))]
    return metrics, curves


def faltinsen(data, config, ref_dir):
    depth = config["fluid"]["box"][5]
    t, eta = data["time"], data["gauge_left_m"] - depth
    path = os.path.join(ref_dir, "faltinsen2000-surge-sloshing", "faltinsen2000_wave_elevation_h0.6_T1.3_digitised_pysph.txt")
    ref = np.loadtxt(path, comments="#")
    t_ref, eta_ref = ref[:, 0], ref[:, 1]
    period = 2 * math.pi / excitation_omega(config)
    t0, t1 = max(t_ref[0], 0.1), min(t[-1], t_ref[-1])
    comparison = reference_comparison(t, eta, t_ref, eta_ref, period, None, t0, t1)
    # the digitised points are sparse (about 17 per second): RMS at the reference points instead of bins
    comparison["rms_difference"] = rms_at_points(t, eta, t_ref, eta_ref, t0, t1)
    comparison["reference_peaks"] = peak_summary(t_ref, eta_ref, period)["peaks"]
    # crests about the measured ones, not per period window: the gauge beats (crests 1.1, 2.55,
    # 4.0 s apart by more than T), so [2.6, 3.9) holds only crest 2's flank
    comparison["crests"] = crests_against(t, eta, t_ref[t_ref >= t0], eta_ref[t_ref >= t0], period)
    # linear potential theory with the run's start (from rest, X = A sin(omega t + phase)), against
    # the same measured crests: how much of a crest's error the linear response already has
    surge, length = config["motion"]["surge"], config["tank"]["length"]
    eta_th, _ = linear_surge(t, config["gauges"]["left"][0], depth, surge["amplitude"], surge["omega"], length, depth,
                             config["gravity"], modes=400, phase=math.radians(surge["phase"]))
    comparison["linear_theory_crests"] = crests_against(t, eta_th, t_ref[t_ref >= t0], eta_ref[t_ref >= t0], period)
    run_peaks = peak_summary(t, eta, period)
    metrics = {"gauge_left_m": {**run_peaks, "reference": comparison}}
    curves = [("gauge left", "elevation above still water (m)", t, eta,
               [(t_ref, eta_ref, "Faltinsen et al. 2000, digitised"), (t, eta_th, "linear theory, from rest")])]
    return metrics, curves


def bouscasse(data, config, ref_dir):
    """The gauge 0.05 m from the left wall against Bouscasse et al.'s measured elevation (t/T 8.547 to
    10.998, at the run's forcing period): RMS at the digitised points, the best lag within half a
    period and each measured crest against the run's; the per-period peaks of the whole run."""
    depth = config["fluid"]["box"][5]
    t, eta = data["time"], data["gauge_left_m"] - depth
    period = 2 * math.pi / excitation_omega(config)
    phase_ref, eta_ref = bouscasse_reference(ref_dir)
    t_ref = phase_ref * period
    t0, t1 = float(t_ref[0]), min(float(t[-1]), float(t_ref[-1]))
    if t1 <= t0:
        comparison = {"window_s": None, "note": f"the run ends at {t[-1]:.3f} s, before the digitised record "
                                                f"(t/T {phase_ref[0]:.3f}, {t0:.3f} s)"}
    else:
        comparison = reference_comparison(t, eta, t_ref, eta_ref, period, peak_summary(t_ref, eta_ref, period)["peaks"],
                                          t0, t1)
        comparison["window_periods"] = [t0 / period, t1 / period]
        # the digitised points are sparse (about 12 per second): RMS at the reference points instead of bins
        comparison["rms_difference"] = rms_at_points(t, eta, t_ref, eta_ref, t0, t1)
        # the record holds 2.45 periods: its first and last crests (t/T 8.88, 10.87) lie within half
        # a period of its ends, so the windows the ends cut count too
        comparison["crests"] = crests_against(t, eta, t_ref, eta_ref, period, whole_window=False)
    metrics = {"gauge_left_m": {**peak_summary(t, eta, period), "reference": comparison}}
    curves = [("gauge left", "elevation above still water (m)", t, eta,
               (t_ref, eta_ref, "Bouscasse et al. 2013, Series 5, measured (digitised)"))]
    return metrics, curves


def linear(data, config, ref_dir):
    length, depth = config["tank"]["length"], config["fluid"]["box"][5]
    rho, g = config["fluid"]["density"], config["gravity"]
    surge = config["motion"]["surge"]
    amplitude, omega = surge["amplitude"], surge["omega"]
    w1 = natural_frequency(1, length, depth, g)
    t = data["time"]
    signals = []
    for name in data:
        if name.startswith("gauge_"):
            x = config["gauges"][name[len("gauge_"):-2]][0]
            signals.append((name, data[name] - depth, x, depth, "elevation above still water (m)", 0.0))
        elif name != "time":
            x, z = config["probes"][name][0], config["probes"][name][2]
            signals.append((name, data[name], x, z, "pressure (Pa)", rho * g * (depth - z)))
    metrics, curves = {}, []
    t0 = min(2 * 2 * math.pi / omega, 0.5 * t[-1])  # skip 2 forcing periods (half of a shorter run)
    fit_window = t >= t0
    for name, y, x, z, label, static in signals:
        eta_th, p_th = linear_surge(t, x, z, amplitude, omega, length, depth, g, rho, phase=math.radians(surge.get("phase", 0.0)))
        is_gauge = name.startswith("gauge_")
        theory = (eta_th if is_gauge else p_th + static)
        steady = linear_surge_steady_amplitude(x, z, amplitude, omega, length, depth, g, rho)[0 if is_gauge else 1]
        fit = fit_harmonics(t[fit_window], y[fit_window], [omega, w1])
        fit_th = fit_harmonics(t[fit_window], theory[fit_window], [omega, w1])
        forced = fit[f"omega_{omega:.4f}"]
        theory_phase = 0.0 if steady >= 0 else 180.0
        phase_error = (forced["phase_deg"] - theory_phase + 180.0) % 360.0 - 180.0
        metrics[name] = {**peak_summary(t, y, 2 * math.pi / omega),
                         "reference": {"theory": "linear potential flow, forced surge from rest",
                                       "steady_amplitude": abs(steady), "steady_phase_deg": theory_phase,
                                       "fit_window_s": [t0, float(t[-1])],
                                       "fit_window_forcing_periods": (t[-1] - t0) * omega / (2 * math.pi),
                                       "fit": fit, "fit_of_theory": fit_th,
                                       "amplitude_error_rel": forced["amplitude"] / abs(steady) - 1,
                                       "phase_error_deg": phase_error,
                                       "rms_difference": float(np.sqrt(np.mean((y - theory)[fit_window] ** 2))),
                                       "peaks_of_theory": peak_summary(t, theory, 2 * math.pi / omega)["peaks"]}}
        curves.append((name, label, t, y, (t, theory, "linear theory (from rest)")))
    return metrics, curves


def free_decay(data, config, ref_dir, settle=0.8):
    length, depth, g = config["tank"]["length"], config["fluid"]["box"][5], config["gravity"]
    w1 = natural_frequency(1, length, depth, g)
    t = data["time"]
    metrics, curves = {"theory": {"omega_1": w1, "period_s": 2 * math.pi / w1, "fit_from_s": settle}}, []
    m = t >= settle
    for name in data:
        if name == "time":
            continue
        y = data[name] - (depth if name.startswith("gauge_") else 0.0)
        # Crossings of the running mean over SMOOTHING_S: the particle noise alone crosses the
        # mean many times a period (the raw signal gave 0.43 s against T1 = 1.17 s).
        smooth = running_mean(t, y, SMOOTHING_S)
        valid = m & np.isfinite(smooth)
        period, crossings = upward_crossing_period(t[valid], smooth[valid], hysteresis=HYSTERESIS)
        first = crossings[1] - crossings[0] if len(crossings) > 1 else None
        entry = {"upward_crossings_s": crossings, "smoothing_s": SMOOTHING_S, "hysteresis": HYSTERESIS,
                 "period_s": period,
                 "period_error_rel": (period * w1 / (2 * math.pi) - 1) if period else None,
                 "first_period_s": first, "first_period_error_rel": (first * w1 / (2 * math.pi) - 1) if first else None}
        if period:
            peaks = period_peaks(t[valid], smooth[valid] - np.mean(smooth[valid]), period, start=float(crossings[0]))
            values = [p["peak"] for p in peaks]
            if len(values) > 1 and min(values) > 0:
                entry["log_decrement"] = float(np.mean(np.log(np.array(values[:-1]) / np.array(values[1:]))))
            entry["peaks"] = peaks
        metrics[name] = entry
        label = "elevation above still water (m)" if name.startswith("gauge_") else "pressure (Pa)"
        curves.append((name, label, t, y, None))
    return metrics, curves


def generic(data, config, ref_dir):
    omega = excitation_omega(config)
    period = 2 * math.pi / omega if omega else None
    metrics, curves = {}, []
    depth = config["fluid"]["box"][5]
    for name in data:
        if name == "time":
            continue
        gauge = name.startswith("gauge_")
        y = data[name] - (depth if gauge else 0.0)
        metrics[name] = peak_summary(data["time"], y, period)
        curves.append((name, "elevation above still water (m)" if gauge else "pressure (Pa)", data["time"], y, None))
    return metrics, curves


CASES = {"roll_spheric10": spheric, "surge_faltinsen2000": faltinsen, "surge_linear_small": linear,
         "free_decay": free_decay, "shallow_bouscasse2013": bouscasse}


def compare_runs(data, other_dir, config):
    other, _, _ = read_run(other_dir)
    omega = excitation_omega(config)
    period = 2 * math.pi / omega if omega else 1.0
    out = {}
    for name in data:
        if name == "time" or name not in other:
            continue
        mine, theirs = peak_summary(data["time"], data[name], period), peak_summary(other["time"], other[name], period)
        key = "mean_of_peaks_after_first" if mine["mean_of_peaks_after_first"] else "mean_of_peaks"
        t1 = min(data["time"][-1], other["time"][-1])
        t0 = min(period, 0.5 * t1)  # skip the first period (half of a shorter run)
        ratio = mine[key] / theirs[key] if mine[key] and theirs[key] else None
        out[name] = {"other_run": other_dir, "mean_peak_ratio": ratio, "ratio_of": key, "window_s": [t0, t1],
                     "lag": best_lag(data["time"], data[name], other["time"], other[name], t0, t1, 0.5 * period)}
    return out


# ---------------------------------------------------------------- output

def headline(value):
    """The metrics without the per-period lists, for the terminal."""
    if isinstance(value, dict):
        return {k: headline(v) for k, v in value.items()
                if k not in ("peaks", "reference_peaks", "peaks_of_theory", "upward_crossings_s")}
    return value


def family_of(case):
    name = case[:-len("_coarse")] if case.endswith("_coarse") else case
    for family in CASES:
        if name.startswith(family):
            return family
    return name


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--png", default=None)
    ap.add_argument("--json", default=None)
    ap.add_argument("--compare", default=None, help="another run of the same tank and probes")
    ap.add_argument("--reference-dir", default=VALIDATION_DIR)
    args = ap.parse_args()
    data, summary, config = read_run(args.run)
    family = family_of(summary["case"])
    metrics, curves = CASES.get(family, generic)(data, config, args.reference_dir)
    result = {"case": summary["case"], "family": family, "simulated_time_s": summary["simulated_time"],
              "spacing_m": summary["spacing"], "metrics": metrics}
    if args.compare:
        result["compare"] = compare_runs(data, args.compare, config)
    png = args.png or os.path.join(args.run, "validation.png")
    out = args.json or os.path.join(args.run, "validation.json")
    ranks = summary["ranks"]
    plots.time_histories(curves, f"{summary['case']} (l0 = {summary['spacing']:.4g} m, {ranks} rank{'s' if ranks > 1 else ''})", png)
    with open(out, "w") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(headline(result), indent=1))
    print(f"wrote {png} and {out}")


if __name__ == "__main__":
    main()
