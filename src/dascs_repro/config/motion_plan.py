"""The motion ahead of a run, as a controller's optional ``prepare`` receives it
(:class:`~dascs_repro.control.contract.MotionPlan`): one builder for the run
(:mod:`dascs_repro.run.closed_loop`) and for the pre-run check
(:func:`dascs_repro.config.plugins.output_problems`), so that the two cannot differ.
"""

from __future__ import annotations

import numpy as np

from dascs_repro.control.contract import MotionPlan, is_external
from dascs_repro.model.geometry import geometry_from_config
from dascs_repro.model.trajectories import desired_pose

__all__ = ["motion_plan", "prepared"]


def motion_plan(rc: dict) -> MotionPlan:
    """The plan of a run: its sample times t_k = k * sample_period, k = 0 ..
    duration / sample_period - 1, the desired pose, rate and acceleration there, and the
    nominal inverse dynamics of its plant along them
    (:func:`~dascs_repro.model.nominal_dynamics.nominal_leg_forces`), with the model error
    of a built-in controller's ``model_error`` and the drives of its ``model_drive`` (absent:
    the exact model, the run's own plant; a controller of one's own owns its parameters, so
    its plan is always the exact model).

    ``rc`` is a resolved run config (:func:`~dascs_repro.config.resolve.run_config`); its
    ``plant``, ``controller_config``, ``trajectory``, ``duration`` and ``sample_period``
    are read.
    """
    # the inverse dynamics need the plant model, which imports the simulator: imported
    # here, so that validating a config whose controllers have no prepare imports none
    from dascs_repro.model.nominal_dynamics import nominal_leg_forces

    ts = float(rc["sample_period"])
    t = np.arange(int(round(rc["duration"] / ts))) * ts
    pose, rate, acceleration = desired_pose(rc["trajectory"], t)
    geometry = geometry_from_config(rc["plant"]["geometry"])
    entry = rc.get("controller_config")   # absent in the pre-run check of one's own
    own = entry is None or is_external(entry["type"])
    model_error = None if own else entry.get("model_error")
    drive = None if own else entry.get("model_drive")
    plant = rc["plant"] if drive is None else {**rc["plant"], **drive}
    return MotionPlan(t, pose, rate, acceleration, nominal_leg_forces(
        geometry, plant, t, pose, rate, acceleration, model_error))


def prepared(controller, rc: dict):
    """``controller`` after ``controller.prepare(motion_plan(rc))`` if it has ``prepare``
    (the contract's optional step before the first sample), else as it is."""
    if hasattr(controller, "prepare"):
        controller.prepare(motion_plan(rc))
    return controller
