# Capsize count of the paper's two sea-state-4 cases (docs/studies/capsize.md):
# scenarios/paper/suite_mc.yaml reduced to the wave cases and 10 repetitions
# (seeds 1-10, the first 10 of the Monte Carlo).
name: capsize
repetitions: 10
seed: 1
cases:
  - {name: waves, scenario: ../../paper/waves.yaml}
  - {name: current_waves, scenario: ../../paper/current_waves.yaml}
controllers:
  - {name: adrc, file: ../../paper/controllers/adrc.yaml}
  - {name: pid, file: ../../paper/controllers/pid.yaml}
