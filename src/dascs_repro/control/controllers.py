"""Decentralized adaptive controllers: SMRAC (Seraji 1989, ref. [30]) and DASCS.

Both share one adaptive law, eq. (15) with the adaptation laws of eq. (25)
(:mod:`dascs_repro.control.adaptive_law`).

The two controllers differ only in the error r and the command u the law acts on:

* SMRAC: r = q_e (eq. 6), u = q_d -- the decentralized MRAC of Seraji;
* DASCS: r = e* + alpha int e* (eq. 14), u of eq. (13), with the cross-coupling error e*
  of eq. (8) built from the synchronization errors of eq. (7).

DASCS with alpha = beta = 0 *is* SMRAC (r = q_e, u = q_d); the tests check that their
forces are identical to the last bit.

Discrete time: the controller is sampled every ``sample_period`` (zero-order hold on its
force). Every integral (the adaptation integrals I_g, int e* and int (eps_i - eps_(i-1))
of eqs. 8 and 13) is accumulated by the trapezoidal rule from t = 0 with zero initial
value. Every derivative is analytic: q_d', q_d'' come from the trajectory, q' is
measured, and r', u', u'' follow by differentiating eqs. (8), (13), (14) -- nothing is
finite-differenced.

Every controller, built-in or one's own, enters the pipeline by the contract of
:mod:`dascs_repro.control.contract`:
:func:`~dascs_repro.control.registry.make_controller` builds it from its type and
parameters, and its ``step(t, q, q_dot, q_d, q_d_dot, q_d_ddot)`` returns the six leg
forces. A built-in law's one sample with what it computed on the way (r, gains) is its
``update``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dascs_repro.control.adaptive_law import GAIN_NAMES, N_LEGS, AdaptiveLaw, Trapezoid
from dascs_repro.control.synchronization import (
    COUPLING_READINGS,
    coupling_difference,
    literal_command,
    synchronization_errors,
    synchronization_errors_rate,
)

__all__ = ["ControllerStep", "SMRAC", "DASCS", "PID"]


@dataclass
class ControllerStep:
    """What one controller step computed."""

    force: np.ndarray  # shape (6,), N
    r: np.ndarray  # shape (6,), the generalized error of the law
    # shape (6 gains, 6 legs), adaptive_law.GAIN_NAMES order (PID: kp, ki, kd, int_qe)
    gains: np.ndarray = field(repr=False)


class _BuiltIn:
    """The contract's ``step`` and ``gains`` over a built-in law's ``update``."""

    #: Names of the rows of :attr:`ControllerStep.gains`.
    gain_names: tuple[str, ...] = GAIN_NAMES
    last: ControllerStep | None = None

    def step(self, t, q, q_dot, qd, qd_dot, qd_ddot) -> np.ndarray:
        """The contract's sample at time t (s): the six leg forces (N) of :meth:`update`."""
        self.last = self.update(q, q_dot, qd, qd_dot, qd_ddot)
        return self.last.force

    def gains(self) -> dict[str, np.ndarray]:
        """Each gain of the last sample over the six legs (none before the first): rows
        of that sample's gain array, which every sample makes anew (read, not written)."""
        if self.last is None:
            return {}
        return dict(zip(self.gain_names, self.last.gains))


class SMRAC(_BuiltIn):
    """Seraji's decentralized MRAC: the law of eq. (15)/(25) on r = q_e, u = q_d."""

    def __init__(self, law: AdaptiveLaw):
        self.law = law

    def update(self, q, q_dot, qd, qd_dot, qd_ddot) -> ControllerStep:
        """One sample: measured q, q' and reference q_d, q_d', q_d'' (all shape (6,))."""
        qe, qe_dot = qd - q, qd_dot - q_dot  # eq. (6)
        force, gains = self.law.step(qe, qe_dot, qd, qd_dot, qd_ddot)
        return ControllerStep(force, qe, gains)


class DASCS(_BuiltIn):
    """Decentralized adaptive synchronized control scheme (paper Sections 2-3).

    Parameters
    ----------
    law : AdaptiveLaw
    alpha : float
        alpha of eqs. (13)-(14), 1/s.
    beta : float
        Coupling parameter beta of eq. (8), m/s (eps is dimensionless).
    coupling_reading : {"consistent", "literal"}
        Which synchronization difference drives u_i in eq. (13); see
        :func:`~dascs_repro.control.synchronization.coupling_difference`. The literal reading
        (eps_n - eps_(n-1) for every leg) breaks eq. (14) for legs 1..5.
    """

    def __init__(self, law: AdaptiveLaw, alpha: float, beta: float, coupling_reading="consistent"):
        if coupling_reading not in COUPLING_READINGS:
            raise ValueError(f"coupling reading {coupling_reading!r} is not one of "
                             f"{COUPLING_READINGS}")
        self.law = law
        self.alpha, self.beta, self.reading = float(alpha), float(beta), coupling_reading
        self.int_difference = Trapezoid(law.integral.dt)  # int (eps_i - eps_(i-1)), eq. (8)
        self.int_e_star = Trapezoid(law.integral.dt)  # int e*, eqs. (13)-(14)

    def update(self, q, q_dot, qd, qd_dot, qd_ddot) -> ControllerStep:
        """One sample: measured q, q' and reference q_d, q_d', q_d'' (all shape (6,))."""
        alpha, beta = self.alpha, self.beta
        qe, qe_dot = qd - q, qd_dot - q_dot  # eq. (6)
        eps = synchronization_errors(qe, qd)  # eq. (7)
        eps_dot = synchronization_errors_rate(qe, qe_dot, qd, qd_dot)
        difference = coupling_difference(eps)  # eps_i - eps_(i-1), eq. (8)
        int_difference = self.int_difference.add(difference)
        e_star = qe + beta * int_difference  # eq. (8)
        e_star_dot = qe_dot + beta * difference
        int_command, command, command_dot = self._command_terms(
            int_difference, difference, coupling_difference(eps_dot))
        offset = beta * int_command + alpha * self.int_e_star.add(e_star)
        offset_dot = beta * command + alpha * e_star
        u, u_dot = qd + offset, qd_dot + offset_dot  # eq. (13)
        u_ddot = qd_ddot + beta * command_dot + alpha * e_star_dot
        r, r_dot = qe + offset, qe_dot + offset_dot  # r = u - q = e* + alpha int e*, eq. (14)
        force, gains = self.law.step(r, r_dot, u, u_dot, u_ddot)
        return ControllerStep(force, r, gains)

    def _command_terms(self, int_difference, difference, difference_dot):
        """The synchronization difference that drives u_i in eq. (13): its integral, value
        and rate. Consistent reading: eq. (8)'s own difference; literal (eq. 13 as
        printed): leg n's, for every leg (the integral of leg n's difference is leg n's
        entry of the integral)."""
        terms = (int_difference, difference, difference_dot)
        if self.reading == "literal":
            return tuple(literal_command(x) for x in terms)
        return terms


class PID(_BuiltIn):
    """Decentralized PID on the tracking error with fixed gains (no adaptation, not in the
    paper): T = kp q_e + ki int q_e + kd q_e' (eq. 6), the integral by the trapezoidal rule.

    Parameters
    ----------
    kp : float
        N/m.
    ki : float
        N/(m s).
    kd : float
        N s/m.
    sample_period : float
        s.
    """

    #: The fixed gains and the integrator's state int q_e (m s): an integrating state,
    #: recorded so that a run's drift is judged alike for every family.
    gain_names = ("kp", "ki", "kd", "int_qe")

    def __init__(self, kp: float, ki: float, kd: float, sample_period: float):
        self.gain_matrix = np.array([[float(kp)], [float(ki)], [float(kd)]]) * np.ones(N_LEGS)
        self.int_error = Trapezoid(sample_period)

    def update(self, q, q_dot, qd, qd_dot, qd_ddot) -> ControllerStep:
        """One sample: measured q, q' and reference q_d, q_d', q_d'' (all shape (6,))."""
        qe, qe_dot = qd - q, qd_dot - q_dot  # eq. (6)
        int_qe = self.int_error.add(qe)
        force = (self.gain_matrix * np.array([qe, int_qe, qe_dot])).sum(axis=0)
        return ControllerStep(force, qe, np.vstack([self.gain_matrix, int_qe]))
