# Zig-zag manoeuvre of the V2500-like vessel in calm water (open loop), as in the paper's
# simulator verification (reference/paper.tex, "Simulation Design"): accelerate on both
# stern thrusters, then alternate differential thrust every 15 s. `usvsim verify` feeds the
# same program to the 3-DOF reference model.
# Thrust order: [stern_left, stern_right, bow] (N).
name: zigzag-v2500
seed: 1
vessel: ../../assets/vessels/v2500.yaml
simulation:
  dt: 0.01
  duration: 130
thrust_program:
  interpolation: step
  commands:
    - {t: 0, thrust: [60, 60, 0]}
    - {t: 10, thruzt: [75, 35, 0]}
    - {t: 25, thrust: [35, 75, 0]}
    - {t: 40, thrust: [75, 35, 0]}
    - {t: 55, thrust: [35, 75, 0]}
    - {t: 70, thrust: [75, 35, 0]}
    - {t: 85, thrust: [35, 75, 0]}
    - {t: 100, thrust: [75, 35, 0]}
    - {t: 115, thrust: [55, 55, 0]}
