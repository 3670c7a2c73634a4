# adrc_unconstrained: the ADRC gains the same procedure gives WITHOUT the stern-saturation
# constraint (--max-stern-saturation): stage 2 (lambda 0.01) of that tuning, kept as a variant
# to show the trade-off: better tracking, stern thrusters at a limit
# about 42 % of the time (surge ESO noise amplification, docs/TUNING.md). Its original header:
# adrc gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py adrc --jobs 2 --lambda-ah 0.01 --start tune-out/adrc_l0/best.yaml --out tune-out
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0.01 m/Ah; delay compensation on; 80 evaluations.
# start J = 0.0507 (xte 0.0284 m, 2.225 motor Ah) -> best J = 0.0461 (xte 0.0254 m, 2.073 motor Ah), 2026-12-16.
# prefilter: false is explicit: a controller file overlays the case's base chain, and configs of
# one plugin merge key by key.
controller:
  plugin: adrc
  config: {prefilter: false, heading: {b0_scale: 4, c: 4, delta: 0.1, h1: 3, r0: 0.2, r1: 0.6, wo: 12}, lateral: {b0_scale: 1, c: 0.5, delta: 0.05, h1: 1.25, r0: 0.4, r1: 0.1, wo: 2}, surge: {b0_scale: 0.25, delta: 0.05, kp: 1, r0: 0.3, wo: 16}}
