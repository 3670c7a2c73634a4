# Diagnosis base (docs/WAVES.md): the paper's wave case (scenarios/paper/base.yaml +
# waves.yaml: V2500, sensors, L1 guidance with crab, exact mixer, delay compensator, ADRC
# gains, PM sea state 4 from the north, 64 components) on one straight leg in open water (no
# map, so no quays). The leg files below set the waypoints; suite.yaml overlays PID.
base: ../../paper/controllers/adrc.yaml
name: waves-diagnosis
seed: 1
vessel: ../../../assets/vessels/v2500.yaml
simulation:
  dt: 0.01
  duration: 330
  stop_at_path_end: true
  controller_period: 0.05
sensors:
  position_sigma: 0.01
  heading_sigma_deg: 0.1
  velocity_sigma: 0.01
  yaw_rate_sigma: 0.002
mission:
  speed: 1.4
  turning_radius: auto
  waypoints: [[0, 0], [0, 400]]
guidance:
  law: l1
  l1_period: 20
  l1_damping: 0.75
  crab: true
allocation:
  mixer: exact
  tau_d: [0.5, 0.5, 0.25]
  lead_ratio: 1.5
environment:
  waves:
    spectrum: pierson-moskowitz
    sea_state: 4
    from_deg: 0
    components: 64
output:
  telemetry_rate: 10
