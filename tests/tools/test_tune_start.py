"""tools/tune.py takes its start point from the plugin (`usvsim plugins --config CTRL`, the ABI 1.4
key table) and keeps no copy of the defaults: its start values are the plugin's, in the table's
order, less the keys its documented rules leave out. Run from the repository root with
USVSIM_BIN set to the usvsim binary (CTest: python.tune_start)."""

import json
import os
import stat
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
USVSIM = os.environ.get("USVSIM_BIN", os.path.join(REPO, "build", "bin", "usvsim"))
TUNE = os.path.join(REPO, "tools", "tune.py")


def plugin_table(ctrl):
    p = subprocess.run([USVSIM, "plugins", "--config", ctrl], capture_output=True, text=True,
                       check=True)
    return json.loads(p.stdout)["keys"]


def tune_start(ctrl, *extra, usvsim=USVSIM):
    p = subprocess.run([sys.executable, TUNE, ctrl, "--print-start", "--usvsim", usvsim, *extra],
                       capture_output=True, text=True, cwd=REPO)
    return p


# The keys each controller's table has that the procedure does not search, with the rule.
LEFT_OUT = {
    "pid": {"surge.kd"},  # default 0
    "adrc": {"heading.wf", "lateral.wf", "surge.wf"},  # prefilter only
    "adrc_model": {"heading.wf", "lateral.wf", "surge.wf", "surge.k_ff", "heading.k_ff",
                   "lateral.k_ff", "surge.ff_tau", "heading.ff_tau", "lateral.ff_tau"},
}
# docs/TUNING.md: 14 PID gains, 19 ADRC gains (22 with the prefilter).
COUNT = {("pid", False): 14, ("adrc", False): 19, ("adrc", True): 22,
         ("adrc_model", False): 19, ("adrc_model", True): 22}


@pytest.mark.parametrize("ctrl,prefilter", sorted(COUNT))
def test_start_values_are_the_plugins_defaults(ctrl, prefilter):
    table = plugin_table(ctrl)
    p = tune_start(ctrl, *(["--prefilter"] if prefilter else []))
    assert p.returncode == 0, p.stderr
    start = json.loads(p.stdout)
    assert len(start) == COUNT[(ctrl, prefilter)]
    defaults = {e["key"]: e["default"] for e in table}
    for key, value in start.items():
        assert value == defaults[key], key  # exactly the plugin's value
    numbers = [e["key"] for e in table if e["kind"] == "number"]
    left_out = LEFT_OUT[ctrl] - ({k for k in LEFT_OUT[ctrl] if k.endswith(".wf")}
                                 if prefilter else set())
    assert list(start) == [k for k in numbers if k not in left_out]  # table order


def test_prefilter_needs_a_plugin_with_the_flag():
    p = tune_start("pid", "--prefilter")
    assert p.returncode != 0
    assert "has no `prefilter` flag" in p.stderr


def test_an_unknown_plugin_is_an_error():
    p = tune_start("no_such_plugin")
    assert p.returncode != 0
    assert "no_such_plugin" in p.stderr


def test_the_start_point_comes_from_the_binary(tmp_path):
    """A stand-in usvsim that reports other defaults: tune.py follows it (it has no copy)."""
    fake = tmp_path / "usvsim"
    table = {"plugin": "pid", "host_abi": "1.4", "keys": [
        {"key": "heading.kp", "kind": "number", "default": 123.5, "unit": "N m/rad", "doc": "x"},
        {"key": "heading.enabled", "kind": "flag", "default": 1, "unit": "-", "doc": "x"},
        {"key": "surge.kd", "kind": "number", "default": 0, "unit": "-", "doc": "x"},
        {"key": "surge.k_ff", "kind": "number", "default": 0.5, "unit": "-", "doc": "x"},
        {"key": "surge.ki", "kind": "number", "default": 7.25, "unit": "N/m", "doc": "x"}]}
    fake.write_text("#!/bin/sh\ncat <<'END'\n" + json.dumps(table) + "\nEND\n")
    fake.chmod(fake.stat().st_mode | stat.S_IEXEC)
    p = tune_start("pid", usvsim=str(fake))
    assert p.returncode == 0, p.stderr
    assert json.loads(p.stdout) == {"heading.kp": 123.5, "surge.ki": 7.25}
