"""Verdicts over plants with their uncertainty (issue 37 items 5 and 6): each family's pick
at each matched level of a comparison record, run on the named scenarios and on the
Monte Carlo draws of the plant (config ``monte_carlo``; `dascs-repro verdicts`).

A comparison record is its table (comparison_front.csv, :mod:`dascs_repro.search.comparison`)
and its JSON beside it: the JSON's ``settings.comparison`` gives the matched levels
(``matched_delay_margins`` x ``matched_gain_margins``) and the variants a family runs as.
A family's pick at a level and objective is its least ATE (or MTE) among the robust
candidates with at least both margins (:func:`~dascs_repro.analysis.fronts.matched`); a
table without the MTE front (``on_front_mte``: the protocol of issue 24) picks by ATE
only.

Each pick is run

* on each scenario of ``monte_carlo.scenarios`` (a variant of a config scenario), as
  configured: no delay is added;
* on the ``monte_carlo.draws`` draws of :func:`~dascs_repro.config.plant_draws.plant_draws`
  at the level's delay margin: draw k is the same plant for every family at that level
  (common random numbers), so the pairs are paired.

A run's outcome (:func:`verdict_run`): ATE = mean over the legs of mean |q_e| and MTE =
max |q_e| over the whole run (mm, as the comparison's), the nominal effort (the largest
leg's RMS force above ``metrics.effort_cutoff_hz``, N) and whether it failed by the
whole-run criterion of the margins (:func:`~dascs_repro.analysis.run_verdict.run_failure`,
config ``margins.judge``). Every run goes through the search harness (parallel,
checkpointed, resumable, a progress line); a job carries only the config sections its
run reads (:data:`RUN_READS`, :func:`~dascs_repro.search.harness.config_sections`).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pandas as pd

from dascs_repro.analysis.fronts import matched
from dascs_repro.analysis.run_verdict import run_failure
from dascs_repro.config.overrides import config_for, variant_scenario
from dascs_repro.config.plant_draws import base_problems, plant_draws, range_problems
from dascs_repro.config.resolve import run_config
from dascs_repro.errors import ConfigError
from dascs_repro.search.comparison import runs_as
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search, config_sections
from dascs_repro.search.objective import effort_n, judged_run, tracking_errors_mm

__all__ = ["RUN_READS", "OBJECTIVES", "DRAW_COLUMNS", "SCENARIO_COLUMNS", "read_record",
           "verdict_settings", "check_verdicts", "picks", "run_job", "verdict_run",
           "run_verdicts"]

#: What a verdict run reads of the config, besides its scenario: its job's part.
RUN_READS = ("plant", "solver", "controllers", "metrics.effort_cutoff_hz", "margins.judge")
#: The objectives a pick is chosen by: the table's column -> its name.
OBJECTIVES = {"ate_mm": "ATE", "mte_mm": "MTE"}
#: The outcome of a run (:func:`verdict_run`).
OUTCOME = ["ate_mm", "mte_mm", "effort_hf_n", "failed", "failure"]
#: The columns of draws.csv (docs/data-contracts.md): the level, the pick, the draw's
#: plant and the outcome.
DRAW_COLUMNS = ["delay_margin_s", "gain_margin", "objective", "family", "candidate", "draw",
                "payload_mass_kg", "payload_time_s", "payload_inertia_scale",
                "friction_coulomb_n", "friction_viscous_n_s_per_m", "rotor_inertia_kg_m2",
                "reflected_mass_kg", "noise_position_std_m", "noise_velocity_std_m_per_s",
                "noise_seed", "actuator_delay_s", *OUTCOME]
#: The columns of scenarios.csv: the level, the pick, the scenario and the outcome.
SCENARIO_COLUMNS = ["delay_margin_s", "gain_margin", "objective", "family", "candidate",
                    "scenario", *OUTCOME]


def read_record(csv_path) -> tuple[pd.DataFrame, dict]:
    """A comparison record: its table (``csv_path``) and its JSON (the same stem)."""
    csv_path = Path(csv_path)
    json_path = csv_path.with_suffix(".json")
    for path in (csv_path, json_path):
        if not path.is_file():
            raise ConfigError(f"--comparison-record {csv_path}: {path} not found (a record "
                              "is comparison_front.csv and the .json beside it)")
    return pd.read_csv(csv_path), json.loads(json_path.read_text())


def verdict_settings(config: dict) -> dict:
    """The config's ``monte_carlo`` section with the verdicts' keys (``scenarios``,
    ``pairs``, ``levels``) at their schema defaults where it leaves them."""
    if "monte_carlo" not in config:
        raise ConfigError("the config has no `monte_carlo` section (config/config.yaml "
                          "shows one)")
    spec = config["monte_carlo"]
    return {**spec,
            "scenarios": spec.get("scenarios", {
                "paper": {"base": "paper"}, "paper_drives": {"base": "paper_drives"},
                "helix": {"base": "paper", "set": {"trajectory.type": "helix",
                                                   "trajectory.vertical_amplitude": 0.05,
                                                   "trajectory.vertical_frequency": 0.5}},
                "rest": {"base": "paper", "set": {"initial_condition": "rest"}}}),
            "pairs": spec.get("pairs", [["DASCS", "SMRAC"], ["DASCS", "DASCS_beta0"],
                                        ["DASCS", "PID_FF"], ["DASCS", "PID_FF_model_error"],
                                        ["DASCS", "PID"], ["SMRAC", "PID"]]),
            "levels": spec.get("levels")}


def check_verdicts(config: dict, table: pd.DataFrame, record: dict) -> list[tuple]:
    """Refuse, before any run, a verdict whose pair names a family the record does not
    hold, whose level is not one of the record's matched levels, whose scenario's base is
    not a config scenario, or whose draws cannot be made; the levels to run, each
    ``(delay margin s, gain margin)``."""
    spec = verdict_settings(config)
    problems = range_problems(spec) + base_problems(spec, config["scenarios"])
    families = list(dict.fromkeys(table["controller"]))
    for k, pair in enumerate(spec["pairs"]):
        for family in pair:
            if family not in families:
                problems.append(f"config key `monte_carlo.pairs[{k}]` = {pair}: {family!r} "
                                f"is not a family of the record (families: "
                                f"{', '.join(families)})")
        if len(set(pair)) != 2:
            problems.append(f"config key `monte_carlo.pairs[{k}]` = {pair}: must be two "
                            "different families")
    comparison = record["settings"]["comparison"]
    known = [(float(d), float(g)) for g in comparison["matched_gain_margins"]
             for d in comparison["matched_delay_margins"]]
    levels = known if spec["levels"] is None else [tuple(map(float, x)) for x in spec["levels"]]
    for level in levels:
        if not any(math.isclose(level[0], d) and math.isclose(level[1], g) for d, g in known):
            problems.append(f"config key `monte_carlo.levels`: {list(level)} is not a matched "
                            "level [delay margin s, gain margin] of the record (levels: "
                            f"{', '.join(str(list(x)) for x in known)})")
    for name, entry in spec["scenarios"].items():
        if entry["base"] not in config["scenarios"]:
            problems.append(f"config key `monte_carlo.scenarios.{name}.base` = "
                            f"{entry['base']!r}: must be one of the scenarios: "
                            f"{', '.join(config['scenarios'])}")
    if problems:
        raise ConfigError("\n".join(problems))
    return levels


def picks(table: pd.DataFrame, levels, families) -> list[dict]:
    """Each family's pick at each level and objective: ``{delay_margin_s, gain_margin,
    objective, family, candidate}`` (candidate None: no robust candidate of the family has
    both margins). Objectives: ATE, and MTE where the table has its front."""
    objectives = [o for o in OBJECTIVES if o == "ate_mm" or "on_front_mte" in table]
    found = []
    for d, g in levels:
        for objective in objectives:
            best = matched(table, [d], g, objective).set_index("controller")
            for family in families:
                value = best[f"candidate@{d * 1e3:g}ms"].get(family) if family in best.index \
                    else None
                found.append({"delay_margin_s": d, "gain_margin": g, "objective": objective,
                              "family": family,
                              "candidate": None if pd.isna(value) else int(value)})
    return found


def run_job(config: dict, scenario: dict, label: str, controller: str) -> dict:
    """The job of one run: ``controller`` on ``scenario`` (named ``label``) with the config
    sections of :data:`RUN_READS` only, so that its checkpoint key changes exactly when
    what the run reads does."""
    return {"config": config_sections({**config, "scenarios": {label: scenario}}, *RUN_READS),
            "controller": controller, "scenario": label}


def verdict_run(job: dict) -> dict:
    """One run of :func:`run_job`'s ``job``: its ATE and MTE (mm), nominal effort (N) and
    whole-run verdict (``failed``, ``failure``: why, empty if it held)."""
    config = job["config"]
    judge, cutoff = config["margins"]["judge"], config["metrics"]["effort_cutoff_hz"]
    run = judged_run(run_config(config, job["scenario"], job["controller"]), judge["window"])
    if run.series is None:
        return {"ate_mm": None, "mte_mm": None, "effort_hf_n": None, "failed": True,
                "failure": run.failure}
    ate, mte = tracking_errors_mm(run.series)
    failure = run_failure(run.series, run.meta.get("gains"), judge, cutoff)
    return {"ate_mm": ate, "mte_mm": mte, "effort_hf_n": effort_n(run.series, cutoff),
            "failed": bool(failure), "failure": failure}


def run_verdicts(config: dict, table: pd.DataFrame, record: dict, workers: int = 2,
                 executor: str = "local", checkpoint=None, stream=sys.stderr
                 ) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Every pick run on every scenario and draw: the draws table (:data:`DRAW_COLUMNS`),
    the scenarios table (:data:`SCENARIO_COLUMNS`) and the settings they were run with.
    The config is checked first (:func:`check_verdicts`); a pick shared by several levels
    or objectives is run once per distinct plant. Each pick runs with the controllers the
    comparison measured it with: the record's ``settings.controllers`` where it has them
    (a pick's overrides set only its searched values; the rest, and a config point's
    whole entry, are the record's, not those of the config at verdict time), else the
    config's (a record written before records carried them)."""
    levels = check_verdicts(config, table, record)
    config = {**config, "controllers": record["settings"].get("controllers",
                                                              config["controllers"])}
    spec = verdict_settings(config)
    families = list(dict.fromkeys(f for pair in spec["pairs"] for f in pair))
    chosen = [p for p in picks(table, levels, families) if p["candidate"] is not None]
    named = {name: variant_scenario(config["scenarios"][e["base"]], e.get("set", {}),
                                    f"monte_carlo.scenarios.{name}")
             for name, e in spec["scenarios"].items()}
    draws = {d: plant_draws(spec, config["scenarios"], spec["draws"], spec["seed"], d)
             for d in sorted({d for d, _ in levels})}
    base = config["scenarios"][spec["base_scenario"]]
    jobs, rows = {}, {"draws": [], "scenarios": []}
    for pick in chosen:
        controller, values = _pick_values(table, record, pick)
        for name, scenario in named.items():
            label = f"{name}-{pick['family']}-{pick['candidate']}"
            job = run_job(config, variant_scenario(scenario, values, label), label, controller)
            rows["scenarios"].append(({**pick, "scenario": name}, _job_id(jobs, job)))
        undrawn = _undrawn_model(config, spec["base_scenario"], controller)
        for k, draw in enumerate(draws[pick["delay_margin_s"]]):
            label = f"{spec['base_scenario']}-draw{k}-{pick['family']}-{pick['candidate']}"
            job = run_job(config, variant_scenario(base, {**draw, **values, **undrawn}, label),
                          label, controller)
            rows["draws"].append(({**pick, "draw": k, **_draw_columns(draw, base)},
                                  _job_id(jobs, job)))
    outcomes = _run_all(list(jobs), workers, executor, checkpoint, stream)
    frames = {part: pd.DataFrame([{**row, **outcomes[i]} for row, i in found])
              for part, found in rows.items()}
    settings = {"levels": [list(x) for x in levels], "pairs": spec["pairs"],
                "draws": spec["draws"], "seed": spec["seed"],
                "scenarios": spec["scenarios"], "runs": len(jobs),
                "judged_by": "analysis.run_verdict.run_failure, config margins.judge",
                "judge": config["margins"]["judge"]}
    return (frames["draws"].reindex(columns=DRAW_COLUMNS),
            frames["scenarios"].reindex(columns=SCENARIO_COLUMNS), settings)


def _undrawn_model(config: dict, base: str, controller: str) -> dict:
    """For a controller with a nominal model (type pid_feedforward), the config value that
    makes its model's drives those of scenario ``base`` as configured
    (``controllers.<name>.model_drive``), so that a draw changes the plant's drives and not
    the model's (built from the drawn plant, the model would know each draw's friction and
    reflected mass); for any other controller none."""
    if config["controllers"][controller]["type"] != "pid_feedforward":
        return {}
    plant = config_for(config, config["scenarios"][base], f"scenarios.{base}.overrides")["plant"]
    return {f"controllers.{controller}.model_drive": {"friction": plant.get("friction"),
                                                      "actuator": plant.get("actuator")}}


def _pick_values(table: pd.DataFrame, record: dict, pick: dict) -> tuple[str, dict]:
    """The controller a pick runs and the config values it sets (its variant's fixed
    values, then its overrides in the table)."""
    row = table[(table["controller"] == pick["family"])
                & (table["candidate"] == pick["candidate"])].iloc[0]
    controller, fixed = runs_as(record["settings"]["comparison"], pick["family"])
    return controller, {**fixed, **json.loads(row["overrides"])}


def _job_id(jobs: dict, job: dict) -> int:
    """The index of ``job`` among the distinct jobs (added if new)."""
    key = json.dumps(job, sort_keys=True, default=str)
    return jobs.setdefault(key, len(jobs))


def _run_all(keys: list[str], workers, executor, checkpoint, stream) -> list[dict]:
    """Every distinct job through the harness, with a progress line."""
    progress, failed = Progress(stream), []

    def show(i, result):
        failed.append(result["failed"])
        progress("verdict runs", len(failed), len(keys), f"{sum(failed)} failed")

    with open_executor(executor, workers) as pool:
        search = Search(pool, Checkpoint(checkpoint))
        return search.map(verdict_run, [json.loads(k) for k in keys], on_result=show)


def _draw_columns(draw: dict, base: dict) -> dict:
    """A draw's plant as the draws table's columns."""
    friction, actuator, noise = draw["plant.friction"], draw["plant.actuator"], \
        draw["sensor_noise"]
    return {"payload_mass_kg": draw["payload"]["mass"],
            "payload_time_s": draw["payload"]["time"],
            "payload_inertia_scale": draw["payload"]["inertia"][0] / base["payload"]["inertia"][0],
            "friction_coulomb_n": friction["coulomb"],
            "friction_viscous_n_s_per_m": friction["viscous"],
            "rotor_inertia_kg_m2": actuator["rotor_inertia"],
            "reflected_mass_kg": actuator["rotor_inertia"]
            * (2.0 * math.pi / actuator["screw_lead"]) ** 2,
            "noise_position_std_m": noise["position_std"],
            "noise_velocity_std_m_per_s": noise["velocity_std"],
            "noise_seed": noise["seed"],
            "actuator_delay_s": draw["plant.actuator_delay"]}
