"""The fixed-gain loops' margins against the solver step, in the frequency domain (issue
36, item 4): the sampled loop of :mod:`~dascs_repro.analysis.loop_margins` with the plant
stepped by generalized-alpha ``substeps`` times a sample
(:func:`~dascs_repro.analysis.solver_step.generalized_alpha_plant`) and held exactly (the
limit h -> 0), and the project's rule (:mod:`~dascs_repro.analysis.convergence`) applied.

The perturbations are those of the time-domain margins
(:class:`~dascs_repro.model.actuators.ActuatorLag`), on all six legs at once and, like
them, advanced at every solver step on the command held over the sample:

* gain: the force times a factor (:func:`~dascs_repro.analysis.loop_margins.
  simultaneous_gain_margin`);
* lag: F_j = a F_j-1 + (1 - a) u, a = exp(-h / tau), held over solver step j
  (:func:`lagged_plant`); held exactly, the continuous lag tau F' = u - F;
* transport delay: the mean over each solver step of the command d late,
  F_j = (1 - f) u_(j-m) + f u_(j-m-1) for d / h = m + f, as
  :class:`~dascs_repro.model.actuators.TransportDelay` (:func:`delayed_plant`); held
  exactly, the delayed zero-order hold (the modified z-transform).

Beside them, the classical delay margin PM / omega_c of each leg's loop with the other
five closed (:func:`~dascs_repro.analysis.loop_margins.classical_margins`), the least
over the legs: a delay in one loop, not in all six.
"""

from __future__ import annotations

import csv
import math

import control as ct
import numpy as np
from scipy.linalg import expm

from dascs_repro.analysis.convergence import CONVERGENCE_TOLERANCE, converged_step
from dascs_repro.analysis.frequency import plant_system
from dascs_repro.analysis.frequency_families import fixed_gain_names
from dascs_repro.analysis.frequency_report import operating_conditions
from dascs_repro.analysis.loop_margins import (
    classical_margins,
    first_order_lag,
    loop_at_a_time,
    sampled_loop,
    simultaneous_gain_margin,
    pid_controller,
    stability_boundary,
)
from dascs_repro.analysis.margin_comparison import row_gains
from dascs_repro.analysis.solver_step import generalized_alpha_plant, held_over_sample
from dascs_repro.config.resolve import run_config
from dascs_repro.model.actuators import WHOLE_STEP_TOLERANCE
from dascs_repro.model.linearization import LegSpaceModel

__all__ = ["SUBSTEPS", "EXACT", "MARGINS", "LARGEST_LAG", "LARGEST_DELAY", "AGREEMENT",
           "TIME_DOMAIN", "stepped_plant", "lagged_plant", "delayed_plant", "step_margins",
           "margins_against_step", "verdicts", "check_substeps", "comparison_rows",
           "step_margin_record", "beside_time_domain"]

#: Solver steps per sample compared (h = T_s / substeps).
SUBSTEPS = (1, 2, 4, 8, 16)
#: The label of the exact hold (h -> 0) among the substeps.
EXACT = "exact"
#: The margins: key -> what it is (all six legs at once but the classical one).
MARGINS = {"gain": "simultaneous gain margin (factor)",
           "lag_s": "simultaneous lag margin (time constant, s)",
           "delay_s": "simultaneous transport-delay margin (s)",
           "classical_delay_s": "classical delay margin PM / omega_c, one leg at a time (s)"}
#: s: the largest lag and transport delay searched (beyond: an infinite margin).
LARGEST_LAG, LARGEST_DELAY = 0.1, 0.02
#: Issue 36: frequency- and time-domain margins agree within 10 %, or it is explained.
AGREEMENT = 0.10
#: The time-domain margin names (``docs/solver_step.json``) and their keys here.
TIME_DOMAIN = {"gain": "gain", "lag": "lag_s", "delay": "delay_s"}


def stepped_plant(model: LegSpaceModel, sample_period: float, spectral_radius: float,
                  substeps: int | str, restart: bool = False) -> ct.StateSpace:
    """G_d at T_s: generalized-alpha at h = T_s / ``substeps`` (``restart``: restarted at
    every step, ``solver.restart_each_step``), or the exact hold (``substeps`` =
    :data:`EXACT`)."""
    if substeps == EXACT:
        return ct.sample_system(plant_system(model, rates=True), sample_period, method="zoh")
    return generalized_alpha_plant(model, sample_period / substeps, spectral_radius, substeps,
                                   restart)


def lagged_plant(model: LegSpaceModel, sample_period: float, spectral_radius: float,
                 substeps: int | str, time_constant: float, restart: bool = False) -> ct.StateSpace:
    """The first-order lag tau (s) on all six legs, then G, at T_s: the lag advanced at
    each solver step (:func:`~dascs_repro.analysis.loop_margins.first_order_lag` at h)
    and the plant stepped with it, or both continuous and held exactly
    (:data:`EXACT`)."""
    if substeps == EXACT:
        eye = np.eye(6)
        lag = ct.ss(-eye / time_constant, eye / time_constant, eye, 0 * eye)
        return ct.sample_system(plant_system(model, rates=True) * lag, sample_period,
                                method="zoh")
    h = sample_period / substeps
    return held_over_sample(generalized_alpha_plant(model, h, spectral_radius, restart=restart)
                            * first_order_lag(time_constant, h, mean_over_step=restart),
                            substeps)


def delayed_plant(model: LegSpaceModel, sample_period: float, spectral_radius: float,
                  substeps: int | str, delay: float, restart: bool = False) -> ct.StateSpace:
    """The command ``delay`` s late on all six legs, then G, at T_s, as the solver steps
    it (module notes) or held exactly (:data:`EXACT`).

    Returns
    -------
    control.StateSpace
        x_k+1 = Phi x_k + sum_p Gamma_p u_k-p, the past commands u_k-1 ... u_k-P as
        states; 6 inputs, 12 outputs (q, q') as :func:`stepped_plant`.
    """
    if substeps == EXACT:
        a, b, c = _continuous(model)
        whole, fraction = _whole_and_fraction(delay / sample_period)
        late = fraction * sample_period
        gammas = {whole: _integral(a, b, sample_period - late)}
        if late:
            gammas[whole + 1] = expm(a * (sample_period - late)) @ _integral(a, b, late)
        return _with_history(expm(a * sample_period), gammas, c, sample_period)
    n = int(substeps)
    one = generalized_alpha_plant(model, sample_period / n, spectral_radius, restart=restart)
    a, b = np.asarray(one.A), np.asarray(one.B)
    whole, fraction = _whole_and_fraction(delay * n / sample_period)
    gammas, power = {}, np.eye(a.shape[0])
    for j in reversed(range(n)):  # power = A^(n-1-j)
        for lateness, weight in ((whole, 1.0 - fraction), (whole + 1, fraction)):
            if weight:
                p = -((j - lateness) // n)  # the sample whose command step j gets
                gammas[p] = gammas.get(p, 0.0) + weight * power @ b
        power = power @ a
    return _with_history(power, gammas, np.asarray(one.C), sample_period)


def step_margins(model: LegSpaceModel, controller: ct.StateSpace, spectral_radius: float,
                 substeps: int | str, restart: bool = False, margins=tuple(MARGINS)) -> dict:
    """The margins ``margins`` (keys of :data:`MARGINS`, all by default; s for the times)
    of ``controller`` (discrete at T_s, as
    :func:`~dascs_repro.analysis.loop_margins.pid_controller`) on ``model``, the plant
    stepped ``substeps`` times a sample (``restart``: restarted at every step) or held
    exactly (:data:`EXACT`)."""
    ts = controller.dt
    args = (model, ts, spectral_radius, substeps)
    loop = sampled_loop(model, controller, plant=stepped_plant(*args, restart))
    found = {
        "gain": lambda: simultaneous_gain_margin(loop),
        "lag_s": lambda: stability_boundary(lambda tau: sampled_loop(
            model, controller, plant=lagged_plant(*args, tau, restart)), ts * 1e-3, LARGEST_LAG),
        "delay_s": lambda: stability_boundary(lambda d: sampled_loop(
            model, controller, plant=delayed_plant(*args, d, restart)), ts * 1e-3, LARGEST_DELAY),
        "classical_delay_s": lambda: min(
            classical_margins(loop_at_a_time(loop, leg))["delay_margin_s"] for leg in range(6)),
    }
    return {key: found[key]() for key in margins}


def margins_against_step(models: list[LegSpaceModel], controller: ct.StateSpace,
                         spectral_radius: float, substeps=SUBSTEPS,
                         restart: bool = False) -> dict:
    """Each margin's least over the operating conditions ``models`` at each of
    ``substeps`` (``restart``: the solver restarted at every step) and with the exact
    hold.

    Returns
    -------
    dict
        margin -> {``"<substeps>"`` or :data:`EXACT` -> {``value`` (None: infinite),
        ``payload_kg`` of the condition where it is least}}.
    """
    out = {key: {} for key in MARGINS}
    for n in [*substeps, EXACT]:
        found = [step_margins(m, controller, spectral_radius, n, restart) for m in models]
        for key in MARGINS:
            least = int(np.argmin([f[key] for f in found]))
            value = float(found[least][key])
            out[key][str(n)] = {"value": value if math.isfinite(value) else None,
                                "payload_kg": float(models[least].payload_mass)}
    return out


def verdicts(margins: dict, substeps=SUBSTEPS,
             tolerance: float = CONVERGENCE_TOLERANCE) -> dict:
    """The rule applied to each margin of :func:`margins_against_step`: ``converged``
    (the coarsest substeps within ``tolerance`` of the finest, with every finer one;
    None: none coarser than the finest) and ``converged_to_exact`` (the same with the
    exact hold as the reference, the finest substeps included; None: not even the
    finest)."""
    out = {}
    for key, by_step in margins.items():
        values = [by_step[str(n)]["value"] for n in substeps]
        out[key] = {"converged": converged_step(values, list(substeps), tolerance),
                    "converged_to_exact": converged_step(
                        [*values, by_step[EXACT]["value"]], [*substeps, EXACT], tolerance)}
    return out


def check_substeps(substeps) -> tuple:
    """``substeps`` as a tuple; ValueError unless at least two whole numbers >= 1,
    increasing."""
    substeps = tuple(substeps)
    if (len(substeps) < 2 or any(int(n) != n or n < 1 for n in substeps)
            or list(substeps) != sorted(set(substeps))):
        raise ValueError(f"substeps = {list(substeps)}: at least two whole numbers >= 1, "
                         "increasing (solver steps a sample)")
    return substeps


def comparison_rows(config: dict, front, labels) -> dict:
    """``{"FAMILY/candidate": row}`` of the comparison CSV ``front`` for ``labels``;
    KeyError naming a label it lacks or one whose family is not fixed-gain."""
    with open(front, newline="") as fh:
        index = {f"{r['controller']}/{r['candidate']}": r for r in csv.DictReader(fh)}
    fixed = fixed_gain_names(config)
    for label in labels:
        if label not in index:
            raise KeyError(f"row {label} is not in {front} (FAMILY/candidate, e.g. "
                           f"{next(iter(index))})")
        if index[label]["controller"] not in fixed:
            raise KeyError(f"row {label}: not a fixed-gain family (those: "
                           f"{', '.join(fixed)}); an adaptive loop has no fixed margins")
    return {label: index[label] for label in labels}


def step_margin_record(config: dict, rows: dict, scenario: str = "paper", n_poses: int = 4,
                       substeps=SUBSTEPS, progress=None, restart: bool = False) -> dict:
    """The margins of fixed-gain comparison rows against the solver step.

    Parameters
    ----------
    config : dict
        The validated config.
    rows : dict
        ``"FAMILY/candidate"`` -> its row of the comparison CSV (``controller``,
        ``candidate``, ``overrides``), of a family of type pid or pid_feedforward.
    scenario, n_poses
        The operating conditions (:func:`~dascs_repro.analysis.frequency_report.
        operating_conditions`: ``n_poses`` poses, each without and with the payload).
    progress : callable, optional
        ``progress(done, total, label)`` after each row.
    restart : bool
        The solver restarted at every step (``solver.restart_each_step``).

    Returns
    -------
    dict
        ``settings``; ``rows``: label -> ``margins`` (:func:`margins_against_step`) and
        ``converged`` (:func:`verdicts`); ``adopted``: per rule, the coarsest substeps at
        which every margin of every row is converged (None: none of them). ValueError
        for ``substeps`` not increasing whole numbers >= 1 (two at least).
    """
    substeps = check_substeps(substeps)
    models, out = {}, {}
    for done, (label, row) in enumerate(rows.items(), 1):
        rc = run_config(config, scenario, row["controller"])
        ts, rho = float(rc["sample_period"]), float(rc["solver"]["spectral_radius"])
        if row["controller"] not in models:
            models[row["controller"]] = operating_conditions(rc, n_poses)
        gains = row_gains(config, row)
        margins = margins_against_step(models[row["controller"]],
                                       pid_controller(gains["kp"], gains["ki"], gains["kd"], ts),
                                       rho, substeps, restart)
        out[label] = {"margins": margins, "converged": verdicts(margins, substeps)}
        if progress:
            progress(done, len(rows), label)
    adopted = {}
    for rule in ("converged", "converged_to_exact"):
        found = [v[rule] for r in out.values() for v in r["converged"].values()]
        adopted[rule] = None if None in found else max(found)
    return {"settings": {"scenario": scenario, "n_poses": n_poses, "sample_period_s": ts,
                         "spectral_radius": rho, "substeps": list(substeps),
                         "restart_each_step": restart,
                         "tolerance": CONVERGENCE_TOLERANCE, "margins": MARGINS,
                         "largest_lag_s": LARGEST_LAG, "largest_delay_s": LARGEST_DELAY},
            "rows": out, "adopted": adopted}


def beside_time_domain(record: dict, time_domain: dict) -> list[dict]:
    """Each time-domain margin of ``time_domain`` (``docs/solver_step.json``: ``margins``
    row -> margin -> divisor -> ``margin``) of a row of ``record``
    (:func:`step_margin_record`) beside the frequency-domain one at the same solver step.

    Returns
    -------
    list of dict
        ``row``, ``margin`` (gain, lag, delay), ``substeps``, ``time_domain``,
        ``frequency_domain``, ``ratio`` (frequency over time domain), ``agrees`` (within
        :data:`AGREEMENT`), ``beyond_range`` (the time domain's bisection found no
        failure).
    """
    out = []
    for label, found in time_domain["margins"].items():
        if label not in record["rows"]:
            continue
        for margin, by_step in found.items():
            for n, result in by_step.items():
                frequency = record["rows"][label]["margins"][TIME_DOMAIN[margin]].get(n)
                if frequency is None or result["margin"] is None:
                    continue
                ratio = frequency["value"] / result["margin"]
                out.append({"row": label, "margin": margin, "substeps": int(n),
                            "time_domain": result["margin"],
                            "frequency_domain": frequency["value"], "ratio": ratio,
                            "agrees": bool(abs(ratio - 1) <= AGREEMENT),
                            "beyond_range": bool(result["beyond_range"])})
    return out


def _continuous(model: LegSpaceModel):
    system = plant_system(model, rates=True)
    return np.asarray(system.A), np.asarray(system.B), np.asarray(system.C)


def _integral(a: np.ndarray, b: np.ndarray, t: float) -> np.ndarray:
    """Gamma(t) = int_0^t exp(a s) ds b (the zero-order hold's input matrix over t)."""
    n = a.shape[0]
    block = np.zeros((n + b.shape[1], n + b.shape[1]))
    block[:n, :n], block[:n, n:] = a * t, b * t
    return expm(block)[:n, n:]


def _whole_and_fraction(periods: float) -> tuple[int, float]:
    """d / h as m + f, 0 <= f < 1, a whole number within
    :data:`~dascs_repro.model.actuators.WHOLE_STEP_TOLERANCE` taken as whole (as
    :class:`~dascs_repro.model.actuators.TransportDelay` does)."""
    if abs(periods - round(periods)) <= WHOLE_STEP_TOLERANCE:
        periods = float(round(periods))
    whole = int(math.floor(periods))
    return whole, periods - whole


def _with_history(phi: np.ndarray, gammas: dict, c: np.ndarray, dt: float) -> ct.StateSpace:
    """x_k+1 = phi x_k + sum_p gammas[p] u_k-p, y = c x, the past commands as states
    (u_k-1 first)."""
    nx, depth = phi.shape[0], max(gammas)
    a = np.zeros((nx + 6 * depth, nx + 6 * depth))
    b = np.zeros((nx + 6 * depth, 6))
    a[:nx, :nx] = phi
    b[:nx] = gammas.get(0, 0.0)
    for p, gamma in gammas.items():
        if p:
            a[:nx, nx + 6 * (p - 1):nx + 6 * p] = gamma
    if depth:
        b[nx:nx + 6] = np.eye(6)
        a[nx + 6:, nx:nx + 6 * (depth - 1)] = np.eye(6 * (depth - 1))
    return ct.ss(a, b, np.hstack([c, np.zeros((c.shape[0], 6 * depth))]),
                 np.zeros((c.shape[0], 6)), dt)
