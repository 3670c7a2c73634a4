# The paper's wave case with Hs = 1.34 m (H_max = 2.5 m reading), without and with the filter:
#   build/bin/usvsim bench scenarios/studies/waves_diagnosis/suite_hmax.yaml --out /tmp/wd/hmax
name: waves-diagnosis-hmax
repetitions: 5
seed: 1
cases:
  - {name: waves_hmax, scenario: paper_waves_hmax.yaml}
  - {name: waves_hmax_wf, scenario: paper_waves_hmax_wf.yaml}
controllers:
  - {name: adrc, file: ../../paper/controllers/adrc.yaml}
  - {name: pid, file: ../../paper/controllers/pid.yaml}
