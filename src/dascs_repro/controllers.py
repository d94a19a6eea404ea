"""Decentralized adaptive controllers: SMRAC (Seraji 1989, ref. [30]) and DASCS.

Both share one adaptive law, eq. (15) with the adaptation laws of eq. (25)::

    T = f + k0 r + k1 r' + a u + b u' + c u''
    g(t) = g(0) + rate_p * Omega s(t) + rate_i * int_0^t Omega s dw,  Omega = P2 r + P3 r'

for each gain g in (f, k0, k1, a, b, c) with its signal s in (1, r, r', u, u', u''). They
differ only in the error r and the command u the law acts on:

* SMRAC: r = q_e (eq. 6), u = q_d -- the decentralized MRAC of Seraji;
* DASCS: r = e* + alpha int e* (eq. 14), u of eq. (13), with the cross-coupling error e*
  of eq. (8) built from the synchronization errors of eq. (7).

DASCS with alpha = beta = 0 *is* SMRAC (r = q_e, u = q_d): the test suite checks that
their forces are identical to the last bit.

Discrete time: the controller is sampled every ``sample_period`` (zero-order hold on its
force). Every integral (the adaptation integrals of eq. 25, int e* and
int (eps_i - eps_(i-1)) of eqs. 8 and 13) is accumulated by the trapezoidal rule from
t = 0 with zero initial value. Every derivative is analytic: q_d', q_d'' come from the
trajectory, q' is measured, and r', u', u'' follow by differentiating eqs. (8), (13),
(14) symbolically -- nothing is finite-differenced.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .reference_model import omega_weights
from .synchronization import (coupling_difference, synchronization_errors,
                              synchronization_errors_rate)

__all__ = ["GAIN_NAMES", "CONTROLLER_TYPES", "ControllerStep", "AdaptiveLaw", "SMRAC", "DASCS",
           "make_controller"]

#: Adaptive gains of eq. (15) in the order of their signals (1, r, r', u, u', u'').
GAIN_NAMES = ("f", "k0", "k1", "a", "b", "c")
N_LEGS = 6


class _Trapezoid:
    """Running trapezoidal integral of a vector signal sampled every ``dt``."""

    def __init__(self, shape, dt: float):
        self.dt = dt
        self._half_dt = 0.5 * dt
        self.value = np.zeros(shape)
        self._last = np.zeros(shape)
        self._started = False

    def add(self, sample: np.ndarray) -> np.ndarray:
        """Add the sample of the current instant; return the integral up to it."""
        if self._started:
            self.value += self._half_dt * (sample + self._last)
        self._started = True
        self._last[...] = sample
        return self.value


@dataclass
class ControllerStep:
    """What one controller step computed, for logging (arrays of shape (6,))."""

    force: np.ndarray
    eps: np.ndarray
    r: np.ndarray
    gains: np.ndarray = field(repr=False)  # shape (6 gains, 6 legs)


class AdaptiveLaw:
    """Control law (15) with the adaptation laws (25), vectorized over the six legs.

    Parameters
    ----------
    P2, P3 : float
        Entries of the Lyapunov matrix P of eq. (24); Omega = P2 r + P3 r'.
    initial_gains, integral_rates, proportional_rates : dict
        Keyed by :data:`GAIN_NAMES`; scalars (shared by all legs). The integral rates are
        eta_1, gamma_1, lambda_1, mu_1, rho_1, sigma_1 of eq. (25), the proportional ones
        eta_2 ... sigma_2.
    sample_period : float
        Controller sample period, s.
    """

    def __init__(self, P2, P3, initial_gains, integral_rates, proportional_rates, sample_period):
        self.P2, self.P3 = float(P2), float(P3)
        self.g0 = np.array([initial_gains[k] for k in GAIN_NAMES], dtype=float)[:, None]
        self.rate_i = np.array([integral_rates[k] for k in GAIN_NAMES], dtype=float)[:, None]
        self.rate_p = np.array([proportional_rates[k] for k in GAIN_NAMES], dtype=float)[:, None]
        self._proportional = bool(np.any(self.rate_p))
        self.integral = _Trapezoid((len(GAIN_NAMES), N_LEGS), sample_period)
        self.signals = np.ones((len(GAIN_NAMES), N_LEGS))

    def step(self, r, r_dot, u, u_dot, u_ddot):
        """Force T of eq. (15) and the current gains, shape (6,) and (6, 6)."""
        s = self.signals
        s[1], s[2], s[3], s[4], s[5] = r, r_dot, u, u_dot, u_ddot
        weighted = (self.P2 * r + self.P3 * r_dot) * s  # Omega * s, eq. (25)
        gains = self.g0 + self.rate_i * self.integral.add(weighted)
        if self._proportional:
            gains += self.rate_p * weighted
        return (gains * s).sum(axis=0), gains


class SMRAC:
    """Seraji's decentralized MRAC: the law of eq. (15)/(25) on r = q_e, u = q_d."""

    def __init__(self, law: AdaptiveLaw):
        self.law = law

    def step(self, q, q_dot, qd, qd_dot, qd_ddot) -> ControllerStep:
        """One sample: measured q, q' and reference q_d, q_d', q_d'' (all shape (6,))."""
        qe, qe_dot = qd - q, qd_dot - q_dot
        force, gains = self.law.step(qe, qe_dot, qd, qd_dot, qd_ddot)
        return ControllerStep(force, synchronization_errors(qe, qd), qe, gains)


class DASCS:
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
        :func:`~dascs_repro.synchronization.coupling_difference`. The literal reading
        (eps_n - eps_(n-1) for every leg) breaks eq. (14) for legs 1..5.
    """

    def __init__(self, law: AdaptiveLaw, alpha: float, beta: float, coupling_reading="consistent"):
        self.law = law
        self.alpha, self.beta, self.reading = float(alpha), float(beta), coupling_reading
        dt = law.integral.dt
        self.int_sync = _Trapezoid(N_LEGS, dt)  # int (eps_i - eps_(i-1)), eqs. (8), (13)
        self.int_sync_literal = _Trapezoid(N_LEGS, dt)  # int (eps_n - eps_(n-1)), eq. (13)
        self.int_estar = _Trapezoid(N_LEGS, dt)  # int e*, eqs. (13)-(14)

    def step(self, q, q_dot, qd, qd_dot, qd_ddot) -> ControllerStep:
        """One sample: measured q, q' and reference q_d, q_d', q_d'' (all shape (6,))."""
        a, b = self.alpha, self.beta
        qe, qe_dot = qd - q, qd_dot - q_dot
        eps = synchronization_errors(qe, qd)
        eps_dot = synchronization_errors_rate(qe, qe_dot, qd, qd_dot)
        diff = coupling_difference(eps)
        int_diff = self.int_sync.add(diff)
        e_star = qe + b * int_diff  # eq. (8)
        e_star_dot = qe_dot + b * diff
        int_e_star = self.int_estar.add(e_star)
        if self.reading == "consistent":
            diff_cmd, int_diff_cmd = diff, int_diff
        else:
            diff_cmd = coupling_difference(eps, self.reading)
            int_diff_cmd = self.int_sync_literal.add(diff_cmd)
        offset = b * int_diff_cmd + a * int_e_star  # u - q_d, eq. (13)
        rate = b * diff_cmd + a * e_star  # its time derivative
        u, u_dot = qd + offset, qd_dot + rate
        u_ddot = qd_ddot + b * coupling_difference(eps_dot, self.reading) + a * e_star_dot
        r, r_dot = qe + offset, qe_dot + rate  # r = u - q, eq. (14)
        force, gains = self.law.step(r, r_dot, u, u_dot, u_ddot)
        return ControllerStep(force, eps, r, gains)


CONTROLLER_TYPES = ("smrac", "dascs")


def make_controller(controller_cfg: dict, common_cfg: dict, sample_period: float):
    """Build a controller from its config block and the gains common to all controllers."""
    rm = common_cfg["reference_model"]
    P2, P3 = omega_weights(rm["omega"], rm["zeta"], common_cfg["lyapunov_Q"])
    law = AdaptiveLaw(P2, P3, common_cfg["initial_gains"], common_cfg["integral_rates"],
                      common_cfg["proportional_rates"], sample_period)
    kind = controller_cfg["type"]
    if kind == "smrac":
        return SMRAC(law)
    if kind == "dascs":
        return DASCS(law, controller_cfg["alpha"], controller_cfg["beta"],
                     controller_cfg.get("coupling_reading", "consistent"))
    raise ValueError(f"controller type {kind!r} is not one of {CONTROLLER_TYPES}")
