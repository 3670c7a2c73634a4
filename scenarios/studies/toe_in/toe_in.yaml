# Toe-in sweep (tools/toe_in_sweep.py): the paper's calm case, cut to its first 240 s (the
# first legs and corners of the Derde Haven route), with the current gains of
# scenarios/paper/controllers/. The script overlays a copy of the V2500 asset with the stern
# thrusters toed in by alpha = 0 ... 12 deg, the mixer (paper | exact) and the controller.
base: ../../paper/calm.yaml
name: toe-in-sweep
simulation:
  duration: 240
output:
  telemetry_rate: 10
