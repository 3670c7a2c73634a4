# Sensitivity to the reading of the paper's "maximum wave height of 2.5 m at sea state 4"
# (reference/paper.tex, "Simulated Experiment"; docs/WAVES.md). The paper case uses Hs = 2.5 m,
# the top of Douglas/WMO sea state 4 (WMO code table 3700: 1.25-2.5 m, a SIGNIFICANT height).
# Read as the largest single wave instead, H_max = 2.5 m gives Hs = 2.5 / 1.86 = 1.34 m
# (Rayleigh-distributed heights: the most probable largest of N = 1000 waves is
# H_s sqrt(ln N / 2) = 1.86 H_s; Longuet-Higgins 1952, J. Marine Res. 11). Tp from the PM
# relation w_p = 0.40 sqrt(g / Hs): 5.8 s. A study case only; the paper case is unchanged.
base: ../../paper/waves.yaml
name: waves-hmax
environment:
  waves: {spectrum: pierson-moskowitz, hs: 1.34, from_deg: 0, components: 64}
