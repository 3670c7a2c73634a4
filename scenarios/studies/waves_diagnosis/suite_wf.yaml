# The straight legs of suite.yaml with the wave filter on (docs/WAVES.md):
#   build/bin/usvsim bench scenarios/studies/waves_diagnosis/suite_wf.yaml --out /tmp/wd/legs_wf
name: waves-diagnosis-wf
repetitions: 1
seed: 1
cases:
  - {name: head, scenario: head_wf.yaml}
  - {name: beam, scenario: beam_wf.yaml}
  - {name: following, scenario: following_wf.yaml}
controllers:
  - {name: adrc, file: ../../paper/controllers/adrc.yaml}
  - {name: pid, file: ../../paper/controllers/pid.yaml}
