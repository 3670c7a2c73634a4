#!/usr/bin/python3
"""Draws the benchmark figures of `usvsim bench` from its output folder.

usage: tools/report.py BENCH_DIR

Reads BENCH_DIR/results.csv, BENCH_DIR/summary.csv and the kept per-run telemetry
(BENCH_DIR/runs/<case>/<controller>/rep<i>/{telemetry.csv,path.csv,quays.csv}) and writes
BENCH_DIR/figures/{xte,battery,trajectories,z3,pareto}.png in the form of the paper's
figures: bars with min-max error bars per case and controller, trajectories of every
controller over the reference path for the first and the last case, the disturbance
estimates z3 (surge: z2) over time of each ADRC-type controller (adrc, adrc_model) for the
last case, one panel per channel, and a Pareto figure: RMS XTE against motor Ah, one point
per run, one panel per case; and, from
BENCH_DIR/stats.csv, figures/paired.png: each controller's paired change against the PID
baseline with its 95 % confidence interval, per case, for RMS XTE and battery.
Figures can be redrawn at any time without re-running the simulations.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"adrc": "#1f77b4", "pid": "#d62728", "adrc_model": "#2ca02c", "adrc_prefilter": "#9467bd"}
# Controllers without a colour of their own get the next unused one, so that no two share one
# (matplotlib's default cycle would give a fifth controller ADRC's blue).
_SPARE = ["#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]


def colour(name):
    if name not in COLOURS:
        used = set(COLOURS.values())
        free = [c for c in _SPARE if c not in used]
        COLOURS[name] = free[0] if free else _SPARE[len(COLOURS) % len(_SPARE)]
    return COLOURS[name]
# Controllers with ADRC's disturbance-estimate diagnostics (surge.z2, heading.z3, lateral.z3).
ESO_CONTROLLERS = ("adrc", "adrc_model")


def energy_key(row, suffix=""):
    """The motor-energy column: motor_Ah (the current name), else battery_Ah (older output)."""
    return "motor_Ah" + suffix if "motor_Ah" + suffix in row else "battery_Ah" + suffix


def num(cell):
    """A number of a results/summary CSV cell; an empty cell (a metric without data) is NaN."""
    return float(cell) if cell not in ("", None) else np.nan


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_columns(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if r]
    data = np.array(rows, dtype=float) if rows else np.zeros((0, len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}


def bar_figure(summary, metric, ylabel, title, out):
    cases = list(dict.fromkeys(r["case"] for r in summary))
    ctrls = list(dict.fromkeys(r["controller"] for r in summary))
    width = 0.8 / max(len(ctrls), 1)
    fig, ax = plt.subplots(figsize=(7, 4))
    for j, c in enumerate(ctrls):
        means, lo, hi = [], [], []
        for case in cases:
            row = next((r for r in summary if r["case"] == case and r["controller"] == c), None)
            m = num(row[metric + "_mean"]) if row else np.nan
            means.append(m)
            lo.append(m - num(row[metric + "_min"]) if row and not np.isnan(m) else 0)
            hi.append(num(row[metric + "_max"]) - m if row and not np.isnan(m) else 0)
        x = np.arange(len(cases)) + (j - (len(ctrls) - 1) / 2) * width
        ax.bar(x, means, width, yerr=[lo, hi], capsize=4, label=c.upper(),
               color=colour(c))
    ax.set_xticks(np.arange(len(cases)))
    ax.set_xticklabels(cases)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def first_run(results, case, ctrl):
    for r in results:
        if r["case"] == case and r["controller"] == ctrl and r["failed"] == "0":
            return r
    return None


def draw_map(ax, run_dir):
    quays = os.path.join(run_dir, "quays.csv")
    if os.path.exists(quays):
        polys = {}
        for row in read_csv(quays):
            polys.setdefault(row["polygon"], []).append((float(row["y[m]"]), float(row["x[m]"])))
        for pts in polys.values():
            ax.fill(*zip(*pts), color="#b0a990", alpha=0.8, lw=0)
    path = os.path.join(run_dir, "path.csv")
    if os.path.exists(path):
        p = read_columns(path)
        ax.plot(p["y[m]"], p["x[m]"], "k--", lw=1, label="reference path")


def trajectories(bench, results, cases, ctrls, out):
    pick = [cases[0], cases[-1]] if len(cases) > 1 else cases
    fig, axes = plt.subplots(1, len(pick), figsize=(6 * len(pick), 5.5), squeeze=False)
    for ax, case in zip(axes[0], pick):
        drawn_map = False
        for c in ctrls:
            r = first_run(results, case, c)
            if not r:
                continue
            run_dir = os.path.join(bench, r["run_dir"])
            if not drawn_map:
                draw_map(ax, run_dir)
                drawn_map = True
            tel = os.path.join(run_dir, "telemetry.csv")
            if os.path.exists(tel):
                t = read_columns(tel)
                ax.plot(t["y[m]"], t["x[m]"], lw=1.2, label=c.upper(), color=colour(c))
        ax.set_aspect("equal")
        ax.set_xlabel("east y [m]")
        ax.set_ylabel("north x [m]")
        ax.set_title(f"{case}")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        ax.annotate("", xy=(0.93, 0.83), xytext=(0.93, 0.95), xycoords="axes fraction",
                    arrowprops=dict(arrowstyle="->", lw=2))
        ax.text(0.93, 0.96, "disturbance\nfrom N", transform=ax.transAxes, ha="center",
                va="bottom", fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def z3_figure(bench, results, cases, ctrls, out):
    """Disturbance estimates of the first run of each ADRC-type controller in the last case,
    one panel per channel: what adrc_model's z3 keeps (external disturbance + model error)
    next to plain ADRC's total disturbance."""
    case = cases[-1]
    chans = [("surge.z2", "surge z2 [m/s^2]"), ("heading.z3", "heading z3 [rad/s^2]"),
             ("lateral.z3", "lateral z3 [m/s^2]")]
    fig, axes = plt.subplots(len(chans), 1, figsize=(9, 7), sharex=True)
    drawn = False
    for c in [c for c in ctrls if c in ESO_CONTROLLERS]:
        r = first_run(results, case, c)
        if not r:
            continue
        tel = os.path.join(bench, r["run_dir"], "telemetry.csv")
        if not os.path.exists(tel):
            continue
        t = read_columns(tel)
        names = {n.split("[")[0]: n for n in t}
        for ax, (ch, label) in zip(axes, chans):
            if ch in names:
                ax.plot(t["t[s]"], t[names[ch]], lw=0.8, label=c.upper(), color=colour(c))
                ax.set_ylabel(label, fontsize=8)
                drawn = True
    axes[0].set_title(f"Disturbance estimates, case {case}" if drawn
                      else "no ADRC-type run in the suite")
    axes[-1].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        if drawn:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def pareto_figure(results, cases, ctrls, out):
    """RMS XTE against motor Ah, one point per (completed) run, one panel per case."""
    fig, axes = plt.subplots(1, len(cases), figsize=(4 * len(cases), 3.8), squeeze=False)
    for ax, case in zip(axes[0], cases):
        for c in ctrls:
            rows = [r for r in results if r["case"] == case and r["controller"] == c
                    and r["failed"] == "0"]
            if not rows:
                continue
            ah = [num(r[energy_key(r)]) for r in rows]
            xte = [num(r["rms_xte_m"]) for r in rows]
            ax.plot(ah, xte, "o", ms=5, alpha=0.8, label=c.upper(), color=colour(c))
        ax.set_title(case)
        ax.set_xlabel("motor energy [Ah]")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("RMS XTE [m]")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Tracking against energy, one point per run (lower left is better)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def paired_figure(stats_rows, out):
    """Change vs the baseline (paired, % of its mean) with 95 % CI bars, per case."""
    metrics = [("rms_xte_m", "RMS XTE"), ("motor_Ah", "motor battery")]
    rows = [r for r in stats_rows if r["baseline"] and r["change_pct"]]
    cases = list(dict.fromkeys(r["case"] for r in stats_rows))
    ctrls = list(dict.fromkeys(r["controller"] for r in rows))
    fig, axes = plt.subplots(1, len(metrics), figsize=(11, 0.6 * len(cases) + 2), squeeze=False)
    for ax, (metric, label) in zip(axes[0], metrics):
        for j, c in enumerate(ctrls):
            for i, case in enumerate(cases):
                r = next((x for x in rows if x["case"] == case and x["controller"] == c
                          and x["metric"] == metric), None)
                if r is None:
                    continue
                y = i + (j - (len(ctrls) - 1) / 2) * 0.25
                m = float(r["change_pct"])
                if r["change_ci95_lo_pct"]:
                    lo, hi = float(r["change_ci95_lo_pct"]), float(r["change_ci95_hi_pct"])
                    ax.errorbar(m, y, xerr=[[m - lo], [hi - m]], fmt="o", capsize=4,
                                color=colour(c), label=c.upper() if i == 0 else None)
                else:
                    ax.plot(m, y, "o", color=colour(c), label=c.upper() if i == 0 else None)
                p = r["p_paired_t"]
                ax.annotate(f"p={float(p):.2g}" if p else "", (m, y), textcoords="offset points",
                            xytext=(0, 7), ha="center", fontsize=7)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_yticks(np.arange(len(cases)))
        ax.set_yticklabels(cases)
        ax.invert_yaxis()
        ax.set_xlabel(f"{label}: paired change vs {rows[0]['baseline'].upper() if rows else 'PID'}"
                      " [% of its mean], 95 % CI")
        ax.grid(axis="x", alpha=0.3)
        if ctrls:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    bench = sys.argv[1]
    results = read_csv(os.path.join(bench, "results.csv"))
    summary = read_csv(os.path.join(bench, "summary.csv"))
    figs = os.path.join(bench, "figures")
    os.makedirs(figs, exist_ok=True)
    cases = list(dict.fromkeys(r["case"] for r in summary))
    ctrls = list(dict.fromkeys(r["controller"] for r in summary))
    bar_figure(summary, "rms_xte_m", "RMS cross-track error [m]",
               "RMS XTE (mean of repetitions, min-max bars)", os.path.join(figs, "xte.png"))
    bar_figure(summary, "motor_Ah", "motor battery use [Ah]",
               "Battery use of the motors (mean, min-max bars)", os.path.join(figs, "battery.png"))
    trajectories(bench, results, cases, ctrls, os.path.join(figs, "trajectories.png"))
    z3_figure(bench, results, cases, ctrls, os.path.join(figs, "z3.png"))
    pareto_figure(results, cases, ctrls, os.path.join(figs, "pareto.png"))
    stats_csv = os.path.join(bench, "stats.csv")
    if os.path.exists(stats_csv):
        paired_figure(read_csv(stats_csv), os.path.join(figs, "paired.png"))
    print(f"figures: {figs}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
