# Speed reference (docs/BENCHMARKS.md): 600 s open loop in calm water at dt = 0.01 s, 32 hull sections.
# `build/bin/usvsim run scenarios/perf/open_loop_600s.yaml` prints the real-time factor.
name: open-loop-600s
seed: 1
vessel: ../../assets/vessels/v2500.yaml
simulation:
  dt: 0.01
  duration: 600
thrust_program:
  commands:
    - {t: 0, thrust: [60, 60, 0]}
    - {t: 100, thrust: [70, 50, 0]}
