# Shared work: validate the config before any job runs, wildcard constraints, and the
# input functions of the other rules. Logic lives in the dascs_repro package.
import json
from pathlib import Path

from snakemake.utils import validate

from dascs_repro.config import compares_with_paper
from dascs_repro.config_gate import refuse_invalid_config
from dascs_repro.figures import figure_stems
from dascs_repro.probe import with_joint_layout
from dascs_repro.provenance import source_fingerprint
from dascs_repro.simulate import run_config

# Reject a bad config before the DAG is built, naming the key, the value and what is
# allowed (docs/bad_inputs.md); a repeated key in any config file is caught too, which
# YAML (and so Snakemake's config) silently resolves to the last one.
refuse_invalid_config(workflow.configfiles, config)
validate(config, schema="../../config/schema.yaml")

SCENARIOS = list(config["scenarios"])
# A parameter of every job: editing the package reruns what it computed.
CODE = source_fingerprint()
CONTROLLERS = [c for c in config["controllers"] if c != "common"]


wildcard_constraints:
    scenario="|".join(SCENARIOS),
    controller="|".join(CONTROLLERS),


def scenario_controllers(scenario):
    return config["scenarios"][scenario]["controllers"]


def payload_time(scenario):
    payload = config["scenarios"][scenario]["payload"]
    return None if payload is None else payload["time"]


def series_of(scenario):
    return {c: f"results/sim/{scenario}/{c}.csv.gz" for c in scenario_controllers(scenario)}


def metrics_of(scenario):
    return {c: f"results/metrics/{scenario}/{c}.csv" for c in scenario_controllers(scenario)}


def claim_scenarios():
    """Scenarios whose runs the audit tests the paper's claims on (the audit's only list):
    those that reproduce the paper's experiment (`compare_with_paper: true`)."""
    return [s for s in SCENARIOS if config["scenarios"][s].get("compare_with_paper", False)]


def claim_runs():
    """(scenario, controller) of every run the claims are tested on, in config order."""
    return [(s, c) for s in claim_scenarios() for c in scenario_controllers(s)]


def figure_files(scenario):
    return [f"paper_figures/{scenario}/{stem}.{ext}"
            for stem in figure_stems(scenario_controllers(scenario)) for ext in ("pdf", "png")]


def all_outputs():
    outputs = [f"results/audit/paper_audit{s}" for s in (".json", ".md", "_claims.json")]
    for s in SCENARIOS:
        outputs += list(metrics_of(s).values())
        outputs += [f"results/tables/table2_{s}.{ext}" for ext in ("csv", "md", "tex")]
        outputs += figure_files(s)
    return outputs
