# adrc gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py adrc --jobs 2 --lambda-ah 0.01 --no-delay-comp --start tune-out/adrc_l0_nodc/best.yaml --out tune-out
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0.01 m/Ah; delay compensation off; 80 evaluations.
# start J = 0.0807 (xte 0.0553 m, 2.540 motor Ah) -> best J = 0.0470 (xte 0.0244 m, 2.264 motor Ah), 2026-12-16.
controller:
  plugin: adrc
  config: {heading: {b0_scale: 2, c: 8, delta: 0.1, h1: 12, r0: 0.8, r1: 0.15, wo: 12}, lateral: {b0_scale: 1, c: 0.5, delta: 0.2, h1: 0.625, r0: 0.2, r1: 0.4, wo: 4}, surge: {b0_scale: 1, delta: 0.2, kp: 2, r0: 0.3, wo: 8}}
allocation: {delay_compensation: false}
