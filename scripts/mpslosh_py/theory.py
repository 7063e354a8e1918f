"""Linear potential-flow sloshing in a rectangular tank (Faltinsen & Timokha, Sloshing, 2009)."""
import math

import numpy as np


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
