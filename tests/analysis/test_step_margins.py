"""The margins against the solver step (analysis.step_margins): the delayed and lagged
plants against the runs' own actuator models and exact discretisations, the margins on
one modal mass, the rule, and the rows and the time-domain records read."""
import control as ct
import numpy as np
import pytest

from dascs_repro.analysis import step_margins as sm
from dascs_repro.analysis.frequency import plant_system
from dascs_repro.analysis.loop_margins import (
    pid_controller,
    sampled_loop,
    simultaneous_lag_margin,
    stability_boundary,
)
from dascs_repro.analysis.solver_step import generalized_alpha_plant, held_over_sample
from dascs_repro.model.actuators import TransportDelay
from dascs_repro.model.linearization import LegSpaceModel

TS, RHO = 1e-3, 0.8
#: PID 13 of the comparison (kp, ki, kd) on the lightest modal mass, 3.30 kg.
PID_13 = (645438.9719241725, 419080.3613104406, 1761.74892522073)


def _mass(mass=3.30, damping=0.0, stiffness=0.0) -> LegSpaceModel:
    eye = np.eye(6)
    return LegSpaceModel(np.zeros(6), 0.0, mass * eye, damping * eye, stiffness * eye)


def _response(system, u):
    return ct.forced_response(system, U=u)[1]


@pytest.mark.parametrize("delay", [1.3e-3, 0.5e-3, 2e-3])
def test_the_delayed_plant_is_the_runs_transport_delay_stepped_by_the_solver(delay):
    """Four solver steps a sample, each applying TransportDelay's mean of the command
    held over the sample (as SampleLoop does): the same q, q' at every sample."""
    model, n = _mass(damping=20.0, stiffness=1e4), 4
    one = generalized_alpha_plant(model, TS / n, RHO)
    rng = np.random.default_rng(3)
    u = np.zeros((6, 30))
    u[:, 1:] = rng.normal(size=(6, 29))
    line, x, expected = TransportDelay(delay, TS / n), np.zeros(24), []
    for k in range(u.shape[1]):
        expected.append(one.C @ x)
        for _ in range(n):
            x = one.A @ x + one.B @ line.apply(u[:, k])
    modelled = _response(sm.delayed_plant(model, TS, RHO, n, delay), u)
    expected = np.array(expected).T
    np.testing.assert_allclose(modelled, expected, atol=1e-10 * np.abs(expected).max())


@pytest.mark.parametrize("quarters", [0, 1, 5])
def test_the_exact_delayed_hold_is_the_zero_order_hold_of_the_delayed_command(quarters):
    """A delay of whole quarter samples: the plant held exactly over each quarter, its
    command a delay line of quarters, gives the same response at the samples."""
    model = _mass(damping=20.0, stiffness=1e4)
    quarter = ct.sample_system(plant_system(model, rates=True), TS / 4, method="zoh")
    if quarters:
        eye = np.eye(6 * quarters)
        line = ct.ss(np.eye(6 * quarters, k=-6), eye[:, :6], eye[-6:], np.zeros((6, 6)),
                     TS / 4)
        quarter = quarter * line
    reference = held_over_sample(quarter, 4)
    u = np.random.default_rng(4).normal(size=(6, 20))
    expected = _response(reference, u)
    modelled = _response(sm.delayed_plant(model, TS, RHO, sm.EXACT, quarters * TS / 4), u)
    np.testing.assert_allclose(modelled, expected, atol=1e-9 * np.abs(expected).max())


def test_one_substep_is_the_frequency_reports_solver_step_lag_margin():
    """The lag advanced at one solver step a sample is loop_margins' first-order lag:
    the same simultaneous lag margin as the frequency report's solver_step one."""
    model, controller = _mass(), pid_controller(*PID_13, TS)
    found = stability_boundary(lambda tau: sampled_loop(
        model, controller, plant=sm.lagged_plant(model, TS, RHO, 1, tau)), TS * 1e-3,
        sm.LARGEST_LAG)
    assert found == pytest.approx(simultaneous_lag_margin(
        model, controller, plant=generalized_alpha_plant(model, TS, RHO)), rel=1e-12)


@pytest.mark.acceptance
def test_on_one_mass_the_margins_tend_to_the_exact_holds():
    """PID 13 on 3.30 kg: gain margin 2.97 at one step a sample and 3.75 held exactly
    (test_solver_step's numbers); every margin at 16 substeps nearer the exact hold's
    than at one; on six identical uncoupled legs the simultaneous transport-delay
    margin is the classical PM / omega_c one (1 %) at 16 substeps and held exactly (at
    one step a sample the delayed command's mean over a whole sample is not a delay of
    the response: 2.4 % apart). About 5 s, 11 s on a loaded machine."""
    model, controller = _mass(), pid_controller(*PID_13, TS)
    coarse, fine, exact = (sm.step_margins(model, controller, RHO, n) for n in (1, 16, sm.EXACT))
    assert coarse["gain"] == pytest.approx(2.97, abs=0.005)
    assert exact["gain"] == pytest.approx(3.75, abs=0.005)
    for key in sm.MARGINS:
        assert abs(fine[key] - exact[key]) < abs(coarse[key] - exact[key]), key
    for found in (fine, exact):
        assert found["delay_s"] == pytest.approx(found["classical_delay_s"], rel=0.01)
    # asked for some margins, it computes those alone, to the same values
    assert sm.step_margins(model, controller, RHO, 1, margins=("gain",)) == {
        "gain": coarse["gain"]}


def _margins(values: dict) -> dict:
    return {key: {n: {"value": v, "payload_kg": 0.0} for n, v in by_step.items()}
            for key, by_step in values.items()}


def test_the_rule_against_the_finest_step_and_against_the_exact_hold():
    steps = {"1": 1.0, "2": 1.85, "4": 2.0, "8": 2.02, "16": 2.05}
    found = sm.verdicts(_margins({"gain": {**steps, "exact": 2.2},
                                  "lag_s": {**steps, "exact": 2.0}}))
    assert found["gain"] == {"converged": 4, "converged_to_exact": None}
    assert found["lag_s"] == {"converged": 4, "converged_to_exact": 4}
    drifting = sm.verdicts(_margins({"gain": {"1": 1.0, "2": 1.2, "4": 1.5, "8": 1.8,
                                              "16": 2.0, "exact": 2.05}}))
    assert drifting["gain"] == {"converged": None, "converged_to_exact": 16}


def test_time_domain_margins_beside_the_frequency_domain_ones():
    record = {"rows": {"PID/37": {"margins": _margins(
        {"gain": {"1": 1.6, "2": 2.9}, "delay_s": {"1": 4e-4, "2": 4.8e-4}})}}}
    time_domain = {"margins": {
        "PID/37": {"gain": {"1": {"margin": 1.68, "beyond_range": False},
                            "2": {"margin": 2.83, "beyond_range": False}},
                   "delay": {"1": {"margin": 4e-4, "beyond_range": True},
                             "2": {"margin": 5.69e-4, "beyond_range": False}}},
        "DASCS/12": {"gain": {"1": {"margin": 5.9, "beyond_range": False}}}}}
    beside = sm.beside_time_domain(record, time_domain)
    assert [(b["row"], b["margin"], b["substeps"]) for b in beside] == [
        ("PID/37", "gain", 1), ("PID/37", "gain", 2), ("PID/37", "delay", 1),
        ("PID/37", "delay", 2)]
    assert beside[0]["ratio"] == pytest.approx(1.6 / 1.68) and beside[0]["agrees"]
    assert beside[2]["beyond_range"] and not beside[3]["agrees"]


def test_rows_are_read_from_the_comparison_and_must_be_fixed_gain(config):
    rows = sm.comparison_rows(config, "docs/comparison_front.csv", ["PID/37", "PID_FF/4"])
    assert [(r["controller"], r["candidate"]) for r in rows.values()] == [
        ("PID", "37"), ("PID_FF", "4")]
    with pytest.raises(KeyError, match="DASCS/12: not a fixed-gain family"):
        sm.comparison_rows(config, "docs/comparison_front.csv", ["DASCS/12"])
    with pytest.raises(KeyError, match="PID/999 is not in"):
        sm.comparison_rows(config, "docs/comparison_front.csv", ["PID/999"])


@pytest.mark.parametrize("substeps", [[1], [2, 1], [1, 1, 2], [0, 1], [1, 2.5]])
def test_substeps_must_increase_from_one_on(substeps):
    with pytest.raises(ValueError, match="substeps"):
        sm.check_substeps(substeps)


def test_the_mean_over_step_lag_is_the_actuators_own():
    """first_order_lag(mean_over_step=True) responds to a command sequence as
    ActuatorLag(mean_over_step=True) applies it (the restarted solver's lag), to
    rounding."""
    from dascs_repro.analysis.loop_margins import first_order_lag
    from dascs_repro.model.actuators import ActuatorLag
    tau, h = 2e-3, 1e-4
    commands = np.random.default_rng(1).normal(size=50)
    lag = ActuatorLag(tau, h, mean_over_step=True)
    lag.apply(np.zeros(6))  # starts at its first command, as the model's zero state
    applied = [lag.apply(np.full(6, u))[0] for u in commands]
    u = np.zeros((6, len(commands)))
    u[0] = commands
    modelled = _response(first_order_lag(tau, h, mean_over_step=True), u)[0]
    np.testing.assert_allclose(modelled, applied, rtol=0, atol=1e-12)


def test_restarted_the_lag_margin_tends_to_the_continuous_lag_s():
    """PID 13 on the lightest modal mass: with the solver restarted and the lag's mean
    applied over each step, the simultaneous lag margin is the exact hold's of the
    continuous lag (1.638 ms) within 3 % at one step a sample (1.682) and 1 % at two
    (1.649)."""
    model, controller = _mass(), pid_controller(*PID_13, TS)
    exact, one, two = (stability_boundary(lambda tau: sampled_loop(
        model, controller, plant=sm.lagged_plant(model, TS, RHO, n, tau, restart=True)),
        TS * 1e-3, sm.LARGEST_LAG) for n in (sm.EXACT, 1, 2))
    assert exact == pytest.approx(1.638e-3, rel=1e-3)
    assert abs(one / exact - 1) < 0.03 and abs(two / exact - 1) < 0.01
