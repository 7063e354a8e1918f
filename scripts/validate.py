#!/usr/bin/python3
"""Compare a run with its reference: plot probe pressure (and gauge elevation) against time with the
reference curve, and write metrics.

usage: scripts/validate.py RUN_DIR [--png FILE] [--json FILE] [--compare OTHER_RUN_DIR]
                                   [--reference-dir DIR]

RUN_DIR holds probes.csv, summary.json and case_resolved.yaml. The case (summary.json "case", without
a `_coarse` suffix) picks the reference:
  roll_spheric10        SPHERIC Test 10 Sensor 1 (measured), impact peaks 2.375/4.067/5.672/7.303 s
  surge_faltinsen2000   Faltinsen et al. (2000) Fig. 7 wave elevation 0.05 m from the wall (digitised)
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
the SPHERIC min/max envelope and the particle noise do not dominate). For the linear case also the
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

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_REFERENCE_DIR = os.environ.get("MPSLOSH_VALIDATION_DIR", "/work/shared/validation")
SPHERIC_IMPACTS = [(2.375, 3683.0), (4.067, 3890.0), (5.672, 2663.0), (7.303, 7148.0)]
SPHERIC_PERIOD = 1.6366  # s, steady cycles of the measured roll angle (reference README)
BIN = 0.005  # s, averaging bin of the RMS difference


# ---------------------------------------------------------------- reading a run

def parse_scalar(text):
    text = text.strip()
    try:
        return float(text)
    except ValueError:
        return {"true": True, "false": False}.get(text, text)


def split_top(text):
    """Splits 'a: 1, b: [1, 2], c: x' at the commas outside brackets."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        depth += ch in "[{"
        depth -= ch in "]}"
        if ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def parse_value(text):
    text = text.strip()
    if text.startswith("{"):
        out = {}
        for item in split_top(text[1:-1]):
            key, _, value = item.partition(":")
            out[key.strip()] = parse_value(value)
        return out
    if text.startswith("["):
        return [parse_value(v) for v in split_top(text[1:-1])]
    return parse_scalar(text)


def read_resolved(path):
    """Reads case_resolved.yaml as mpslosh writes it (block maps two deep, flow maps and lists)."""
    root, section = {}, None
    with open(path) as f:
        for line in f:
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            indented = line.startswith(" ")
            key, _, value = line.strip().partition(":")
            target = root[section] if indented and section is not None else root
            if not indented and not value.strip():
                root[key] = {}
                section = key
            else:
                target[key] = parse_value(value)
                if not indented:
                    section = None
    return root


def read_run(run):
    data = np.genfromtxt(os.path.join(run, "probes.csv"), delimiter=",", names=True)
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    config = read_resolved(os.path.join(run, "case_resolved.yaml"))
    return data, summary, config


def excitation_omega(config):
    """The forcing frequency: the omega of the harmonic DOFs (the first with an amplitude), or None."""
    for dof in ["surge", "sway", "heave", "roll", "pitch", "yaw"]:
        m = config.get("motion", {}).get(dof)
        if isinstance(m, dict) and m.get("amplitude", 0) != 0:
            return m["omega"]
    return None


# ---------------------------------------------------------------- linear theory

def natural_frequency(n, length, depth, g=9.81):
    """omega_n of the n-th sloshing mode along the length: omega_n^2 = g k_n tanh(k_n h), k_n = n pi / L."""
    k = n * math.pi / length
    return math.sqrt(g * k * math.tanh(k * depth))


def linear_surge(t, x, z, amplitude, omega, length, depth, g=9.81, rho=1000.0, from_rest=True, modes=101):
    """Linear potential-flow response of a rectangular tank to surge X(t) = A sin(omega t)
    (Faltinsen & Timokha, Sloshing, 2009, ch. 5: modal solution), in the tank frame with x from the
    left wall and z above the bottom. Returns (elevation above still water at x, dynamic pressure at
    (x, z)) as arrays over t. The relative potential is sum_n p_n(t) cos(k_n x) cosh(k_n z)/cosh(k_n h)
    over odd n, with p_n'' + omega_n^2 p_n = c_n A omega^3 cos(omega t) and c_n = -4 L / (n pi)^2 the
    cosine coefficients of x - L/2. Steady state: p_n = c_n A omega^3 cos(omega t) / (omega_n^2 - omega^2);
    from rest (p_n = p_n' = 0 at t = 0, fluid moving with the tank) the free modes add -cos(omega_n t).
    Then eta = -(p_t + a (x - L/2)) / g at z = h, p_dyn = -rho (p_t + a (x - L/2)), a = -A omega^2 sin(omega t)."""
    t = np.asarray(t, dtype=float)
    accel = -amplitude * omega**2 * np.sin(omega * t)
    phi_t_surface = np.zeros_like(t)
    phi_t_depth = np.zeros_like(t)
    for n in range(1, 2 * modes, 2):
        k = n * math.pi / length
        wn = natural_frequency(n, length, depth, g)
        c = -4.0 * length / (n * math.pi) ** 2
        scale = c * amplitude * omega**3 / (wn**2 - omega**2)
        rate = -omega * np.sin(omega * t)
        if from_rest:
            rate = rate + wn * np.sin(wn * t)
        shape = math.cos(k * x)
        phi_t_surface += scale * rate * shape
        phi_t_depth += scale * rate * shape * math.cosh(k * z) / math.cosh(k * depth)
    frame = accel * (x - 0.5 * length)
    return -(phi_t_surface + frame) / g, -rho * (phi_t_depth + frame)


def linear_surge_steady_amplitude(x, z, amplitude, omega, length, depth, g=9.81, rho=1000.0):
    """Steady-state (elevation, dynamic pressure) at (x, z) as signed coefficients of sin(omega t)."""
    t = np.array([0.5 * math.pi / omega])  # sin = 1, and the from-rest part is left out
    eta, p = linear_surge(t, x, z, amplitude, omega, length, depth, g, rho, from_rest=False)
    return float(eta[0]), float(p[0])


# ---------------------------------------------------------------- signal metrics

def period_peaks(t, y, period, start=0.0):
    peaks = []
    while start + period <= t[-1] + 1e-9:
        m = (t >= start) & (t < start + period)
        if m.any():
            k = int(np.argmax(y[m]))
            peaks.append({"window_s": [round(start, 4), round(start + period, 4)], "time_s": float(t[m][k]),
                          "peak": float(y[m][k])})
        start += period
    return peaks


def peak_summary(t, y, period):
    peaks = period_peaks(t, y, period) if period else []
    values = [p["peak"] for p in peaks]
    return {"period_s": period, "peaks": peaks, "mean_of_peaks": float(np.mean(values)) if values else None,
            "mean_of_peaks_after_first": float(np.mean(values[1:])) if len(values) > 1 else None}


def bin_mean(t, y, t0, t1, width=BIN):
    edges = np.arange(t0, t1 + 0.5 * width, width)
    index = np.digitize(t, edges) - 1
    ok = (index >= 0) & (index < len(edges) - 1)
    sums = np.bincount(index[ok], weights=y[ok], minlength=len(edges) - 1)
    counts = np.bincount(index[ok], minlength=len(edges) - 1)
    centres = 0.5 * (edges[1:] + edges[:-1])
    filled = counts > 0
    return centres[filled], sums[filled] / counts[filled]


def bin_max(t, y, t0, t1, width=BIN):
    """Largest sample of each BIN-wide bin over [t0, t1]: the upper envelope of a min/max record."""
    edges = np.arange(t0, t1 + 0.5 * width, width)
    index = np.digitize(t, edges) - 1
    ok = (index >= 0) & (index < len(edges) - 1)
    out = np.full(len(edges) - 1, -np.inf)
    np.maximum.at(out, index[ok], y[ok])
    centres = 0.5 * (edges[1:] + edges[:-1])
    filled = np.isfinite(out)
    return centres[filled], out[filled]


def envelope_rms_difference(t, y, t_ref, y_ref, t0, t1):
    """RMS of (run - reference) upper envelopes: the largest sample of each 5 ms bin of both, on the
    common bins; the SPHERIC file is such a min/max envelope, so this compares like with like."""
    return rms_difference(t, y, t_ref, y_ref, t0, t1, binning=bin_max)


def rms_difference(t, y, t_ref, y_ref, t0, t1, binning=None):
    """RMS of (run - reference) over [t0, t1], both reduced into BIN-wide bins (means unless
    `binning` says otherwise), on the common bins."""
    binning = binning or bin_mean
    a_t, a = binning(t, y, t0, t1)
    b_t, b = binning(t_ref, y_ref, t0, t1)
    common, ia, ib = np.intersect1d(np.round(a_t, 6), np.round(b_t, 6), return_indices=True)
    if len(common) == 0:
        return None
    return float(np.sqrt(np.mean((a[ia] - b[ib]) ** 2)))


def best_lag(t, y, t_ref, y_ref, t0, t1, max_lag):
    """Lag (s) that maximises the correlation of run(t) and reference(t - lag) over [t0, t1]."""
    grid = np.arange(t0, t1, BIN)
    ref = np.interp(grid, t_ref, y_ref)
    ref = ref - ref.mean()
    best, best_corr = 0.0, -np.inf
    for lag in np.arange(-max_lag, max_lag + 0.5 * BIN, BIN):
        run = np.interp(grid + lag, t, y)
        run = run - run.mean()
        corr = float(np.dot(run, ref) / (np.linalg.norm(run) * np.linalg.norm(ref) + 1e-300))
        if corr > best_corr:
            best, best_corr = float(lag), corr
    return {"lag_s": round(best, 4), "correlation": round(best_corr, 4)}


def fit_harmonics(t, y, omegas):
    """Least squares y = c + sum_k (a_k sin(w_k t) + b_k cos(w_k t)); amplitude and phase of each w_k
    (y_k = amplitude sin(w_k t + phase), phase in degrees)."""
    columns = [np.ones_like(t)]
    for w in omegas:
        columns += [np.sin(w * t), np.cos(w * t)]
    coef, *_ = np.linalg.lstsq(np.column_stack(columns), y, rcond=None)
    out = {"mean": float(coef[0])}
    for k, w in enumerate(omegas):
        a, b = coef[1 + 2 * k], coef[2 + 2 * k]
        out[f"omega_{w:.4f}"] = {"amplitude": float(math.hypot(a, b)), "phase_deg": float(math.degrees(math.atan2(b, a)))}
    return out


SMOOTHING_S = 0.2
HYSTERESIS = 0.1  # of the largest excursion: a free-decay crossing must swing beyond 10 % of it


def running_mean(t, y, width):
    """Centred running mean over width seconds; NaN in the half window at each end."""
    w = max(3, int(round(width / (t[1] - t[0]))) | 1)
    out = np.full(len(y), np.nan)
    out[w // 2:len(y) - w // 2] = np.convolve(y, np.ones(w) / w, mode="valid")
    return out


def upward_crossing_period(t, y, hysteresis=0.0):
    """Mean spacing of the upward zero crossings of y - mean(y) (linear interpolation); crossing times.

    With hysteresis h > 0 (a fraction of max |y - mean|) a crossing counts only when y was below -h
    before it and rises above +h after it, with no dip below -h between: the last upward crossing
    of such a swing is taken, so noise around zero adds none.
    """
    y = y - np.mean(y)
    h = hysteresis * float(np.max(np.abs(y))) if len(y) else 0.0
    times, armed, crossing = [], h == 0.0, None
    for i in range(len(y) - 1):
        if y[i] < -h:
            armed, crossing = True, None
        if y[i] < 0 <= y[i + 1]:
            crossing = t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
        risen = y[i + 1] > h if h > 0 else y[i + 1] >= 0
        if armed and crossing is not None and risen:
            times.append(float(crossing))
            armed, crossing = h == 0.0, None
    return (float(np.mean(np.diff(times))) if len(times) > 1 else None), times


def reference_comparison(t, y, t_ref, y_ref, period, peaks_ref, t0, t1):
    out = {"window_s": [t0, t1], "rms_difference": rms_difference(t, y, t_ref, y_ref, t0, t1),
           "lag": best_lag(t, y, t_ref, y_ref, t0, t1, 0.5 * period)}
    if peaks_ref is not None:
        out["reference_peaks"] = peaks_ref
    return out


# ---------------------------------------------------------------- cases

def spheric(data, config, ref_dir):
    t, p = data["time"], data["Sensor1"]
    path = os.path.join(ref_dir, "spheric-test10-roll-sloshing", "exp_pressure_sensor1_lateral_water_1x_time_sorted.csv")
    ref = np.loadtxt(path, delimiter=",", comments="#", skiprows=3)  # 2 comment lines, the header
    t_ref, p_ref = ref[:, 0], ref[:, 1]
    impacts = []
    for t_imp, p_imp in SPHERIC_IMPACTS:
        m = (t >= t_imp - 0.3) & (t <= t_imp + 0.3)
        if not m.any() or t[-1] < t_imp + 0.1:  # the run must pass the impact by 0.1 s at least
            continue
        k = int(np.argmax(p[m]))
        impacts.append({"reference_time_s": t_imp, "reference_peak_Pa": p_imp, "time_s": float(t[m][k]),
                        "peak_Pa": float(p[m][k]), "time_error_s": float(t[m][k] - t_imp),
                        "peak_error_Pa": float(p[m][k] - p_imp), "peak_error_rel": float(p[m][k] / p_imp - 1)})
    t1 = min(t[-1], t_ref[-1])
    upper = ref[:, 2] == 1  # even rows: the upper envelope (window maxima)
    envelope = {"window_s": [0.5, t1], "what": "RMS of run minus measured upper envelopes (5 ms bin maxima)",
                "rms_difference": envelope_rms_difference(t, p, t_ref[upper], p_ref[upper], 0.5, t1)}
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
    comparison["rms_difference"] = float(np.sqrt(np.mean((np.interp(t_ref, t, eta) - eta_ref)[t_ref <= t1] ** 2)))
    ref_peaks = peak_summary(t_ref, eta_ref, period)["peaks"]
    comparison["reference_peaks"] = ref_peaks
    run_peaks = peak_summary(t, eta, period)
    comparison["peak_errors_m"] = [r["peak"] - q["peak"] for r, q in zip(run_peaks["peaks"], ref_peaks)]
    metrics = {"gauge_left_m": {**run_peaks, "reference": comparison}}
    curves = [("gauge left", "elevation above still water (m)", t, eta,
               (t_ref, eta_ref, "Faltinsen et al. 2000, digitised"))]
    return metrics, curves


def linear(data, config, ref_dir):
    length, depth = config["tank"]["length"], config["fluid"]["box"][5]
    rho, g = config["fluid"]["density"], config["gravity"]
    surge = config["motion"]["surge"]
    amplitude, omega = surge["amplitude"], surge["omega"]
    w1 = natural_frequency(1, length, depth, g)
    t = data["time"]
    signals = []
    for name in data.dtype.names:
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
        eta_th, p_th = linear_surge(t, x, z, amplitude, omega, length, depth, g, rho)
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
    for name in data.dtype.names:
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
    for name in data.dtype.names:
        if name == "time":
            continue
        gauge = name.startswith("gauge_")
        y = data[name] - (depth if gauge else 0.0)
        metrics[name] = peak_summary(data["time"], y, period)
        curves.append((name, "elevation above still water (m)" if gauge else "pressure (Pa)", data["time"], y, None))
    return metrics, curves


CASES = {"roll_spheric10": spheric, "surge_faltinsen2000": faltinsen, "surge_linear_small": linear,
         "free_decay": free_decay}


def compare_runs(data, other_dir, config):
    other, _, _ = read_run(other_dir)
    omega = excitation_omega(config)
    period = 2 * math.pi / omega if omega else 1.0
    out = {}
    for name in data.dtype.names:
        if name == "time" or name not in other.dtype.names:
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

def plot(curves, title, png):
    fig, axes = plt.subplots(len(curves), 1, figsize=(10, 3.2 * len(curves)), dpi=110, squeeze=False)
    for ax, (name, label, t, y, reference) in zip(axes[:, 0], curves):
        if reference is not None:
            ax.plot(reference[0], reference[1], lw=0.8, color="black", alpha=0.7, label=reference[2])
        ax.plot(t, y, lw=0.8, color="tab:blue", label=f"mpslosh {name}")
        ax.set_xlabel("time (s)")
        ax.set_ylabel(label)
        ax.set_xlim(0, t[-1])
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
    axes[0, 0].set_title(title)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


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
    ap.add_argument("--reference-dir", default=DEFAULT_REFERENCE_DIR)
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
    plot(curves, f"{summary['case']} (l0 = {summary['spacing']:.4g} m, {ranks} rank{'s' if ranks > 1 else ''})", png)
    with open(out, "w") as f:
        json.dump(result, f, indent=1)
    print(json.dumps(headline(result), indent=1))
    print(f"wrote {png} and {out}")


if __name__ == "__main__":
    main()
