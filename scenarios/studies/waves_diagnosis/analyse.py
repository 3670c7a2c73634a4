#!/usr/bin/python3
"""Split the cross-track error of every run of a bench output into its low-frequency
(< 0.3 rad/s) and wave-frequency (>= 0.3 rad/s) parts (docs/WAVES.md).

usage: /usr/bin/python3 scenarios/studies/waves_diagnosis/analyse.py BENCH_OUT [BENCH_OUT...]

The split is an ideal (FFT brick-wall) filter on the XTE of the true position after the first
30 s; 0.3 rad/s is the L1 guidance loop's natural frequency (2 pi / 20 s), far below the
SS4 spectrum, whose energy below 0.5 omega_p = 0.4 rad/s is 2e-9 of m0 (PM: exp(-1.25 * 2^4)). Also prints the
heading's standard deviation, the stern/bow saturation fractions and quay collisions."""
import glob
import json
import sys

import numpy as np


def load(f):
    with open(f) as fh:
        head = fh.readline().strip().split(',')
    a = np.loadtxt(f, delimiter=',', skiprows=1)
    return {k: a[:, i] for i, k in enumerate(head)}


for out in sys.argv[1:]:
    print(f"== {out}")
    for d in sorted(glob.glob(out + '/runs/*/*/rep0')):
        T = load(d + '/telemetry.csv')
        s = json.load(open(d + '/summary.json'))
        t, x = T['t[s]'], T['xte[m]']
        m = t > 30.0
        x, t = x[m], t[m]
        X = np.fft.rfft(x - x.mean())
        w = 2 * np.pi * np.fft.rfftfreq(len(x), t[1] - t[0])
        lf = np.fft.irfft(X * (w < 0.3), len(x)) + x.mean()
        wf = np.fft.irfft(X * (w >= 0.3), len(x))
        yaw = np.unwrap(T['yaw[rad]'][m])
        sat = s['saturation_fraction']
        case, ctrl = d.split('/')[-3], d.split('/')[-2]
        print(f"{case:>14} {ctrl:>5}: rms {np.sqrt(np.mean(x ** 2)):6.3f} m  LF {np.sqrt(np.mean(lf ** 2)):6.3f}"
              f"  WF {np.sqrt(np.mean(wf ** 2)):6.3f}  mean {x.mean():6.2f}  yaw std {np.degrees(yaw.std()):6.1f} deg"
              f"  sat stern {0.5 * (sat[0] + sat[1]):.2f} bow {sat[2]:.2f}  quay {s['collisions']}"
              f"  {'done' if s['completed'] else 'NOT DONE'}")
