# Does the ESO measurement prefilter make adrc_prefilter leave the route in the wave cases?
# (docs/studies/guidance_in_waves.md.) The same gains with
# the prefilter on and off, 40 seeds (1-40; the paper suite's five are 1-5):
#   build/bin/usvsim bench scenarios/studies/waves_diagnosis/suite_prefilter.yaml --jobs 2 \
#       --no-figures --out /tmp/wd/prefilter
# The guidance's fold rule keeps the L1 reference point from skipping the route's fold, and no
# run of this suite stops at the time limit.
name: waves-diagnosis-prefilter
repetitions: 40
seed: 1
cases:
  - {name: waves, scenario: ../../paper/waves.yaml}
  - {name: current_waves, scenario: ../../paper/current_waves.yaml}
controllers:
  - {name: pf, file: ../../paper/controllers/adrc_prefilter.yaml}
  - {name: nopf, file: controllers/adrc_prefilter_off.yaml}
