# pid gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py pid --jobs 2 --lambda-ah 0.01 --no-delay-comp --start tune-out/pid_l0_nodc/best.yaml --out tune-out
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0.01 m/Ah; delay compensation off; 80 evaluations;
# a run fails above 0.03 m/s speed shortfall or 0.1 of path time with a stern thruster at a limit (best: 0.037).
# start J = 0.0789 (xte 0.0535 m, 2.538 motor Ah) -> best J = 0.0753 (xte 0.0491 m, 2.619 motor Ah), 2026-12-16.
controller:
  plugin: pid
  config: {heading: {kd: 180, ki: 0.0625, kp: 140, tf: 0.8, tt: 3}, lateral: {kd: 100, ki: 32, kp: 120, tf: 0.075, tt: 20}, surge: {ki: 50, kp: 400, tf: 0.2, tt: 0.25}}
allocation: {delay_compensation: false}
