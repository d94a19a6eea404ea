"""The frequency-domain check of a scenario (issue 36, item 5), as one JSON-ready dict.

The plant is linearised at poses along the scenario's circle, with and without its
payload (:mod:`dascs_repro.model.linearization`); for each operating condition the
report gives the leg-space modes, the RGA of G at the loops' crossover
(:mod:`dascs_repro.analysis.frequency`) and, for each fixed-gain controller, the margins
of its sampled loop (:mod:`dascs_repro.analysis.loop_margins`), with the plant held
exactly over each sample and as the solver steps it
(:mod:`dascs_repro.analysis.solver_step`); given the runs of the adaptive controllers,
the same margins of each frozen at the gains its run ended with
(:mod:`dascs_repro.analysis.frozen_gains`). Infinite margins are written as None (JSON
has no infinity).
"""

from __future__ import annotations

import numpy as np

from dascs_repro.analysis.frequency import frequency_matrix, modes, rga
from dascs_repro.analysis.frequency_families import ADAPTIVE_TYPES, fixed_gain_names
from dascs_repro.analysis.frozen_gains import final_gains, frozen_controllers
from dascs_repro.analysis.loop_margins import (
    classical_margins,
    disk_margins,
    loop_at_a_time,
    pid_controller,
    sampled_loop,
    simultaneous_margins,
)
from dascs_repro.analysis.solver_step import generalized_alpha_plant
from dascs_repro.config.resolve import run_config
from dascs_repro.model.geometry import geometry_from_config, leg_lengths
from dascs_repro.model.linearization import LegSpaceModel, circle_poses, linearize

__all__ = ["operating_conditions", "controller_margins", "adaptive_margins",
           "frequency_report"]


def operating_conditions(rc: dict, n_poses: int) -> list[LegSpaceModel]:
    """The plant of a resolved run config ``rc`` linearised at ``n_poses`` poses of its
    circle, each without and then with its payload: 2 n_poses models."""
    geometry = geometry_from_config(rc["plant"]["geometry"])
    return [linearize(geometry, rc["plant"], pose, payload)
            for pose in circle_poses(rc["trajectory"], n_poses)
            for payload in (None, rc["payload"])]


def controller_margins(models: list[LegSpaceModel], controllers: list, sample_period: float,
                       spectral_radius: float) -> list[dict]:
    """Each condition's margins of its sampled controller (``controllers``: one discrete
    state-space system per model, 12 inputs q, q', 6 outputs, at T_s in s; e.g.
    :func:`~dascs_repro.analysis.loop_margins.pid_controller`).

    Per condition, with the plant held exactly over each sample (zero-order hold): the
    loop-at-a-time classical and disk margins (the least over the six legs, with the
    leg), the multiloop disk margins, and the simultaneous gain and lag margins (all six
    actuators at once, as the time-domain margins are measured); and under
    ``solver_step`` the simultaneous ones with the plant stepped as the solver steps it
    (generalized-alpha, ``spectral_radius``, one step a sample).
    """
    rows = []
    for model, controller in zip(models, controllers):
        loop = sampled_loop(model, controller)
        legs = [loop_at_a_time(loop, leg) for leg in range(6)]
        stepped = generalized_alpha_plant(model, sample_period, spectral_radius)
        rows.append({**_condition(model),
                     "loop_at_a_time": _least([classical_margins(L) for L in legs]),
                     "loop_at_a_time_disk": _least([disk_margins(L) for L in legs]),
                     "multiloop_disk": disk_margins(loop),
                     **simultaneous_margins(model, controller),
                     "solver_step": simultaneous_margins(model, controller, stepped)})
    return rows


def adaptive_margins(config: dict, models: list[LegSpaceModel], runs: dict,
                     scenario: str = "paper") -> dict:
    """The margins of each adaptive controller frozen at the gains its run of
    ``scenario`` ended with (:func:`~dascs_repro.analysis.frozen_gains.final_gains`).

    Parameters
    ----------
    models : list of LegSpaceModel
        The operating conditions (:func:`operating_conditions`).
    runs : dict
        Controller name -> its run's metadata (``gains`` recorded).

    Returns
    -------
    dict
        name -> ``gains_time_s``, ``gains`` (name -> per leg) and ``conditions``
        (:func:`controller_margins` of the frozen controller at each model's pose).
    """
    out = {}
    for name, meta in runs.items():
        rc = run_config(config, scenario, name)
        t, gains = final_gains(meta)
        geometry = geometry_from_config(rc["plant"]["geometry"])
        controllers = frozen_controllers(rc, gains, [leg_lengths(geometry, m.pose)
                                                     for m in models])
        out[name] = {"gains_time_s": t, "gains": gains,
                     "conditions": controller_margins(models, controllers,
                                                      float(rc["sample_period"]),
                                                      rc["solver"]["spectral_radius"])}
    return out


def frequency_report(config: dict, scenario: str = "paper", n_poses: int = 4,
                     runs: dict | None = None) -> dict:
    """The frequency-domain check of ``scenario`` for every fixed-gain controller of the
    config, and for the adaptive ones whose runs are given.

    Parameters
    ----------
    config : dict
        The validated config; its solver takes one step a sample (else ValueError).
    scenario : str
        Its plant (with the scenario's overrides), circle, payload and T_s.
    n_poses : int
        Poses along one period of the circle, the first at t = 0.
    runs : dict, optional
        Adaptive controller (type in
        :data:`~dascs_repro.analysis.frequency_families.ADAPTIVE_TYPES`) -> the metadata of its
        run of ``scenario`` (ValueError for another type); None: none.

    Returns
    -------
    dict
        ``scenario``, ``sample_period_s``; ``modal_table``: per condition (pose,
        payload_kg) the modes of :func:`~dascs_repro.analysis.frequency.modes`;
        ``margins``: controller -> per condition (:func:`controller_margins`);
        ``rga``: per condition, |RGA| of G at the first fixed-gain controller's
        loop-at-a-time crossover (rad/s); ``adaptive_margins``: of
        :func:`adaptive_margins` ({} without runs). All JSON-serialisable.
    """
    names = fixed_gain_names(config)
    rc = run_config(config, scenario, names[0])
    ts = float(rc["sample_period"])
    if not np.isclose(rc["solver"]["step"], ts, rtol=1e-12, atol=0):
        raise ValueError(f"the frequency-domain check models one solver step a sample: "
                         f"solver.step = {rc['solver']['step']} s, scenarios.{scenario}"
                         f".sample_period = {ts} s")
    runs = runs or {}
    wrong = [n for n in runs if config["controllers"][n]["type"] not in ADAPTIVE_TYPES]
    if wrong:
        raise ValueError(f"runs of {wrong}: frozen-gain margins need a controller of type "
                         f"{ADAPTIVE_TYPES}")
    models = operating_conditions(rc, n_poses)
    margins = {name: controller_margins(models, [_pid(config, scenario, name, ts)] * len(models),
                                        ts, rc["solver"]["spectral_radius"]) for name in names}
    crossovers = [row["loop_at_a_time"]["crossover_rad_s"] for row in margins[names[0]]]
    return _json({
        "scenario": scenario, "sample_period_s": ts,
        "modal_table": [{**_condition(m), **_modes_row(m)} for m in models],
        "margins": margins,
        "rga": [{**_condition(m), "controller": names[0], "frequency_rad_s": w,
                 "abs_rga": np.abs(rga(frequency_matrix(m, [w])[0]))}
                for m, w in zip(models, crossovers)],
        "adaptive_margins": adaptive_margins(config, models, runs, scenario),
    })


def _pid(config: dict, scenario: str, name: str, sample_period: float):
    gains = run_config(config, scenario, name)["controller_config"]
    return pid_controller(gains["kp"], gains["ki"], gains["kd"], sample_period)


def _condition(model: LegSpaceModel) -> dict:
    return {"pose": model.pose, "payload_kg": model.payload_mass}


def _modes_row(model: LegSpaceModel) -> dict:
    table = modes(model)
    del table["shapes"]
    return table


def _least(per_leg: list[dict]) -> dict:
    """Each margin's least value over the legs, with the (1-based) leg where it is, and
    the crossover of the least delay margin (if the margins are classical)."""
    out = {}
    for key in per_leg[0]:
        if key.endswith("_margin") or key.endswith("_margin_s") or key.endswith("_deg"):
            values = [row[key] for row in per_leg]
            leg = int(np.argmin(values))
            out[key], out[f"{key}_leg"] = values[leg], leg + 1
    if "crossover_rad_s" in per_leg[0]:
        out["crossover_rad_s"] = per_leg[out["delay_margin_s_leg"] - 1]["crossover_rad_s"]
    return out


def _json(value):
    """Numpy arrays and scalars as lists and floats, infinities as None, recursively."""
    if isinstance(value, dict):
        return {k: _json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_json(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if np.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    return value
