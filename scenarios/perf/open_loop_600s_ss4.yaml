# Speed reference (docs/BENCHMARKS.md): the same 600 s open-loop run in sea state 4 (PM, 64 components).
base: open_loop_600s.yaml
name: open-loop-600s-ss4
environment:
  waves:
    spectrum: pierson-moskowitz
    sea_state: 4
    components: 64
