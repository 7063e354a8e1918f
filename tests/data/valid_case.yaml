tank: {length: 0.8, width: 0.35, height: 0.5}
fluid: {depth: 0.25}
particles: {spacing: 0.025}
time: {end: 1.0, dt: 1.0e-3}
motion:
  omega: 4.49
  surge: {amplitude: 0.0575}
  roll: {amplitude: 4, phase: 90}
probes:
  P: [0.0, 0.175, 0.0575]
