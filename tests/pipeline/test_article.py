"""The article end to end (acceptance: needs the optional extra `article`, typst and
pypdf, which `make test-acceptance` installs): the PDF's text, read back by pypdf,
holds the numbers of the files it was built from.

Two builds. The rule itself, `snakemake article/article.pdf`, on a copy of the
session's reference run (the short config: its `paper` scenario is cut to 1 s and not
compared with the paper, so the audit tests no claim on it; the rule runs the audit and
the article): Table 2's cells, the audit's counts and that no verdict is claimed. And
the article of the stored baselines (the metrics of the full `paper` run, whose Table 2
and audit `dascs-repro docs sync --from-baselines` writes without a run; no figures):
Table 2's paper, ours and ratio cells, the ratios of the claims' verdicts, the audit's
counts, and the title's [Re]/[¬Re], which the committed metadata.yaml must carry."""
from __future__ import annotations

import contextlib
import json
import re
import shutil
from collections import Counter

import pandas as pd
import pytest
import yaml

from conftest import ROOT
from dascs_repro.audit.records import format_value
from dascs_repro.pipeline.article_data import HEADLINE, number, title_prefix
from workflow_helpers import copy_run, snakemake

pytestmark = [pytest.mark.acceptance, pytest.mark.workflow]
CALIBRATIONS = {"tables": ROOT / "docs" / "calibration_record.json",
                "drives": ROOT / "docs" / "calibration_drives_record.json",
                "drives_seed2026": ROOT / "docs" / "calibration_seeds" / "drives_seed2026.json",
                "drives_seed2": ROOT / "docs" / "calibration_seeds" / "drives_seed2.json",
                "drives_seed3": ROOT / "docs" / "calibration_seeds" / "drives_seed3.json"}


def pdf_text(path) -> str:
    """The PDF's text, whitespace runs as one space, and its lines; Typst's typographic
    apostrophes read as the plain one."""
    from pypdf import PdfReader   # the optional extra `article`

    text = "\n".join(page.extract_text() for page in PdfReader(path).pages).replace("’", "'")
    return " ".join(text.split()), text.splitlines()


def table2_lines(lines: list[str]) -> dict[str, list[str]]:
    """Table 2's rows as the PDF's text has them: quantity -> the cells after the unit."""
    return {line.split(" ")[0]: line.split(" ")[2:] for line in lines
            if re.match(r"^(X|Y|Z|qe\d|eps\d) (mm|1e-3) ", line)}


def audit_sentence(folder) -> str:
    findings = json.loads((folder / "paper_audit.json").read_text(encoding="utf-8"))
    claims = json.loads((folder / "paper_audit_claims.json").read_text(encoding="utf-8"))
    major = sum(f["severity"] == "major" for f in findings)
    return (f"The audit finds {len(findings)} inconsistencies of the paper, {major} major "
            f"and {len(findings) - major} minor, and {len(claims['passed_checks'])} checks")


# --- the rule on a completed run ------------------------------------------------------

@pytest.fixture(scope="module")
def run_article(reference_run, tmp_path_factory):
    """The reference run's copy with the rule's article built: (repo, text, lines)."""
    repo = copy_run(reference_run, tmp_path_factory.mktemp("article") / "repo")
    snakemake(repo, "--cores", "2", "article/article.pdf")
    return repo, *pdf_text(repo / "article" / "article.pdf")


def test_the_rule_s_table2_cells_are_the_run_s(run_article):
    repo, _, lines = run_article
    table = pd.read_csv(repo / "results" / "tables" / f"table2_{HEADLINE}.csv")
    rows = table2_lines(lines)
    assert set(rows) == set(table["quantity"])
    for _, row in table.iterrows():
        ours = [number(row[f"{c}_{s}_ours"]) for s in ("max", "mean") for c in ("SMRAC", "DASCS")]
        # not compared with the paper: each cell is "– ours –"
        assert rows[row["quantity"]] == [x for v in ours for x in ("–", v, "–")], row["quantity"]


def test_the_rule_s_audit_counts_and_no_verdict(run_article):
    repo, text, _ = run_article
    assert audit_sentence(repo / "results" / "audit") in text
    assert "is not the paper's experiment" in text
    assert "No claim was tested in this run" in text
    assert "Title's verdict none: no claim of the paper could be tested" in text
    head = text.split(" Rule of the title.")[0]
    assert "[Re]" not in head and "[¬Re]" not in head
    assert (repo / "results" / "article" / "article_data.json").is_file()


# --- the stored baselines (the full paper run) ----------------------------------------

@pytest.fixture(scope="module")
def baseline_article(tmp_path_factory):
    """The article of the baselines' Table 2 and audit: (folder, text, lines, claims)."""
    from dascs_repro.pipeline.article_pdf import build_article
    from dascs_repro.pipeline.quotes import baseline_contents

    folder = tmp_path_factory.mktemp("baseline_article")
    baseline_contents(ROOT, folder)
    (folder / "article").mkdir()
    shutil.copy2(ROOT / "article" / "article.typ", folder / "article" / "article.typ")
    # the records by their repository paths, as the rule passes them (from the checkout's
    # root): the article prints them so, whatever the checkout's own path
    with contextlib.chdir(ROOT):
        build_article(folder / "article.pdf", folder / "article_data.json",
                      folder / "article" / "article.typ", root=folder, scenario=HEADLINE,
                      table2=folder / f"table2_{HEADLINE}.csv",
                      claims_json=folder / "paper_audit_claims.json",
                      audit_json=folder / "paper_audit.json", figures=[],
                      metadata_yaml=ROOT / "metadata.yaml",
                      calibrations={name: path.relative_to(ROOT)
                                    for name, path in CALIBRATIONS.items()},
                      compared_with_paper=True)
    claims = json.loads((folder / "paper_audit_claims.json").read_text(encoding="utf-8"))
    return folder, *pdf_text(folder / "article.pdf"), claims


def test_table2_paper_ours_and_ratio_cells_are_the_baselines(baseline_article):
    folder, _, lines, _ = baseline_article
    table = pd.read_csv(folder / f"table2_{HEADLINE}.csv", dtype=str, keep_default_na=False)
    rows = table2_lines(lines)
    assert set(rows) == set(table["quantity"])
    for _, row in table.iterrows():
        cells = [[row[f"{c}_{s}_paper"], number(row[f"{c}_{s}_ours"]),
                  number(row[f"{c}_{s}_ratio"])]
                 for s in ("max", "mean") for c in ("SMRAC", "DASCS")]
        assert rows[row["quantity"]] == sum(cells, []), row["quantity"]


def test_the_verdicts_ratios_and_the_audit_counts_are_the_baselines(baseline_article):
    folder, text, _, claims = baseline_article
    ratios = [f"{r['quantity']} {format_value(r['ours']['ratio'])}"
              for c in claims["claims"] for v in c["verdicts"] for r in v["rows"]
              if "ratio" in r.get("ours", {})]
    assert ratios, "no claim of the baselines reads a ratio"
    assert [r for r in ratios if r not in text] == []
    assert audit_sentence(folder) in text
    for record in CALIBRATIONS.values():
        residual = json.loads(record.read_text(encoding="utf-8"))["best_residual"]
        assert f"{record.relative_to(ROOT).as_posix()} {number(residual)} " in text


def test_the_figures_sentences_carry_the_audit_s_verdicts_and_ratios(baseline_article):
    """Each of Figures 8-14 beside the paper's sentences about it (here without our
    images): every stated behaviour's verdict and each ratio it read on our metrics, and
    the finding that Figure 8's description names the actuator lengths."""
    _, text, _, claims = baseline_article
    figures = claims["figure_descriptions"]
    assert [f["number"] for f in figures] == [8, 9, 10, 11, 12, 13, 14]
    for figure in figures:
        assert f"The paper's Figure {figure['number']}: " in text
    ratios = [r for f in figures for s in f["statements"] if s["behaviour"]
              and "Ratios: " in s["behaviour"]["detail"]
              for r in s["behaviour"]["detail"].split("Ratios: ")[1].rstrip(".").split("; ")]
    assert ratios, "no figure description read a ratio"
    assert [r for r in ratios if r not in text] == []
    verdicts = Counter(s["behaviour"]["verdict"] for f in figures for s in f["statements"]
                       if s["behaviour"])
    shown = Counter(re.findall(r"In our run: (holds here|does not reproduce here|cannot be "
                               r"tested)", text))
    assert shown == verdicts
    assert "(finding FIG8-named-quantity)" in text


def test_the_committed_title_follows_the_rule_on_the_baselines(baseline_article):
    """metadata.yaml (so .zenodo.json and CITATION.cff, tests/test_metadata.py) says [Re]
    or [¬Re] as the article's rule decides on the claims of the stored baselines, and the
    baselines' article carries that title."""
    _, text, _, claims = baseline_article
    title = yaml.safe_load((ROOT / "metadata.yaml").read_text(encoding="utf-8"))["title"]
    assert title.split(" ")[0] == title_prefix(claims["claims"], HEADLINE)
    assert f"REPRODUCIBILITY {title} " in text
