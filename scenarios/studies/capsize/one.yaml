# One run of the capsize study (docs/studies/capsize.md): set seed and --filter, e.g.
#   USVSIM_ROLL_DIAG=1 build/bin/usvsim bench scenarios/studies/capsize/one.yaml \
#       --filter waves/adrc --no-figures --out /tmp/cap9   (with roll_diag.patch applied)
name: capsize
repetitions: 1
seed: 9
cases:
  - {name: waves, scenario: ../../paper/waves.yaml}
  - {name: current_waves, scenario: ../../paper/current_waves.yaml}
controllers:
  - {name: adrc, file: ../../paper/controllers/adrc.yaml}
  - {name: pid, file: ../../paper/controllers/pid.yaml}
