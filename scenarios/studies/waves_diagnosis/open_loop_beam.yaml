# Open loop in the beam sea: no controller, no guidance; both stern thrusters at a constant
# 25 N (about 1.4 m/s in calm water), heading east at the start, SS4 from the north. Shows the
# yaw and sway the waves alone cause (docs/studies/waves_diagnosis.md, section 3).
name: diag-open-loop-beam
seed: 1
vessel: ../../../assets/vessels/v2500.yaml
simulation: {dt: 0.01, duration: 300}
initial: {x: 0, y: 0, heading_deg: 90, speed: 1.4}
environment:
  waves: {spectrum: pierson-moskowitz, sea_state: 4, from_deg: 0, components: 64}
thrust_program:
  commands:
    - {t: 0, thrust: [25, 25, 0]}
output: {telemetry_rate: 10}
