"""Where the legs' maxima come from (issue 38, item 5): the start, the payload, or
elsewhere.

Table 2's maxima of q_e (eq. 6) and eps (eq. 7) are single instants. The paper's text
ties them to the legs' reaction to the payload (Section 4.2, 40 kg at t = 3 s); a fit
whose maxima are the start transient reproduces the numbers by another event. For each
leg row of each controller this module reports the time of its maximum and its phase,
as the metrics table has them (:func:`~dascs_repro.analysis.metrics.compute_metrics`:
``t_max``, ``t_max_phase``; the payload time is the scenario's and the window is config
``metrics.transient_window``): ``"start"`` within the window of the first sample,
``"payload"`` within it after the payload lands, ``"steady motion"`` elsewhere; and the
largest |value| before and after the payload, which says how far the other event is
from making the maximum.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from dascs_repro.analysis.metrics import LEGS, PHASES, failed_run_metrics, read_metrics

__all__ = ["LEG_ROWS", "TIMING_COLUMNS", "maxima_timing", "phase_counts", "phase_tally",
           "scenario_metrics"]

#: The rows whose maxima are timed: every leg's q_e and eps, in Table 2's order.
LEG_ROWS = (*(f"qe{i}" for i in LEGS), *(f"eps{i}" for i in LEGS))
#: Columns of :func:`maxima_timing`'s table.
TIMING_COLUMNS = ("controller", "quantity", "max_abs", "t_max", "phase", "max_abs_before",
                  "max_abs_after")


def maxima_timing(metrics: Mapping[str, pd.DataFrame]) -> pd.DataFrame:
    """The time and phase of each leg row's maximum, per controller.

    Parameters
    ----------
    metrics : mapping of str to DataFrame
        Controller -> its run's metrics table
        (:func:`~dascs_repro.analysis.metrics.compute_metrics`), in the order reported.

    Returns
    -------
    DataFrame
        One row per controller and :data:`LEG_ROWS` row, columns :data:`TIMING_COLUMNS`:
        max |v| and its first time ``t_max`` (s), its ``phase`` (:data:`~dascs_repro.
        analysis.metrics.PHASES`, or ``"undefined"`` for a failed run), and max |v| over
        t < payload and t >= payload (reported units: mm, 1000 eps).
    """
    frames = []
    for controller, table in metrics.items():
        rows = table.set_index("quantity").loc[list(LEG_ROWS)]
        frames.append(pd.DataFrame({
            "controller": controller, "quantity": list(LEG_ROWS),
            "max_abs": rows["max_abs"].to_numpy(float), "t_max": rows["t_max"].to_numpy(float),
            "phase": rows["t_max_phase"].to_numpy(str),
            "max_abs_before": rows["max_abs_before"].to_numpy(float),
            "max_abs_after": rows["max_abs_after"].to_numpy(float)}))
    return pd.concat(frames, ignore_index=True)[list(TIMING_COLUMNS)]


def phase_counts(timing: pd.DataFrame) -> pd.DataFrame:
    """How many leg maxima fall in each phase: one row per controller and row kind
    (``"qe"``, ``"eps"``), one column per phase of :data:`~dascs_repro.analysis.
    metrics.PHASES` (and ``"undefined"`` if any), and the range of ``t_max`` (s)."""
    kind = timing["quantity"].str.rstrip("0123456789")
    grouped = timing.assign(kind=kind).groupby(["controller", "kind"], sort=False)
    counts = grouped["phase"].value_counts().unstack(fill_value=0)
    phases = [p for p in PHASES if p in counts] + [p for p in counts if p not in PHASES]
    counts = counts.reindex(columns=list(dict.fromkeys([*PHASES, *phases])), fill_value=0)
    counts["t_max_min"] = grouped["t_max"].min()
    counts["t_max_max"] = grouped["t_max"].max()
    return counts.reset_index().rename_axis(columns=None)


def phase_tally(metrics: pd.DataFrame) -> dict[str, dict[str, int]]:
    """How many leg maxima of one run fall in each phase, as a small record: row kind
    (``"qe"``, ``"eps"``) -> phase -> count, phases that occur only, from a table with
    ``quantity`` and ``t_max_phase`` (a metrics table, or a calibration evaluation's)."""
    phases = metrics.set_index("quantity").loc[list(LEG_ROWS), "t_max_phase"]
    tally: dict[str, dict[str, int]] = {}
    for row, phase in phases.items():
        kind = tally.setdefault(row.rstrip("0123456789"), {})
        kind[phase] = kind.get(phase, 0) + 1
    return tally


def scenario_metrics(config: dict, scenario: str, controllers, metrics_dir=None
                     ) -> dict[str, pd.DataFrame]:
    """Controller -> the metrics table of ``scenario``'s run: read from
    ``{metrics_dir}/{scenario}/{controller}.csv`` where the pipeline wrote it, else
    simulated and measured here (config ``metrics``); a run that fails gives the table
    of a failed run (every phase ``"undefined"``)."""
    from dascs_repro.analysis.probe import probe_run   # the simulator, only for a missing run
    from dascs_repro.config.resolve import run_config

    tables = {}
    for controller in controllers:
        path = None if metrics_dir is None else Path(metrics_dir) / scenario / f"{controller}.csv"
        if path is not None and path.is_file():
            tables[controller] = read_metrics(path)
            continue
        outcome = probe_run(run_config(config, scenario, controller), config["metrics"])
        tables[controller] = (pd.DataFrame(outcome["metrics"])
                              if outcome["status"] == "completed" else failed_run_metrics())
    return tables
