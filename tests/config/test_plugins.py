"""A controller of one's own (dascs_repro.config.plugins) and the example of
examples/sliding_mode.py: the law on known cases, what the contract checks before any
job, the module's file hash, and the pre-run step after prepare(), as the run does it."""

from __future__ import annotations

import hashlib
import sys
import textwrap

import jsonschema
import numpy as np
import pytest

from dascs_repro.config import plugins
from dascs_repro.config.motion_plan import motion_plan
from dascs_repro.config.plugins import (contract_problems, controller_source, load_class,
                                        output_problems)
from dascs_repro.config.resolve import context_controllers, run_config
from dascs_repro.config.validation import validate_config
from dascs_repro.control.contract import ContractError, MotionPlan
from dascs_repro.control.registry import make_controller
from workflow_helpers import ROOT, short_config

EXAMPLE = "python:examples.sliding_mode:SlidingMode"
TS = 1e-3
Q_D = np.full(6, 0.6)
ZERO = np.zeros(6)
#: A controller that refuses to step before prepare() (as the built-in PIDFeedforward
#: does) and then feeds the plan's nominal forces forward; it keeps every plan it gets.
NEEDS_PLAN = textwrap.dedent('''
    import numpy as np

    PLANS = []

    class NeedsPlan:
        def __init__(self, params, sample_period):
            self.sample_period, self.plan = sample_period, None

        def prepare(self, plan):
            PLANS.append(plan)
            self.plan = plan

        def step(self, t, q, q_dot, q_d, q_d_dot, q_d_ddot):
            if self.plan is None:
                raise RuntimeError("step before prepare()")
            return self.plan.nominal_forces[int(round(t / self.sample_period))]
''')


@pytest.fixture(scope="module")
def example_params(config):
    return {k: v for k, v in config["controllers"]["SlidingMode"].items() if k != "type"}


@pytest.fixture
def needs_plan(tmp_path, monkeypatch):
    """The module of :data:`NEEDS_PLAN`, importable as ``needs_plan_controller``."""
    (tmp_path / "needs_plan_controller.py").write_text(NEEDS_PLAN)
    monkeypatch.syspath_prepend(tmp_path)
    monkeypatch.delitem(sys.modules, "needs_plan_controller", raising=False)
    # The pre-run check is cached per process by type and run: a session that ran these
    # tests before (mutmut reruns them in one process) would skip this module's check.
    plugins._output_problems.cache_clear()
    return "python:needs_plan_controller:NeedsPlan"


def _law(p, e, e_dot, qd_ddot):
    """F = m (q_d'' + lambda e') + f0 + k s + K sat(s / phi), s = e' + lambda e, by hand."""
    s = e_dot + p["lambda"] * e
    return (p["mass"] * (qd_ddot + p["lambda"] * e_dot) + p["weight_force"] + p["k"] * s
            + p["switching_gain"] * np.clip(s / p["boundary_layer"], -1, 1))


def test_the_example_law_outside_inside_and_across_the_boundary_layer(example_params):
    """Legs 1-2 outside the layer (|s| > phi: the switching term is +-K), 3-4 inside it
    (linear), 5 on the surface (s = 0: equivalent control and f0 only), 6 with q_d''."""
    p = example_params
    controller = load_class(EXAMPLE)(p, TS)
    e = np.array([1e-3, -1e-3, 1e-4, -2e-4, 1e-4, 0.0])
    e_dot = np.array([0.0, 0.0, 0.0, 0.01, -p["lambda"] * 1e-4, 0.0])
    qd_ddot = np.array([0, 0, 0, 0, 0, 3.0])
    forces = controller.step(0.0, Q_D - e, ZERO - e_dot, Q_D, ZERO, qd_ddot)
    # lambda = 200 1/s, phi = 0.1 m/s: s = 0.2, -0.2 (saturated), 0.02, -0.03, 0, 0
    np.testing.assert_allclose(forces, _law(p, e, e_dot, qd_ddot), rtol=1e-12)
    K, f0 = p["switching_gain"], p["weight_force"]
    assert forces[0] == pytest.approx(f0 + p["k"] * 0.2 + K)
    assert forces[1] == pytest.approx(f0 - p["k"] * 0.2 - K)
    assert forces[2] == pytest.approx(f0 + (p["k"] + K / p["boundary_layer"]) * 0.02)
    assert forces[4] == pytest.approx(f0 + p["mass"] * p["lambda"] * e_dot[4])
    assert forces[5] == pytest.approx(f0 + p["mass"] * 3.0)
    c = p["k"] + K / p["boundary_layer"]
    np.testing.assert_array_equal(controller.gains()["stiffness"], np.full(6, p["lambda"] * c))


def test_the_example_schema_admits_the_config_and_refuses_a_bad_value(example_params):
    schema = load_class(EXAMPLE).schema()
    jsonschema.validate(example_params, schema)
    assert contract_problems(EXAMPLE, example_params) == []
    assert contract_problems(EXAMPLE, dict(example_params, mass=-1.0)) == [
        ("mass", "-1.0 is less than the minimum of 0 (SlidingMode.schema())")]


def test_a_controller_of_ones_own_is_built_from_its_entry_without_the_common_gains(
        config, example_params):
    controller = make_controller(config["controllers"]["SlidingMode"], None, TS,
                                 load=load_class)
    assert (controller.lam, controller.phi) == (example_params["lambda"],
                                                example_params["boundary_layer"])
    rc = run_config(config, "paper", "SlidingMode")
    assert rc["common_gains"] is None and rc["controller_config"]["type"] == EXAMPLE
    path = ROOT / "examples" / "sliding_mode.py"
    assert rc["controller_source"] == {"module": "examples.sliding_mode",
                                       "file": "examples/sliding_mode.py",
                                       "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}
    assert "controller_source" not in run_config(config, "paper", "SMRAC")
    assert context_controllers(config, ["SMRAC", "PID", "DASCS", "SlidingMode"]) == [
        "PID", "SlidingMode"]


def test_the_module_file_hash_follows_its_bytes(tmp_path, monkeypatch):
    """A module of the working directory (the repository root) is found, and an edit of
    its file moves its hash, which reruns its runs (run_config carries it)."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.delitem(sys.modules, "hash_probe_controller", raising=False)  # an earlier run's
    module = tmp_path / "hash_probe_controller.py"
    module.write_text(textwrap.dedent("""
        import numpy as np
        class Zero:
            def __init__(self, params, sample_period):
                pass
            def step(self, t, q, q_dot, q_d, q_d_dot, q_d_ddot):
                return np.zeros(6)
    """))
    kind = "python:hash_probe_controller:Zero"
    first = controller_source(kind)
    assert first["file"] == "hash_probe_controller.py"
    with open(module, "a") as fh:
        fh.write("# an edit\n")
    assert controller_source(kind)["sha256"] == hashlib.sha256(module.read_bytes()).hexdigest()
    assert controller_source(kind)["sha256"] != first["sha256"]


@pytest.mark.parametrize("kind, reason", [
    ("smrac", "is not of the form python:<module>:<Class>"),
    ("python:examples.sliding_mode", "is not of the form python:<module>:<Class>"),
    ("python:examples.nothing_here:X", "no module named examples.nothing_here"),
    ("python:examples.sliding_mode:Nope", "has no class Nope (its classes: SlidingMode)"),
])
def test_load_class_names_the_reason(kind, reason):
    with pytest.raises(ContractError, match=reason.replace("(", r"\(").replace(")", r"\)")):
        load_class(kind)


def test_a_step_that_raises_or_returns_bad_forces_is_reported(config):
    rc = run_config(config, "paper", "SMRAC")
    assert output_problems("python:broken_controllers:ThreeForces", {}, rc) == [
        "step returned forces of shape (3,), not (6,) at the first sample (t = 0.0 s)"]
    assert output_problems(EXAMPLE, {}, rc)[0].startswith(
        "SlidingMode(params, sample_period = 0.001) raised KeyError")
    assert output_problems("python:broken_controllers:NaNForces", {}, rc)[0].startswith(
        "step returned non-finite forces")
    assert output_problems("python:broken_controllers:WordGains", {}, rc) == [
        "gains() after the first sample does not give a dict of arrays of numbers (ValueError: "
        "could not convert string to float: 'high')"]


def _with_own(kind: str, duration: float) -> dict:
    """:func:`short_config` whose one scenario runs ``kind`` alone for ``duration`` s."""
    cfg = short_config()
    cfg.pop("tuning")   # its robustness members would step the controller on other plants
    cfg.pop("margins")  # and so would the margins' conditions
    cfg["controllers"]["Own"] = {"type": kind}
    cfg["scenarios"] = {"paper": cfg["scenarios"]["paper"] | {
        "duration": duration, "payload": None, "controllers": ["Own"]}}
    return cfg


def test_the_pre_run_check_prepares_a_controller_as_the_run_does(config, needs_plan):
    """A controller that refuses step before prepare() passes the check, which gives it
    the run's own plan (every array equal to the last bit)."""
    cfg = _with_own(needs_plan, 0.05)
    validate_config(cfg)
    rc = run_config(cfg, "paper", "Own")
    assert output_problems(needs_plan, {}, rc) == []
    plans = sys.modules["needs_plan_controller"].PLANS
    expected = motion_plan(rc)
    assert len(plans) == 1 and isinstance(plans[0], MotionPlan)   # the check is cached
    for field in ("t", "pose", "rate", "acceleration", "nominal_forces"):
        np.testing.assert_array_equal(getattr(plans[0], field), getattr(expected, field))
    assert len(expected.t) == 50 and expected.nominal_forces.shape == (50, 6)


def test_a_prepare_that_raises_is_reported_before_the_first_sample(config, tmp_path,
                                                                    monkeypatch):
    (tmp_path / "bad_prepare_controller.py").write_text(NEEDS_PLAN.replace(
        "PLANS.append(plan)", "raise ValueError('no plan wanted')"))
    monkeypatch.syspath_prepend(tmp_path)
    rc = run_config(config, "paper", "SMRAC")
    assert output_problems("python:bad_prepare_controller:NeedsPlan", {}, rc) == [
        "prepare(plan) raised ValueError: no plan wanted before the first sample"]


@pytest.mark.exudyn
def test_a_controller_that_needs_its_plan_closes_the_loop(config, needs_plan):
    """The run prepares it as the check does (with :func:`motion_plan`, the test above):
    its forces are the plan's nominal forces. (The run's plan is the last one given: the
    check's, cached per process, may or may not have run in this one.)"""
    from dascs_repro.run.closed_loop import run_closed_loop

    cfg = _with_own(needs_plan, 0.02)
    validate_config(cfg)
    rc = run_config(cfg, "paper", "Own")
    series, _ = run_closed_loop(rc)
    run_plan = sys.modules["needs_plan_controller"].PLANS[-1]
    np.testing.assert_array_equal(run_plan.nominal_forces, motion_plan(rc).nominal_forces)
    np.testing.assert_array_equal(series[[f"force{i}" for i in range(1, 7)]].to_numpy(),
                                  run_plan.nominal_forces)
