#!/usr/bin/python3
"""Light checks of the linear theory and signal helpers in scripts/validate.py (not part of ctest).

usage: /usr/bin/python3 tests/python/test_validate_theory.py
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import validate  # noqa: E402


def test_natural_frequency():
    # the values the validation README quotes
    assert abs(validate.natural_frequency(1, 0.8, 0.25) - 5.389) < 1e-3
    assert abs(validate.natural_frequency(1, 0.9, 0.093) - 3.2775) < 1e-3
    assert abs(validate.natural_frequency(1, 1.73, 0.6) - 3.767) < 1e-3


def test_quasi_static_limit():
    # omega << omega_1: the surface tilts with the inertial force f = -X'' = A omega^2 sin(omega t)
    # (towards +x): at the left wall eta = -(f / g) L / 2 and the dynamic pressure is -rho f L / 2
    A, w, L, h = 0.01, 0.05, 0.8, 0.25
    eta, p = validate.linear_surge_steady_amplitude(0.0, 0.1, A, w, L, h)
    assert abs(eta / (-A * w * w / 9.81 * L / 2) - 1) < 1e-3
    assert abs(p / (-1000 * A * w * w * L / 2) - 1) < 1e-3
    eta_mid, _ = validate.linear_surge_steady_amplitude(0.4, 0.1, A, w, L, h)
    assert abs(eta_mid) < 1e-9  # the node of the odd modes


def test_surface_pressure_is_rho_g_eta_and_start_from_rest():
    A, w, L, h = 0.01, 3.772, 0.8, 0.25
    t = np.linspace(0, 3, 301)
    eta, p_surface = validate.linear_surge(t, 0.0, h, A, w, L, h)
    assert np.max(np.abs(p_surface - 1000 * 9.81 * eta)) < 1e-9
    assert abs(eta[0]) < 1e-12  # at rest at t = 0
    # steady amplitude at the wall for 0.7 omega_1: 10.4 mm, as cases/surge_linear_small.yaml states
    eta_s, p_s = validate.linear_surge_steady_amplitude(0.0, 0.0575, A, w, L, h)
    assert abs(eta_s + 0.0104) < 2e-4 and abs(p_s + 87) < 2  # in antiphase with X = A sin(omega t)


def test_fit_and_crossings():
    t = np.linspace(0, 10, 5001)
    y = 2.0 + 0.5 * np.sin(3.0 * t + 0.3) + 0.2 * np.sin(5.0 * t)
    fit = validate.fit_harmonics(t, y, [3.0, 5.0])
    assert abs(fit["omega_3.0000"]["amplitude"] - 0.5) < 1e-9
    assert abs(fit["omega_3.0000"]["phase_deg"] - math.degrees(0.3)) < 1e-6
    period, _ = validate.upward_crossing_period(t, np.sin(2 * math.pi * t / 1.166))
    assert abs(period - 1.166) < 1e-4
    lag = validate.best_lag(t, np.sin(3.0 * (t - 0.1)), t, np.sin(3.0 * t), 1.0, 9.0, 0.5)
    assert abs(lag["lag_s"] - 0.1) < 0.006


def test_noisy_decay_period():
    # a decaying oscillation of period 1.166 s buried in particle-like noise: the raw crossings
    # are far too many; the running mean with hysteresis finds the period within 1 %
    rng = np.random.default_rng(1)
    t = np.arange(0, 6, 0.002)
    y = 200 * np.exp(-0.7 * t / 1.166) * np.sin(2 * math.pi * t / 1.166) + rng.normal(0, 30, t.size)
    raw, _ = validate.upward_crossing_period(t, y)
    assert raw < 0.5
    smooth = validate.running_mean(t, y, validate.SMOOTHING_S)
    ok = np.isfinite(smooth)
    assert not ok[0] and not ok[-1]
    period, crossings = validate.upward_crossing_period(t[ok], smooth[ok], hysteresis=validate.HYSTERESIS)
    assert abs(period / 1.166 - 1) < 0.01, period
    assert 3 <= len(crossings) <= 5


def test_read_resolved(tmp="/tmp/mpslosh_test_resolved.yaml"):
    with open(tmp, "w") as f:
        f.write("# x\ntank: {length: 0.8, width: 0.35, height: 0.5}\nfluid:\n  box: [0, 0, 0, 0.8, 0.35, 0.25]\n"
                "motion:\n  center: [0.4, 0.175, 0.25]\n  surge: {amplitude: 0.01, omega: 3.772, phase: 0}\n"
                "gauges:\n  wall: [0, 0.175]\noutput: {dir: out/x, every: 0}\n")
    c = validate.read_resolved(tmp)
    assert c["tank"]["length"] == 0.8 and c["fluid"]["box"][5] == 0.25
    assert c["motion"]["surge"]["omega"] == 3.772 and c["gauges"]["wall"] == [0.0, 0.175]
    assert validate.excitation_omega(c) == 3.772


if __name__ == "__main__":
    for name, fn in sorted(globals().items()):
        if name.startswith("test_") and callable(fn):
            fn()
            print(f"ok {name}")
