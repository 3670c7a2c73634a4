# Shared base of the paper's four disturbance cases (reference/paper.tex, "Simulated
# Experiment"): the V2500-like vessel on the Derde Haven route at the mission speed of
# 1.4 m/s, L1 guidance with crab compensation, controllers at 20 Hz on noisy GNSS/IMU
# measurements (sigma 0.01 m), the paper's control mixer and delay compensator. Each case
# file sets `base: base.yaml` and adds its disturbances; the controller defaults to ADRC
# (controllers/adrc.yaml) and a suite overlays controllers/pid.yaml for the baseline.
base: controllers/adrc.yaml
name: paper-base
description: ADRC vs PID trajectory tracking in the Derde Haven (paper reproduction)
seed: 1
vessel: ../../assets/vessels/v2500.yaml
simulation:
  dt: 0.01
  duration: 1200            # s, upper bound; runs stop at the end of the path
  stop_at_path_end: true
  controller_period: 0.05   # 20 Hz
sensors:
  position_sigma: 0.01      # m, paper: +-0.01 m GNSS/IMU fusion
  heading_sigma_deg: 0.1
  velocity_sigma: 0.01
  yaw_rate_sigma: 0.002
mission:
  map: ../../assets/maps/derde_haven.yaml
  route: paper
  speed: 1.4                # m/s, paper
  turning_radius: auto
guidance:
  law: l1                   # Park, Deyst & How on the course over ground (guidance.hpp)
  l1_period: 20             # s, PX4 default; L1 = damping * period * V / pi = 6.7 m at 1.4 m/s
  l1_damping: 0.75
  crab: true                # heading = course setpoint - drift angle: crabs in the current
# Allocation: exact constrained allocation on the real thruster geometry (allocation.hpp;
# mixer: paper is the paper's small-angle mixer as printed, kept for comparison:
# scenarios/studies/toe_in/) and the paper's delay compensator with its tau_d, as a filtered
# lead of noise gain lead_ratio. delay_compensation is left to the controller fragments
# (controllers/*.yaml may set allocation.delay_compensation; default true), so that it is
# per controller in a suite.
allocation:
  mixer: exact
  tau_d: [0.5, 0.5, 0.25]   # s, paper
  lead_ratio: 1.5
output:
  telemetry_rate: 10
