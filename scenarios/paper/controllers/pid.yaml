# pid gains from the project's tuning procedure (docs/TUNING.md):
#   /usr/bin/python3 tools/tune.py pid --jobs 2 --lambda-ah 0.01 --start tune-out/pid_l0/best.yaml --out tune-out
# cases scenarios/paper/calm.yaml, scenarios/paper/current.yaml; seeds [1, 2, 3]; lambda = 0.01 m/Ah; delay compensation on; 80 evaluations;
# a run fails above 0.03 m/s speed shortfall or 0.1 of path time with a stern thruster at a limit (best: 0.042).
# start J = 0.0794 (xte 0.0556 m, 2.373 motor Ah) -> best J = 0.0781 (xte 0.0550 m, 2.316 motor Ah), 2026-12-16.
controller:
  plugin: pid
  config: {heading: {kd: 180, ki: 0.0625, kp: 140, tf: 0.8, tt: 3}, lateral: {kd: 50, ki: 8, kp: 120, tf: 0.3, tt: 10}, surge: {ki: 25, kp: 800, tf: 0.2, tt: 2}}
