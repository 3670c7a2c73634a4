# The k_ff study (docs/ADRC_MODEL.md; the paper's future work: "scaling the feedforward term"): the
# tuned adrc_model on the paper's current case (0.5 m/s from the north), with the fraction
# k_ff of its ESO's disturbance estimate that is fed forward set to 0, 0.25, 0.5, 0.75 and 1,
# in all three channels (all_*) and in the heading and lateral loops only (hl_*, surge at 1).
# k_ff = 1 is the tuned controller itself. The controller overlays are in controllers/. Changes are against PID, as in the paper suite.
#   build/bin/usvsim bench scenarios/studies/kff/suite.yaml --out bench-kff
# (about a minute on the 2-core build machine; docs/ADRC_MODEL.md has the results.)
name: kff
repetitions: 5
seed: 1
cases:
  - {name: current, scenario: ../../paper/current.yaml}
controllers:
  - {name: pid, file: ../../paper/controllers/pid.yaml}
  - {name: all_0, file: controllers/all_0.yaml}
  - {name: all_025, file: controllers/all_025.yaml}
  - {name: all_05, file: controllers/all_05.yaml}
  - {name: all_075, file: controllers/all_075.yaml}
  - {name: all_1, file: controllers/all_1.yaml}
  - {name: hl_0, file: controllers/hl_0.yaml}
  - {name: hl_025, file: controllers/hl_025.yaml}
  - {name: hl_05, file: controllers/hl_05.yaml}
  - {name: hl_075, file: controllers/hl_075.yaml}
