# Shared work: validate the config before any job runs, wildcard constraints, and the
# input functions of the other rules. Logic lives in the dascs_repro package.
import json
from pathlib import Path

from dascs_repro.analysis.record_paths import COMMITTED_RUN
from dascs_repro.config.resolve import (
    compares_with_paper,
    context_controllers,
    controller_names,
    run_config,
    with_joint_layout,
)
from dascs_repro.outputs.figure_names import (
    FIGURE_STEMS,
    caption_name,
    figure_stems,
    paper_controllers,
)
from dascs_repro.pipeline.fingerprints import LAYERS, layer_fingerprint
from dascs_repro.pipeline.gate import refuse_invalid_config
from dascs_repro.pipeline.resources import (
    CPUS_PER_TASK,
    LIGHT_MEM_MB,
    MIN_RUNTIME_MIN,
    SIMULATION_MEM_MB,
    simulation_runtime,
)
from dascs_repro.search.calibration_space import BASE as CALIBRATED_SCENARIO
from dascs_repro.search.calibration_space import CONTROLLERS as CALIBRATED_CONTROLLERS
from dascs_repro.search.calibration_space import STABILITY_FACTOR as CALIBRATION_STABILITY_FACTOR
from dascs_repro.search.calibration_space import evaluation_count
from dascs_repro.search.harness import config_sections as job_config_sections
from dascs_repro.studies.plan import figure_layout, figure_stems as study_figure_stems, plan_studies
from dascs_repro.studies.plan import studies_fingerprint

# Reject a bad config before the DAG is built, naming the key, the value and what is
# allowed (docs/bad_inputs.md); a repeated key in any config file is caught too, which
# YAML (and so Snakemake's config) silently resolves to the last one.
refuse_invalid_config(workflow.configfiles, config, step_controllers=workflow.is_main_process)

SCENARIOS = list(config["scenarios"])
# A parameter of every job: the fingerprint of the package layer it runs
# (dascs_repro.pipeline.fingerprints), so that editing the code reruns what it computed
# and nothing else: a figure fix reruns the figures, a plant change every simulation.
CODE = {layer: layer_fingerprint(layer) for layer in LAYERS}
CONTROLLERS = controller_names(config)
# Studies expand into generated scenarios before the DAG is built (dascs_repro.studies);
# their runs are made in batches by the rules of studies.smk, not by simulate/metrics.
STUDY_PLANS = plan_studies(config)
STUDY_BATCH_SIZE = config.get("study_batch_size", 10)
# What a job asks a cluster for (dascs_repro.pipeline.resources: measured, with margin);
# a job that simulates asks for a wall time from its solver steps (simulation_job).
LIGHT_JOB = {"runtime": MIN_RUNTIME_MIN, "mem_mb": LIGHT_MEM_MB, "cpus_per_task": CPUS_PER_TASK}


wildcard_constraints:
    scenario="|".join(SCENARIOS),
    study="|".join(STUDY_PLANS) or "no-study",
    controller="|".join(CONTROLLERS),


def simulation_job(run_configs):
    """Resources of a job that makes these runs, one after the other."""
    return {
        "runtime": simulation_runtime(run_configs),
        "mem_mb": SIMULATION_MEM_MB,
        "cpus_per_task": CPUS_PER_TASK,
    }


def config_sections(*sections, scenarios=None):
    """The sections of the config a script reads, and of `scenarios` only those named
    (all if None), for its params: a config edit reruns the job exactly when it changes
    what the job reads (Snakemake's params rerun trigger; the searches key their
    checkpoints by the same function)."""
    return job_config_sections(config, *sections, scenarios=scenarios)


def scenario_controllers(scenario):
    return config["scenarios"][scenario]["controllers"]


def scenario_context(scenario):
    """The scenario's controllers that are not the paper's, by type (the PID, one's own)."""
    return context_controllers(config, scenario_controllers(scenario))


def payload_time(scenario):
    payload = config["scenarios"][scenario]["payload"]
    return None if payload is None else payload["time"]


def run_configs_of(scenario):
    """Each run's resolved config (its overrides applied), by controller: what the
    captions print, rather than the global values the overrides replace."""
    return {c: run_config(config, scenario, c) for c in scenario_controllers(scenario)}


def figure_category(stem):
    """The report's category of a figure: Figures 8-14, or the context figure's own."""
    return "Figures 8-14" if stem in FIGURE_STEMS else "Context: a baseline beside the paper's"


def series_of(scenario):
    return {c: f"results/sim/{scenario}/{c}.csv.gz" for c in scenario_controllers(scenario)}


def metrics_of(scenario):
    return {c: f"results/metrics/{scenario}/{c}.csv" for c in scenario_controllers(scenario)}


def claim_scenarios():
    """Scenarios whose runs the audit tests the paper's claims on (the audit's only list):
    those that reproduce the paper's experiment (`compare_with_paper: true`)."""
    return [s for s in SCENARIOS if compares_with_paper(config["scenarios"][s])]


def claim_runs():
    """(scenario, controller) of every run the claims are tested on, in config order."""
    return [(s, c) for s in claim_scenarios() for c in scenario_controllers(s)]


def figure_files(scenario):
    return [
        f"paper_figures/{scenario}/{stem}.{ext}"
        for stem in figure_stems(scenario_controllers(scenario), scenario_context(scenario))
        for ext in ("pdf", "png")
    ]


#: The committed run of the fair comparison (make compare; docs/comparison.md).
COMPARISON_FRONT = COMMITTED_RUN


def comparison_inputs():
    """The committed comparison run, once there is one (and a `comparison` section): its
    table first, then its record (what its delay margin moved)."""
    if "comparison" not in config or not Path(COMPARISON_FRONT).is_file():
        return []
    record = Path(COMPARISON_FRONT).with_suffix(".json")
    return [COMPARISON_FRONT] + ([str(record)] if record.is_file() else [])


def comparison_verdict_settings():
    """What the comparison's verdicts depend on: its matched margins and verdict pairs,
    the effort its conditions describe (if any), and the margins' run length and
    bisection tolerance that their conditions state."""
    spec, margins = config.get("comparison", {}), config.get("margins", {})
    keys = ("matched_delay_margins", "matched_gain_margins", "verdicts", "effort")
    return {
        "comparison": {k: spec[k] for k in keys if k in spec},
        "margins": {k: margins[k] for k in ("duration", "tolerance") if k in margins},
    }


def comparison_outputs():
    """The comparison's figure and table, once a run of it is committed."""
    if not comparison_inputs():
        return []
    return [
        f"results/comparison/{f}" for f in ("fronts.png", "fronts.pdf", "matched.md", "matched.csv")
    ]


def all_outputs():
    outputs = [f"results/audit/paper_audit{s}" for s in (".json", ".md", "_claims.json")]
    for s in SCENARIOS:
        outputs += list(metrics_of(s).values())
        outputs += [f"results/effort/{s}/{c}.csv" for c in scenario_controllers(s)]
        outputs += [f"results/tables/table2_{s}.{ext}" for ext in ("csv", "md", "tex")]
        outputs += figure_files(s)
    if claim_scenarios():
        outputs.append("results/summary.md")
    return (
        outputs
        + comparison_outputs()
        + ["paper_figures/mechanism.pdf", "paper_figures/mechanism.png"]
    )


def run_files(scenario, controller):
    """Time series, metadata and metrics of one run."""
    return [
        f"results/sim/{scenario}/{controller}.csv.gz",
        f"results/sim/{scenario}/{controller}.json",
        f"results/metrics/{scenario}/{controller}.csv",
    ]


def study_figure_files(study):
    layout = figure_layout(STUDY_PLANS[study], config["studies"][study])
    return [
        f"results/studies/{study}/{stem}.{ext}"
        for stem in study_figure_stems(layout)
        for ext in ("pdf", "png")
    ]
