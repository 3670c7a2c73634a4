# Harbour map: a basin in the spirit of the Derde Haven (third harbour) of Scheveningen,
# the Netherlands, where the paper's USV trajectory was run (reference/paper.tex, section
# "Simulated experiments", figure "In-harbour trajectory").
#
# APPROXIMATION. The paper's map figure is not available, so this geometry is NOT a survey of
# the real harbour: it is an idealised elongated basin of the size the paper implies (a few
# hundred metres long, about 150 m wide), with straight quay walls. The real basin's
# orientation is not reproduced either: the long axis is laid exactly east-west so that the
# route's legs run along the four cardinal directions and a disturbance coming from the
# north meets the vessel head-on (northbound legs), from astern (southbound), from port
# (eastbound) and from starboard (westbound).
#
# Frame: NED world frame N, metres. x = north, y = east. Origin (0, 0) = the south-west
# corner of the basin's water: where the west quay (head of the basin) meets the south quay.
# Water: 0 < x < 150 (150 m wide, north-south), 0 < y < 450 (450 m long, east-west); the east
# end opens through a 60 m entrance between two pier heads (45 < x < 105) towards the rest of
# the harbour, which is not modelled. Quays are land polygons (closed implicitly); their outer
# extent (40 m of land) only matters for drawing.
name: derde_haven
description: >-
  Idealised Derde Haven, Scheveningen: 450 m x 150 m basin, long axis east-west, entrance at
  the east end; approximate geometry (the paper's figure is not available).
origin: >-
  (0, 0) = south-west corner of the basin water (west quay meets south quay); x north, y east,
  metres (NED).

quays:
  - name: south_quay
    vertices: [[0, -40], [0, 450], [-40, 450], [-40, -40]]
  - name: north_quay
    vertices: [[150, -40], [190, -40], [190, 450], [150, 450]]
  - name: west_quay
    vertices: [[0, -40], [150, -40], [150, 0], [0, 0]]
  - name: south_pier_head
    vertices: [[-40, 450], [45, 450], [45, 480], [-40, 480]]
  - name: north_pier_head
    vertices: [[105, 450], [190, 450], [190, 480], [105, 480]]
  - name: north_jetty          # finger pier from the north quay, 25 m long
    vertices: [[125, 395], [150, 395], [150, 405], [125, 405]]
  - name: south_pontoon        # moored pontoon along the south quay
    vertices: [[0, 340], [6, 340], [6, 420], [0, 420]]

routes:
  # The paper-like route: straight legs joined by three 90 deg corners and two acute turns
  # (about 41 deg between the legs, a heading change of 139 deg), legs heading S, E, N, W,
  # SE and W. Waypoint polyline 849 m; after filleting with the auto radius at 1.4 m/s
  # (R = 7.84 m, rule in engine/planning/include/usvsim/path.hpp) the path is about 793 m long and
  # stays at least 25 m from every quay (tests/unit/map.cpp checks >= 20 m).
  paper:
    description: >-
      Derde Haven test trajectory (approximation of the paper's): south, east, north, west,
      an acute turn to the south-east, an acute turn back to the west.
    speed: 1.4                 # m/s, the paper's mission speed
    waypoints:
      - [125, 40]              # start, heading south
      - [30, 40]               # 90 deg turn to the east
      - [30, 300]              # 90 deg turn to the north
      - [120, 300]             # 90 deg turn to the west
      - [120, 170]             # acute turn (139 deg, to port) to the south-east
      - [55, 245]              # acute turn (139 deg, to starboard) to the west
      - [55, 70]               # end
  # A short route for quick tests: a straight, one 90 deg corner and one acute turn
  # (141 deg heading change); about 188 m after filleting at R = 7.84 m.
  short:
    description: east, 90 deg turn to the north, acute turn to the south-west
    speed: 1.4
    waypoints:
      - [30, 40]
      - [30, 120]
      - [95, 120]
      - [40, 75]
