"""Reference model (eqs. 18-20) and the Lyapunov matrix P of eq. (24)."""

from __future__ import annotations

import numpy as np

__all__ = ["reference_matrix", "check_lyapunov_inputs", "lyapunov_matrix", "omega_weights"]


def reference_matrix(omega: float, zeta: float) -> np.ndarray:
    """D of eq. (19): r_m'' + 2 omega zeta r_m' + omega^2 r_m = 0 in state space."""
    return np.array([[0.0, 1.0], [-omega**2, -2.0 * omega * zeta]])


def lyapunov_matrix(D: np.ndarray, Q: np.ndarray) -> np.ndarray:
    """Symmetric positive definite P with P D + D^T P = -Q (eq. 24).

    Raises
    ------
    ValueError
        If D is not Hurwitz or Q is not symmetric positive definite: then eq. (24) has
        no positive definite solution and the adaptation laws of eq. (25) lose their
        Lyapunov guarantee.
    """
    # scipy here, not at the top: the config's validation, which every Snakemake parse runs,
    # checks D and Q (check_lyapunov_inputs) without loading it.
    from scipy.linalg import solve_continuous_lyapunov

    D, Q = check_lyapunov_inputs(D, Q)
    return solve_continuous_lyapunov(D.T, -Q)


def check_lyapunov_inputs(D, Q) -> tuple[np.ndarray, np.ndarray]:
    """D and Q as arrays, if eq. (24) has a positive definite solution P for them.

    Raises
    ------
    ValueError
        If D is not Hurwitz or Q is not symmetric positive definite.
    """
    D = np.asarray(D, dtype=float)
    Q = np.asarray(Q, dtype=float)
    if not np.all(np.linalg.eigvals(D).real < 0):
        raise ValueError(f"reference model matrix D = {D.tolist()} is not Hurwitz "
                         "(needs omega > 0 and zeta > 0)")
    if not np.allclose(Q, Q.T) or np.any(np.linalg.eigvalsh(0.5 * (Q + Q.T)) <= 0):
        raise ValueError(f"Lyapunov weight Q = {Q.tolist()} is not symmetric positive definite")
    return D, Q


def omega_weights(omega: float, zeta: float, Q) -> tuple[float, float]:
    """(P2, P3) of the adaptation signal Omega = P2 r + P3 r_dot (eq. 25)."""
    P = lyapunov_matrix(reference_matrix(omega, zeta), np.asarray(Q, dtype=float))
    return float(P[0, 1]), float(P[1, 1])
