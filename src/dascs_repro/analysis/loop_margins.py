"""Margins of the sampled fixed-gain loops on the linearised plant (python-control).

The loop is the one :func:`~dascs_repro.run.closed_loop.run_closed_loop` closes: at each
sample t_k the controller reads q_k and q'_k (the state at the start of the step) and
its force is held over [t_k, t_k+1] (zero-order hold), so the plant is G ZOH-discretised
at T_s and the loop has the one-sample delay of any sampled loop (q_k+1 is the first to
feel F_k) and no other. The PID (:class:`~dascs_repro.control.controllers.PID`, and the
feedback part of PID_FF) is

    F_k = kp e_k + ki I_k + kd e'_k,   I_k = I_k-1 + T_s (e_k + e_k-1) / 2,

with e = q_d - q and e' = q_d' - q' the measured rate: per leg
C(z) = kp + ki (T_s/2)(z + 1)/(z - 1) on q and kd on q'. The loop broken at the
actuators is L(z) = C(z) G_d(z), 6 x 6, closed with negative feedback.

Exact zero-order hold differs from the project's runs, whose generalized-alpha solver
takes one step per sample (issue 36: up to 21 % in gain margin on one modal mass); pass
:func:`~dascs_repro.analysis.solver_step.generalized_alpha_plant` as ``plant`` for the
loop the runs close.
"""

from __future__ import annotations

import control as ct
import numpy as np

from dascs_repro.analysis.frequency import plant_system
from dascs_repro.model.linearization import LegSpaceModel

__all__ = ["pid_controller", "sampled_loop", "first_order_lag", "loop_at_a_time",
           "classical_margins", "frequencies", "disk_margins", "simultaneous_gain_margin",
           "simultaneous_lag_margin", "simultaneous_margins", "stability_boundary"]

#: Bisection: relative width at which a simultaneous margin is taken as found.
BISECTION_TOLERANCE = 1e-4
#: Frequencies of the classical margins' response (its crossings are interpolated).
N_FREQUENCIES = 1000
#: Frequencies of the disk margins, a minimum over them (300 and 400 give the config's
#: PID the same margins to 0.1 %).
N_DISK_FREQUENCIES = 300
#: Largest simultaneous gain margin searched; beyond it the margin is reported infinite.
MAX_GAIN_MARGIN = 1e3


def pid_controller(kp: float, ki: float, kd: float, sample_period: float) -> ct.StateSpace:
    """The six legs' discrete PID as a state-space system (sample time T_s).

    Parameters
    ----------
    kp, ki, kd : float
        N/m, N/(m s), N s/m.
    sample_period : float
        T_s, s.

    Returns
    -------
    control.StateSpace
        12 inputs (q, q': m, m/s), 6 outputs (the force with the sign of negative
        feedback, N); one state per leg, w_k+1 = w_k + q_k, so that
        ki I_k = ki T_s w_k + ki T_s q_k / 2.
    """
    eye = np.eye(6)
    return ct.ss(eye, np.hstack([eye, 0 * eye]), ki * sample_period * eye,
                 np.hstack([(kp + ki * sample_period / 2) * eye, kd * eye]), sample_period)


def first_order_lag(time_constant: float, sample_period: float,
                    mean_over_step: bool = False) -> ct.StateSpace:
    """The actuators' lag of :class:`~dascs_repro.model.actuators.ActuatorLag` at one
    solver step per sample, 6 x 6, a = exp(-T_s / tau): its value at the step's end,
    (1 - a) z / (z - a) per leg, or with ``mean_over_step`` its mean over the step,
    (1 - c) + c (1 - a) / (z - a), c = tau (1 - a) / T_s."""
    a = np.exp(-sample_period / time_constant)
    eye = np.eye(6)
    if mean_over_step:
        c = time_constant * (1 - a) / sample_period
        return ct.ss(a * eye, (1 - a) * eye, c * eye, (1 - c) * eye, sample_period)
    return ct.ss(a * eye, eye, a * (1 - a) * eye, (1 - a) * eye, sample_period)


def sampled_loop(model: LegSpaceModel, controller: ct.StateSpace,
                 actuator: ct.StateSpace | None = None,
                 plant: ct.StateSpace | None = None) -> ct.StateSpace:
    """L(z) = C(z) G_d(z) [A(z)], broken at the actuators' input, 6 x 6.

    Parameters
    ----------
    model : LegSpaceModel
    controller : control.StateSpace
        Discrete, 12 inputs (q, q'), 6 outputs (:func:`pid_controller`).
    actuator : control.StateSpace, optional
        Discrete 6 x 6 between the command and the legs (:func:`first_order_lag`, a
        delay); None: ideal actuators.
    plant : control.StateSpace, optional
        G_d, discrete at T_s, 6 inputs, 12 outputs (q, q'), e.g. the solver's
        (:func:`~dascs_repro.analysis.solver_step.generalized_alpha_plant`); None: G
        ZOH-discretised at T_s.
    """
    if plant is None:
        plant = ct.sample_system(plant_system(model, rates=True), controller.dt, method="zoh")
    loop = controller * plant
    return loop if actuator is None else loop * actuator


def loop_at_a_time(loop: ct.StateSpace, leg: int) -> ct.StateSpace:
    """The SISO loop seen at leg ``leg`` (0-based) with the other five closed."""
    others = np.eye(6)
    others[leg, leg] = 0.0
    return ct.feedback(loop, others)[leg, leg]


def classical_margins(loop: ct.StateSpace, n_frequencies: int = N_FREQUENCIES) -> dict:
    """Gain, phase and delay margins of a SISO discrete loop, from its frequency
    response on :func:`frequencies` (python-control's polynomial method is
    ill-conditioned at this order with every pole near z = 1; the response is not), and
    the crossing at the Nyquist frequency, which the response's search does not see.

    Returns
    -------
    dict
        ``gain_margin`` (the least crossing above 1 of the negative real axis: how much
        the gain may rise; inf if none), ``gain_margin_lower`` (the largest below 1, or
        0: how far it may fall), ``phase_margin_deg``, ``delay_margin_s`` (the least of
        PM / omega_c over the gain crossovers: a transport delay, exact in whole
        samples), ``crossover_rad_s`` (where that least delay margin is).
    """
    response = ct.frd(loop, frequencies(loop.dt, n_frequencies), smooth=True)
    gm, pm, _, _, wc, _ = ct.stability_margins(response, returnall=True)
    at_nyquist = complex(loop(-1.0)).real  # L(-1) is real; the response search ends there
    gm = np.append(np.asarray(gm, dtype=float), 1 / -at_nyquist if at_nyquist < 0 else [])
    delays = np.deg2rad(pm) / np.asarray(wc, dtype=float)
    first = int(np.argmin(np.where(delays > 0, delays, np.inf))) if len(wc) else None
    return {"gain_margin": float(gm[gm > 1].min(initial=np.inf)),
            "gain_margin_lower": float(gm[gm < 1].max(initial=0.0)),
            "phase_margin_deg": float(pm[first]) if first is not None else np.inf,
            "delay_margin_s": float(delays[first]) if first is not None else np.inf,
            "crossover_rad_s": float(wc[first]) if first is not None else np.nan}


def frequencies(sample_period: float, n_frequencies: int = N_FREQUENCIES) -> np.ndarray:
    """Log-spaced frequencies, rad/s, shape (n_frequencies,): four decades up to the
    Nyquist frequency pi / T_s itself (where a sampled loop's phase often crosses
    -180 deg)."""
    nyquist = np.pi / sample_period
    return np.logspace(np.log10(nyquist) - 4, np.log10(nyquist), n_frequencies)


def disk_margins(loop: ct.StateSpace, n_frequencies: int = N_DISK_FREQUENCIES) -> dict:
    """Balanced (skew 0) disk margins, python-control's :func:`control.disk_margins`,
    on :func:`frequencies`.

    A MIMO ``loop`` gives the multiloop margin (independent complex perturbations on
    every leg at once, mu upper bound by SLICOT AB13MD); a SISO one the loop's own.

    Returns
    -------
    dict
        ``disk_margin`` (alpha), ``disk_gain_margin`` (factor, not dB),
        ``disk_phase_margin_deg``.
    """
    alpha, gain_db, phase = ct.disk_margins(loop, frequencies(loop.dt, n_frequencies),
                                            skew=0.0)
    return {"disk_margin": float(alpha), "disk_gain_margin": float(10 ** (gain_db / 20)),
            "disk_phase_margin_deg": float(phase)}


def simultaneous_gain_margin(loop: ct.StateSpace) -> float:
    """The factor on all six actuators' forces at once at which the loop loses
    stability (closed-loop poles on the unit circle, by bisection); what the
    time-domain gain margin (``plant.actuator_gain``) measures."""
    return stability_boundary(lambda k: k * loop, 1.0, MAX_GAIN_MARGIN)


def simultaneous_lag_margin(model: LegSpaceModel, controller: ct.StateSpace,
                            largest: float = 0.1, plant: ct.StateSpace | None = None) -> float:
    """The actuator time constant tau (s) at which the loop with :func:`first_order_lag`
    on all six legs loses stability (by bisection up to ``largest``; ``plant`` as
    :func:`sampled_loop` takes it); what the time-domain "delay margin"
    (``plant.actuator_time_constant``) measures."""
    ts = controller.dt
    return stability_boundary(
        lambda tau: sampled_loop(model, controller, first_order_lag(tau, ts), plant),
        ts * 1e-3, largest)


def simultaneous_margins(model: LegSpaceModel, controller: ct.StateSpace,
                         plant: ct.StateSpace | None = None) -> dict:
    """:func:`simultaneous_gain_margin` and :func:`simultaneous_lag_margin` (s) of the
    loop of :func:`sampled_loop` (``plant`` as it takes it)."""
    return {"simultaneous_gain_margin": simultaneous_gain_margin(
                sampled_loop(model, controller, plant=plant)),
            "simultaneous_lag_margin_s": simultaneous_lag_margin(model, controller, plant=plant)}


def stability_boundary(loop_at, low: float, high: float) -> float:
    """The value x at which the loop ``loop_at(x)`` (6 x 6, closed with negative unit
    feedback) loses stability, by bisection between ``low`` (assumed stable) and
    ``high`` to :data:`BISECTION_TOLERANCE`; inf if it is stable at ``high``."""
    return _bisect(lambda x: _stable(loop_at(x)), low, high)


def _stable(loop: ct.StateSpace) -> bool:
    """Whether the loop closed with negative unit feedback is stable (|poles| < 1)."""
    return bool(np.max(np.abs(ct.feedback(loop, np.eye(6)).poles())) < 1.0)


def _bisect(stable, low: float, high: float) -> float:
    """The boundary between ``stable(low)`` (assumed) and instability below ``high``;
    inf if ``stable(high)``."""
    if stable(high):
        return np.inf
    while high - low > BISECTION_TOLERANCE * low:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if stable(middle) else (low, middle)
    return low
