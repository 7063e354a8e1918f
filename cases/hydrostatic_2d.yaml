# Still water in the x-z plane of the sway tank of Yang, Tang & Wan section 3.1.1 (L 0.8, H 0.5 m,
# depth 0.25 m; tank.dimensions 2: the width and the probe's y are ignored), l0 = 0.0125 m:
# 64 columns, 20 layers, 1 280 fluid particles. Expected probe pressure at P: rho g (d - z) =
# 1000 * 9.81 * (0.25 - 0.0575) = 1888 Pa; scripts/check_run.py hydrostatic checks the first step
# and the mean over 0.3-0.6 s. hydrostatic_coarse.yaml with -tank_dimensions 2 is CI's 2D check.
tank: {dimensions: 2, length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25, density: 1000, viscosity: 1.0e-6}
gravity: 9.81
particles: {spacing: 0.0125}
time: {end: 0.6, dt: 1.0e-3}
probes:
  P: [0.0, 0.175, 0.0575]
output: {dir: out/hydrostatic_2d, progress_every: 100}
ppe: {ksp_rtol: 1.0e-8}
