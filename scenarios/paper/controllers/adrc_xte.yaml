# adrc gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py adrc --jobs 2 --lambda-ah 0 --out tune-out
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0 m/Ah; delay compensation on; 80 evaluations.
# start J = 0.1703 (xte 0.1703 m, 2.815 motor Ah) -> best J = 0.0284 (xte 0.0284 m, 2.225 motor Ah), 2026-12-16.
controller:
  plugin: adrc
  config: {heading: {b0_scale: 4, c: 4, delta: 0.05, h1: 3, r0: 0.2, r1: 1.2, wo: 12}, lateral: {b0_scale: 1, c: 0.5, delta: 0.05, h1: 1.25, r0: 0.2, r1: 0.1, wo: 2}, surge: {b0_scale: 1, delta: 0.05, kp: 2, r0: 0.6, wo: 16}}
