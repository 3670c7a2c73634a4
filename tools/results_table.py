#!/usr/bin/python3
"""Prints the README's results table (markdown) from a bench output folder.

usage: tools/results_table.py BENCH_DIR [--metrics rms_xte_m,motor_Ah]

One row per case and controller: runs that did not fail, then per metric the mean with its
95 % bootstrap interval and the paired change against the baseline (PID) with its 95 % t
interval and p, in bold where p < 0.05; then the mean completion time. Everything comes from
BENCH_DIR/stats.csv, summary.csv and results.csv as `usvsim bench` wrote them, so the README's
table is regenerated, never typed.
"""
import csv
import os
import sys

CASES = {"calm": "calm", "current": "current 0.5 m/s", "waves": "sea state 4",
         "current_waves": "current + sea state 4"}
LABEL = {"rms_xte_m": ("RMS XTE [m]", "Δ XTE"), "motor_Ah": ("motor [Ah]", "Δ motor Ah")}


def sig(v, n=3):
    v = float(v)
    return f"{v:.{n}g}" if abs(v) >= 1e-3 else f"{v:.2e}"


def pct(v):
    v = float(v)
    return f"{'+' if v >= 0 else '−'}{abs(v):.1f} %"


def pct0(v):
    v = float(v)
    return f"{'+' if v >= 0 else '−'}{abs(v):.0f}"


def pval(p):
    p = float(p)
    return "p < 0.0001" if p < 1e-4 else f"p {p:.2g}"


def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__)
        return 2
    bench = args[0]
    metrics = ["rms_xte_m", "motor_Ah"]
    if "--metrics" in args:
        metrics = args[args.index("--metrics") + 1].split(",")
    stats = list(csv.DictReader(open(os.path.join(bench, "stats.csv"))))
    summary = list(csv.DictReader(open(os.path.join(bench, "summary.csv"))))
    head = "| case | controller | runs not failed |"
    for m in metrics:
        a, b = LABEL.get(m, (m, "Δ " + m))
        head += f" {a} [95 % CI] | {b} vs PID [95 % CI], p |"
    print(head + " completion [s] |")
    print("|---" * (3 + 2 * len(metrics) + 1) + "|")
    for s in summary:
        case, ctrl = s["case"], s["controller"]
        runs = int(s["runs"])
        ok = runs - int(s["failed"])
        row = f"| {CASES.get(case, case)} | {ctrl.upper() if ctrl in ('adrc', 'pid') else ctrl} | {ok}/{runs} |"
        for m in metrics:
            r = next((x for x in stats if x["case"] == case and x["controller"] == ctrl
                      and x["metric"] == m), None)
            if r is None or not r["mean"]:
                row += " — | — |"
                continue
            ci = f" [{sig(r['ci95_lo'])}, {sig(r['ci95_hi'])}]" if r["ci95_lo"] else ""
            row += f" {sig(r['mean'])}{ci} |"
            if r["change_pct"] and r["baseline"] and r["baseline"] != ctrl:
                d = pct(r["change_pct"])
                if r["change_ci95_lo_pct"]:
                    d += f" [{pct0(r['change_ci95_lo_pct'])}, {pct0(r['change_ci95_hi_pct'])}]"
                if r["p_paired_t"]:
                    d += ", " + pval(r["p_paired_t"])
                    if float(r["p_paired_t"]) < 0.05:
                        d = "**" + d + "**"
                row += f" {d} |"
            else:
                row += " — |"
        t = s["completion_time_s_mean"]  # empty when no run has the value
        row += f" {float(t):.1f} |" if t else " — |"
        print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main())
