"""The restarted solver (``solver.restart_each_step``, dascs_repro.model.solver): one
Newmark(beta', gamma') run whose start-of-step accelerations are set to the consistent
ones is the generalized-alpha integrator restarted at every step, on the real plant,
through a payload landing, a transport delay, a drive lag and a gain on the force, with
the drives' friction and reflected mass at two solver steps a sample, and under a load
that is a function of time."""

import copy
from types import SimpleNamespace

import exudyn as exu
import numpy as np
import pytest

import dascs_repro.model.solver as solver_module
from dascs_repro.config.resolve import run_config
from dascs_repro.model.solver import restarted_step_by_step, simulation_settings, solve
from dascs_repro.run.closed_loop import run_closed_loop

pytestmark = pytest.mark.exudyn


#: Newton's tolerances tight enough that the two ways of stepping reach the same
#: discrete solution to far below the bound (at the configured 1e-8 relative they differ
#: by up to 4.5e-10 m, Newton's tolerance: the fast way keeps its Jacobian across steps).
CONVERGED = {"newton_relative_tolerance": 1e-11, "newton_absolute_tolerance": 1e-13}


@pytest.mark.parametrize("scenario, controller, changes", [
    ("paper", "DASCS", {"plant.actuator_delay": 0.0005}),          # a delay of half a step
    ("paper", "PID", {"plant.actuator_time_constant": 0.001, "plant.actuator_gain": 2.0}),
    # the drives (friction law, reflected mass) and two solver steps a sample
    ("paper_drives", "SMRAC", {"sample_period": 0.002}),
])
def test_the_restarted_solver_is_the_integrator_restarted_at_every_step(
        config, monkeypatch, scenario, controller, changes):
    """0.3 s with the 40 kg landing at 0.1 s, Newton converged: leg errors within 1e-10 m
    of the step-by-step restart's (errors of about 0.5 mm), forces within 1e-7 of their
    scale; one generalized-alpha run is off by more than 1e-7 m."""
    rc = run_config(config, scenario, controller)
    rc.update(duration=0.3, payload=dict(rc["payload"], time=0.1))
    for key, value in changes.items():
        if key.startswith("plant."):
            rc["plant"] = dict(rc["plant"], **{key.removeprefix("plant."): value})
        else:
            rc[key] = value
    rc["solver"] = dict(rc["solver"], restart_each_step=True, **CONVERGED)
    ours, _ = run_closed_loop(copy.deepcopy(rc))
    monkeypatch.setattr(solver_module, "_solve_restarting", restarted_step_by_step)
    reference, _ = run_closed_loop(copy.deepcopy(rc))
    errors = [f"qe{i}" for i in range(1, 7)]
    forces = [f"force{i}" for i in range(1, 7)]
    assert np.abs(reference[errors]).to_numpy().max() > 1e-4
    assert np.abs(ours[errors] - reference[errors]).to_numpy().max() < 1e-10
    scale = np.abs(reference[forces]).to_numpy().max()
    assert np.abs(ours[forces] - reference[forces]).to_numpy().max() < 1e-7 * scale
    blended, _ = run_closed_loop(dict(copy.deepcopy(rc), solver=dict(
        rc["solver"], restart_each_step=False)))
    assert np.abs(blended[errors] - reference[errors]).to_numpy().max() > 1e-7


def _point_mass_under_a_load_of_time(config, monkeypatch, reference: bool):
    """Positions at each step's start of a point mass under a force that is a function
    of time, evaluated by Exudyn in every Newton iteration at the system's time, beside
    a held force set in the pre-step."""
    solver_cfg = dict(config["solver"])
    h = solver_cfg["step"]
    mbs = exu.SystemContainer().AddSystem()
    body = mbs.CreateMassPoint(referencePosition=[0, 0, 0], mass=2.0)
    mbs.CreateForce(itemNumber=body, loadVector=[0, 0, 0],
                    loadVectorUserFunction=lambda mbs, t, load: [np.sin(300.0 * t), 0, 0])
    held = mbs.CreateForce(itemNumber=body, loadVector=[0, 0, 0])
    node = mbs.GetObject(body)["nodeNumber"]
    mbs.Assemble()
    positions = []

    def pre_step(mbs, t):
        positions.append(mbs.GetNodeOutput(node, exu.OutputVariableType.Position)[0])
        mbs.SetLoadParameter(held, "loadVector", [(-1.0) ** round(t / h), 0, 0])
        return True

    if reference:
        monkeypatch.setattr(solver_module, "_solve_restarting", restarted_step_by_step)
    assert solve(SimpleNamespace(mbs=mbs), simulation_settings(solver_cfg, 20 * h), pre_step,
                 restart_each_step=True)
    return np.array(positions)


def test_a_load_of_time_sees_each_step_s_time(config, monkeypatch):
    """The restart's consistent solve sets the system's time to the run's start; each
    step's time is put back, so that a load of time acts as when restarted step by step
    (to 1e-9 of the motion; a load evaluated at t = 0 moves it by far more)."""
    ours = _point_mass_under_a_load_of_time(config, monkeypatch, reference=False)
    reference = _point_mass_under_a_load_of_time(config, monkeypatch, reference=True)
    scale = np.abs(reference).max()
    assert scale > 0
    np.testing.assert_allclose(ours, reference, rtol=0, atol=1e-9 * scale)
