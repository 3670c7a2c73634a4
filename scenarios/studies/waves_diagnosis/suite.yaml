# Straight-leg diagnosis suite (docs/WAVES.md): head, beam and following SS4 legs, ADRC and
# PID with the paper's gains, one repetition (seed 1):
#   build/bin/usvsim bench scenarios/studies/waves_diagnosis/suite.yaml --out /tmp/wd/legs
name: waves-diagnosis
repetitions: 1
seed: 1
cases:
  - {name: head, scenario: head.yaml}
  - {name: beam, scenario: beam.yaml}
  - {name: following, scenario: following.yaml}
controllers:
  - {name: adrc, file: ../../paper/controllers/adrc.yaml}
  - {name: pid, file: ../../paper/controllers/pid.yaml}
