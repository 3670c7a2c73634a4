# adrc gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py adrc --prefilter --lambda-ah 0.01 --start tune-out/adrc_l0_pf/best.yaml --jobs 1 --out tune-out
# (run 2026-12-16 as: /usr/bin/python3 tools/tune.py adrc --prefilter --lambda-ah 0.01 --start /tmp/eso6/tune2/adrc_l0_pf/best.yaml --usvsim /tmp/eso6/tb2/bin/usvsim --jobs 1 --out /tmp/eso6/tune2;
#  /tmp/eso6/tb2 was a copy of build/bin/usvsim and build/lib of the build of commit 8b7b65c (later commits change comments and docs only), so that
#  rebuilding during the search could not change it; docs/TUNING.md)
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0.01 m/Ah; delay compensation on; 80 evaluations;
# a run fails above 0.03 m/s speed shortfall or 0.1 of path time with a stern thruster at a limit (best: 0.098).
# start J = 0.1521 (xte 0.1145 m, 3.767 motor Ah) -> best J = 0.0842 (xte 0.0599 m, 2.432 motor Ah), 2026-12-16.
controller:
  plugin: adrc
  config: {prefilter: true, heading: {b0_scale: 2, c: 4, delta: 0.2, h1: 3, r0: 0.1, r1: 0.6, wf: 80, wo: 6}, lateral: {b0_scale: 1, c: 0.5, delta: 0.4, h1: 2.5, r0: 0.1, r1: 0.1, wf: 10, wo: 2}, surge: {b0_scale: 0.5, delta: 0.05, kp: 4, r0: 0.075, wf: 20, wo: 16}}
