# The tuning variants of docs/TUNING.md side by side on the two cases they were tuned on:
# J = RMS XTE + 0.01 m/Ah x motor Ah (adrc, pid: the main suite's controllers), XTE only
# (lambda = 0: *_xte), tuned with the delay compensator off (*_nodc), ADRC as tuned without
# the stern-saturation constraint (adrc_unconstrained), and ADRC re-tuned with the constraint
# and the ESO measurement prefilter (adrc_prefilter*; adrc, adrc_xte and adrc_nodc have no
# prefilter). Changes are against `pid`.
#   build/bin/usvsim bench scenarios/paper/suite_tunings.yaml --out bench-tunings
name: paper-tunings
repetitions: 5
seed: 1
cases:
  - {name: calm, scenario: calm.yaml}
  - {name: current, scenario: current.yaml}
controllers:
  - {name: adrc, file: controllers/adrc.yaml}
  - {name: pid, file: controllers/pid.yaml}
  - {name: adrc_xte, file: controllers/adrc_xte.yaml}
  - {name: pid_xte, file: controllers/pid_xte.yaml}
  - {name: adrc_nodc, file: controllers/adrc_nodc.yaml}
  - {name: pid_nodc, file: controllers/pid_nodc.yaml}
  - {name: adrc_unconstrained, file: controllers/adrc_unconstrained.yaml}
  - {name: adrc_prefilter, file: controllers/adrc_prefilter.yaml}
  - {name: adrc_prefilter_xte, file: controllers/adrc_prefilter_xte.yaml}
