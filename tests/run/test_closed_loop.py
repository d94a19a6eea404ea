"""The closed-loop runner (dascs_repro.run.closed_loop).

The runner's contract: every column and metadata key of a closed-loop run against its
definition (docs/data-contracts.md), and the run config, initial plant, payload event and force-limit
failure it builds on.

A 0.2 s run of the real runner, with the plant's state and the forces it receives
recorded at the plant boundary: the pose columns are the plant's pose, q and qdot its leg
lengths and rates, qd the inverse kinematics (eq. 41) of the desired pose, qe = qd - q
(eq. 6), eps eq. (7) of them, and force what the plant was given. Mutation testing found
these columns unchecked by the fast tests (e.g. ``qe = qd + q`` survived). The circle runs
at 0.7 Hz so that the start pose differs from the pose one second later; a second case
steps the solver twice per control sample, and a third adds a first-order actuator lag
(``plant.actuator_time_constant``), whose applied forces are checked against the exact
step response tau F' = F_cmd - F. (Starting at rest is not covered: with the configured
gains both controllers fail within 5 ms from rest.)

The paper scenario, shortened to 4 s (payload at 3 s), closes the loop through the payload
and runs deterministically to the last bit."""

import contextlib
import copy
import re
import time
from importlib import metadata
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from dascs_repro.config.resolve import run_config
from dascs_repro.config.plugins import load_class
from dascs_repro.control.contract import ContractError
from dascs_repro.control.registry import make_controller
from dascs_repro.errors import SimulationError
from dascs_repro.model.geometry import geometry_from_config, leg_lengths
from dascs_repro.model.plant import StewartPlant
from dascs_repro.model.trajectories import desired_leg_motion, desired_pose
from dascs_repro.run.closed_loop import (GAIN_RECORD_PERIOD, RECORDED_PACKAGES, GainTrace,
                                         Watch, _check_forces, _check_state,
                                         apply_payload_if_due, initial_plant, run_closed_loop)
from dascs_repro.run.series import TIME_SERIES_COLUMNS

pytestmark = pytest.mark.exudyn

LEGS = range(1, 7)
POSE = ("x", "y", "z", "roll", "pitch", "yaw")


def _run(config, solver_step, time_constant):
    cfg = copy.deepcopy(config)
    sc = cfg["scenarios"]["paper"]
    sc["duration"] = 0.2
    sc["trajectory"] = dict(sc["trajectory"], frequency=0.7)
    sc["payload"]["time"] = 0.1
    cfg["solver"]["step"] = solver_step
    cfg["plant"]["actuator_time_constant"] = time_constant
    rc = run_config(cfg, "paper", "DASCS")
    states, forces = [], []
    read_state, set_leg_forces = StewartPlant.read_state, StewartPlant.set_leg_forces

    def recording_read_state(plant):
        states.append(read_state(plant))
        return states[-1]

    def recording_set_leg_forces(plant, value):
        forces.append(np.array(value, dtype=float))
        set_leg_forces(plant, value)

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(StewartPlant, "read_state", recording_read_state)
        patch.setattr(StewartPlant, "set_leg_forces", recording_set_leg_forces)
        start = time.perf_counter()
        series, meta = run_closed_loop(rc)
        elapsed = time.perf_counter() - start
    return rc, series, meta, states, np.array(forces), elapsed


@pytest.mark.parametrize("solver_step, time_constant", [(0.001, None), (0.0005, None),
                                                        (0.0005, 0.0002)])
def test_columns_and_metadata_are_their_definitions(config, solver_step, time_constant):
    rc, series, meta, states, applied, elapsed = _run(config, solver_step, time_constant)
    n = int(round(rc["duration"] / rc["sample_period"]))
    assert list(series.columns) == list(TIME_SERIES_COLUMNS) and len(series) == n
    assert all(series[c].dtype == float for c in TIME_SERIES_COLUMNS)
    assert len(states) == n  # the controller runs once per sample only
    command = series[[f"force{i}" for i in LEGS]].to_numpy()
    if time_constant is None:  # ideal: the command, once per sample
        np.testing.assert_array_equal(applied, command)
    else:  # the lag advances every solver step on the command held over the sample
        held = np.repeat(command, int(round(rc["sample_period"] / solver_step)), axis=0)
        expected = [held[0]]
        for value in held[1:]:
            expected.append(value + (expected[-1] - value) * np.exp(-solver_step / time_constant))
        np.testing.assert_allclose(applied, expected, rtol=1e-13, atol=1e-9)
    t = series["t"].to_numpy()
    np.testing.assert_array_equal(t, np.arange(n) * rc["sample_period"])
    pose_d = desired_pose(rc["trajectory"], t)[0]
    np.testing.assert_array_equal(series[[f"{p}_d" for p in POSE]].to_numpy(), pose_d)
    np.testing.assert_allclose(series[list(POSE)].to_numpy(), [s.pose for s in states],
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(series[list(POSE)].to_numpy()[0], pose_d[0], rtol=0, atol=1e-12)
    geometry = geometry_from_config(rc["plant"]["geometry"])
    qd = series[[f"qd{i}" for i in LEGS]].to_numpy()
    q = series[[f"q{i}" for i in LEGS]].to_numpy()
    qe = series[[f"qe{i}" for i in LEGS]].to_numpy()
    np.testing.assert_allclose(qd, leg_lengths(geometry, pose_d), rtol=0, atol=1e-14)
    np.testing.assert_array_equal(q, [s.q for s in states])
    np.testing.assert_array_equal(series[[f"qdot{i}" for i in LEGS]].to_numpy(),
                                  [s.q_dot for s in states])
    np.testing.assert_array_equal(qe, qd - q)
    np.testing.assert_allclose(series[[f"eps{i}" for i in LEGS]].to_numpy(),
                               qe / qd - np.roll(qe / qd, -1, axis=1), rtol=0, atol=1e-15)
    assert np.abs(states[0].q_dot).max() > 0.05  # m/s: on the circle from t = 0

    assert meta["status"] == "ok"  # what the metrics and the log lines read (failed: run.files)
    assert meta["run_config"] == rc and meta["payload"] == rc["payload"]
    assert meta["sensor_noise"] == rc["sensor_noise"] and meta["legs"] == rc["plant"]["leg"]
    assert meta["versions"] == {"python": meta["versions"]["python"],
                                **{p: metadata.version(p) for p in RECORDED_PACKAGES}}
    assert meta["solver_statistics"]["dof"] == 6
    np.testing.assert_array_equal(meta["base_joints"], geometry.base_joints)
    np.testing.assert_array_equal(meta["platform_joints"], geometry.platform_joints)
    assert 0.0 < meta["wall_time_s"] <= elapsed
    record = meta["gains"]   # every GAIN_RECORD_PERIOD from t = 0
    assert record["names"] == ["f", "k0", "k1", "a", "b", "c"]
    every = int(round(GAIN_RECORD_PERIOD / rc["sample_period"]))
    assert record["t"] == series["t"].to_numpy()[::every].tolist()
    values = np.asarray(record["values"])
    assert values.shape == (len(record["t"]), 6, 6) and len(values) > 1
    # each record holds its own sample's gains: the adaptive ones move during the run
    assert not np.array_equal(values[0], values[-1])


def test_gains_of_another_shape_break_the_contract_by_name():
    class Ragged:
        def gains(self):
            return {"k0": np.ones(3)}

    with pytest.raises(ContractError, match=r"^gains\(\) gave \['k0'\] with shapes other than "
                                            r"\(6,\) or a scalar"):
        GainTrace(Ragged(), 4).take(0)


class _Gains:
    """A controller whose ``gains()`` are a scalar (one value for the six legs) and a
    value per leg: the ragged case of ``_per_leg_rows``."""

    def gains(self):
        return {"k0": 2.0, "k1": np.arange(6.0)}


@pytest.mark.parametrize("sample_period, n, every", [
    (0.001, 1, 1),     # one sample: no period to read from the samples
    (0.001, 2, 100),   # two: the period from the first two
    (0.2, 5, 1),       # samples sparser than the record's period: every one
    (0.05, 6, 2),
])
def test_the_gain_record_takes_a_sample_every_period_even_of_a_short_or_sparse_run(
        sample_period, n, every):
    trace = GainTrace(_Gains(), n)
    for k in range(n):
        trace.take(k)
    t = np.arange(n) * sample_period
    record = trace.record(t)
    assert record["names"] == ["k0", "k1"] and record["t"] == t[::every].tolist()
    assert np.asarray(record["values"]).tolist() == [[[2.0] * 6, list(np.arange(6.0))]] * len(
        record["t"])


def _leg_errors(config, solver_step, restart_each_step):
    cfg = copy.deepcopy(config)
    cfg["solver"]["restart_each_step"] = restart_each_step
    rc, series, meta, _, _, _ = _run(cfg, solver_step, None)
    assert rc["solver"]["restart_each_step"] is restart_each_step
    n = int(round(rc["duration"] / rc["sample_period"]))
    assert len(series) == n and np.isfinite(series.to_numpy(dtype=float)).all()
    assert meta["solver_statistics"]["steps"] == int(round(rc["duration"] / solver_step)) + 1
    return series[[f"qe{i}" for i in LEGS]].to_numpy()


@pytest.mark.slow
@pytest.mark.acceptance
def test_the_restarted_solver_is_converged_at_the_sample_period(config):
    """``solver.restart_each_step`` on DASCS's loop through a payload landing: at
    h = T_s the legs' errors are those at T_s/8 restarted within 0.1 % of their largest
    value (measured 0.04 %), while one generalized-alpha run at T_s is 5 % or more off
    (measured 10.6 %) and at T_s/8 still nearer the restarted T_s than its own T_s
    (first-order convergence to the same solution, issue 36)."""
    reference = _leg_errors(config, 0.001 / 8, True)
    scale = np.abs(reference).max()
    restarted = np.abs(_leg_errors(config, 0.001, True) - reference).max()
    blended = np.abs(_leg_errors(config, 0.001, False) - reference).max()
    blended_fine = np.abs(_leg_errors(config, 0.001 / 8, False) - reference).max()
    assert restarted < 1e-3 * scale
    assert blended > 0.05 * scale
    assert blended_fine < 0.25 * blended


def test_run_config_applies_the_scenario_s_layout_and_names_bad_overrides(config):
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["joint_layout"] = "literal"
    rc = run_config(cfg, "paper", "SMRAC")
    assert rc["plant"]["geometry"]["joint_layout"] == "literal"
    assert cfg["plant"]["geometry"]["joint_layout"] == "conventional"  # a copy was changed
    cfg["scenarios"]["paper"]["overrides"] = {"metrics.settling_band": 2.0}
    with pytest.raises(ValueError, match=r"`scenarios\.paper\.overrides\.metrics\.settling_band`"):
        run_config(cfg, "paper", "SMRAC")


@pytest.mark.parametrize("initial_condition", ["desired", "rest"])
def test_initial_plant_starts_on_the_desired_pose_moving_or_at_rest(config, initial_condition):
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["initial_condition"] = initial_condition
    rc = run_config(cfg, "paper", "SMRAC")
    state = initial_plant(rc, geometry_from_config(rc["plant"]["geometry"]))
    np.testing.assert_allclose(state.read_state().pose, desired_pose(rc["trajectory"], 0.0)[0][0],
                               rtol=0, atol=1e-15)
    speed = np.abs(state.read_state().q_dot).max()
    assert speed < 1e-15 if initial_condition == "rest" else speed > 0.1


class _PayloadProbe:
    """Stands in for the plant: records add_payload calls."""

    def __init__(self):
        self.payload_added, self.calls = False, []

    def add_payload(self, mass, inertia):
        self.calls.append((mass, inertia))
        self.payload_added = True


@pytest.mark.parametrize("mass", [0.5, 40.0])
def test_payload_of_any_positive_mass_lands_once_on_its_sample(mass):
    probe = _PayloadProbe()
    payload = {"mass": mass, "time": 0.003, "inertia": [0.0, 0.0, 0.0]}
    for k in range(6):
        apply_payload_if_due(probe, payload, k * 0.001, 0.001)
        assert probe.calls == ([] if k < 3 else [(mass, [0.0, 0.0, 0.0])])


def test_a_payload_of_no_mass_adds_nothing():
    """Mass 0 is a payload event that adds nothing (config schema), its inertia included."""
    probe = _PayloadProbe()
    for k in range(6):
        apply_payload_if_due(probe, {"mass": 0.0, "time": 0.003, "inertia": [0.1, 0.1, 0.2]},
                             k * 0.001, 0.001)
    assert probe.calls == []


@contextlib.contextmanager
def _recorded_states():
    """The plant's states as the runner reads them, appended to the yielded list."""
    states = []
    read_state = StewartPlant.read_state
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(StewartPlant, "read_state",
                      lambda plant: states.append(read_state(plant)) or states[-1])
        yield states


@pytest.mark.parametrize("restart_each_step", [False, True])
def test_force_limit_failure_names_the_leg_and_its_force(config, restart_each_step):
    """With a 1 N limit the run fails at the first sample whose force exceeds it; the
    message names the leg whose force is largest in magnitude and that force, both
    recomputed here by replaying the same controller on the states the plant reported.
    The restarted solver stops on the pre-step's False as one run does."""
    cfg = copy.deepcopy(config)
    cfg["plant"]["actuator_force_limit"] = 1.0
    cfg["solver"]["restart_each_step"] = restart_each_step
    cfg["scenarios"]["paper"]["duration"] = 0.01
    rc = run_config(cfg, "paper", "SMRAC")
    with _recorded_states() as states, pytest.raises(SimulationError) as failure:
        run_closed_loop(rc)
    geometry = geometry_from_config(rc["plant"]["geometry"])
    t = np.arange(len(states)) * rc["sample_period"]
    qd, qd_dot, qd_ddot = desired_leg_motion(geometry, *desired_pose(rc["trajectory"], t))
    controller = make_controller(rc["controller_config"], rc["common_gains"], rc["sample_period"])
    for k, state in enumerate(states):
        force = controller.update(state.q, state.q_dot, qd[k], qd_dot[k], qd_ddot[k]).force
    leg = int(np.argmax(np.abs(force)))
    assert np.abs(force).max() > 1.0 and len(states) > 1
    assert str(failure.value).endswith(
        f"actuator force {force[leg]:.1f} N on leg {leg + 1} exceeds "
        f"plant.actuator_force_limit = 1.0 N at t = {t[-1]:.4f} s")


def test_a_controller_of_ones_own_closes_the_loop(config):
    """The example of examples/sliding_mode.py over 0.2 s: the forces the plant got are its
    law replayed on the states the plant reported, and its gains() are in the metadata."""
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 0.2
    rc = run_config(cfg, "paper", "SlidingMode")
    with _recorded_states() as states:
        series, meta = run_closed_loop(rc)
    t = series["t"].to_numpy()
    geometry = geometry_from_config(rc["plant"]["geometry"])
    qd, qd_dot, qd_ddot = desired_leg_motion(geometry, *desired_pose(rc["trajectory"], t))
    replay = make_controller(rc["controller_config"], None, rc["sample_period"],
                             load=load_class)
    expected = [replay.step(t[k], s.q, s.q_dot, qd[k], qd_dot[k], qd_ddot[k])
                for k, s in enumerate(states)]
    np.testing.assert_array_equal(series[[f"force{i}" for i in LEGS]].to_numpy(), expected)
    record = meta["gains"]   # the example's gains are constant: every record is the replay's
    assert record["names"] == list(replay.gains())
    assert np.asarray(record["values"]).tolist() == [
        [np.broadcast_to(v, (6,)).tolist() for v in replay.gains().values()]] * len(record["t"])
    assert meta["run_config"]["controller_source"]["module"] == "examples.sliding_mode"
    assert np.abs(series[[f"qe{i}" for i in LEGS]].to_numpy()).max() < 1e-3  # m: it tracks


def test_a_step_that_goes_wrong_during_the_run_fails_it_naming_the_step(config):
    """The config check steps a controller once; a wrong shape later fails the run."""
    cfg = copy.deepcopy(config)
    cfg["controllers"]["Late"] = {"type": "python:broken_controllers:LateThreeForces"}
    cfg["scenarios"]["paper"]["duration"] = 0.01
    with pytest.raises(SimulationError, match=r"controller 'Late': controller: step returned "
                       r"forces of shape \(3,\), not \(6,\) at t = 0.0010 s"):
        run_closed_loop(run_config(cfg, "paper", "Late"))


def test_a_controller_that_raises_stops_the_run_naming_its_exception(config, monkeypatch):
    """Any exception of a controller's step is a stop that names itself (no diagnosis):
    its type and words, and the sample's time."""
    import dascs_repro.run.closed_loop as closed_loop
    make = closed_loop.make_controller

    def raising_on_the_third_step(*args, **kwargs):
        controller, calls = make(*args, **kwargs), []

        def step(*step_args):
            calls.append(1)
            if len(calls) == 3:
                raise ZeroDivisionError("no room left")
            return controller.update(*step_args[1:]).force
        return type("Raising", (), {"step": staticmethod(step)})()

    monkeypatch.setattr(closed_loop, "make_controller", raising_on_the_third_step)
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 0.01
    with pytest.raises(SimulationError) as failure:
        run_closed_loop(run_config(cfg, "paper", "SMRAC"))
    assert str(failure.value) == ("scenario 'paper', controller 'SMRAC': controller step "
                                  "raised ZeroDivisionError: no room left at t = 0.0020 s")


def test_a_watch_sees_the_samples_so_far_and_its_answer_stops_the_run(config):
    """A watch is called every ``every`` s on the samples so far (their q_e and forces
    those of the series); one that never answers leaves the run as it is, one that
    answers stops it there, naming the time and its answer (no diagnosis)."""
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 0.3
    rc = run_config(cfg, "paper", "PID")
    plain, _ = run_closed_loop(rc)
    seen = []

    def silent(t, qe, force):
        seen.append((t.copy(), qe.copy(), force.copy()))
        return ""

    watched, _ = run_closed_loop(rc, Watch(0.1, silent))
    pd.testing.assert_frame_equal(watched, plain)
    assert [len(t) for t, _, _ in seen] == [100, 200]  # not at the run's last sample
    t, qe, force = seen[-1]
    assert t.tolist() == plain["t"][:200].tolist()
    assert qe.tolist() == plain[[f"qe{i}" for i in LEGS]][:200].to_numpy().tolist()
    assert force.tolist() == plain[[f"force{i}" for i in LEGS]][:200].to_numpy().tolist()
    with pytest.raises(SimulationError) as stopped:
        run_closed_loop(rc, Watch(0.1, lambda t, qe, force: "too late" if t[-1] > 0.15 else ""))
    assert str(stopped.value) == ("scenario 'paper', controller 'PID': stopped at "
                                  "t = 0.1990 s: too late")


@pytest.fixture(scope="module")
def short_paper(config):
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 4.0
    return cfg


@pytest.mark.parametrize("controller", ["SMRAC", "DASCS"])
def test_paper_scenario_closed_loop(short_paper, controller):
    rc = run_config(short_paper, "paper", controller)
    series, meta = run_closed_loop(rc)
    assert list(series.columns) == list(TIME_SERIES_COLUMNS) and len(series) == 4000
    assert np.all(np.isfinite(series.to_numpy()))
    qe = series[[f"qe{i}" for i in range(1, 7)]].to_numpy()
    # bounded: the 40 kg payload at 3 s moves the legs by well under 1 mm (paper: ~3-6 mm)
    assert 1e-5 < np.abs(qe).max() < 1e-3
    after = series["t"].to_numpy() >= 3.0
    assert np.abs(qe[after]).max() > 2 * np.abs(qe[~after][-1000:]).max()  # the payload shows
    # eps column is eq. (7) of the logged errors
    qd = series[[f"qd{i}" for i in range(1, 7)]].to_numpy()
    eps = qe / qd - np.roll(qe / qd, -1, axis=1)
    np.testing.assert_allclose(series[[f"eps{i}" for i in range(1, 7)]].to_numpy(), eps,
                               rtol=0, atol=1e-15)
    assert meta["solver_statistics"]["dof"] == 6
    again, _ = run_closed_loop(rc)
    assert again.equals(series)  # deterministic to the last bit


def _stopped(rc) -> str:
    with pytest.raises(SimulationError) as failure:
        run_closed_loop(rc)
    return str(failure.value)


@pytest.mark.slow
def test_a_diverging_loop_is_named_unstable_with_its_frequency_and_growth(config, capfd):
    """DASCS's ablation with beta = 100 m/s on the paper scenario diverges within 2 s: the
    message names the loop's instability, the oscillation's frequency (above the 50 Hz
    cut-off) and its growth, and keeps the solver's own words as the cause; Exudyn's own
    failure banner is not printed (it would bury a search's progress)."""
    cfg = copy.deepcopy(config)
    cfg["controllers"]["DASCS"].update(type="dascs_ablation", beta=100.0)
    cfg["scenarios"]["paper"]["duration"] = 2.5
    why = _stopped(run_config(cfg, "paper", "DASCS"))
    assert "SOLVER FAILED" not in capfd.readouterr().out
    found = re.search(r"control loop unstable: forces oscillate at (\d+) Hz, .* "
                      r"\(x([0-9.e+]+)\) \(solver failure", why)
    assert found, why
    assert float(found.group(1)) >= 50 and float(found.group(2)) >= 2


@pytest.mark.parametrize("steps", [0, "all"])
def test_a_solver_that_returns_unfinished_without_raising_fails_the_run(config, monkeypatch,
                                                                        steps):
    """Exudyn's solver may report an unfinished run by its return value alone, no
    exception and no cause recorded: before the first sample (`steps` 0) or after every
    sample was logged (its last step's Newton failing). Either way the run fails, its
    message naming the last sample logged and the non-convergence."""
    import dascs_repro.run.closed_loop as closed_loop
    solve = closed_loop.solve

    def unfinished(plant, settings, pre_step, *how):
        if steps == "all":
            solve(plant, settings, pre_step, *how)
        return False

    monkeypatch.setattr(closed_loop, "solve", unfinished)
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 0.05
    why = _stopped(run_config(cfg, "paper", "SMRAC"))
    last = "0.0490" if steps == "all" else "0.0000"
    assert f"(solver stopped after t = {last} s (Newton did not converge))" in why, why


@pytest.mark.slow
def test_a_solver_stop_with_the_loop_calm_is_a_numerical_failure(config, monkeypatch):
    """The paper scenario's SMRAC, its solver made to stop at t = 1.5 s as Exudyn does on
    a Newton failure: forces and gains were steady, so the message says a numerical
    failure with the loop calm, and gives the forces' growth that shows it."""
    import dascs_repro.run.closed_loop as closed_loop
    solve = closed_loop.solve

    def stopping_solve(plant, settings, pre_step, *how):
        def pre_step_until(mbs, t_end):
            if t_end > 1.5:
                raise RuntimeError("SolveDynamic terminated")
            return pre_step(mbs, t_end)
        return solve(plant, settings, pre_step_until, *how)

    monkeypatch.setattr(closed_loop, "solve", stopping_solve)
    cfg = copy.deepcopy(config)
    why = _stopped(run_config(cfg, "paper", "SMRAC"))
    assert "numerical failure with the loop calm" in why and "gains steady" in why, why
    growth = float(re.search(r"\(x([0-9.e+]+)\)", why).group(1))
    assert growth < 2


@pytest.mark.parametrize("lengths, message", [
    ((0.6, 0.6, 0.6, 0.6, 0.6, 0.4401), "leg 6 is 0.4401 m long"),     # below the stroke
    ((0.6, 0.7512, 0.6, 0.6, 0.6, 0.6), "leg 2 is 0.7512 m long"),     # above it
    ((0.449, 0.6, 0.6, 0.6, 0.6, 0.76), "leg 6 is 0.7600 m long"),     # both: the farther
    ((0.45, 0.6, 0.6, 0.6, 0.6, 0.75), None),                          # on the bounds: inside
])
def test_the_stroke_check_names_the_leg_farthest_outside(lengths, message):
    """The run's stop at the leg stroke (plant.leg.min_length, max_length) names the leg
    farthest outside it and its length; a state on a bound is inside; a non-finite rate
    stops the run first."""
    state = SimpleNamespace(q=np.array(lengths), q_dot=np.zeros(6))
    if message is None:
        _check_state(state, (0.45, 0.75))
    else:
        with pytest.raises(SimulationError) as stop:
            _check_state(state, (0.45, 0.75))
        assert str(stop.value) == (f"leg stroke limit: {message}, outside [plant.leg.min_length, "
                                   "plant.leg.max_length] = [0.45, 0.75] m")
    state.q_dot[3] = np.nan
    with pytest.raises(SimulationError, match="^non-finite plant state$"):
        _check_state(state, (0.45, 0.75))


def test_the_force_check_names_the_largest_force_above_the_limit():
    """The run's stop at plant.actuator_force_limit: a force of the limit's size is
    allowed; above it the largest (in magnitude) is named with its leg; non-finite first."""
    at_limit = np.array([100.0, -500.0, 0.0, 500.0, 20.0, 0.0])
    _check_forces(at_limit, 500.0)
    _check_forces(at_limit * 10, None)                  # no limit: any finite force
    with pytest.raises(SimulationError) as stop:
        _check_forces(np.array([100.0, -500.5, 0.0, 500.2, 20.0, 0.0]), 500.0)
    assert str(stop.value) == ("actuator force -500.5 N on leg 2 exceeds "
                               "plant.actuator_force_limit = 500.0 N")
    with pytest.raises(SimulationError, match="^non-finite actuator force$"):
        _check_forces(np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0]), None)
