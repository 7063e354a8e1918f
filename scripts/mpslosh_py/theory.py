"""Linear potential-flow sloshing in a rectangular tank (Faltinsen & Timokha, Sloshing, 2009)."""
import math

import numpy as np


def hydrostatic_pressure(config, probe):
    """rho g (d - z) at a probe of a resolved case (case_resolved.yaml), d the top of the fluid box."""
    return config["fluid"]["density"] * config["gravity"] * (config["fluid"]["box"][5] - config["probes"][probe][2])


def natural_frequency(n, length, depth, g=9.81):
    """omega_n of the n-th sloshing mode along the length: omega_n^2 = g k_n tanh(k_n h), k_n = n pi / L."""
    k = n * math.pi / length
    return math.sqrt(g * k * math.tanh(k * depth))


def depth_decay(k, z, depth):
    """cosh(k z) / cosh(k h), without overflow for the high modes (k h of hundreds)."""
    return math.exp(k * (z - depth)) * (1 + math.exp(-2 * k * z)) / (1 + math.exp(-2 * k * depth))


def linear_surge(t, x, z, amplitude, omega, length, depth, g=9.81, rho=1000.0, from_rest=True, modes=101, phase=0.0):
    """Linear potential-flow response of a rectangular tank to surge X(t) = A sin(omega t + phase)
    (Faltinsen & Timokha, Sloshing, 2009, ch. 5: modal solution), in the tank frame with x from the
    left wall and z above the bottom. Returns (elevation above still water at x, dynamic pressure at
    (x, z)) as arrays over t. The relative potential is sum_n p_n(t) cos(k_n x) cosh(k_n z)/cosh(k_n h)
    over odd n, with p_n'' + omega_n^2 p_n = -c_n a'(t), a = X'' = -A omega^2 sin(omega t + phase), and
    c_n = -4 L / (n pi)^2 the cosine coefficients of x - L/2. Steady state: p_n = S_n cos(omega t + phase),
    S_n = c_n A omega^3 / (omega_n^2 - omega^2). From rest (the water at rest and level at t = 0:
    p_n = 0 and p_n' = -c_n a(0), so that eta = 0 even under a sudden acceleration, as phase = 90 deg,
    X = A cos(omega t), starts) the free modes add S_n omega_n cos(phase) sin(omega_n t) +
    (c_n A omega^2 + S_n omega) sin(phase) cos(omega_n t) to p_n'.
    Then eta = -(p_t + a (x - L/2)) / g at z = h, p_dyn = -rho (p_t + a (x - L/2))."""
    t = np.asarray(t, dtype=float)
    accel = -amplitude * omega**2 * np.sin(omega * t + phase)
    phi_t_surface = np.zeros_like(t)
    phi_t_depth = np.zeros_like(t)
    for n in range(1, 2 * modes, 2):
        k = n * math.pi / length
        wn = natural_frequency(n, length, depth, g)
        c = -4.0 * length / (n * math.pi) ** 2
        steady = c * amplitude * omega**3 / (wn**2 - omega**2)
        rate = -steady * omega * np.sin(omega * t + phase)
        if from_rest:
            rate = rate + steady * wn * math.cos(phase) * np.sin(wn * t) + \
                (c * amplitude * omega**2 + steady * omega) * math.sin(phase) * np.cos(wn * t)
        shape = math.cos(k * x)
        phi_t_surface += rate * shape
        phi_t_depth += rate * shape * depth_decay(k, z, depth)
    frame = accel * (x - 0.5 * length)
    return -(phi_t_surface + frame) / g, -rho * (phi_t_depth + frame)


def linear_surge_steady_amplitude(x, z, amplitude, omega, length, depth, g=9.81, rho=1000.0):
    """Steady-state (elevation, dynamic pressure) at (x, z) as signed coefficients of sin(omega t)."""
    t = np.array([0.5 * math.pi / omega])  # sin = 1, and the from-rest part is left out
    eta, p = linear_surge(t, x, z, amplitude, omega, length, depth, g, rho, from_rest=False)
    return float(eta[0]), float(p[0])
