#!/usr/bin/python3
"""usvsim's one gain-tuning procedure, the same for every controller.

usage: tools/tune.py CONTROLLER [--evals N] [--lambda-ah L] [--seeds 1,2,3]
                     [--cases scenarios/paper/calm.yaml,scenarios/paper/current.yaml]
                     [--no-delay-comp] [--prefilter] [--jobs J] [--duration S] [--out tune-out]
                     [--max-speed-shortfall M/S] [--max-stern-saturation FRACTION]
                     [--usvsim build/bin/usvsim] [--write FILE] [--print-start]

The procedure (docs/TUNING.md states it in full; every controller gets exactly this):
  1. Start point: the plugin's own defaults, read from the plugin (its ABI 1.4 key table,
     `usvsim plugins --config CONTROLLER` of the --usvsim binary; tune.py keeps no copy), or
     with --start FILE the config of an earlier stage's best.yaml. Nothing hand-tuned goes in.
     The project's gains come from two stages with the same budget each: stage 1 with
     lambda = 0 from the defaults (track first), stage 2 with lambda = 0.01 from stage 1's best
     (then trade energy against tracking). --print-start prints the searched keys and their
     start values (JSON) and exits.
  2. Searched: every number key of the table with a non-zero default, filter and anti-windup
     constants included (PID: kp, ki, kd, tf, tt per channel; ADRC: TD r0, ESO bandwidth wo,
     fal delta, b0 scale, NLSEF c, r1, h1 per channel, surge kp; adrc_model: the same 19 as
     ADRC, with k_ff = 1 and no z3 low-pass), except (the rules of not_searched() below):
       - flags (enabled, realised_forces, prefilter, model, ...): switches, not gains;
       - keys whose default is 0 (PID surge.kd, adrc_model ff_tau): a multiplicative search
         cannot move them, they stay 0;
       - k_ff (adrc_model): it lives in [0, 1] with its default at the upper bound, where x*2 is
         out of range; ff_tau in any case (the k_ff trade-off is the study
         scenarios/studies/kff/);
       - the prefilter bandwidths wf, unless --prefilter.
     With --prefilter (a plugin whose table has the flag `prefilter`: adrc, adrc_model) the
     ESOs' measurement prefilter is switched on (`prefilter: true`, fixed like --no-delay-comp)
     and its bandwidth wf per channel is searched too, from the plugin's default: 22 gains.
     Keys the table does not list (ADRC's h0, beta*, b0: derived at run time) are not searched.
  3. Objective, over every case in --cases and every seed in --seeds (default: the calm and
     the 0.5 m/s current cases, seeds 1, 2, 3: six full-route runs per evaluation):
        J = mean(RMS XTE [m]) + lambda * mean(motor Ah)  (+ 100 per failed, incomplete or
                                                           colliding run)
     lambda defaults to 0.01 m/Ah: one ampere-hour over the 800 m route weighs as much as
     one centimetre of RMS cross-track error. lambda = 0 gives the XTE-only tuning.
     A run also counts as failed when its mean surge-speed shortfall, mean(u_ref - u) over
     the telemetry, exceeds --max-speed-shortfall (default 0.03 m/s, 2 % of the 1.4 m/s
     mission speed): the task is to follow the path at the mission speed, and without this
     constraint a search with energy in J learns to sail slowly (a first PID tuning ran the
     route 0.22 m/s below its setpoint, taking 700 s instead of 590 s).
     A run also counts as failed when one of its stern thrusters (telemetry name "stern*")
     has its command at or beyond a limit for more than --max-stern-saturation of the path
     time (default 0.10): a tuning that keeps the main thrusters at their stops has no
     control authority left for a disturbance, and without this constraint the first ADRC
     tuning sat at a stern limit 42 % of the calm path time (ESO noise amplification in its
     surge loop; docs/TUNING.md).
  4. Coordinate search in the fixed order of the plugin's key table (the order in which the
     plugin lists its keys; adrc and pid list them heading, lateral, surge, which is the order
     of the earlier START table): for each gain try x*f and x/f
     (f = 2 on the first sweep; f -> sqrt(f) after a sweep without improvement), keep the
     first improvement, until the budget of --evals evaluations (default 80, the same for
     every controller) is used or f < 1.02.
  5. Output: history.csv (every evaluation), best.yaml (the controller file to commit, with
     the command, J, the XTE and Ah of the best point in its header), and a summary line.
Deterministic: fixed seeds and cases, fixed order, so the same budget gives the same result.
"""
import argparse
import concurrent.futures
import csv
import datetime
import json
import math
import os
import re
import subprocess
import sys

# Keys of the table that are never searched, whatever their default (see the docstring, 2.):
# suffix -> reason.
NOT_SEARCHED_SUFFIXES = {
    ".k_ff": "in [0, 1] with the default at the upper bound; the k_ff study covers it",
    ".ff_tau": "default 0 (no low-pass); the k_ff study covers it",
}


def plugin_keys(usvsim, ctrl):
    """The key table plugin `ctrl` reports (`usvsim plugins --config CTRL`, ABI 1.4): a list of
    {"key", "kind", "default", "unit", "doc"} in the plugin's order."""
    p = subprocess.run([usvsim, "plugins", "--config", ctrl], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"tune: {usvsim} plugins --config {ctrl} failed: {p.stderr.strip()}")
    table = json.loads(p.stdout)
    if table.get("keys") is None:
        raise SystemExit(f"tune: plugin {ctrl} reports no configuration keys (ABI < 1.4): "
                         "there is no start point to search from")
    return table["keys"]


def not_searched(entry, prefilter):
    """Why a table entry is not searched ("" when it is)."""
    key = entry["key"]
    if entry["kind"] != "number":
        return "a flag"
    if entry["default"] == 0.0:
        return "default 0: a multiplicative search cannot move it"
    for suffix, why in NOT_SEARCHED_SUFFIXES.items():
        if key.endswith(suffix):
            return why
    if key.endswith(".wf") and not prefilter:
        return "prefilter bandwidth, searched with --prefilter only"
    if "." not in key:
        return "a top-level key (the search writes channel keys only)"
    return ""


def search_keys(table, prefilter):
    """The searched keys and their start values (the plugin's defaults), in table order."""
    return {e["key"]: float(e["default"]) for e in table if not not_searched(e, prefilter)}


PENALTY = 100.0


def from_yaml_map_file(path, ctrl, keys):
    """The `config: {ch: {k: v, ...}, ...}` line of a best.yaml (the form to_yaml_map writes)."""
    text = open(path).read()
    m = re.search(r"^\s*plugin:\s*(\S+)\s*$", text, re.M)
    if not m or m.group(1) != ctrl:
        raise SystemExit(f"tune: {path}: not a {ctrl} controller file")
    m = re.search(r"^\s*config:\s*(\{.*\})\s*$", text, re.M)
    if not m:
        raise SystemExit(f"tune: {path}: no one-line config map")
    cfg = {}
    for ch, inner in re.findall(r"(\w+): \{([^{}]*)\}", m.group(1)):
        for kv in inner.split(","):
            k, v = kv.split(":")
            cfg[f"{ch}.{k.strip()}"] = float(v)
    unknown = sorted(set(cfg) - set(keys))
    if unknown:
        raise SystemExit(f"tune: {path}: keys not searched by this procedure: {unknown}")
    return cfg


def to_yaml_map(cfg, fixed=""):
    chans = {}
    for k, v in cfg.items():
        ch, key = k.split(".")
        chans.setdefault(ch, {})[key] = v
    parts = []
    for ch in sorted(chans):
        inner = ", ".join(f"{k}: {chans[ch][k]:.6g}" for k in sorted(chans[ch]))
        parts.append(f"{ch}: {{{inner}}}")
    return "{" + fixed + ", ".join(parts) + "}"


def speed_shortfall(telemetry):
    """Mean of u_ref - u [m/s] over the telemetry rows that have a speed setpoint."""
    with open(telemetry, newline="") as f:
        rows = csv.reader(f)
        head = next(rows)
        iu, ir = head.index("u[m/s]"), head.index("u_ref[m/s]")
        total, n = 0.0, 0
        for r in rows:
            try:
                d = float(r[ir]) - float(r[iu])
            except (ValueError, IndexError):
                continue
            if math.isfinite(d):
                total, n = total + d, n + 1
    return total / n if n else float("inf")


def stern_saturation(summary, telemetry):
    """Largest fraction of path time that one stern thruster spends with its command at or
    beyond a limit (summary.json's saturation_fraction; the thrusters are in telemetry order,
    and the stern ones are those whose telemetry name starts with "stern")."""
    with open(telemetry, newline="") as f:
        head = next(csv.reader(f))
    names = [h[len("thrust_cmd_"):].split("[")[0] for h in head if h.startswith("thrust_cmd_")]
    sat = summary.get("saturation_fraction", [])
    stern = [sat[i] for i, n in enumerate(names) if n.startswith("stern") and i < len(sat)]
    if not stern:
        raise SystemExit(f"tune: {telemetry}: no stern thruster in the telemetry")
    return max(stern)


def one_run(args, ctrl, cfg, folder, case, seed):
    os.makedirs(folder, exist_ok=True)
    scen = os.path.join(folder, "scenario.yaml")
    with open(scen, "w") as f:
        f.write(f"base: {os.path.abspath(case)}\nname: tune\nseed: {seed}\n"
                f"controller:\n  plugin: {ctrl}\n  config: {to_yaml_map(cfg, args.fixed)}\n")
        if args.no_delay_comp:
            f.write("allocation: {delay_compensation: false}\n")
    cmd = [args.usvsim, "run", scen, "--out", folder, "-q"]
    if args.duration:
        cmd += ["--duration", str(args.duration)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError):
        return None, p.stderr.strip()[:300]
    ok = bool(s.get("completed")) and not s.get("failed") and s.get("collisions", 0) == 0
    if args.duration:  # a shortened smoke run cannot complete the route
        ok = not s.get("failed") and s.get("collisions", 0) == 0
    ah = s.get("motor_Ah", s.get("battery_Ah", float("nan")))
    if s.get("rms_xte_m") is None or ah is None:  # null: the run has no such data
        return None, (s.get("failure_reason") or "the run has no XTE or battery figure")[:300]
    tel = os.path.join(folder, "telemetry.csv")
    # A run that failed at its start (e.g. a gain the plugin rejects) writes no telemetry.
    sat = stern_saturation(s, tel) if os.path.exists(tel) else float("nan")
    if ok and speed_shortfall(tel) > args.max_speed_shortfall:
        ok = False
    if ok and sat > args.max_stern_saturation:
        ok = False
    return (s["rms_xte_m"], ah, ok, sat), ""


def evaluate(args, pool, ctrl, cfg, n):
    futs = []
    for ci, case in enumerate(args.cases):
        for seed in args.seeds:
            d = os.path.join(args.out, f"eval{n:03d}", f"c{ci}_s{seed}")
            futs.append(pool.submit(one_run, args, ctrl, cfg, d, case, seed))
    xte, ah, sat, bad, err = [], [], [], 0, ""
    for fu in futs:
        r, e = fu.result()
        if r is None:
            bad += 1
            err = err or e
            continue
        xte.append(r[0])
        ah.append(r[1])
        if math.isfinite(r[3]):
            sat.append(r[3])
        bad += 0 if r[2] else 1
    if not xte:
        return 1e9, float("nan"), float("nan"), bad, float("nan"), err
    mx, ma = sum(xte) / len(xte), sum(ah) / len(ah)
    return (mx + args.lambda_ah * ma + PENALTY * bad, mx, ma, bad,
            max(sat) if sat else float("nan"), err)


def parse_args():
    """The command line, checked; the output folder made; the fixed config keys."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("controller", help="plugin name (adrc, adrc_model, pid, ...)")
    ap.add_argument("--evals", type=int, default=80)
    ap.add_argument("--lambda-ah", type=float, default=0.01, help="m of RMS XTE per motor Ah")
    ap.add_argument("--max-speed-shortfall", type=float, default=0.03, help="m/s")
    ap.add_argument("--max-stern-saturation", type=float, default=0.10,
                    help="fraction of path time a stern thruster may spend at a limit")
    ap.add_argument("--start", default="", help="best.yaml of an earlier stage to start from")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--cases", default="scenarios/paper/calm.yaml,scenarios/paper/current.yaml")
    ap.add_argument("--no-delay-comp", action="store_true")
    ap.add_argument("--prefilter", action="store_true",
                    help="adrc/adrc_model: ESO measurement prefilter on, its wf searched")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--duration", type=float, default=0.0, help="shorten runs (smoke tests)")
    ap.add_argument("--out", default="tune-out")
    ap.add_argument("--usvsim", default="build/bin/usvsim")
    ap.add_argument("--write", default="", help="also write best.yaml to this path")
    ap.add_argument("--print-start", action="store_true",
                    help="print the searched keys and their start values (JSON) and exit")
    args = ap.parse_args()
    if args.evals < 1 or args.lambda_ah < 0 or args.jobs < 1 or args.max_stern_saturation < 0:
        ap.error("--evals and --jobs must be >= 1, --lambda-ah and --max-stern-saturation >= 0")
    args.seeds = [int(s) for s in args.seeds.split(",") if s]
    args.cases = [c for c in args.cases.split(",") if c]
    args.table = plugin_keys(args.usvsim, args.controller)
    has_prefilter = any(e["key"] == "prefilter" and e["kind"] == "flag" for e in args.table)
    if args.prefilter and not has_prefilter:
        ap.error(f"--prefilter: plugin {args.controller} has no `prefilter` flag")
    # The switch is written either way: a run's config merges with the base chain's (the paper
    # base inherits controllers/adrc.yaml), so leaving it out would inherit the base's setting.
    args.fixed = ("prefilter: true, " if args.prefilter else
                  "prefilter: false, " if has_prefilter else "")
    if args.print_start:
        return args
    tag = (f"{args.controller}_l{args.lambda_ah:g}" + ("_pf" if args.prefilter else "")
           + ("_nodc" if args.no_delay_comp else "")
           + ("_from_start" if args.start else ""))
    args.out = os.path.join(args.out, tag)
    os.makedirs(args.out, exist_ok=True)
    return args


def write_outputs(args, history, best, cfg, n):
    """history.csv and best.yaml (with the command that reproduces it) in the output folder."""
    with open(os.path.join(args.out, "history.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["eval", "J", "mean_rms_xte_m", "mean_motor_Ah", "failed_runs",
                    "max_stern_saturation", "config"])
        w.writerows(history)
    argv = " ".join(a for a in sys.argv[1:] if not a.startswith("--write"))
    text = (
        f"# {args.controller} gains from the project's tuning procedure (docs/TUNING.md):\n"
        f"#   /usr/bin/python3 tools/tune.py {argv}\n"
        f"# cases {', '.join(args.cases)}; seeds {args.seeds}; lambda = {args.lambda_ah:g} m/Ah;"
        f" delay compensation {'off' if args.no_delay_comp else 'on'}; {n + 1} evaluations;\n"
        f"# a run fails above {args.max_speed_shortfall:g} m/s speed shortfall or"
        f" {args.max_stern_saturation:g} of path time with a stern thruster at a limit"
        f" (best: {best[4]:.3f}).\n"
        f"# start J = {history[0][1]:.4f} (xte {history[0][2]:.4f} m, {history[0][3]:.3f} motor Ah)"
        f" -> best J = {best[0]:.4f} (xte {best[1]:.4f} m, {best[2]:.3f} motor Ah),"
        f" {datetime.date.today().isoformat()}.\n"
        f"controller:\n  plugin: {args.controller}\n  config: {to_yaml_map(cfg, args.fixed)}\n")
    if args.no_delay_comp:
        text += "allocation: {delay_compensation: false}\n"
    with open(os.path.join(args.out, "best.yaml"), "w") as fh:
        fh.write(text)
    if args.write:
        with open(args.write, "w") as fh:
            fh.write(text)


def main():
    args = parse_args()
    start = search_keys(args.table, args.prefilter)
    if args.print_start:
        print(json.dumps(start))
        return 0
    keys = list(start)
    cfg = dict(start)
    if args.start:
        cfg.update(from_yaml_map_file(args.start, args.controller, keys))
    history = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        n = 0
        best = evaluate(args, pool, args.controller, cfg, n)
        if best[0] >= 1e9:
            print(f"tune: the start point did not run: {best[5]}", file=sys.stderr)
            return 1
        history.append((n, *best[:5], to_yaml_map(cfg, args.fixed)))
        print(f"start J={best[0]:.4f} xte={best[1]:.4f} m Ah={best[2]:.3f} failed={best[3]} "
              f"stern at limit {best[4]:.3f}", flush=True)
        f = 2.0
        while n < args.evals - 1 and f >= 1.02:
            improved = False
            for key in keys:
                for factor in (f, 1.0 / f):
                    if n >= args.evals - 1:
                        break
                    trial = dict(cfg)
                    trial[key] = cfg[key] * factor
                    n += 1
                    r = evaluate(args, pool, args.controller, trial, n)
                    history.append((n, *r[:5], to_yaml_map(trial, args.fixed)))
                    if r[0] < best[0] - 1e-6:
                        best, cfg, improved = r, trial, True
                        print(f"eval {n}: J={r[0]:.4f} xte={r[1]:.4f} m Ah={r[2]:.3f} "
                              f"stern at limit {r[4]:.3f} ({key} x{factor:.3g})", flush=True)
                        break
            if not improved:
                f = math.sqrt(f)
    write_outputs(args, history, best, cfg, n)
    print(f"best J = {best[0]:.4f} (xte {best[1]:.4f} m, motor {best[2]:.3f} Ah) after {n + 1} "
          f"evaluations")
    print(f"config: {to_yaml_map(cfg, args.fixed)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
