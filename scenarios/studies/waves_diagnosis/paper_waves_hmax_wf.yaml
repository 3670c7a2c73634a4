# paper_waves_hmax.yaml with the wave filter at its peak frequency 0.40 sqrt(g / 1.34) = 1.08 rad/s.
base: paper_waves_hmax.yaml
name: waves-hmax-wf
sensors: {wave_filter_omega: 1.08, wave_filter_zeta: 0.1}
