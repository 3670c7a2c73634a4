# The paper's two wave cases on the Derde Haven route, without and with the wave filter, one
# repetition each (seed 1; the paper suite's rep0):
#   build/bin/usvsim bench scenarios/studies/waves_diagnosis/suite_paper.yaml --out /tmp/wd/paper
name: waves-diagnosis-paper
repetitions: 1
seed: 1
cases:
  - {name: waves, scenario: ../../paper/waves.yaml}
  - {name: waves_wf, scenario: paper_waves_wf.yaml}
  - {name: current_waves, scenario: ../../paper/current_waves.yaml}
  - {name: current_waves_wf, scenario: paper_current_waves_wf.yaml}
controllers:
  - {name: adrc, file: ../../paper/controllers/adrc.yaml}
  - {name: pid, file: ../../paper/controllers/pid.yaml}
