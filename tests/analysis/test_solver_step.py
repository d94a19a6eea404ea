"""The plant as the solver steps it (analysis.solver_step) against Exudyn's own
generalized-alpha on a point mass, and its effect on a loop's gain margin."""
import control as ct
import exudyn as exu
import numpy as np
import pytest

from dascs_repro.analysis.loop_margins import pid_controller, sampled_loop, simultaneous_gain_margin
from dascs_repro.analysis.solver_step import generalized_alpha_plant
from dascs_repro.model.linearization import LegSpaceModel
from dascs_repro.model.solver import simulation_settings

#: A force pulse and a step back, over a dozen steps (enough for alpha_m's transient).
FORCES = np.array([1.0, 0, 0, -0.5, 0, 0, 0, 0, 0, 0, 0, 0])
MASS = 2.0


def _exudyn_point_mass(solver_cfg):
    """Position and velocity at the start of each step of a free point mass under
    FORCES, set in the pre-step as the plant's actuators are."""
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
        mbs.SetLoadParameter(load, "loadVector", [FORCES[k] if k < len(FORCES) else 0.0, 0, 0])
        return True

    mbs.SetPreStepUserFunction(pre_step)
    mbs.SolveDynamic(simulation_settings(solver_cfg, len(FORCES) * h))
    return np.array(states[:len(FORCES)])


@pytest.mark.exudyn
def test_the_model_steps_a_point_mass_as_exudyn_does(config):
    """Same positions and velocities to 1e-9 of their scale (Newton's tolerance on a
    linear step is far below it)."""
    solver = config["solver"]
    expected = _exudyn_point_mass(solver)
    model = LegSpaceModel(np.zeros(6), 0.0, MASS * np.eye(6), np.zeros((6, 6)), np.zeros((6, 6)))
    plant = generalized_alpha_plant(model, solver["step"], solver["spectral_radius"])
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
