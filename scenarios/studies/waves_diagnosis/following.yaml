# Following sea: 400 m southward, waves from astern.
base: base.yaml
name: diag-following
mission: {waypoints: [[0, 0], [-400, 0]]}
