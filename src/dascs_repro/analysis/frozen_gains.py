"""The adaptive controllers frozen at the gains a run reached: an LTI sampled controller
for the margins of :mod:`dascs_repro.analysis.loop_margins` (issue 36, item 5).

Control law (15), T = f + k0 r + k1 r' + a u + b u' + c u'', with its gains held at their
values g(t_end) and linearised about zero error with the reference at rest (q_d the leg
lengths of the linearised pose, q_d' = q_d'' = 0, as the plant's linearisation is):

* SMRAC (r = q_e, u = q_d): the force depends on q through k0 q_e + k1 q_e' only; a, b,
  c multiply the reference and are feedforward, outside the loop.
* DASCS (r = e* + alpha int e*, eqs. 8, 13-14): the offset of u from q_d depends on q,
  so a, b and c are in the loop too. With d = eps_i - eps_(i-1) = Gamma q_e (eqs. 7-8,
  Gamma = the ring's differences scaled by 1/q_d; the command's difference L d, L = I in
  the consistent reading, leg n's row for every leg in the literal one),

      e* = q_e + beta int d,          e*' = q_e' + beta d,
      u - q_d = beta L int d + alpha int e*,     u' - q_d' = beta L d + alpha e*,
      u'' - q_d'' = beta L Gamma q_e' + alpha e*',

  and r, r' = q_e, q_e' plus the offsets of u, u'.
* The proportional terms of eq. (25), rate_p Omega s with Omega = P2 r + P3 r', are
  instantaneous and are linearised too: for s = r, r' they are quadratic in the error
  (no linear part); for f (s = 1) and a (s = u, u^2 = q_d^2 at zero error) they add
  (rate_p_f + rate_p_a q_d^2) Omega to the force; b and c multiply u'^2, u''^2, zero at
  rest.

The integrals are the controllers' trapezoidal sums (:class:`~dascs_repro.control.
adaptive_law.Trapezoid`): int x_k = T_s (w_k + x_k / 2), w_k+1 = w_k + x_k. The state
of int d is kept on the range of Gamma (the differences sum to zero over the ring): its
complement is never excited and would be an uncontrollable pole at z = 1.

A frozen-gain loop is an LTI snapshot. It says nothing of the adaptation's own dynamics
(the gains move with the error, and a perturbation that lowers a margin also changes the
gains), of the drift of k0, k1 under a sustained error, nor of the time-varying reference
the run follows; it is the loop at one instant.
"""

from __future__ import annotations

import control as ct
import numpy as np

from dascs_repro.analysis.frequency_families import ADAPTIVE_TYPES
from dascs_repro.control.adaptive_law import GAIN_NAMES, AdaptiveLaw
from dascs_repro.control.registry import adaptive_law
from dascs_repro.control.synchronization import (
    coupling_difference,
    literal_command,
    synchronization_errors,
)

__all__ = ["final_gains", "adaptive_controller", "frozen_controllers"]

#: Singular values of Gamma below this fraction of the largest span no direction of its
#: range (Gamma has rank 5: a ring's differences).
RANK_TOLERANCE = 1e-9


def final_gains(meta: dict) -> tuple[float, dict[str, np.ndarray]]:
    """The gains of a run's last record (its metadata's ``gains``: ``names``, ``t``,
    ``values`` of shape (n, n_gains, 6)).

    Returns
    -------
    t : float
        s, the time of that record.
    gains : dict
        name -> ndarray, shape (6,), per leg (f N, k0 N/m, k1 N s/m, a N/m, b N s/m,
        c N s^2/m).
    """
    record = meta.get("gains")
    if not record or not record.get("t"):
        raise ValueError("the run's metadata records no gains (a controller without "
                         "gains(), or a run stopped before its first record)")
    values = np.asarray(record["values"], dtype=float)[-1]
    return float(record["t"][-1]), dict(zip(record["names"], values))


def adaptive_controller(gains: dict, law: AdaptiveLaw, leg_lengths, sample_period: float,
                        alpha: float = 0.0, beta: float = 0.0,
                        coupling_reading: str = "consistent") -> ct.StateSpace:
    """Control law (15) at frozen ``gains``, linearised about zero error (module notes).

    Parameters
    ----------
    gains : dict
        :data:`~dascs_repro.control.adaptive_law.GAIN_NAMES` -> shape (6,) (or scalar).
    law : AdaptiveLaw
        For P2, P3 and the proportional rates of eq. (25).
    leg_lengths : array_like, shape (6,)
        q_d at the pose, m.
    sample_period : float
        T_s, s.
    alpha, beta : float
        DASCS's (1/s, m/s); 0 and 0 is SMRAC.
    coupling_reading : {"consistent", "literal"}

    Returns
    -------
    control.StateSpace
        Discrete at T_s, 12 inputs (q, q': m, m/s), 6 outputs (the force with the sign
        of negative feedback, N), as :func:`~dascs_repro.analysis.loop_margins.
        pid_controller`; no state for SMRAC, int d (rank of Gamma) if beta != 0 and
        int e* (6) if alpha != 0.
    """
    qd = np.asarray(leg_lengths, dtype=float)
    ts, eye = float(sample_period), np.eye(6)
    g = {name: np.broadcast_to(np.asarray(gains[name], dtype=float), (6,))
         for name in GAIN_NAMES}
    rate_p = dict(zip(GAIN_NAMES, law.rate_p[:, 0]))
    omega_factor = rate_p["f"] + rate_p["a"] * qd**2  # times Omega = P2 r + P3 r'
    k_r = np.diag(g["k0"] + law.P2 * omega_factor)
    k_v = np.diag(g["k1"] + law.P3 * omega_factor)
    a, b, c = np.diag(g["a"]), np.diag(g["b"]), np.diag(g["c"])
    # Gamma: d = Gamma q_e; L: the command's difference (eq. 13) from eq. (8)'s.
    gamma = coupling_difference(synchronization_errors(eye, qd)).T
    command = literal_command(eye).T if coupling_reading == "literal" else eye
    basis = _range(gamma) if beta else np.zeros((6, 0))
    n_w, n_v = basis.shape[1], 6 if alpha else 0
    # Every signal as a matrix on z = (w, v, q_e, q_e'), the states then the inputs.
    n = n_w + n_v + 12
    w, v = np.eye(n_w, n), np.eye(n_v, n, n_w)
    qe, qe_dot = np.eye(6, n, n_w + n_v), np.eye(6, n, n_w + n_v + 6)
    d = gamma @ qe
    int_d = ts * basis @ w + ts / 2 * d
    e_star = qe + beta * int_d
    int_e_star = ts * v + ts / 2 * e_star if n_v else np.zeros((6, n))
    offset = beta * command @ int_d + alpha * int_e_star
    offset_dot = beta * command @ d + alpha * e_star
    offset_ddot = beta * command @ gamma @ qe_dot + alpha * (qe_dot + beta * d)
    force = (k_r @ (qe + offset) + k_v @ (qe_dot + offset_dot) + a @ offset
             + b @ offset_dot + c @ offset_ddot)
    following = np.vstack([w + basis.T @ d, v + e_star if n_v else np.zeros((0, n))])
    nx = n_w + n_v
    return ct.ss(following[:, :nx], following[:, nx:], force[:, :nx], force[:, nx:], ts)


def frozen_controllers(rc: dict, gains: dict, leg_lengths) -> list[ct.StateSpace]:
    """:func:`adaptive_controller` of a resolved run config ``rc`` (type in
    :data:`~dascs_repro.analysis.frequency_families.ADAPTIVE_TYPES`) at each pose's leg lengths ``leg_lengths`` (shape
    (n_poses, 6), m)."""
    entry, ts = rc["controller_config"], float(rc["sample_period"])
    if entry["type"] not in ADAPTIVE_TYPES:
        raise ValueError(f"controller type {entry['type']!r} has no adaptive law of eq. "
                         f"(15); frozen gains need one of {ADAPTIVE_TYPES}")
    law = adaptive_law(rc["common_gains"], ts)
    sync = {"alpha": float(entry.get("alpha", 0.0)), "beta": float(entry.get("beta", 0.0)),
            "coupling_reading": entry.get("coupling_reading", "consistent")}
    return [adaptive_controller(gains, law, q, ts, **sync) for q in leg_lengths]


def _range(matrix: np.ndarray) -> np.ndarray:
    """An orthonormal basis of the range of ``matrix`` (columns)."""
    u, s, _ = np.linalg.svd(matrix)
    return u[:, s > RANK_TOLERANCE * s[0]]
