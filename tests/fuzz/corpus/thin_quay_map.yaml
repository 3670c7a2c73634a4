name: thin
quays:
  - name: wall
    vertices: [[40.03, 100], [40.13, 100], [40.13, 200], [40.03, 200]]
routes:
  across: {waypoints: [[0, 150], [80, 150]]}
