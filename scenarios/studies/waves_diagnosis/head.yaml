# Head sea: 400 m northward, into the waves.
base: base.yaml
name: diag-head
mission: {waypoints: [[0, 0], [400, 0]]}
