"""Studies (config ``studies``): a base scenario varied over a set of points.

A study names a base scenario and the keys it varies, as dotted paths (a path under
plant, solver or controllers is a config value, any other a scenario key; see
:mod:`dascs_repro.config.overrides`). It varies them in one of three ways:

* ``values``: one axis, ``{key: [v1, v2, ...], ...}``; several keys of an axis move
  together (their lists have one length);
* ``grid``: two such axes, every combination of their values;
* ``random``: ``{samples, seed, ranges: {key: [low, high]}, log: [keys]}``, seeded
  uniform (or log-uniform) samples.

``fixed`` values apply to every point first (e.g. turn on sensor noise, then vary its
size). Each point becomes a generated scenario, named ``{study}-{index:03d}``, that runs
through the same simulate and metrics rules as any scenario; it records a failed run
instead of failing its job (``record_failure``), because a failed point is a result.
Its figures' files (:func:`figure_layout`, :func:`figure_stems`) are planned here too, so
that the workflow knows them without loading matplotlib.
A run whose resolved config does not depend on the point (SMRAC in an alpha x beta
grid of DASCS) is made once, at the first point, and shared by the others.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

from dascs_repro.config.overrides import CONFIG_SECTIONS, variant_scenario
from dascs_repro.config.resolve import run_config
from dascs_repro.config.study_points import point_values
from dascs_repro.text import sha256_digest

__all__ = ["StudyPlan", "plan_study", "plan_studies", "value_at", "figure_layout",
           "figure_stems", "studies_fingerprint"]


@dataclass
class StudyPlan:
    """The runs of one study.

    Attributes
    ----------
    name : str
    keys : list of str
        Varied keys, in the order of the spec.
    values : list of dict
        Per point: varied key -> value.
    controllers : list of str
    runs : dict
        (point index, controller) -> the generated scenario that holds that run.
    scenarios : dict
        Generated scenario name -> scenario (its ``controllers``: the runs it holds).
    run_configs : dict
        (scenario, controller) -> resolved run config of every run to make.
    base_values : dict
        Varied key -> its value in the base (the paper's operating point of a study of
        the paper scenario); None where the base has no value there.
    """

    name: str
    keys: list[str]
    values: list[dict]
    controllers: list[str]
    runs: dict = field(default_factory=dict)
    scenarios: dict = field(default_factory=dict)
    run_configs: dict = field(default_factory=dict)
    base_values: dict = field(default_factory=dict)

    def point_name(self, index: int) -> str:
        return f"{self.name}-{index:03d}"

    def batches(self, size: int) -> list[list[tuple[str, str]]]:
        """The runs to make, (scenario, controller) in point order, in groups of ``size``."""
        runs = list(self.run_configs)
        return [runs[k:k + size] for k in range(0, len(runs), size)]


def value_at(config: dict, scenario: dict, key: str):
    """The value at a dotted ``key`` of a scenario, or of the config for a config key
    (None where the path does not exist)."""
    node = config if key.split(".")[0] in CONFIG_SECTIONS else scenario
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def plan_study(config: dict, name: str) -> StudyPlan:
    """The generated scenarios and runs of study ``name`` (assumes a valid config)."""
    spec = config["studies"][name]
    base = config["scenarios"][spec["base"]]
    values = point_values(spec)
    keys = list(dict.fromkeys(k for point in values for k in point))
    controllers = list(spec.get("controllers", base["controllers"]))
    plan = StudyPlan(name, keys, values, controllers,
                     base_values={k: value_at(config, base, k) for k in keys})
    fixed = spec.get("fixed", {})
    seen = {}
    for index, point in enumerate(values):
        scenario_name = plan.point_name(index)
        scenario = variant_scenario(base, {**fixed, **point}, f"studies.{name}")
        scenario["record_failure"] = True
        probe = {**config, "scenarios": {scenario_name: scenario}}
        own = []
        for controller in controllers:
            rc = run_config(probe, scenario_name, controller)
            key = (controller, json.dumps({**rc, "scenario": None}, sort_keys=True, default=str))
            if key not in seen:
                seen[key] = scenario_name
                own.append(controller)
                plan.run_configs[(scenario_name, controller)] = rc
            plan.runs[(index, controller)] = seen[key]
        if own:
            plan.scenarios[scenario_name] = {**scenario, "controllers": own}
    return plan


def plan_studies(config: dict) -> dict[str, StudyPlan]:
    """Every study of the config, by name (none when it has no ``studies``)."""
    return {name: plan_study(config, name) for name in config.get("studies", {})}


def figure_layout(plan: StudyPlan, spec: dict) -> str:
    """How a study's figure draws it (:mod:`dascs_repro.studies.figures`): ``values`` (one axis, or a grid whose second axis only repeats seeds), ``grid`` or
    ``random``."""
    if "grid" in spec and not _is_seed_axis(spec["grid"][1]):
        return "grid"
    return "random" if "random" in spec else "values"


def figure_stems(layout: str) -> list[str]:
    """File stems a study of ``layout`` writes (each as .pdf and .png)."""
    return ["ratio_map"] if layout == "grid" else ["metrics"]


def _is_seed_axis(axis: dict) -> bool:
    return all(key.endswith(".seed") for key in axis)


def studies_fingerprint(run_configs) -> str:
    """sha256 (12 hex digits) of every study's run configs (study -> its run configs):
    what the studies ran."""
    return sha256_digest({s: list(v) for s, v in sorted(run_configs.items())}, digits=12,
                         json_options={"sort_keys": True, "default": str})
