name: m
quays: []
routes:
  "r\x85": {waypoints: [[0, 0], [1, 0]]}
