"""The linearised plant in the frequency domain: G(s), its modes and its RGA.

G(s) = (M s^2 + D s + K)^-1 maps the six leg forces (N) to the six leg lengths (m) of
the plant linearised at a pose (:mod:`dascs_repro.model.linearization`). A decentralized
design (one loop per leg, paper Section 2) is justified where G is close to diagonal at
the loops' crossover: the relative gain array (RGA) there is near the identity.
"""

from __future__ import annotations

import control as ct
import numpy as np
from scipy.linalg import eigh

from dascs_repro.model.linearization import LegSpaceModel

__all__ = ["plant_system", "frequency_matrix", "modes", "rga"]


def plant_system(model: LegSpaceModel, rates: bool = False) -> ct.StateSpace:
    """G as a continuous state-space system, states (q, q'), 12 of them.

    Parameters
    ----------
    model : LegSpaceModel
    rates : bool
        False: outputs the six leg lengths (m); True: the leg lengths and their rates
        (m, m/s), 12 outputs (what the PID measures).

    Returns
    -------
    control.StateSpace
        6 inputs (leg forces, N).
    """
    inv_mass = np.linalg.inv(model.mass)
    zero, eye = np.zeros((6, 6)), np.eye(6)
    a = np.block([[zero, eye], [-inv_mass @ model.stiffness, -inv_mass @ model.damping]])
    b = np.vstack([zero, inv_mass])
    c = np.eye(12) if rates else np.hstack([eye, zero])
    return ct.ss(a, b, c, np.zeros((c.shape[0], 6)))


def frequency_matrix(model: LegSpaceModel, omega) -> np.ndarray:
    """G(j omega) = (K - M omega^2 + j omega D)^-1, m/N, shape (n, 6, 6).

    Parameters
    ----------
    omega : array_like, shape (n,)
        rad/s.
    """
    w = np.asarray(omega, dtype=float)[:, None, None]
    return np.linalg.inv(model.stiffness - model.mass * w**2 + 1j * w * model.damping)


def modes(model: LegSpaceModel) -> dict:
    """The leg-space modes of the mass matrix: its eigenvalues (the modal masses) and
    gravity's stiffness on each.

    Returns
    -------
    dict
        ``modal_mass_kg`` (6,), ascending: eigenvalues of M for unit leg-space
        eigenvectors v_j; ``modal_stiffness_n_per_m`` (6,): v_j^T K v_j;
        ``gravity_frequency_hz`` (6,): sqrt(|k_j| / m_j) / 2 pi, a divergence rate
        where k_j < 0; ``shapes`` (6, 6): the v_j as columns.
        ``eigenvalue_per_s2`` (6,), ascending: the undamped plant's modes, K u = lambda
        M u (the poles s^2 = -lambda); ``mode_frequency_hz`` (6,): sqrt(|lambda|) / 2 pi,
        a resonance where lambda > 0 (gravity restores), a divergence rate where
        lambda < 0 (gravity overturns: an inverted pendulum).

    Notes
    -----
    M's eigenvectors are not the plant's modes, since K is not diagonal on them; the
    generalized eigenvalues are. With D = 0 (ideal legs) G(j omega) is singular at
    omega^2 = lambda > 0 only: the diverging modes put no peak on the j omega axis.
    """
    masses, shapes = np.linalg.eigh(model.mass)
    stiffness = np.einsum("ij,ik,kj->j", shapes, model.stiffness, shapes)
    eigenvalues = eigh(model.stiffness, model.mass, eigvals_only=True)
    return {"modal_mass_kg": masses, "modal_stiffness_n_per_m": stiffness,
            "gravity_frequency_hz": np.sqrt(np.abs(stiffness) / masses) / (2 * np.pi),
            "shapes": shapes, "eigenvalue_per_s2": eigenvalues,
            "mode_frequency_hz": np.sqrt(np.abs(eigenvalues)) / (2 * np.pi)}


def rga(matrix) -> np.ndarray:
    """Relative gain array G .* (G^-1)^T of a square (complex) matrix, same shape.

    Notes
    -----
    Bristol's RGA: entry (i, j) is the gain from input j to output i with every other
    loop open over that gain with them all closed tightly; rows and columns sum to 1.
    The identity means no interaction (Skogestad & Postlethwaite, Multivariable Feedback
    Control, 2nd ed., sec. 3.4).
    """
    g = np.asarray(matrix)
    return g * np.linalg.inv(g).T
