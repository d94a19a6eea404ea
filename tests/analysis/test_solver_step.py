"""The plant as the solver steps it (analysis.solver_step) against Exudyn's own
generalized-alpha on a point mass, its convergence to the exact hold as the solver
substeps a sample, and its effect on a loop's gain margin; the same with the solver
restarted at every step (``solver.restart_each_step``): a zero-order hold."""
from types import SimpleNamespace

import control as ct
import exudyn as exu
import numpy as np
import pytest

from dascs_repro.analysis.loop_margins import pid_controller, sampled_loop, simultaneous_gain_margin
from dascs_repro.analysis.frequency import plant_system
from dascs_repro.analysis.solver_step import (
    generalized_alpha_plant,
    held_over_sample,
)
from dascs_repro.model.linearization import LegSpaceModel
from dascs_repro.model.solver import simulation_settings, solve

#: A force pulse and a step back, over a dozen steps (enough for alpha_m's transient).
FORCES = np.array([1.0, 0, 0, -0.5, 0, 0, 0, 0, 0, 0, 0, 0])
MASS = 2.0


def _exudyn_point_mass(solver_cfg, forces=FORCES, restart_each_step=False):
    """Position and velocity at the start of each step of a free point mass under
    ``forces`` (one a step), set in the pre-step as the plant's actuators are, solved as
    the runs solve (``model.solver.solve``)."""
    h = solver_cfg["step"]
    mbs = exu.SystemContainer().AddSystem()
    body = mbs.CreateMassPoint(referencePosition=[0, 0, 0], mass=MASS)
    load = mbs.CreateForce(itemNumber=body, loadVector=[0, 0, 0])
    node = mbs.GetObject(body)["nodeNumber"]
    mbs.Assemble()
    states = []

    def pre_step(mbs, t):
        k = int(round(t / h)) - 1
        states.append([mbs.GetNodeOutput(node, exu.OutputVariableType.Position)[0],
                       mbs.GetNodeOutput(node, exu.OutputVariableType.Velocity)[0]])
        mbs.SetLoadParameter(load, "loadVector", [forces[k] if k < len(forces) else 0.0, 0, 0])
        return True

    assert solve(SimpleNamespace(mbs=mbs), simulation_settings(solver_cfg, len(forces) * h),
                 pre_step, restart_each_step)
    return np.array(states[:len(forces)])


@pytest.mark.exudyn
@pytest.mark.parametrize("restart", [False, True])
def test_the_model_steps_a_point_mass_as_exudyn_does(config, restart):
    """Same positions and velocities to 1e-9 of their scale (Newton's tolerance on a
    linear step is far below it), in one generalized-alpha run and restarted at every
    step (``solver.restart_each_step``)."""
    solver = config["solver"]
    expected = _exudyn_point_mass(solver, restart_each_step=restart)
    model = LegSpaceModel(np.zeros(6), 0.0, MASS * np.eye(6), np.zeros((6, 6)), np.zeros((6, 6)))
    plant = generalized_alpha_plant(model, solver["step"], solver["spectral_radius"],
                                    restart=restart)
    u = np.zeros((6, len(FORCES)))
    u[0] = FORCES
    _, y = ct.forced_response(plant, U=u)
    for modelled, exudyn in ((y[0], expected[:, 0]), (y[6], expected[:, 1])):
        np.testing.assert_allclose(modelled, exudyn, atol=1e-9 * np.abs(exudyn).max())


def test_the_solvers_step_lowers_the_kd_limited_gain_margin():
    """PID 13 of the comparison on the lightest modal mass (3.30 kg), T_s = h = 1 ms,
    rho_inf = 0.8: exact hold 3.75, the solver's step 2.97 (issue 36's independent
    model, quoted to three figures)."""
    model = LegSpaceModel(np.zeros(6), 0.0, 3.30 * np.eye(6), np.zeros((6, 6)), np.zeros((6, 6)))
    controller = pid_controller(645438.9719241725, 419080.3613104406, 1761.74892522073, 1e-3)
    exact = simultaneous_gain_margin(sampled_loop(model, controller))
    stepped = simultaneous_gain_margin(sampled_loop(
        model, controller, plant=generalized_alpha_plant(model, 1e-3, 0.8)))
    assert exact == pytest.approx(3.75, abs=0.005)
    assert stepped == pytest.approx(2.97, abs=0.005)


@pytest.mark.exudyn
def test_substeps_step_a_point_mass_as_exudyn_does_with_the_force_held(config):
    """Four solver steps a sample, the force held over the sample: the lifted plant's
    state at each sample is Exudyn's at every fourth step."""
    n, solver = 4, {**config["solver"], "step": config["solver"]["step"] / 4}
    expected = _exudyn_point_mass(solver, np.repeat(FORCES, n))[::n]
    model = LegSpaceModel(np.zeros(6), 0.0, MASS * np.eye(6), np.zeros((6, 6)), np.zeros((6, 6)))
    plant = generalized_alpha_plant(model, solver["step"], solver["spectral_radius"], n)
    u = np.zeros((6, len(FORCES)))
    u[0] = FORCES
    _, y = ct.forced_response(plant, U=u)
    for modelled, exudyn in ((y[0], expected[:, 0]), (y[6], expected[:, 1])):
        np.testing.assert_allclose(modelled, exudyn, atol=1e-9 * np.abs(exudyn).max())


def _oscillator(mass=3.3, damping=30.0, stiffness=2e4) -> LegSpaceModel:
    """Six uncoupled mass-spring-dampers (kg, N s/m, N/m)."""
    eye = np.eye(6)
    return LegSpaceModel(np.zeros(6), 0.0, mass * eye, damping * eye, stiffness * eye)


def test_one_substep_is_the_one_step_plant_exactly():
    """substeps=1 is the default, one solver step a sample: the 24-state plant, 6 inputs,
    12 outputs (q, q'), dt = h."""
    model = _oscillator()
    default = generalized_alpha_plant(model, 1e-3, 0.8)
    plant = generalized_alpha_plant(model, 1e-3, 0.8, substeps=1)
    assert np.array_equal(plant.A, default.A) and np.array_equal(plant.B, default.B)
    assert np.array_equal(plant.C, np.hstack([np.eye(12), np.zeros((12, 12))]))
    assert np.array_equal(plant.D, np.zeros((12, 6))) and plant.dt == 1e-3


@pytest.mark.parametrize("substeps", [1, 3])
def test_a_free_mass_under_a_constant_force_moves_as_f_t2_over_2m(substeps):
    """Generalized-alpha integrates a constant acceleration exactly (from a consistent
    start: both accelerations F/m): after N samples q = F t^2 / (2 m), q' = F t / m."""
    mass, force, h, n = 3.3, np.arange(1.0, 7.0), 2.5e-4, 40
    model = LegSpaceModel(np.zeros(6), 0.0, mass * np.eye(6), np.zeros((6, 6)),
                          np.zeros((6, 6)))
    plant = generalized_alpha_plant(model, h, 0.8, substeps=substeps)
    x = np.concatenate([np.zeros(12), force / mass, force / mass])
    for _ in range(n):
        x = plant.A @ x + plant.B @ force
    t = n * substeps * h
    assert np.allclose(x[:6], force * t ** 2 / (2 * mass), rtol=1e-9, atol=0)
    assert np.allclose(x[6:12], force * t / mass, rtol=1e-9, atol=0)


def test_substeps_lift_the_step_over_the_sample():
    """n steps at h with the input held: A^n, sum A^k B; 24 states, 6 in, 12 out,
    dt = n h."""
    model, h, n = _oscillator(), 2.5e-4, 4
    one = generalized_alpha_plant(model, h, 0.8)
    lifted = generalized_alpha_plant(model, h, 0.8, substeps=n)
    assert lifted.A.shape == (24, 24) and lifted.B.shape == (24, 6)
    assert lifted.C.shape == (12, 24) and lifted.dt == pytest.approx(n * h, rel=1e-15)
    np.testing.assert_allclose(lifted.A, np.linalg.matrix_power(one.A, n), rtol=1e-12, atol=1e-15)
    x = np.zeros(24)
    for _ in range(n):
        x = one.A @ x + one.B[:, 0]
    np.testing.assert_allclose(lifted.B[:, 0], x, rtol=1e-12, atol=1e-18)


@pytest.mark.parametrize("substeps", [0, -1, 2.5])
def test_substeps_must_be_a_whole_number_of_at_least_one(substeps):
    with pytest.raises(ValueError, match="substeps"):
        held_over_sample(generalized_alpha_plant(_oscillator(), 1e-3, 0.8), substeps)


def test_substeps_converge_to_the_exact_hold_at_first_order():
    """On a mass-spring-damper at T_s = 1 ms the response at 10, 100, 500 rad/s tends to
    the exact zero-order hold's as h -> 0, halving as h halves: first order, not second,
    because the held force steps at every sample and the method's algorithmic
    acceleration lags the step (trapezoidal rho_inf = 1 does the same). Its leading term
    is a delay of h / 2: without it the rest is under 5 % of the error."""
    model, ts, rho = _oscillator(), 1e-3, 0.8
    z = np.exp(1j * np.array([10.0, 100.0, 500.0]) * ts)
    exact = ct.sample_system(plant_system(model, rates=True), ts, method="zoh")(z)[0, 0]
    errors = []
    for n in (2, 4, 8, 16, 32):
        stepped = generalized_alpha_plant(model, ts / n, rho, n)(z)[0, 0]
        errors.append(np.abs(stepped - exact) / np.abs(exact))
        if n == 8:
            half_step = exact * np.exp(-1j * np.angle(z) / (2 * n))
            assert np.all(np.abs(stepped - half_step) / np.abs(exact) < 0.05 * errors[-1])
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 1.9) & (ratios < 2.1)), ratios
    assert np.all(errors[-1] < 0.01)


@pytest.mark.exudyn
def test_restarted_exudyn_moves_a_point_mass_as_the_zero_order_hold(config):
    """Restarted at every step, Exudyn integrates a free mass under a force held over
    each step exactly: q_k+1 = q_k + h q'_k + F_k h^2 / 2m, q'_k+1 = q'_k + F_k h / m (to
    1e-9 of the scale); one generalized-alpha run does not (it lags the force's steps:
    off by 7 % of the scale in position, 49 % in velocity)."""
    solver, h = config["solver"], config["solver"]["step"]
    q, v, exact = 0.0, 0.0, []
    for force in FORCES:
        exact.append([q, v])
        q, v = q + h * v + force * h * h / (2 * MASS), v + force * h / MASS
    exact = np.array(exact)
    scale = np.abs(exact).max(axis=0)
    restarted = _exudyn_point_mass(solver, restart_each_step=True)
    np.testing.assert_allclose(restarted, exact, rtol=0, atol=1e-9 * scale.min())
    blended = _exudyn_point_mass(solver)
    assert np.all(np.abs(blended - exact).max(axis=0) > 0.05 * scale)


def test_restarted_at_one_step_a_sample_the_plant_is_the_exact_hold():
    """On the mass-spring-damper at T_s = h = 1 ms the restarted plant's response at 10,
    100, 500 rad/s is within 0.4 % of the exact hold's (a restart of generalized-alpha at
    rho_inf < 1 from a = q'' leaves an O(h^2) error a step), more than ten times closer
    than one generalized-alpha run's; PID 13's gain margin on the lightest modal mass is
    the exact hold's 3.75 (2.97 blended)."""
    model, ts, rho = _oscillator(), 1e-3, 0.8
    z = np.exp(1j * np.array([10.0, 100.0, 500.0]) * ts)
    exact = ct.sample_system(plant_system(model, rates=True), ts, method="zoh")(z)[0, 0]
    restarted = generalized_alpha_plant(model, ts, rho, restart=True)(z)[0, 0]
    blended = generalized_alpha_plant(model, ts, rho)(z)[0, 0]
    error = np.abs(restarted - exact) / np.abs(exact)
    assert np.all(error < 0.004), error
    assert np.all(np.abs(blended - exact) / np.abs(exact) > 10 * error)
    mass = LegSpaceModel(np.zeros(6), 0.0, 3.30 * np.eye(6), np.zeros((6, 6)), np.zeros((6, 6)))
    controller = pid_controller(645438.9719241725, 419080.3613104406, 1761.74892522073, 1e-3)
    margin = simultaneous_gain_margin(sampled_loop(
        mass, controller, plant=generalized_alpha_plant(mass, 1e-3, 0.8, restart=True)))
    assert margin == pytest.approx(3.75, abs=0.005)
