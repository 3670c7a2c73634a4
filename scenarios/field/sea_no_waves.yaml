# Field trial 2 without its waves: the wind and the current of sea.yaml only. Not a row of the
# paper's table; it is there so that the sea trial's wind and current can be read apart from
# the wave model's response to the short waves of sea state 2 (docs/ADRC_MODEL.md).
base: sea.yaml
name: sea_no_waves
environment:
  waves:
    spectrum: none
