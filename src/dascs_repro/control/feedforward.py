"""The model-based baseline a robotics engineer builds first (not in the paper): the PID
of eq. (6) on the leg errors plus a feedforward of the nominal inverse dynamics along the
desired motion, computed before the run and given to :meth:`PIDFeedforward.prepare` in
the :class:`~dascs_repro.control.contract.MotionPlan`
(:func:`~dascs_repro.model.nominal_dynamics.nominal_leg_forces`: Kane's equations of the
config's plant without the payload, the platform and every leg body with its mass and
inertia in its swing and slide, and the drives' friction and reflected mass if the plant
has them). The payload is left to the PID part.

With no ``model_error`` in the controller's entry the model is the simulated plant's own
dynamics, exactly: an oracle no engineer has, so its results are an upper bound of the
model-based baseline. ``model_error`` (scale factors on the platform's mass and inertia
and the legs' masses, :func:`~dascs_repro.model.nominal_dynamics.with_model_error`) makes
the model a nominal one with errors (issue 37 item 3).
"""

from __future__ import annotations

import numpy as np

from dascs_repro.control.contract import MotionPlan
from dascs_repro.control.controllers import PID, ControllerStep

__all__ = ["PIDFeedforward"]


class PIDFeedforward(PID):
    """T = F_ff(t_k) + kp q_e + ki int q_e + kd q_e' (the feedforward from :meth:`prepare`)."""

    def __init__(self, kp: float, ki: float, kd: float, sample_period: float):
        super().__init__(kp, ki, kd, sample_period)
        self.sample_period = sample_period
        self.feedforward: np.ndarray | None = None

    def prepare(self, plan: MotionPlan) -> None:
        """Keep the nominal forces at every sample time of the run."""
        self.feedforward = plan.nominal_forces

    def update(self, q, q_dot, qd, qd_dot, qd_ddot, k: int = 0) -> ControllerStep:
        feedback = super().update(q, q_dot, qd, qd_dot, qd_ddot)
        return ControllerStep(feedback.force + self.feedforward[k], feedback.r, feedback.gains)

    def step(self, t, q, q_dot, qd, qd_dot, qd_ddot) -> np.ndarray:
        if self.feedforward is None:
            raise RuntimeError("PIDFeedforward.step before prepare(): no feedforward")
        self.last = self.update(q, q_dot, qd, qd_dot, qd_ddot, int(round(t / self.sample_period)))
        return self.last.force
