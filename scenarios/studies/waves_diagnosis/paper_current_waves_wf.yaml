# The paper's current + wave case (scenarios/paper/current_waves.yaml) with the wave filter.
base: ../../paper/current_waves.yaml
name: current-waves-wf
sensors: {wave_filter_omega: 0.79, wave_filter_zeta: 0.1}
