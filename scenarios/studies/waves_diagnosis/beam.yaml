# Beam sea: 400 m eastward, waves from the north on the port beam.
base: base.yaml
name: diag-beam
mission: {waypoints: [[0, 0], [0, 400]]}
