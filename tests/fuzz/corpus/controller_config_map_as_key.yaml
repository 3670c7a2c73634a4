# pid gains from th(xte 0.0556 m, 2.373 motor Ah), 2026-12-16.
controller:
  plugin: pid
  config: {heading: {kd: 180, ki: 0.5, kp: 140, tf: 1.6, tt: 3}, lateral: {kd: 25, ki: 8, kp: 120, tf: 0.3, tt: 10}, surge, {ki: 25, kp: 800, tf: 0.2, tt: 2}}
