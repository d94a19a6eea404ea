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

Speed (a step runs every control sample, 10 000 times per paper run): a numpy call on
six-element arrays costs ~0.3 us whatever it computes, ~0.35 us more when it broadcasts
a (6,) array over rows. So the steps stack a quantity with its rates into one buffer
that a single call handles, write straight into the law's signal rows, repeat per-leg
values with ``take`` instead of broadcasting them, multiply by 0-d arrays rather than
Python floats (~0.13 us less per product), and skip the int e* branch when alpha = 0.
Every value is still computed by the same floating-point operations in the same order
as the formulas above, so the results are unchanged to the last bit
(tests/test_controllers.py checks this against a plain transcription of the equations).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .reference_model import omega_weights
from .synchronization import (COUPLING_READINGS, coupling_difference, error_rate_term,
                              literal_command, synchronization_errors)

__all__ = ["GAIN_NAMES", "CONTROLLER_TYPES", "ControllerStep", "AdaptiveLaw", "SMRAC", "DASCS",
           "make_controller"]

#: Adaptive gains of eq. (15) in the order of their signals (1, r, r', u, u', u'').
GAIN_NAMES = ("f", "k0", "k1", "a", "b", "c")
N_LEGS = 6


class _Trapezoid:
    """Running trapezoidal integral of a signal sampled every ``dt``.

    ``value`` (zeros of the signal's shape, possibly a view into the caller's buffer)
    holds the integral and is updated in place.
    """

    def __init__(self, value: np.ndarray, dt: float):
        self.dt = dt
        self.value = value
        self._half_dt = np.array(0.5 * dt)
        self._last = np.zeros_like(value)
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
    """What one controller step computed (new arrays, not the controller's buffers)."""

    force: np.ndarray  # shape (6,)
    r: np.ndarray  # shape (6,)
    gains: np.ndarray = field(repr=False)  # shape (6 gains, 6 legs)


def _per_gain(values: dict) -> np.ndarray:
    """Scalars keyed by :data:`GAIN_NAMES` as a (6 gains, 6 legs) array."""
    return np.repeat([[float(values[k])] for k in GAIN_NAMES], N_LEGS, axis=1)


#: Index for ``omega.take``: the six legs' Omega once per gain, shape (6, 6).
_EVERY_GAIN = np.tile(np.arange(N_LEGS), (len(GAIN_NAMES), 1))


class AdaptiveLaw:
    """Control law (15) with the adaptation laws (25), vectorized over the six legs.

    The controller writes r, r', u, u', u'' into the row views :attr:`r` ...
    :attr:`u_ddot` of :attr:`signals` (row 0 is the constant 1), then calls :meth:`step`.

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
        self._g0 = _per_gain(initial_gains)
        self._rate_i = _per_gain(integral_rates)
        self._rate_p = _per_gain(proportional_rates)
        self._proportional = bool(np.any(self._rate_p))
        self.integral = _Trapezoid(np.zeros(self._g0.shape), sample_period)
        self.signals = np.ones(self._g0.shape)
        self.r, self.r_dot, self.u, self.u_dot, self.u_ddot = self.signals[1:]
        self.errors, self.errors_and_commands = self.signals[1:3], self.signals[1:5]
        self._P = np.repeat([[float(P2)], [float(P3)]], N_LEGS, axis=1)
        self._P_errors = np.zeros((2, N_LEGS))
        self._p2_r, self._p3_r_dot = self._P_errors

    def step(self):
        """Force T of eq. (15) and the current gains, shape (6,) and (6, 6)."""
        s = self.signals
        np.multiply(self._P, self.errors, out=self._P_errors)
        omega = self._p2_r + self._p3_r_dot  # Omega = P2 r + P3 r'
        weighted = omega.take(_EVERY_GAIN) * s  # Omega * s, eq. (25)
        gains = self._rate_i * self.integral.add(weighted)
        gains += self._g0
        if self._proportional:
            gains += self._rate_p * weighted
        return np.add.reduce(gains * s, 0), gains  # eq. (15); = .sum(axis=0), 0.1 us less


class SMRAC:
    """Seraji's decentralized MRAC: the law of eq. (15)/(25) on r = q_e, u = q_d."""

    def __init__(self, law: AdaptiveLaw):
        self.law = law

    def step(self, q, q_dot, qd, qd_dot, qd_ddot) -> ControllerStep:
        """One sample: measured q, q' and reference q_d, q_d', q_d'' (all shape (6,))."""
        law = self.law
        r = np.subtract(qd, q, out=law.r)  # q_e, eq. (6)
        np.subtract(qd_dot, q_dot, out=law.r_dot)
        law.u[...] = qd
        law.u_dot[...] = qd_dot
        law.u_ddot[...] = qd_ddot
        force, gains = law.step()
        return ControllerStep(force, r.copy(), gains)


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
        if coupling_reading not in COUPLING_READINGS:
            raise ValueError(f"coupling reading {coupling_reading!r} is not one of "
                             f"{COUPLING_READINGS}")
        self.law = law
        self.alpha, self.beta, self.reading = float(alpha), float(beta), coupling_reading
        self._alpha, self._beta = np.array(self.alpha), np.array(self.beta)
        dt = law.integral.dt
        # Each buffer stacks a quantity with its rates, so one numpy call serves them all.
        # q_e, q_e', q_d, q_d' (r, r', u, u' less the offset of eq. 13) and error_rate_term:
        self._work = np.zeros((5, N_LEGS))
        self._qe, self._qe_dot, self._qd, self._qd_dot, self._rate_term = self._work
        self._errors, self._base = self._work[:2], self._work[:4]
        self._scaled = self._work[::4]  # q_e and error_rate_term: eq. (7) makes eps, eps'
        self._eps = np.zeros((2, N_LEGS))  # eps, eps'
        self._sync = np.zeros((3, N_LEGS))  # int d, d, d' with d_i = eps_i - eps_(i-1)
        # _sync with leg n's values for every leg: eq. (13) as printed (int of leg n's d is
        # leg n's int d, so the consistent integral serves both readings)
        self._literal = np.zeros((3, N_LEGS))
        self._coupled = np.zeros((3, N_LEGS))  # int e*, e*, e*' (eq. 8)
        self._offset = np.zeros((4, N_LEGS))  # u - q_d and its rate (eq. 13), twice
        self._d, self._d_pair = self._sync[1], self._sync[1:]
        self._e_star, self._e_star_pair = self._coupled[1], self._coupled[1:]
        self._offset_pair, self._offset_copy = self._offset[:2], self._offset[2:]
        self.int_sync = _Trapezoid(self._sync[0], dt)  # int (eps_i - eps_(i-1)), eqs. (8), (13)
        self.int_estar = _Trapezoid(self._coupled[0], dt)  # int e*, eqs. (13)-(14)

    def step(self, q, q_dot, qd, qd_dot, qd_ddot) -> ControllerStep:
        """One sample: measured q, q' and reference q_d, q_d', q_d'' (all shape (6,))."""
        law, b = self.law, self._beta
        qe = np.subtract(qd, q, out=self._qe)
        qe_dot = np.subtract(qd_dot, q_dot, out=self._qe_dot)
        self._qd[...] = qd
        self._qd_dot[...] = qd_dot
        error_rate_term(qe, qe_dot, qd, qd_dot, out=self._rate_term)
        eps = synchronization_errors(self._scaled, qd, out=self._eps)  # eps, eps' (eq. 7)
        coupling_difference(eps, out=self._d_pair)
        self.int_sync.add(self._d)
        b_sync = b * self._sync  # b int d, b d, b d'
        command = b_sync if self.reading == "consistent" else \
            b * literal_command(self._sync, out=self._literal)
        offset = self._offset_pair  # u - q_d and its rate, eq. (13)
        u_ddot = np.add(qd_ddot, command[2], out=law.u_ddot)
        if self.alpha:
            np.add(self._errors, b_sync[:2], out=self._e_star_pair)  # e*, e*' (eq. 8)
            self.int_estar.add(self._e_star)
            a_coupled = self._alpha * self._coupled  # a int e*, a e*, a e*'
            np.add(command[:2], a_coupled[:2], out=offset)
            u_ddot += a_coupled[2]
        else:  # alpha = 0 (as tuned): the alpha terms are zeros, e* is not needed
            offset[...] = command[:2]
        self._offset_copy[...] = offset
        np.add(self._base, self._offset, out=law.errors_and_commands)  # r, r' (eq. 14), u, u'
        force, gains = law.step()
        return ControllerStep(force, law.r.copy(), gains)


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
