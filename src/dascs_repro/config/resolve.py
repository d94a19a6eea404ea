"""Resolving the config for one run: everything a run depends on, as plain data.

:func:`run_config` is what the simulate rule passes to its job and what a changed value
reruns (Snakemake's params trigger); it needs no simulator, so that building the DAG and
validating a config import none.
"""

from __future__ import annotations

import copy
import json

from dascs_repro.config.overrides import config_for, variant_scenario
from dascs_repro.config.plugins import controller_source
from dascs_repro.control.contract import is_external, is_paper_type

__all__ = ["run_config", "margin_run_config", "controller_names", "compares_with_paper",
           "context_controllers", "with_joint_layout"]


def run_config(config: dict, scenario: str, controller: str) -> dict:
    """Everything one run depends on, resolved from the full config (JSON-serializable).

    A scenario may override ``plant.geometry.joint_layout`` with its own ``joint_layout``,
    and any value under plant, solver or controllers with its ``overrides``
    (:func:`~dascs_repro.config.overrides.config_for`).
    A controller of one's own (``type: python:...``) adds ``controller_source``, its
    module's file and hash (:func:`~dascs_repro.control.contract.controller_source`), so
    that editing that file reruns its runs.
    """
    sc = config["scenarios"][scenario]
    config = config_for(config, sc, f"scenarios.{scenario}.overrides")
    plant = json.loads(json.dumps(config["plant"]))
    if "joint_layout" in sc:
        plant["geometry"]["joint_layout"] = sc["joint_layout"]
    entry = config["controllers"][controller]
    source = {"controller_source": controller_source(entry["type"])} \
        if is_external(entry["type"]) else {}
    return {
        "scenario": scenario,
        "controller": controller,
        "plant": plant,
        "solver": config["solver"],
        "controller_config": entry,
        # only the paper's (adaptive) controllers use the common gains
        "common_gains": config["controllers"]["common"] if is_paper_type(entry["type"]) else None,
        "trajectory": sc["trajectory"],
        "payload": sc.get("payload"),
        "duration": sc["duration"],
        "sample_period": sc["sample_period"],
        "initial_condition": sc["initial_condition"],
        "sensor_noise": sc.get("sensor_noise"),
        "record_failure": sc.get("record_failure", False),
        **source,
    }


def margin_run_config(config: dict, controller: str, condition: str,
                      changes: dict | None = None) -> dict:
    """The resolved run config of ``controller`` on ``margins.scenario`` under
    ``condition`` of ``margins.conditions``, ``margins.duration`` long, with the dotted
    scenario keys of ``changes`` (a margin's plant key and value) and the margin runs'
    solver (``margins.solver`` over ``solver``)."""
    spec = config["margins"]
    scenario = variant_scenario(config["scenarios"][spec["scenario"]],
                                {**spec["conditions"][condition], **(changes or {}),
                                 "duration": spec["duration"]},
                                f"margins.conditions.{condition}")
    label = f"{spec['scenario']}-margin-{condition}"
    rc = run_config({**config, "scenarios": {label: scenario}}, label, controller)
    return {**rc, "solver": {**rc["solver"], **spec.get("solver", {})}}


def controller_names(config: dict) -> list[str]:
    """The controllers of ``config``, in config order: every key of ``controllers`` but
    ``common``, the settings the paper's controllers share."""
    return [c for c in config["controllers"] if c != "common"]


def compares_with_paper(scenario: dict) -> bool:
    """Whether a scenario declares that it reproduces the paper's experiment (Section 4.2).

    Its Table 2 is then set against the paper's (``compare_with_paper: true``, validated
    against :data:`~dascs_repro.config.validation.PAPER_EXPERIMENT`); otherwise (the
    default) it compares the controllers with each other.
    """
    return bool(scenario.get("compare_with_paper", False))


def context_controllers(config: dict, controllers) -> list[str]:
    """Those of ``controllers`` that are not the paper's (the PID, one's own): Table 2 and
    the figures label them so and draw them in the context figure only."""
    return [c for c in controllers if not is_paper_type(config["controllers"][c]["type"])]


def with_joint_layout(rc: dict, layout: str) -> dict:
    """The resolved run config ``rc`` on another reading of eqs. (28)-(29)."""
    probe = copy.deepcopy(rc)
    probe["plant"]["geometry"]["joint_layout"] = layout
    return probe
