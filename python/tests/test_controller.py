"""Python controllers: parity of the Python PID with the C++ `pid` plugin, the output forms,
errors raised in and by a controller."""

import math

import numpy as np
import pytest

import usvsim
from usvsim.controllers import PidController
from conftest import CALM, PID_YAML


@pytest.fixture(scope="module")
def calm_pid():
    return usvsim.load(CALM, overlays=[PID_YAML])


def test_python_pid_reproduces_the_plugin(calm_pid, pid_config):
    plugin = usvsim.Simulation(calm_pid, seed=1)
    plugin.run()
    rp = plugin.result()
    py = usvsim.Simulation(calm_pid, seed=1, controller=PidController(pid_config))
    py.run()
    rq = py.result()
    assert rp["controller"] == "pid" and rq["controller"] == "python:PidController"
    assert rp["completed"] and rq["completed"]
    # The bound is 1 %: the port does the plugin's arithmetic in the same order in IEEE
    # doubles, and everything else (sensors, guidance, mixer, compensator, physics) is the same
    # code, so only a non-faithful port could differ by more.
    assert rq["rms_xte_m"] == pytest.approx(rp["rms_xte_m"], rel=0.01)
    assert rq["motor_Ah"] == pytest.approx(rp["motor_Ah"], rel=0.01)
    assert rq["completion_time_s"] == pytest.approx(rp["completion_time_s"], rel=0.01)


def test_the_mixer_applies_to_a_python_controller():
    # Fx = 80 N alone through the paper mixer (allocation.hpp): F_SL = F_SR = Fx / (2 cos a),
    # F_B = 0, within the thrusters' limits (100 N), without the delay compensator's lead.
    c = Const((80.0, 0.0, 0.0))
    sim = usvsim.Simulation(usvsim.load(CALM, overlays=[PID_YAML],
                                        allocation={"delay_compensation": False}), controller=c)
    sim.run(until=1.0)
    cmd = sim.state["thrust_cmd"]
    a = c.inputs[0].vessel.alpha_stern
    assert cmd[0] == pytest.approx(40.0 / math.cos(a), rel=1e-12)
    assert cmd[1] == pytest.approx(cmd[0], rel=1e-12) and cmd[2] == pytest.approx(0.0, abs=1e-12)
    # with the compensator (the default) a step of the demand is led: the first command after
    # the step overshoots the mixer's value (high-frequency gain lead_ratio = 1.5)

    class Step(Const):
        def step(self, inp):
            return (80.0 if inp.step_index >= 10 else 0.0, 0.0, 0.0)

    sim = usvsim.Simulation(usvsim.load(CALM, overlays=[PID_YAML]), controller=Step(None))
    sim.run(until=0.51)
    assert sim.state["thrust_cmd"][0] > 40.0 / math.cos(a) * 1.2


class Const:
    def __init__(self, out):
        self.out = out
        self.seeds = []
        self.inputs = []

    def reset(self, seed):
        self.seeds.append(seed)

    def step(self, inp):
        self.inputs.append(inp)
        return self.out


def test_output_forms_and_inputs(calm_pid):
    for out in [(10.0, 0.0, 0.0), [10.0, 0.0, 0.0], np.array([10.0, 0.0, 0.0]),
                {"fx": 10.0}, usvsim.ControllerOutput(fx=10.0, fy=0.0, mz=0.0),
                {"thrust": [5.0, 5.0, 0.0], "diagnostics": {"k": 1.0}}]:
        c = Const(out)
        sim = usvsim.Simulation(calm_pid, controller=c)
        sim.step(20)
        assert len(c.seeds) == 1 and len(c.inputs) == 4  # 20 Hz control, 100 Hz physics
        assert sim.state["thrust_cmd"][0] > 0.0
    inp = c.inputs[-1]
    assert inp.period == pytest.approx(0.05) and inp.t == pytest.approx(0.15)
    assert inp.step_index == 3 and inp.vessel.n_thrusters == 3
    assert inp.thrust_realised.shape == (3,) and inp.path_length > 0.0


@pytest.mark.parametrize("out, exc, text", [
    ((1.0, float("nan"), 0.0), ValueError, "fy"),
    ((1.0, 2.0), ValueError, "(fx, fy, mz)"),
    ({"fx": 1.0, "thrust": [1, 1, 1]}, ValueError, "not both"),
    ({"fz": 1.0}, ValueError, "unknown key"),
    ("abc", TypeError, "expected"),
])
def test_bad_outputs_raise(calm_pid, out, exc, text):
    sim = usvsim.Simulation(calm_pid, controller=Const(out))
    with pytest.raises(exc, match=text.replace("(", r"\(").replace(")", r"\)")):
        sim.step(10)
    assert sim.done and sim.result()["failed"]


def test_exception_in_controller_propagates(calm_pid):
    class Boom(Const):
        def step(self, inp):
            if inp.step_index == 2:
                raise KeyError("boom")
            return (0.0, 0.0, 0.0)

    sim = usvsim.Simulation(calm_pid, controller=Boom(None))
    with pytest.raises(KeyError, match="boom"):
        sim.run()
    r = sim.result()
    assert r["failed"] and "boom" in r["failure_reason"]
    assert sim.time == pytest.approx(0.1)


def test_controller_needs_the_methods(calm_pid):
    with pytest.raises(TypeError, match="reset"):
        usvsim.Simulation(calm_pid, controller=object())
