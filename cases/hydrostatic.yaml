# Still water in the sway tank of Yang, Tang & Wan section 3.1.1 (no motion).
# Expected probe pressure at P: rho g (d - z) = 1000 * 9.81 * (0.25 - 0.0575) = 1888 Pa.
tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.0125}
time: {end: 1.5, dt: 1.0e-3}
probes:
  P: [0.0, 0.175, 0.0575]
output: {dir: out/hydrostatic}
# The paper's scheme (eq. 5, Laplacian at 4.01 l0, P = 0 on the surface particles): the still water of issue 11's per-step timing targets
# (benchmarks/step_targets.sh), comparable with every timing in docs/performance.md.
mps: {re_gradient: 2.1, re_laplacian: 4.01, gamma: 0.01, gradient: conservative, surface_condition: particles}
ppe: {ksp_rtol: 1.0e-8}
