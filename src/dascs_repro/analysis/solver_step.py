"""The linearised plant as the project's solver steps it: generalized-alpha at a solver
step h, ``substeps`` steps a sample (T_s = substeps h), instead of the exact zero-order
hold.

Exudyn's implicit generalized-alpha (Arnold & Bruels 2007), with the force set in the
pre-step and held over the step, maps the state x_n = (q, q', a, q'') (a the algorithmic
acceleration) by

    M q''_n+1 + D q'_n+1 + K q_n+1 = F_n,
    (1 - alpha_m) a_n+1 + alpha_m a_n = (1 - alpha_f) q''_n+1 + alpha_f q''_n,
    q_n+1 = q_n + h q'_n + h^2 ((1/2 - beta) a_n + beta a_n+1),
    q'_n+1 = q'_n + h ((1 - gamma) a_n + gamma a_n+1),

with alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1), gamma = 1/2 + alpha_f -
alpha_m, beta = (gamma + 1/2)^2 / 4 for the spectral radius rho_inf. On a point mass in
Exudyn 1.13.6 this reproduces the solver's positions and velocities to the last printed
digit (tests/analysis/test_solver_step.py). It responds later than the exact hold: one
step after a force step a mass has moved half as far, which lowers a stiff loop's
margins (issue 36: up to 21 % in gain margin, x2.6 in lag margin on one modal mass).
With the force held over the sample and the plant stepped ``substeps`` times within it
(:func:`held_over_sample`), the plant tends to the exact hold as h -> 0, but at first
order only: the held force steps at every sample, and the algorithmic acceleration
carried across the step blends the new force with the last.

Restarted at every step (``solver.restart_each_step``, ``restart=True``), the step begins
with a = q'' = M^-1 (F - D q' - K q) for the force just set, so the force is constant over
the step and the step second order: the sampled loop's margins are then the exact hold's
at one step a sample (``docs/solver_step_frequency.md``).
"""

from __future__ import annotations

import control as ct
import numpy as np

from dascs_repro.model.linearization import LegSpaceModel

__all__ = ["generalized_alpha_parameters", "generalized_alpha_plant", "held_over_sample"]


def generalized_alpha_parameters(spectral_radius: float) -> dict:
    """alpha_m, alpha_f, gamma, beta of the generalized-alpha method for rho_inf."""
    rho = float(spectral_radius)
    alpha_m, alpha_f = (2 * rho - 1) / (rho + 1), rho / (rho + 1)
    gamma = 0.5 + alpha_f - alpha_m
    return {"alpha_m": alpha_m, "alpha_f": alpha_f, "gamma": gamma,
            "beta": 0.25 * (gamma + 0.5) ** 2}


def generalized_alpha_plant(model: LegSpaceModel, step: float, spectral_radius: float,
                            substeps: int = 1, restart: bool = False) -> ct.StateSpace:
    """The leg-space plant stepped by generalized-alpha at ``step`` (s), ``substeps``
    steps a sample.

    Parameters
    ----------
    model : LegSpaceModel
    step : float
        The solver step h, s.
    spectral_radius : float
        rho_inf (``solver.spectral_radius``).
    substeps : int
        Solver steps per sample, >= 1: T_s = substeps h (``sample_period / solver.step``).
    restart : bool
        Each step preceded by the restart of ``solver.restart_each_step`` (module notes).

    Returns
    -------
    control.StateSpace
        Discrete (dt = T_s), 24 states (q, q', a, q''), 6 inputs (the leg forces held over
        the sample, N), 12 outputs (q, q' at the start of the sample: m, m/s), as
        :func:`~dascs_repro.analysis.loop_margins.sampled_loop` takes it.
    """
    p = generalized_alpha_parameters(spectral_radius)
    h, eye, zero = step, np.eye(6), np.zeros((6, 6))
    alpha_m, alpha_f, gamma, beta = p["alpha_m"], p["alpha_f"], p["gamma"], p["beta"]
    # a_n+1 = c1 q''_n+1 + a_rest x_n
    c1 = (1 - alpha_f) / (1 - alpha_m)
    a_rest = np.hstack([zero, zero, -alpha_m * eye, alpha_f * eye]) / (1 - alpha_m)
    # q_n+1 = q_acc q''_n+1 + q_rest x_n, likewise q'_n+1
    q_acc, v_acc = h * h * beta * c1, h * gamma * c1
    q_rest = np.hstack([eye, h * eye, h * h * (0.5 - beta) * eye, zero]) + h * h * beta * a_rest
    v_rest = np.hstack([zero, eye, h * (1 - gamma) * eye, zero]) + h * gamma * a_rest
    # M q''_n+1 + D q'_n+1 + K q_n+1 = F_n solved for q''_n+1 = acc_state x_n + solve F_n
    solve = np.linalg.inv(model.mass + v_acc * model.damping + q_acc * model.stiffness)
    acc_state = -solve @ (model.damping @ v_rest + model.stiffness @ q_rest)
    a = np.vstack([q_rest + q_acc * acc_state, v_rest + v_acc * acc_state,
                   a_rest + c1 * acc_state, acc_state])
    b = np.vstack([q_acc * solve, v_acc * solve, c1 * solve, solve])
    if restart:
        a, b = _restarted(model, a, b)
    c = np.hstack([np.eye(12), np.zeros((12, 12))])
    one_step = ct.ss(a, b, c, np.zeros((12, 6)), step)
    return one_step if substeps == 1 else held_over_sample(one_step, substeps)


def held_over_sample(system: ct.StateSpace, substeps: int) -> ct.StateSpace:
    """A discrete system at the solver step h, its input held over ``substeps`` steps
    and its output read at their start: x_k+1 = A^n x_k + (sum_j<n A^j) B u_k, the same C
    and D, dt = n h (the sample, T_s).

    ValueError unless ``substeps`` is a whole number >= 1.
    """
    if int(substeps) != substeps or substeps < 1:
        raise ValueError(f"substeps = {substeps!r}: solver steps per sample must be a whole "
                         "number >= 1")
    n = int(substeps)
    a, b = np.asarray(system.A), np.asarray(system.B)
    power, total = np.eye(a.shape[0]), np.zeros_like(b)
    for _ in range(n):
        total = total + power @ b
        power = power @ a
    return ct.ss(power, total, system.C, system.D, n * system.dt)


def _restarted(model: LegSpaceModel, a: np.ndarray, b: np.ndarray):
    """The step (a, b) on x = (q, q', a, q'') preceded by the restart: q, q' kept, a and
    q'' set to M^-1 (F - D q' - K q), F the force of the step."""
    inverse = np.linalg.inv(model.mass)
    consistent = np.hstack([-inverse @ model.stiffness, -inverse @ model.damping,
                            np.zeros((6, 12))])
    state = np.vstack([np.hstack([np.eye(12), np.zeros((12, 12))]), consistent, consistent])
    force = np.vstack([np.zeros((12, 6)), inverse, inverse])
    return a @ state, a @ force + b
