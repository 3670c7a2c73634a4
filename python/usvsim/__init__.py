"""usvsim from Python: load scenarios, run simulations, write controllers, run the benchmark.

    import usvsim
    sc = usvsim.load("scenarios/paper/calm.yaml", simulation={"duration": 60})
    sim = usvsim.Simulation(sc, seed=1)          # the scenario's plugin controller
    sim.run()
    print(sim.result()["rms_xte_m"])

See python/README.md for the controller protocol, the environment and the benchmark.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Mapping, Optional, Sequence

import numpy as np


def _add_build_plugin_dir() -> None:
    # The plugins next to the package: in the build tree the package is build/python/usvsim and
    # the plugins are in build/lib; installed, the package is PREFIX/lib/python3.X/dist-packages/
    # usvsim and the plugins are in PREFIX/lib/usvsim (which the engine also searches when the
    # prefix is the configured one: usvsim/plugin_host.hpp, step 4). Appended to
    # USVSIM_PLUGIN_PATH, after any directory the user set.
    here = Path(__file__).resolve().parents
    for lib in (here[2] / "lib", here[3] / "usvsim"):
        if any(lib.glob("usvsim_controller_*.so")):
            cur = os.environ.get("USVSIM_PLUGIN_PATH", "")
            dirs = [d for d in cur.split(":") if d]
            if str(lib) not in dirs:
                os.environ["USVSIM_PLUGIN_PATH"] = ":".join(dirs + [str(lib)])
            return


_add_build_plugin_dir()

from . import _usvsim  # noqa: E402
from ._errors import ControllerError, Diagnostic, ScenarioError  # noqa: E402,F401
from ._usvsim import ControllerInput, Scenario, VesselConstants  # noqa: E402,F401

ABI_VERSION = _usvsim.ABI_VERSION
__all__ = [
    "load", "Simulation", "ControllerOutput", "ControllerInput", "VesselConstants", "Scenario",
    "ScenarioError", "ControllerError", "Diagnostic", "bench", "path", "force_limits",
]

# Scenario keys whose values are file paths: an override's relative path is taken from the
# current directory (a scenario file's own paths are relative to that file).
_PATH_KEYS = {("vessel",), ("base",), ("mission", "map")}


def _nest(overrides: Mapping[str, Any]) -> Dict[str, Any]:
    """{"simulation.duration": 60, "mission__speed": 1} -> nested dicts."""
    out: Dict[str, Any] = {}
    for k, v in overrides.items():
        parts = k.replace("__", ".").split(".")
        d = out
        for p in parts[:-1]:
            d = d.setdefault(p, {})
            if not isinstance(d, dict):
                raise ValueError(f"override {k!r} conflicts with another override")
        if isinstance(v, Mapping) and isinstance(d.get(parts[-1]), dict):
            d[parts[-1]].update(_nest(v))
        else:
            d[parts[-1]] = _nest(v) if isinstance(v, Mapping) else v
    return out


def _scalar(v: Any) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if v is None:
        return "null"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if math.isnan(f):
            return ".nan"
        if math.isinf(f):
            return ".inf" if f > 0 else "-.inf"
        return repr(f)
    if isinstance(v, os.PathLike):
        v = os.fspath(v)
    if isinstance(v, str):
        return json.dumps(v)  # a double-quoted YAML scalar
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{json.dumps(str(k))}: {_scalar(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (Sequence, np.ndarray)):
        return "[" + ", ".join(_scalar(x) for x in v) + "]"
    raise TypeError(f"override value {v!r}: expected a number, string, bool, list or dict")


def _yaml(d: Mapping[str, Any], indent: int = 0, keys=()) -> str:
    text = ""
    for k, v in d.items():
        path = keys + (k,)
        if isinstance(v, dict) and v and path != ("controller", "config"):
            text += " " * indent + json.dumps(k) + ":\n" + _yaml(v, indent + 2, path)
        else:
            if path in _PATH_KEYS and isinstance(v, (str, os.PathLike)):
                v = os.path.abspath(os.fspath(v))
            text += " " * indent + json.dumps(k) + ": " + _scalar(v) + "\n"
    return text


def load(path: "str | os.PathLike[str]", overlays: Sequence["str | os.PathLike[str]"] = (),
         **overrides: Any) -> Scenario:
    """Loads a scenario file strictly (as `usvsim validate`), with optional overlays and
    overrides, and compiles it (vessel, map, path, waves; the plugin must be found).

    overlays: scenario fragments applied in order, as a suite applies its controller files
    (e.g. ``overlays=["scenarios/paper/controllers/pid.yaml"]``).

    Overrides are scenario keys: nested dicts (``simulation={"duration": 60}``), dotted keys
    (``**{"simulation.duration": 60}``) or ``__`` for the dot (``simulation__duration=60``).
    They are checked like a file's keys; their errors name the file ``<overrides>``. Relative
    paths in overrides are taken from the current directory.

    Raises ScenarioError (a ValueError) with file, line, column and key of the first problem.
    """
    tmp = None
    overlays = [os.fspath(o) for o in overlays]
    try:
        if overrides:
            tmp = tempfile.mkdtemp(prefix="usvsim-overrides-")
            f = os.path.join(tmp, "overrides.yaml")
            with open(f, "w", encoding="utf-8") as out:
                out.write(_yaml(_nest(overrides)))
            overlays.append(f)
        try:
            return _usvsim._load(os.fspath(path), overlays)
        except ScenarioError as e:
            if tmp is None:
                raise
            raw = [(d.file, d.line, d.column, d.message) for d in e.diagnostics]
            raise ScenarioError.from_diagnostics(raw, {overlays[-1]: "<overrides>"}) from None
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


@dataclass
class ControllerOutput:
    """What a Python controller's step() may return (a dict or (fx, fy, mz) works too).

    Either forces (fx N, fy N in B; mz N m about the CG; the host mixes them and applies the
    delay compensator) or thrust (N per thruster, the vessel's order; the host bypasses the
    mixer). diagnostics: up to 16 name -> value pairs, written to telemetry.csv.
    """

    fx: Optional[float] = None
    fy: Optional[float] = None
    mz: Optional[float] = None
    thrust: Optional[Sequence[float]] = None
    diagnostics: Optional[Dict[str, float]] = field(default=None)


class Simulation(_usvsim._Simulation):
    """One run of a scenario.

    Simulation(scenario, seed=None, controller=None, out_dir=None, record=True)

    scenario: a Scenario (usvsim.load) or a path. seed: the run's seed (default: the
    scenario's); it seeds the waves, gusts, sensor noise and the controller stream, so the
    same seed gives the same run bit for bit. controller: a Python object with reset(seed) and
    step(inputs) -> outputs that replaces the scenario's plugin (python/README.md). out_dir:
    also write telemetry.csv and summary.json there, as `usvsim run --out`. record: keep the
    telemetry in memory for telemetry().

    reset(seed=None) starts over (a new seed when given); step(n=1) and run(until=None)
    advance (they return `done`); state is a dict (t, pose [x, y, z, roll, pitch, yaw] in N,
    velocity [u, v, w, p, q, r] in B, thrust_cmd, thrust, xte, along_track, motor_Ah, total_Ah) whose
    arrays are read-only views that the next step overwrites (copy() to keep); result() ends
    the run and returns its metrics.
    """

    def __init__(self, scenario, seed: Optional[int] = None, controller: Any = None,
                 out_dir: "str | os.PathLike[str] | None" = None, record: bool = True):
        if not isinstance(scenario, Scenario):
            scenario = load(scenario)
        self.scenario = scenario
        self.controller = controller
        super().__init__(scenario, seed, controller,
                         None if out_dir is None else os.fspath(out_dir), record)

    def telemetry(self, frame: bool = False):
        """Telemetry rows (at output.telemetry_rate, as telemetry.csv): a dict of NumPy arrays,
        or a pandas DataFrame with frame=True (ImportError without pandas)."""
        cols = super().telemetry()
        if frame:
            import pandas  # optional dependency

            return pandas.DataFrame(cols)
        return cols


def bench(suite: "str | os.PathLike[str]", jobs: int = 0, repeats: Optional[int] = None,
          filter: str = "", duration: Optional[float] = None,
          out_dir: "str | os.PathLike[str] | None" = None, keep_telemetry: bool = False,
          progress: bool = False, timeout_s: float = 600.0, frame: bool = False):
    """Runs a suite as `usvsim bench` does (isolated child processes, `jobs` at a time; 0: all
    cores) and returns the results table, one entry per run in suite order: a dict of NumPy
    arrays (the columns of results.csv without the per-thruster saturation), or a pandas
    DataFrame with frame=True. With out_dir, results.csv, summary.csv and report.md are written
    there as well; without, the runs go to a temporary folder that is removed."""
    if jobs < 0:
        raise ValueError("bench(jobs): must be >= 0")
    tmp = None
    if out_dir is None:
        tmp = tempfile.mkdtemp(prefix="usvsim-bench-")
    try:
        rows = _usvsim._bench(os.fspath(suite), jobs, repeats, filter, duration,
                              os.fspath(out_dir) if out_dir is not None else tmp,
                              keep_telemetry and tmp is None, progress, timeout_s, tmp is None)
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    names = ["case", "controller", "repetition", "seed", *_usvsim.RESULT_METRICS, "collisions",
             "completed", "failed", "reason"]
    if tmp is None:
        names.append("run_dir")
    table = {n: np.array([r[n] if n != "run_dir" else str(r[n]) for r in rows]) for n in names}
    if frame:
        import pandas

        return pandas.DataFrame(table)
    return table


def path(scenario, ds: float = 0.5) -> Dict[str, Any]:
    """The scenario's smoothed path (legs and corner arcs, as the run follows it) sampled every
    ds metres: s, x (north), y (east), psi (rad) as NumPy arrays, and its length (m)."""
    if not isinstance(scenario, Scenario):
        scenario = load(scenario)
    return _usvsim._route(scenario, ds)


def force_limits(vessel: VesselConstants) -> Dict[str, float]:
    """The per-channel force limits the controller plugins use (blocks::force_limits):
    fx_min, fx_max, fy_min, fy_max (N) and mz_max (N m), from the thrusters' limits."""
    ca = math.cos(vessel.alpha_stern)
    tmax, tmin = vessel.thrust_max, vessel.thrust_min
    t_fwd = min(tmax[0], tmax[1])
    t_rev = max(tmin[0], tmin[1])
    lim = {"fx_min": 2.0 * ca * t_rev, "fx_max": 2.0 * ca * t_fwd,
           "mz_max": vessel.y_stern_thruster * ca * (t_fwd - t_rev), "fy_min": 0.0, "fy_max": 0.0}
    if vessel.n_thrusters >= 3:
        lim["fy_min"], lim["fy_max"] = float(tmin[2]), float(tmax[2])
    return lim
