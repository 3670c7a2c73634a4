#!/usr/bin/python3
"""Reference numbers for tests/unit/hydro_3dof.cpp from Fossen's otter.py, planar subset.

usage: tools/otter_reference.py PVS_ROOT > tests/data/otter_py_reference.csv
PVS_ROOT: a checkout of github.com/cybergalactic/PythonVehicleSimulator (otter.py of commit
61a8f411, 2024-03-11). Needs numpy only.

The Otter's parameters (M, MA, D, lever arms, propeller coefficients, T_n, crossFlowDrag, m2c)
are taken from an instance of otter.py's class and its gnc.py functions, unchanged. The
equations are otter.py's `dynamics` restricted to the horizontal plane (w = p = q = 0 and
phi = theta = 0: rows and columns surge, sway, yaw of its 6-DOF matrices), integrated with the
classical RK4 at dt = 1 ms together with the propeller shaft speeds (otter.py's forward Euler
at its own 20 ms would add an integration error of its own). Commands are thrusts (N), turned
into shaft-speed setpoints n_c = sign(T) sqrt(|T| / k), k = k_pos or k_neg, as usvsim does.
Output: t and otter.py's eta (x, y, psi: the origin CO = midship) and nu (u, v, r at CO).
"""
import math
import os
import sys

import numpy as np

PROGRAM = [(0.0, (60.0, 60.0)), (8.0, (80.0, 40.0)), (16.0, (40.0, 90.0)), (24.0, (-30.0, 30.0)),
           (30.0, (50.0, 50.0))]
T_END = 36.0
DT = 0.001
V_CURRENT, BETA_CURRENT_DEG = 0.3, 60.0  # otter.py's current: speed, direction it flows to


def main():
    root = sys.argv[1]
    sys.path.insert(0, os.path.join(root, "src"))
    from python_vehicle_simulator.lib.gnc import crossFlowDrag, m2c, Smtrx
    from python_vehicle_simulator.vehicles.otter import otter

    o = otter("stepInput", 0.0, V_CURRENT, BETA_CURRENT_DEG, 0.0)
    idx = [0, 1, 5]
    M3inv = np.linalg.inv(o.M[np.ix_(idx, idx)])

    def command(t):
        c = PROGRAM[0][1]
        for t0, cmd in PROGRAM:
            if t >= t0:
                c = cmd
        return [math.copysign(math.sqrt(abs(T) / (o.k_pos if T > 0 else o.k_neg)), T) for T in c]

    def deriv(x, n_c):
        psi = x[2]
        nu = np.array([x[3], x[4], 0.0, 0.0, 0.0, x[5]])
        n = x[6:8]
        u_c = o.V_c * math.cos(o.beta_c - psi)
        v_c = o.V_c * math.sin(o.beta_c - psi)
        nu_r = nu - np.array([u_c, v_c, 0, 0, 0, 0])
        Dnu_c = np.array([nu[5] * v_c, -nu[5] * u_c, 0, 0, 0, 0])
        CRB_CG = np.zeros((6, 6))
        CRB_CG[0:3, 0:3] = o.m_total * Smtrx(nu[3:6])
        CRB_CG[3:6, 3:6] = -Smtrx(np.matmul(o.Ig, nu[3:6]))
        C = o.H_rg.T @ CRB_CG @ o.H_rg + m2c(o.MA, nu_r)
        thrust = [o.k_pos * ni * abs(ni) if ni > 0 else o.k_neg * ni * abs(ni) for ni in n]
        tau = np.array([thrust[0] + thrust[1], 0, 0, 0, 0, -o.l1 * thrust[0] - o.l2 * thrust[1]])
        tau_damp = -np.matmul(o.D, nu_r)
        tau_damp[5] -= 10 * o.D[5, 5] * abs(nu_r[5]) * nu_r[5]
        s = tau + tau_damp + crossFlowDrag(o.L, o.B_pont, o.T, nu_r) - np.matmul(C, nu_r)
        nd = Dnu_c[idx] + M3inv @ s[idx]
        c, sn = math.cos(psi), math.sin(psi)
        return np.array([c * x[3] - sn * x[4], sn * x[3] + c * x[4], x[5], nd[0], nd[1], nd[2],
                         (n_c[0] - n[0]) / o.T_n, (n_c[1] - n[1]) / o.T_n])

    x = np.zeros(8)
    print(f"# made by: /usr/bin/python3 tools/otter_reference.py PVS_ROOT > "
          f"tests/data/otter_py_reference.csv, PVS_ROOT = PythonVehicleSimulator at 61a8f411 "
          f"(otter.py of 2024-03-11): planar subset, RK4 dt = {DT} s; current {V_CURRENT} m/s to "
          f"{BETA_CURRENT_DEG} deg; program (t, [left, right] N) {PROGRAM}")
    print("t,x,y,psi,u,v,r")
    steps = int(round(T_END / DT))
    for k in range(steps + 1):
        t = k * DT
        if k % 1000 == 0:
            print(f"{t:.1f},{x[0]:.9f},{x[1]:.9f},{x[2]:.9f},{x[3]:.9f},{x[4]:.9f},{x[5]:.9f}")
        if k == steps:
            break
        n_c = command(t)
        k1 = deriv(x, n_c)
        k2 = deriv(x + 0.5 * DT * k1, n_c)
        k3 = deriv(x + 0.5 * DT * k2, n_c)
        k4 = deriv(x + DT * k3, n_c)
        x = x + DT / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return 0


if __name__ == "__main__":
    sys.exit(main())
