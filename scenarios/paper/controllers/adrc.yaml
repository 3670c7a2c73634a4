# adrc gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py adrc --jobs 2 --lambda-ah 0.01 --start tune-out/adrc_l0/best.yaml --out tune-out
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0.01 m/Ah; delay compensation on; 80 evaluations;
# a run fails above 0.03 m/s speed shortfall or 0.1 of path time with a stern thruster at a limit (best: 0.051).
# start J = 0.1477 (xte 0.1102 m, 3.749 motor Ah) -> best J = 0.1345 (xte 0.1112 m, 2.335 motor Ah), 2026-12-16.
# The paper suite's ADRC (the tuning with the stern-saturation constraint). prefilter: false is
# explicit: configs of one plugin merge key by key through `base:`. The retune with the ESO
# measurement prefilter is adrc_prefilter.yaml (a fourth controller in suite.yaml): better in calm
# water and the current (README, docs/TUNING.md).
controller:
  plugin: adrc
  config: {prefilter: false, heading: {b0_scale: 1, c: 1, delta: 0.05, h1: 0.75, r0: 0.1, r1: 0.6, wo: 6}, lateral: {b0_scale: 1, c: 0.0625, delta: 0.2, h1: 2.5, r0: 0.4, r1: 0.05, wo: 0.5}, surge: {b0_scale: 2, delta: 0.4, kp: 4, r0: 0.15, wo: 8}}
