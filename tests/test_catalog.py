"""The Snakemake workflow catalog's file (.snakemake-workflow-catalog.yml): the keys the
catalog reads, and the claims it makes about the workflow hold."""

from __future__ import annotations

import re

import yaml

from conftest import ROOT

CATALOG = ROOT / ".snakemake-workflow-catalog.yml"


def test_the_catalog_file_has_the_usage_the_catalog_reads():
    usage = yaml.safe_load(CATALOG.read_text(encoding="utf-8"))["usage"]
    assert set(usage) == {"mandatory-flags", "software-stack-deployment"}
    assert set(usage["mandatory-flags"]) == {"desc", "flags"}
    stack = usage["software-stack-deployment"]
    assert stack == {"conda": True, "apptainer": False, "apptainer+conda": False,
                     "report": True}


def test_its_claims_hold_conda_and_a_report():
    """conda: the environment every rule names exists (tests/pipeline/test_workflow_lint.py:
    `snakemake --lint` fails on a rule without one); report: the Snakefile names a report
    page and the rules mark files for it; the catalog's config page exists."""
    assert (ROOT / "workflow" / "envs" / "dascs_repro.yaml").is_file()
    rules = [p.read_text(encoding="utf-8") for p in (ROOT / "workflow" / "rules").glob("*.smk")]
    assert all("../envs/dascs_repro.yaml" in text for text in rules if "script:" in text)
    assert re.search(r'^report: "workflow/report/workflow.rst"', (ROOT / "Snakefile").read_text(),
                     re.M)
    assert any("report(" in text for text in rules)
    assert (ROOT / "config" / "README.md").is_file()
