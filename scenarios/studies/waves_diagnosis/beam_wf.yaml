# The beam leg with the optional wave filter on the measured velocities (sensors.hpp):
# a notch at the sea's peak frequency, w_p = 0.40 sqrt(g / Hs) = 0.79 rad/s for Hs 2.5 m.
base: beam.yaml
name: diag-beam-wf
sensors: {wave_filter_omega: 0.79, wave_filter_zeta: 0.1}
