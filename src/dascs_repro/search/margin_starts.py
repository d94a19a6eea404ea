"""Where the margin bisections of the fixed-gain loops start (issue 36): at their
frequency-domain margins, so that a right prediction is bracketed in two runs.

A PID's (or PID_FF's feedback part's) gain, lag and delay margins are those of its sampled
loop on the plant linearised at ``margins.start_from_frequency_domain.poses`` poses of the
circle (:func:`~dascs_repro.analysis.step_margins.step_margins`: all six actuators at
once, the plant stepped as the margin runs' solver steps it), the least over the poses
and over the payloads a condition's run sees: none without a payload, the payload alone
when it is there from the start, both when it lands during the run. Restarted at every
step (``margins.solver``), these agree with the multibody runs within a few per cent
(docs/solver_step_frequency_restart.md). A prediction only moves where a bisection starts
(:meth:`~dascs_repro.search.stability_margins.Bisection.around`); the margins are still
measured by runs and the rule. The adaptive loops have no fixed margins and start at
``margins.<margin>.start``.
"""

from __future__ import annotations

import json
import math

from dascs_repro.analysis.frequency_families import FIXED_GAIN_TYPES
from dascs_repro.analysis.frequency_report import operating_conditions
from dascs_repro.analysis.loop_margins import pid_controller
from dascs_repro.analysis.step_margins import step_margins
from dascs_repro.config.resolve import margin_run_config

__all__ = ["STEP_MARGIN", "predicted_margins"]

#: margin name (stability_margins.MARGINS) -> its key in step_margins' result.
STEP_MARGIN = {"delay": "delay_s", "lag": "lag_s", "gain": "gain"}


def predicted_margins(subjects: dict, margins) -> dict:
    """``{(label, margin, condition): value}`` for each subject ``{label: (config,
    controller)}`` of a fixed-gain type whose config has
    ``margins.start_from_frequency_domain``, each margin of ``margins`` and each
    condition of ``margins.conditions``; finite margins only."""
    models, loops, out = {}, {}, {}
    for label, (config, controller) in subjects.items():
        spec = config["margins"]
        predict = spec.get("start_from_frequency_domain")
        if not predict or config["controllers"][controller]["type"] not in FIXED_GAIN_TYPES:
            continue
        for condition in spec["conditions"]:
            rc = margin_run_config(config, controller, condition)
            load = {k: v for k, v in (rc["payload"] or {}).items() if k != "time"}
            plant = json.dumps([rc["plant"], rc["trajectory"], load, predict["poses"]],
                               sort_keys=True)  # one linearisation for every landing time
            if plant not in models:
                models[plant] = operating_conditions(rc, predict["poses"])
            loop = json.dumps([plant, rc["controller_config"], rc["sample_period"],
                               rc["solver"]], sort_keys=True)
            found = []
            for index in _seen(rc, range(len(models[plant]))):
                if (loop, index) not in loops:
                    loops[(loop, index)] = _loop_margins(rc, models[plant][index])
                found.append(loops[(loop, index)])
            for margin in margins:
                value = min(f[STEP_MARGIN[margin]] for f in found)
                if math.isfinite(value):
                    out[(label, margin, condition)] = float(value)
    return out


def _seen(rc: dict, models):
    """The ones of ``models`` (each pose without, then with the payload) that the run of
    ``rc`` sees: without a payload, with it from the start, or both when it lands."""
    payload = rc["payload"]
    if not payload or payload["mass"] <= 0:
        return models[0::2]
    if payload["time"] <= 0.5 * float(rc["solver"]["step"]):
        return models[1::2]
    return models


def _loop_margins(rc: dict, model) -> dict:
    """:func:`~dascs_repro.analysis.step_margins.step_margins` of ``rc``'s PID on
    ``model``, the plant stepped as ``rc``'s solver steps it."""
    gains, ts = rc["controller_config"], float(rc["sample_period"])
    solver = rc["solver"]
    controller = pid_controller(gains["kp"], gains["ki"], gains["kd"], ts)
    substeps = int(round(ts / float(solver["step"])))
    return step_margins(model, controller, float(solver["spectral_radius"]), substeps,
                        bool(solver.get("restart_each_step", False)), STEP_MARGIN.values())
