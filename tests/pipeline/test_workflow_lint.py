"""The workflow is lint-clean (`snakemake --lint`, as CI runs it), and its conda
environment (workflow/envs/) pins what requirements.lock pins."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from workflow_helpers import ROOT, base_config, make_repo, short_config, snakemake

ENV_DIR = ROOT / "workflow" / "envs"
LOCK = ROOT / "requirements.lock"
#: The environment's line that installs this repository's package (see its comments).
PACKAGE_LINE = "-e ../.."


def env_files() -> list[Path]:
    return sorted(ENV_DIR.glob("*.yaml"))


def pip_lines(env: Path) -> list[str]:
    dependencies = yaml.safe_load(env.read_text())["dependencies"]
    return next(d["pip"] for d in dependencies if isinstance(d, dict) and "pip" in d)


@pytest.mark.workflow
def test_snakemake_lint_is_clean(tmp_path):
    """Any lint (a rule without a conda environment, functions mixed with rules, ...)
    makes `snakemake --lint` exit 1 and fails this test with the lint's text."""
    repo = make_repo(tmp_path / "repo", base_config())
    result = snakemake(repo, "--lint", check=False)
    assert result.returncode == 0 and "Lints for" not in result.stdout, result.stdout


@pytest.mark.workflow
def test_lint_fails_on_a_rule_without_environment(tmp_path):
    """The check above can fail: a rule with a script and no conda environment is a lint
    (of the short config: the lint reads the rules, and that config parses faster)."""
    repo = make_repo(tmp_path / "repo", short_config())
    rules = repo / "workflow" / "rules" / "metrics.smk"
    conda = '    conda:\n        "../envs/dascs_repro.yaml"\n'
    rules.write_text(rules.read_text().replace(conda, ""))
    result = snakemake(repo, "--lint", check=False)
    assert result.returncode == 1
    assert re.search(r"Lints for rule metrics .*\n.*Specify a conda environment", result.stdout)


def test_environment_pins_the_lock():
    """Every pip line of the environment is a line of requirements.lock and the other way
    round, plus the package itself; Python is the version pyproject.toml requires."""
    assert env_files(), "no conda environment under workflow/envs/"
    lock = [line.strip() for line in LOCK.read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    pyproject = (ROOT / "pyproject.toml").read_text()
    requires = re.search(r'requires-python = ">=(\d+\.\d+),<', pyproject)
    for env in env_files():
        lines = pip_lines(env)
        assert lines[-1] == PACKAGE_LINE
        assert lines[:-1] == lock, f"{env.name}: pip pins differ from requirements.lock"
        conda = [d for d in yaml.safe_load(env.read_text())["dependencies"] if isinstance(d, str)]
        assert f"python={requires.group(1)}" in conda and "pip" in conda


def test_package_line_points_at_the_repository_root():
    """`-e ../..` is resolved from the environment file's folder: workflow/envs/ here,
    .snakemake/conda/ in a Snakemake run; both are two levels below the repository."""
    for folder in (ENV_DIR, ROOT / ".snakemake" / "conda"):
        assert (folder / PACKAGE_LINE.split()[1]).resolve() == ROOT
