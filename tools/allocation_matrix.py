#!/usr/bin/python3
"""Run the paper's calm and current cases for ADRC and PID with the paper / exact mixer and
the delay compensator on / off (with the gains in scenarios/paper/controllers/), and print
one line per run from summary.json: RMS XTE, battery, the stern thrusters' at-limit fraction
(the larger of the two) and the bow thruster's.

  /usr/bin/python3 tools/allocation_matrix.py [--usvsim build/bin/usvsim] [--root .]
      [--seeds 1] [--mixers paper,exact] [--cases calm,current]
"""
import argparse
import json
import os
import subprocess
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--usvsim", default="build/bin/usvsim")
    ap.add_argument("--root", default=".", help="project root holding scenarios/paper")
    ap.add_argument("--seeds", default="1")
    ap.add_argument("--mixers", default="paper,exact")
    ap.add_argument("--dc", default="1,0")
    ap.add_argument("--cases", default="calm,current")
    ap.add_argument("--controllers", default="adrc,pid")
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    tmp = tempfile.mkdtemp(prefix="usvsim_alloc_")
    print("case     ctrl mixer dc seed  rms_xte[m] battery[Ah] stern_sat bow_sat")
    for case in a.cases.split(","):
        for ctrl in a.controllers.split(","):
            for mixer in a.mixers.split(","):
                for dc in a.dc.split(","):
                    for seed in a.seeds.split(","):
                        name = f"{case}_{ctrl}_{mixer}_dc{dc}_s{seed}"
                        scen = os.path.join(tmp, name + ".yaml")
                        lines = [f"base: {root}/scenarios/paper/{case}.yaml"]
                        # The controller file last: as in a suite, it overlays the case.
                        lines.append(f"controller: null")
                        with open(scen, "w") as f:
                            f.write("\n".join(lines) + "\n")
                        # Build the scenario as case + controller overlay + allocation.
                        with open(scen, "w") as f:
                            f.write(f"base: {root}/scenarios/paper/{case}.yaml\n")
                            ctrl_file = f"{root}/scenarios/paper/controllers/{ctrl}.yaml"
                            with open(ctrl_file) as c:
                                body = [l for l in c.read().splitlines()
                                        if l.strip() and not l.lstrip().startswith("#")]
                            f.write("\n".join(body) + "\n")
                            f.write(f"allocation: {{mixer: {mixer}, "
                                    f"delay_compensation: {'true' if dc == '1' else 'false'}}}\n")
                        out = os.path.join(tmp, name)
                        r = subprocess.run([a.usvsim, "run", scen, "--out", out, "--seed", seed,
                                            "-q"], capture_output=True, text=True)
                        if r.returncode != 0:
                            print(name, "FAILED", r.stderr.strip()[:200])
                            continue
                        s = json.load(open(os.path.join(out, "summary.json")))
                        sat = s["saturation_fraction"]
                        print(f"{case:8s} {ctrl:4s} {mixer:5s} {dc:2s} {seed:4s} "
                              f"{s['rms_xte_m']:10.4f} {s['battery_Ah']:11.4f} "
                              f"{max(sat[0], sat[1]):9.3f} {sat[2]:7.3f}")


if __name__ == "__main__":
    main()
