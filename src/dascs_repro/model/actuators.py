"""What reaches the legs: the commanded actuator force, optionally through a first-order
lag and times a gain error.

The paper models ideal actuators: the force of eq. (15) acts at once and exactly. A real
ball-screw drive with its current loop does not; :class:`ActuatorLag` models the simplest
such bandwidth limit, tau F' = F_cmd - F, solved exactly over each solver step for the
command held over it (zero-order hold), and a gain error: the drive applies ``gain``
times the lagged command (a torque constant off its data sheet, a screw's efficiency),
which is also how a loop's gain margin is measured. The time series records the command
(eq. 15).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["ActuatorLag"]


class ActuatorLag:
    """First-order lag between the commanded and the applied leg forces.

    Parameters
    ----------
    time_constant : float or None
        tau, s (``plant.actuator_time_constant``); None or 0: ideal actuators, the applied
        force is the command.
    step : float
        Solver step h, s: :meth:`apply` advances the lag by one step.
    gain : float
        Applied over commanded force (``plant.actuator_gain``; absent: 1, exact drives).
    """

    def __init__(self, time_constant: float | None, step: float, gain: float = 1.0):
        self.ideal = not time_constant
        self.keep = 0.0 if self.ideal else math.exp(-step / float(time_constant))
        self.gain = float(gain)
        self.force = None

    def apply(self, command: np.ndarray) -> np.ndarray:
        """The force applied over the coming step, N: gain F with
        F <- F_cmd + (F - F_cmd) exp(-h/tau).

        The first call starts the lag at its command (no force step at t = 0).
        """
        if self.ideal or self.force is None:
            self.force = np.array(command, dtype=float)
        else:
            self.force = command + (self.force - command) * self.keep
        return self.force if self.gain == 1.0 else self.gain * self.force
