"""The frequency-domain margins of committed comparison rows beside their time-domain
ones (issue 36, item 5: within 10 %, or the difference explained).

The time-domain margins of ``docs/comparison_front.csv`` are the largest actuator gain
(``gain_margin``) and first-order actuator lag (``delay_margin_s``: a time constant, not
a delay) that a run of the landing scenario survives. Their frequency-domain
counterparts are the simultaneous margins of the sampled loop
(:func:`~dascs_repro.analysis.loop_margins.simultaneous_margins`), least over the
circle's poses, without and with the payload, with the plant held exactly over a sample
and as the solver steps it. A time-domain margin between the two payload conditions' is
a run that lost stability before the payload landed and was rescued by it.
"""

from __future__ import annotations

import json

from dascs_repro.analysis.frequency_report import operating_conditions
from dascs_repro.analysis.loop_margins import pid_controller, simultaneous_margins
from dascs_repro.analysis.solver_step import generalized_alpha_plant
from dascs_repro.config.overrides import apply_overrides
from dascs_repro.config.resolve import run_config

__all__ = ["TOLERANCE", "row_gains", "compared_rows"]

#: Issue 36: agreement within 10 %, or the difference explained.
TOLERANCE = 0.10
#: The time-domain column of each simultaneous margin.
TIME_DOMAIN = {"simultaneous_gain_margin": "gain_margin",
               "simultaneous_lag_margin_s": "delay_margin_s"}


def row_gains(config: dict, row: dict) -> dict:
    """The controller entry of a comparison row: the config's with the row's
    ``overrides`` (a JSON object of ``controllers.<family>.<key>`` paths) applied."""
    overrides = json.loads(row["overrides"])
    prefix = f"controllers.{row['controller']}."
    if any(not key.startswith(prefix) for key in overrides):
        raise ValueError(f"row {row['controller']} {row['candidate']}: overrides outside "
                         f"{prefix}* change the plant; the linearisation is the config's")
    changed = apply_overrides(config, overrides, f"{row['controller']} {row['candidate']}")
    return changed["controllers"][row["controller"]]


def compared_rows(config: dict, rows: list[dict], scenario: str = "paper",
                  n_poses: int = 4) -> list[dict]:
    """Each fixed-gain row's frequency-domain margins beside its time-domain ones.

    Parameters
    ----------
    rows : list of dict
        Rows of the comparison's CSV (``controller``, ``candidate``, ``overrides``,
        ``gain_margin``, ``delay_margin_s``), of families of type pid or
        pid_feedforward.

    Returns
    -------
    list of dict
        Per row: ``controller``, ``candidate``, ``time_domain`` (the two margins) and,
        for ``exact_hold`` and ``solver_step``, each margin's least over the poses
        ``without_payload`` and ``with_payload``, and the ``ratio`` of the least of
        those to the time-domain margin.
    """
    rc = run_config(config, scenario, rows[0]["controller"])
    models = operating_conditions(rc, n_poses)
    ts, rho = float(rc["sample_period"]), float(rc["solver"]["spectral_radius"])
    plants = {"exact_hold": [None] * len(models),
              "solver_step": [generalized_alpha_plant(m, ts, rho) for m in models]}
    out = []
    for row in rows:
        gains = row_gains(config, row)
        controller = pid_controller(gains["kp"], gains["ki"], gains["kd"], ts)
        time_domain = {column: float(row[column]) for column in TIME_DOMAIN.values()}
        entry = {"controller": row["controller"], "candidate": int(row["candidate"]),
                 "time_domain": time_domain}
        for name, stepped in plants.items():
            margins = [simultaneous_margins(m, controller, p) for m, p in zip(models, stepped)]
            entry[name] = _by_payload(models, margins, time_domain)
        out.append(entry)
    return out


def _by_payload(models, margins: list[dict], time_domain: dict) -> dict:
    """Each margin's least over the poses per payload condition, and the ratio of the
    least of the two to the time-domain margin."""
    result = {}
    for key, column in TIME_DOMAIN.items():
        least = {label: min(m[key] for model, m in zip(models, margins)
                            if bool(model.payload_mass) == loaded)
                 for label, loaded in (("without_payload", False), ("with_payload", True))}
        result[key] = {**least, "ratio": min(least.values()) / time_domain[column]}
    return result
