# The paper's field trials (reference/paper.tex, "Field Experiments", table "Experimental
# conditions of field trials") as simulated cases: the same waypoints as the simulated
# experiment (the paper: "replicating the trajectory, defined by the same waypoints"), with the
# wider turns the trials needed ("safety constraints required wider turns"). The paper gives no
# field radius; we take 15 m, about twice the simulation's auto radius of 7.84 m at 1.4 m/s
# (R = U^2 / 0.25 m/s^2, engine/planning/include/usvsim/path.hpp), i.e. half the lateral acceleration.
# Everything else (vessel, sensors, guidance, allocation, controller period) is the paper
# suite's base. docs/ADRC_MODEL.md states the interpretation of the table.
base: ../paper/base.yaml
name: field-base
description: the paper's field trials in simulation (Scheveningen harbour and at sea)
mission:
  turning_radius: 15
