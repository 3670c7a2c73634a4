# adrc gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py adrc --jobs 2 --lambda-ah 0.01 --no-delay-comp --start tune-out/adrc_l0_nodc/best.yaml --out tune-out
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0.01 m/Ah; delay compensation off; 80 evaluations;
# a run fails above 0.03 m/s speed shortfall or 0.1 of path time with a stern thruster at a limit (best: 0.076).
# start J = 0.1377 (xte 0.1012 m, 3.652 motor Ah) -> best J = 0.1217 (xte 0.0977 m, 2.395 motor Ah), 2026-12-16.
# prefilter: false is explicit: a controller file overlays the case's base chain, and configs of
# one plugin merge key by key.
controller:
  plugin: adrc
  config: {prefilter: false, heading: {b0_scale: 1, c: 4, delta: 0.05, h1: 1.5, r0: 0.1, r1: 0.6, wo: 6}, lateral: {b0_scale: 2, c: 0.0625, delta: 0.05, h1: 1.25, r0: 0.2, r1: 0.2, wo: 0.5}, surge: {b0_scale: 4, delta: 0.025, kp: 4, r0: 0.3, wo: 16}}
allocation: {delay_compensation: false}
