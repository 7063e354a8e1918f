"""Refinement and time-step studies: each run's metrics as signed errors, their observed orders.

A study is a list of runs of one case that differ in one parameter (l0, dt or the Courant number)
and possibly in round-off only (replicates). `run_metrics` turns one run folder (after
scripts/validate.py wrote its validation.json) into a flat dict {metric: signed error against
the family's reference}; `observed_order` fits error ~ h^p; `self_convergence_order` needs no
reference: p = log(|f1 - f2| / |f2 - f3|) / log(r) for three runs at h, h/r, h/r^2
(Roache 1998, "Verification and Validation in Computational Science and Engineering", eq. 5.4.1).
"""
import json
import math
import os

import numpy as np

from . import readers
from .theory import hydrostatic_pressure

# The families and what each metric is measured against (the table's legend).
REFERENCES = {
    "hydrostatic": "rho g (d - z) at the probe",
    "free_decay": "linear theory's first-mode period; a decrement of 0 (inviscid)",
    "surge_linear_small": "linear potential flow, forced surge from rest",
    "roll_spheric10": "SPHERIC Test 10 experiment (Souto-Iglesias et al. 2011), Sensor 1",
    "surge_faltinsen2000": "Faltinsen et al. 2000, measured elevation (digitised)",
    "shallow_bouscasse2013": "Bouscasse et al. 2013, Series 5, measured elevation (digitised)",
    "dam_break": "the shallow-water (Ritter 1892) front, x = a + 2 sqrt(g H) t on a dry bed: an upper bound "
                 "(front_speed: the mean front speed since t = 0 over Ritter's, minus 1); positions and the "
                 "column's height at the left wall as values",
}

# dam break: the times (s) at which the front and the column are read from the field output
DAM_BREAK_TIMES = (0.10, 0.15, 0.20)  # before the front reaches the far wall (0.8 m at about 0.29 s)


def family_of(case):
    """The validation family of a case name (hydrostatic is this module's own)."""
    name = case[:-len("_coarse")] if case.endswith("_coarse") else case
    if name.startswith("hydrostatic"):
        return "hydrostatic"
    if name.startswith("dam_break"):
        return "dam_break"
    for family in REFERENCES:
        if name.startswith(family):
            return family
    return name


def hydrostatic_metrics(run, window=(0.1, None), probe="P"):
    """Still water: the probe's first sample and its mean over the window against rho g (d - z)."""
    probes, _, config = readers.read_run(run)
    expected = hydrostatic_pressure(config, probe)
    t, p = probes["time"], probes[probe]
    t1 = window[1] if window[1] is not None else t[-1]
    inside = (t > window[0]) & (t <= t1 + 1e-9)
    return {"first_step": float(p[0] / expected - 1), "mean": float(p[inside].mean() / expected - 1)}


def dam_break_front(x, z, band):
    """The surge front of one field output: the largest x of the fluid particles below z = band."""
    low = z < band
    return float(x[low].max()) if low.any() else float("nan")


def dam_break_metrics(run, times=DAM_BREAK_TIMES):
    """The dam break's front and column from the field output (output.every): at each time, the
    front x_f (largest x of the fluid within 0.02 m of the bottom, plus l0 / 2: a particle's
    centre is half a spacing inside the water) against Ritter's a + 2 sqrt(g H) t, and the column's
    height at the left wall (highest fluid within 0.02 m of x = 0, plus l0 / 2)."""
    _, summary, config = readers.read_run(run)
    box = config["fluid"]["box"]
    a, height = box[3] - box[0], box[5] - box[2]
    g, half = config.get("gravity", 9.81), 0.5 * summary["spacing"]
    rows = readers.fields_index(run)
    out = {}
    for t in times:
        row = min(rows, key=lambda r: abs(float(r["time"]) - t))
        if abs(float(row["time"]) - t) > 0.5e-2:
            raise SystemExit(f"{run}: no field output within 5 ms of t = {t} s (run with -output_every 0.01)")
        fluid = readers.output_fields(run, row)[0]
        front = dam_break_front(fluid[:, 0], fluid[:, 2], 0.02) + half
        column = float(fluid[fluid[:, 0] < 0.02, 2].max()) + half
        out[f"front_speed_{t:.2f}s"] = (front - a) / (2 * math.sqrt(g * height) * t) - 1
        out[f"front_{t:.2f}s_m"] = front
        out[f"column_{t:.2f}s_m"] = column
    return out


def is_value(metric):
    """Metrics that are values of the run, not errors: studied by their differences only."""
    return (metric.endswith(".mean_amplitude") or metric.startswith("energy.")
            or (metric.startswith(("front_", "column_")) and metric.endswith("_m")))


def validated_metrics(family, m):
    """The signed errors of one validation.json's metrics (scripts/validate.py), and a few values
    (is_value) whose differences between runs are studied."""
    out = {}
    if family == "free_decay":
        for name, entry in m.items():
            if name == "theory":
                continue
            out[f"{name}.period"] = entry.get("period_error_rel")
            out[f"{name}.decrement"] = entry.get("log_decrement")
            # a value, not an error: the mean crest of the four periods after the move
            crests = [p["peak"] for p in entry.get("peaks", [])[:4]]
            out[f"{name}.mean_amplitude"] = sum(crests) / len(crests) if len(crests) == 4 else None
    elif family == "surge_linear_small":
        for name, entry in m.items():
            out[f"{name}.amplitude"] = entry["reference"]["amplitude_error_rel"]
            out[f"{name}.phase_deg"] = entry["reference"]["phase_error_deg"]
    elif family == "roll_spheric10":
        impacts = m["Sensor1"]["reference"]["impacts"]
        for k, i in enumerate(impacts, 1):
            out[f"peak{k}"] = i["peak_error_rel"]
            out[f"time{k}_s"] = i["time_error_s"]
            out[f"impulse{k}"] = i["impulse_error_rel_offset_corrected"]
        if impacts:
            out["mean_abs_impulse"] = sum(abs(i["impulse_error_rel_offset_corrected"]) for i in impacts) / len(impacts)
    elif family in ("surge_faltinsen2000", "shallow_bouscasse2013"):
        ref = m["gauge_left_m"]["reference"]
        out["rms_m"] = ref["rms_difference"]
        crests = [c["relative_error"] for c in ref.get("crests", [])]
        for k, c in enumerate(crests, 1):
            out[f"crest{k}"] = c
        valid = [abs(c) for c in crests if c is not None]
        if valid:
            out["mean_abs_crest"] = sum(valid) / len(valid)
    return out


def energy_terms(run):
    """The energy budget's terms summed to the run's end (energy.csv's last row, J), if written."""
    path = os.path.join(run, "energy.csv")
    if not os.path.exists(path):
        return {}
    table = readers.probe_table(path)
    return {k[:-2]: float(v[-1]) for k, v in table.items() if k.endswith("_J")}


def run_metrics(run):
    """{metric: signed error} of one run, its family and its summary.json."""
    summary = readers.read_summary(run)
    family = family_of(summary["case"])
    if family == "hydrostatic":
        values = hydrostatic_metrics(run)
    elif family == "dam_break":
        values = dam_break_metrics(run)
    else:
        path = os.path.join(run, "validation.json")
        if not os.path.exists(path):
            raise SystemExit(f"{run}: no validation.json (run scripts/validate.py {run} first)")
        with open(path) as f:
            values = validated_metrics(family, json.load(f)["metrics"])
    return family, values, summary


def observed_order(h, e):
    """Least-squares slope p of log|e| against log h, or None with fewer than two usable points."""
    pts = [(math.log(a), math.log(abs(b))) for a, b in zip(h, e) if b is not None and b != 0 and a > 0]
    if len(pts) < 2 or len({x for x, _ in pts}) < 2:
        return None
    x, y = np.array(pts).T
    return float(np.polyfit(x, y, 1)[0])


def successive_orders(h, e):
    """p between each pair of neighbouring spacings, coarsest first."""
    out = []
    for (h1, e1), (h2, e2) in zip(zip(h, e), list(zip(h, e))[1:]):
        ok = e1 not in (None, 0) and e2 not in (None, 0) and h1 != h2
        out.append(math.log(abs(e1) / abs(e2)) / math.log(h1 / h2) if ok else None)
    return out


def falls_monotonically(h, e):
    """|e| falls with every refinement (h sorted coarsest first)."""
    v = [abs(x) for x in e]
    return all(b < a for a, b in zip(v, v[1:])) if None not in e else False


def self_convergence_order(h, f):
    """p from the last three values f at h (coarsest first) of a constant ratio r, without a
    reference (Roache's eq. 5.4.1); None if the differences do not shrink."""
    if len(f) < 3 or None in f[-3:]:
        return None
    (h1, h2, h3), (f1, f2, f3) = h[-3:], f[-3:]
    d12, d23 = f1 - f2, f2 - f3
    if d12 == 0 or d23 == 0 or d12 * d23 < 0:
        return None
    return math.log(abs(d12) / abs(d23)) / math.log(math.sqrt((h1 / h2) * (h2 / h3)))


def richardson_extrapolation(h, f, p):
    """The value at l0 -> 0 from the finest two values f at h (coarsest first) and the order p
    (Richardson; Roache's eq. 5.4.2): f_fine + (f_fine - f_coarse) / (r^p - 1); None without p."""
    if p is None or len(f) < 2 or None in f[-2:] or p <= 0:
        return None
    (h1, h2), (f1, f2) = h[-2:], f[-2:]
    return f2 + (f2 - f1) / ((h1 / h2) ** p - 1)


def median_and_interval(values, share=0.90):
    """Median and the central share (90 %) interval of replicate values (None dropped)."""
    v = np.array([x for x in values if x is not None], dtype=float)
    if v.size == 0:
        return None, None, None
    lo, hi = np.percentile(v, [50 * (1 - share), 50 * (1 + share)])
    return float(np.median(v)), float(lo), float(hi)
