# The paper's wave case (scenarios/paper/waves.yaml, unchanged) with the optional wave filter.
base: ../../paper/waves.yaml
name: waves-wf
sensors: {wave_filter_omega: 0.79, wave_filter_zeta: 0.1}
