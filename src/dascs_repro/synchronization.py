"""Synchronization and cross-coupling errors of paper Section 2 (eqs. 6-8, 13-14).

Arguments are numpy arrays (these run in the control loop: no conversion) with the six
legs on the last axis; leg i's neighbours on the ring are i-1 and i+1 (leg 6 wraps to
leg 1), as in eq. (3) and eq. (7).
"""

from __future__ import annotations

import numpy as np

__all__ = ["COUPLING_READINGS", "synchronization_errors",
           "synchronization_errors_rate", "coupling_difference"]

#: Readings of the synchronization term that drives leg i (see :func:`coupling_difference`).
COUPLING_READINGS = ("consistent", "literal")
#: Ring neighbours of legs 1..6: i+1 and i-1 (fancy indexing is ~5x faster than np.roll).
_NEXT = np.array([1, 2, 3, 4, 5, 0])
_PREV = np.array([5, 0, 1, 2, 3, 4])


def synchronization_errors(q_error, q_desired):
    """Synchronization errors eps_i = p_i q_ei - p_{i+1} q_e(i+1), p_i = 1/q_di (eq. 7).

    Dimensionless: a leg-length error over a leg length.
    """
    scaled = q_error / q_desired
    return scaled - scaled[..., _NEXT]


def synchronization_errors_rate(q_error, q_error_rate, q_desired, q_desired_rate):
    """Time derivative of eq. (7), from the error rates (no differencing)."""
    scaled_rate = (q_error_rate - q_error * q_desired_rate / q_desired) / q_desired
    return scaled_rate - scaled_rate[..., _NEXT]


def coupling_difference(eps, reading: str = "consistent"):
    """The synchronization difference that leg i integrates in its command u_i (eq. 13).

    ``consistent``: eps_i - eps_(i-1) for every leg, the difference of eq. (8); this is
    the only reading under which the identity r_i = u_i - q_i = e*_i + alpha int e*_i of
    eq. (14) holds. ``literal``: eq. (13) as printed uses eps_n - eps_(n-1) (the last
    leg's difference) in every leg's command; then eq. (14) holds for leg n only. The
    cross-coupling error e* of eq. (8) always uses the consistent difference.
    """
    own = eps - eps[..., _PREV]
    if reading == "consistent":
        return own
    if reading == "literal":
        return np.repeat(own[..., -1:], own.shape[-1], axis=-1)
    raise ValueError(f"coupling reading {reading!r} is not one of {COUPLING_READINGS}")
