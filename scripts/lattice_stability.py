#!/usr/bin/env python3
"""Linear stability of a cubic particle lattice under a central pair repulsion.

corrected_minimum's repulsive part, (P_i - min P) C_i sum_j w(r) r_ij / r^2, acts as a central
pair force of magnitude f(r) = K w(r) / r. A still lattice is an equilibrium of any such force;
this script says whether it is a stable one (docs/validation.md, "Still water's slow
instability"). Spacing l0 = 1, K = 1.

- The dynamical matrix D(k) = -sum_j K_j (1 - cos k.R_j), with the pair stiffness
  K_j = f'(r) n n + f(r)/r (I - n n), is scanned over the Brillouin zone. A negative eigenvalue
  is an unstable mode; the smallest is printed with its wave vector.
- The alternate-layer shear, the mode seen in still water: the change of the x force on a
  particle when the layers above and below slide by -delta against it, per 2 delta, summed
  over the neighbour shells. Positive pushes the particle further along its slide.

Usage: scripts/lattice_stability.py [--re 2.1] [--family]
"""
import argparse
import itertools

import numpy as np


def eq3_kernel(re):
    """Yang, Tang & Wan eq. 3: W = re / (0.85 r + 0.15 re) - 1; the pair force is W / r."""
    return lambda r: (re / (0.85 * r + 0.15 * re) - 1.0) / r if r < re else 0.0


def power_shape(re, m, n):
    """f = r^m (1 - r/re)^n; m = 1, n = 3 is a Wendland C2 kernel's gradient."""
    return lambda r: r ** m * (1.0 - r / re) ** n if r < re else 0.0


def derivative(f, r, h=1e-6):
    return (f(r + h) - f(r - h)) / (2 * h)


def neighbours(re):
    reach = int(np.ceil(re))
    for a, b, c in itertools.product(range(-reach, reach + 1), repeat=3):
        r = np.sqrt(a * a + b * b + c * c)
        if 0 < r < re:
            yield np.array([a, b, c]), r


def smallest_eigenvalue(f, re, samples=9):
    shells = []
    for offset, r in neighbours(re):
        n = offset / r
        nn = np.outer(n, n)
        shells.append((offset, derivative(f, r) * nn + f(r) / r * (np.eye(3) - nn)))
    worst, where = np.inf, None
    ks = np.linspace(0, np.pi, samples)
    for k in itertools.product(ks, ks, ks):
        k = np.array(k)
        d = np.zeros((3, 3))
        for offset, stiffness in shells:
            d -= stiffness * (1 - np.cos(k @ offset))
        value = np.linalg.eigvalsh(d).min()
        if value < worst:
            worst, where = value, k
    return worst, where


def layer_shear_push(f, re):
    """sum over the neighbours in odd layers of f'(r) n_x^2 + f(r)/r (1 - n_x^2), by shell."""
    shells = {}
    for (a, b, c), r in neighbours(re):
        if c % 2 == 0:
            continue
        nx2 = a * a / (r * r)
        key = (abs(a), abs(b), abs(c))
        shells[key] = shells.get(key, 0.0) + derivative(f, r) * nx2 + f(r) / r * (1 - nx2)
    return sum(shells.values()), shells


def report(name, f, re):
    value, k = smallest_eigenvalue(f, re)
    push, shells = layer_shear_push(f, re)
    by_shell = ", ".join(f"{s}: {v:+.2f}" for s, v in sorted(shells.items()))
    print(f"{name:34s} smallest eigenvalue {value:+.3f} at k/pi = {np.round(k / np.pi, 2)}; "
          f"alternate-layer push {push:+.3f} ({by_shell})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--re", type=float, default=2.1, help="the gradient's support radius, l0")
    parser.add_argument("--family", action="store_true", help="also scan f = r^m (1 - r/re)^n")
    args = parser.parse_args()
    report(f"eq. 3, W/r at {args.re}", eq3_kernel(args.re), args.re)
    report("eq. 3, W/r at 1.2", eq3_kernel(1.2), 1.2)
    report(f"Wendland r (1 - r/re)^3 at {args.re}", power_shape(args.re, 1, 3), args.re)
    if args.family:
        for m in (-1, -0.5, 0, 0.5, 1):
            for n in (2, 3, 4, 5, 6):
                report(f"r^{m} (1 - r/re)^{n}", power_shape(args.re, m, n), args.re)


if __name__ == "__main__":
    main()
