"""What reaches the legs: the commanded actuator force, optionally late (a transport
delay), through a first-order lag and times a gain error.

The paper models ideal actuators: the force of eq. (15) acts at once and exactly. A real
ball-screw drive with its current loop and its bus does not. :class:`TransportDelay`
models a dead time: the command reaches the drive ``delay`` s late. :class:`ActuatorLag`
models the simplest bandwidth limit, tau F' = F_cmd - F, solved exactly over each solver
step for the command held over it (zero-order hold), and a gain error: the drive applies
``gain`` times the lagged command (a torque constant off its data sheet, a screw's
efficiency), which is also how a loop's gain margin is measured. The three act in this
order: delay, then lag, then gain. The time series records the command (eq. 15).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

__all__ = ["WHOLE_STEP_TOLERANCE", "TransportDelay", "ActuatorLag"]

#: A delay within this fraction of a solver step of a whole number of steps is that whole
#: number (d / h in floating point: 0.0003 / 0.0001 is 2.9999999999999996).
WHOLE_STEP_TOLERANCE = 1e-9


class TransportDelay:
    """The command held over each solver step, reaching the legs ``delay`` s late.

    Parameters
    ----------
    delay : float
        d, s (``plant.actuator_delay``), > 0.
    step : float
        Solver step h, s: :meth:`apply` takes the command held over one step.

    Notes
    -----
    With d / h = m + f (m whole steps, 0 <= f < 1), the delayed zero-order hold
    u(t - d) spends the first f h of step n on the command of step n - m - 1 and the rest
    on that of step n - m. :meth:`apply` returns its mean over the step,

        F_n = (1 - f) u_(n-m) + f u_(n-m-1),

    the exact impulse of the delayed hold over the step (which the solver then holds over
    it): a delay line of whole steps (whole samples when d is a multiple of the sample
    period) plus the fraction inside one step. Only the step in which the delayed command
    switches mixes two commands; in every other step the mean is the command itself.
    Until the first command arrives (t < d) the legs get the first command, as the lag
    starts at its command: no force step at t = 0.
    """

    def __init__(self, delay: float, step: float):
        steps = float(delay) / float(step)
        if abs(steps - round(steps)) <= WHOLE_STEP_TOLERANCE:
            steps = float(round(steps))
        self.whole = int(math.floor(steps))
        self.fraction = steps - self.whole
        self.line: deque = deque(maxlen=self.whole + 2)

    def apply(self, command: np.ndarray) -> np.ndarray:
        """The delayed command's mean over the coming step, N (``command``: the one held
        over it, shape (6,))."""
        command = np.array(command, dtype=float)
        if not self.line:
            self.line.extend([command] * self.line.maxlen)
        self.line.append(command)
        newer, older = self.line[-1 - self.whole], self.line[0]
        if self.fraction == 0.0 or np.array_equal(newer, older):
            return newer
        return (1.0 - self.fraction) * newer + self.fraction * older


class ActuatorLag:
    """Transport delay, first-order lag and gain between the commanded and the applied leg
    forces, in this order.

    Parameters
    ----------
    time_constant : float or None
        tau, s (``plant.actuator_time_constant``); None or 0: no lag.
    step : float
        Solver step h, s: :meth:`apply` advances delay and lag by one step.
    gain : float
        Applied over commanded force (``plant.actuator_gain``; absent: 1, exact drives).
    delay : float or None
        d, s (``plant.actuator_delay``, :class:`TransportDelay`); None or 0: none.
    mean_over_step : bool
        The lag's force over a step: its mean over the step (the exact impulse of the
        continuous lag), for a solver that holds each step's force as a zero-order hold
        (``solver.restart_each_step``); False: its value at the step's end, as one
        generalized-alpha run wants it (the run's blend of each force with the last
        delays it by about half a step, so that the pair is near the continuous lag;
        docs/solver_step_frequency.md).

    Attributes
    ----------
    ideal : bool
        Neither delay nor lag: the applied force is ``gain`` times the command at once,
        nothing to update between control samples.
    """

    def __init__(self, time_constant: float | None, step: float, gain: float = 1.0,
                 delay: float | None = None, mean_over_step: bool = False):
        self.lagged = bool(time_constant)
        self.keep = math.exp(-step / float(time_constant)) if self.lagged else 0.0
        # the mean over a step of u + (F - u) exp(-t/tau) is u + (F - u) * start_weight
        self.start_weight = (float(time_constant) * (1.0 - self.keep) / step
                             if self.lagged and mean_over_step else None)
        self.delay = TransportDelay(delay, step) if delay else None
        self.ideal = not self.lagged and self.delay is None
        self.gain = float(gain)
        self.force = None

    def apply(self, command: np.ndarray) -> np.ndarray:
        """The force applied over the coming step, N: gain F with
        F <- u + (F - u) exp(-h/tau), u the command (delayed, if a delay is set: its mean
        over the step is the command the lag holds over it); with ``mean_over_step``,
        gain (u + (F - u) tau (1 - exp(-h/tau)) / h), F the value at the step's start.

        The first call starts the lag at its command (no force step at t = 0).
        """
        if self.delay is not None:
            command = self.delay.apply(command)
        if not self.lagged or self.force is None:
            self.force = np.array(command, dtype=float)
            applied = self.force
        else:
            start = self.force
            self.force = command + (start - command) * self.keep
            applied = (self.force if self.start_weight is None
                       else command + (start - command) * self.start_weight)
        return applied if self.gain == 1.0 else self.gain * applied
