"""Running on a cluster (issue #15) without one: every job declares the resources a
SLURM job needs, the profiles keep site settings out, the wall time of a job that
simulates grows with its solver steps, and the cluster tests (tests/cluster/, run by
`make cluster-test` against a real SLURM) are collected only there."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys

import pandas as pd
import pytest
import yaml

from dascs_repro.pipeline.resources import (JOB_STARTUP_S, MIN_RUNTIME_MIN, RUNTIME_MARGIN,
                                            SECONDS_PER_STEP, simulation_runtime)
from dascs_repro.search.comparison import COLUMNS
from workflow_helpers import ROOT, make_repo, parse_jobs, short_config, snakemake

#: The committed comparison run the pipeline renders (workflow/rules/common.smk).
COMPARISON_FRONT = "docs/comparison_front.csv"

PROFILES = ROOT / "profiles"
#: The resources every job that runs something must declare (docs/cluster.md).
DECLARED = ("runtime", "mem_mb", "cpus_per_task")
#: Target rules: they run nothing, and Snakemake never submits them.
TARGET_RULES = {"all", "studies", "metrics_all"}
#: Settings that belong to a user's own profile or the command line, never to the project's.
SITE_KEYS = re.compile(r"partition|account|qos|reservation|clusters?\b", re.IGNORECASE)


#: Targets with a job of every rule but the target rules: the default target, the studies,
#: the baseline check, the calibration, the front page's summary, the article and the
#: frequency check (the short config has no scenario of the paper's experiment, so `all`
#: alone has no summary job).
EVERY_RULE = ("all", "studies", "baselines_check", "calibration", "summary",
              "article/article.pdf", "results/frequency/frequency.json")


def _undeclared(repo, targets=EVERY_RULE) -> dict[str, set[str]]:
    """Job -> the resources of DECLARED it does not ask for, over every job of ``targets``
    (a dry run from scratch)."""
    jobs = parse_jobs(snakemake(repo, "-n", "--forceall", *targets).stdout).values()
    if targets == EVERY_RULE:
        rules = set(snakemake(repo, "--list-rules").stdout.split())
        assert rules - TARGET_RULES <= {job.name.split("[")[0] for job in jobs}
    return {job.name: missing for job in jobs if job.name not in TARGET_RULES
            and (missing := {r for r in DECLARED if r not in job.resources})}


def _every_rule_repo(dest):
    """A workflow copy where every rule has a job: a study, and the stored baselines
    that the baseline check reads."""
    config = short_config()
    config["studies"] = {"probe": {"description": "d", "base": "second",
                                   "values": {"duration": [0.25, 0.5]}}}
    repo = make_repo(dest, config)
    shutil.copytree(ROOT / "tests" / "baselines", repo / "tests" / "baselines")
    # a committed comparison run, which the rule comparison_fronts renders
    row = {"controller": "PID", "candidate": 0, "overrides": "{}", "robust": True,
           "ate_mm": 1.0, "mte_mm": 3.0, "delay_margin_s": 0.002, "gain_margin": 10.0,
           "on_front": True, "ate_after_mm": 1.2, "mte_after_mm": 3.0, "source": "config",
           "failure": ""}
    pd.DataFrame([row], columns=COLUMNS).to_csv(repo / COMPARISON_FRONT, index=False)
    return repo


@pytest.mark.workflow
def test_every_job_declares_runtime_memory_and_cores(tmp_path):
    repo = _every_rule_repo(tmp_path / "repo")
    assert _undeclared(repo) == {}


@pytest.mark.workflow
def test_a_rule_without_resources_is_found(tmp_path):
    """The check above can fail: the simulate rule with its resources removed."""
    repo = _every_rule_repo(tmp_path / "repo")
    rule = repo / "workflow" / "rules" / "simulate.smk"
    text, n = re.subn(r"    resources:\n(        .*\n)+", "", rule.read_text())
    assert n == 1
    rule.write_text(text)
    undeclared = _undeclared(repo, ("all",))  # the simulate jobs are among all's
    assert undeclared and all(job.startswith("simulate[") for job in undeclared)
    assert set().union(*undeclared.values()) == set(DECLARED)


def _profile(name: str) -> dict:
    return yaml.safe_load((PROFILES / name / "config.yaml").read_text())


def test_the_slurm_profile_uses_the_executor_and_keeps_site_settings_out():
    profile = _profile("slurm")
    assert profile["executor"] == "slurm"
    text = yaml.safe_dump(profile)
    assert not SITE_KEYS.search(text), f"site settings in profiles/slurm: {text}"
    # A workflow profile overrides a user profile key by key: default-resources (or
    # set-resources) here would discard the partition and account the user sets there.
    assert not {"default-resources", "set-resources"} & set(profile)


def test_the_default_profile_runs_locally():
    profile = _profile("default")
    assert "executor" not in profile and profile["cores"] >= 1
    assert not SITE_KEYS.search(yaml.safe_dump(profile))


def _run(duration: float, step: float) -> dict:
    return {"duration": duration, "solver": {"step": step}}


def test_a_short_job_asks_for_the_floor():
    assert simulation_runtime([]) == MIN_RUNTIME_MIN
    assert simulation_runtime([_run(10.0, 1e-3)] * 10) == MIN_RUNTIME_MIN


@pytest.mark.parametrize("runs", [[_run(1000.0, 1e-3)], [_run(250.0, 2.5e-4)] * 3,
                                  [_run(100.0, 1e-3)] * 40])
def test_a_long_job_asks_for_its_steps_with_margin(runs):
    steps = sum(r["duration"] / r["solver"]["step"] for r in runs)
    expected_s = RUNTIME_MARGIN * (JOB_STARTUP_S + steps * SECONDS_PER_STEP)
    minutes = simulation_runtime(runs)
    assert minutes > MIN_RUNTIME_MIN
    assert minutes * 60 >= expected_s > (minutes - 1) * 60   # rounded up to a minute


def _collected(env: dict, path: str) -> str:
    return subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q",
                           "-p", "no:cacheprovider", path], cwd=ROOT,
                          env=env, capture_output=True, text=True).stdout


def test_the_cluster_tests_are_collected_only_when_named():
    """`make test` (pytest on tests/) never collects them: they need the SLURM that
    run.sh starts. run.sh names their file, and then both are collected."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("DASCS_SLURM")}
    assert "no tests collected" in _collected(env, "tests/cluster")
    checks = "tests/cluster/slurm_checks.py"
    named = _collected(env | {"DASCS_SLURM_DIR": "/nonexistent", "DASCS_SLURM_PARTITION": "ci"},
                       checks)
    assert "3 tests collected" in named, named
    assert checks in (ROOT / "tests" / "cluster" / "run.sh").read_text()
