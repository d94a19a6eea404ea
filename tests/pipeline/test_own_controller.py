"""A controller of one's own through Snakemake (docs/controllers.md): the example class
of examples/sliding_mode.py, registered in config/config.yaml, runs in a new scenario and
a study merged in with ``--configfile`` (as examples/sliding_mode.yaml does), gets its
Table 2 column and the context figure, records its module's hash; an edit of its file
reruns its jobs and no other (none of a scenario that does not run it)."""

import copy
import hashlib
import json

import pandas as pd
import pytest
import yaml

from workflow_helpers import parse_jobs, snakemake

pytestmark = [pytest.mark.workflow, pytest.mark.slow, pytest.mark.acceptance]

OWN = "SlidingMode"
#: The merged-in file: a short scenario (the short `paper`: 1 s, payload at 0.5 s) that
#: runs SMRAC beside the controller, and a two-point study of its boundary layer.
SCENARIO, STUDY = "own", "own_layer"


def own_config(config: dict) -> dict:
    scenario = copy.deepcopy(config["scenarios"]["paper"]) | {"controllers": ["SMRAC", OWN]}
    study = {"description": "the example's boundary layer", "base": SCENARIO,
             "controllers": [OWN], "values": {f"controllers.{OWN}.boundary_layer": [0.1, 0.2]}}
    return {"scenarios": {SCENARIO: scenario}, "studies": {STUDY: study}}


TARGETS = (f"results/tables/table2_{SCENARIO}.md", f"paper_figures/{SCENARIO}/context_baseline.png",
           f"results/studies/{STUDY}/points.csv")
#: A scenario of the config that does not run the controller.
OTHER = "results/tables/table2_paper.md"


def test_a_controller_from_a_file_outside_the_package_runs_and_reruns_alone(
        reference_run, completed_copy):
    """On a copy of the reference run (whose `paper` is the config's scenario that does
    not run the controller)."""
    repo = completed_copy
    (repo / "own.yaml").write_text(yaml.safe_dump(own_config(reference_run.config),
                                                  sort_keys=False))
    args = (*TARGETS, "--configfile", "own.yaml")  # --configfile takes every word after it
    snakemake(repo, "--cores", "2", OTHER, *args)

    table = pd.read_csv(repo / f"results/tables/table2_{SCENARIO}.csv")
    assert {f"{OWN}_max_ours", f"{OWN}_mean_ours", f"{OWN}_mean_ratio_to_SMRAC"} <= set(table)
    assert table[f"{OWN}_mean_ours"].between(0, 5).all()        # mm: it tracks
    md = (repo / f"results/tables/table2_{SCENARIO}.md").read_text()
    assert f"{OWN}: not part of the paper (a baseline for context)." in md
    figures = {p.name for p in (repo / "paper_figures" / SCENARIO).iterdir()}
    assert "context_baseline.png" in figures and "fig10_sync_errors_SMRAC.png" in figures
    assert not any("DASCS" in name for name in figures)

    source = repo / "examples" / "sliding_mode.py"
    meta = json.loads((repo / f"results/sim/{SCENARIO}/{OWN}.json").read_text())
    assert meta["run_config"]["controller_source"] == {
        "module": "examples.sliding_mode", "file": "examples/sliding_mode.py",
        "sha256": hashlib.sha256(source.read_bytes()).hexdigest()}
    assert meta["gains"]["names"] == ["stiffness", "damping"]
    points = pd.read_csv(repo / f"results/studies/{STUDY}/points.csv")
    assert points["controller"].tolist() == [OWN, OWN] and (points["status"] == "ok").all()
    assert points[f"param:controllers.{OWN}.boundary_layer"].tolist() == [0.1, 0.2]

    with open(source, "a") as fh:
        fh.write("# an edit of the controller's file\n")
    planned = {job.name for job in parse_jobs(snakemake(repo, "-n", *args).stdout).values()}
    assert planned == {f"simulate[scenario={SCENARIO}, controller={OWN}]",
                       f"metrics[scenario={SCENARIO}, controller={OWN}]",
                       f"table2[scenario={SCENARIO}]", f"figures_{SCENARIO}",
                       f"study_{STUDY}_batch0", f"study_{STUDY}_summary"}
    # the config alone (nothing of it runs the controller): nothing to do
    assert parse_jobs(snakemake(repo, "-n", OTHER).stdout) == {}
