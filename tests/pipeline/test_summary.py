"""The generated summaries (dascs_repro.pipeline.front_page and studies_overview) as
the README and docs/ quote them.

The README quotes results/summary.md: its quote must be what the pipeline writes from the
stored baselines' metrics (tests/baselines, which CI compares every fresh run with), so a
number on the front page cannot go stale. docs/studies.md quotes results/studies/summary.md,
which names the study plans it was made from: they must be the config's. Every verdict
prose cites must be the audit's. The quoting itself: tests/pipeline/test_quotes.py.
"""

from __future__ import annotations

import json
import math
import re

import pandas as pd
import pytest

from conftest import ROOT
from dascs_repro.pipeline.front_page import SUMMARY, rows_brief
from dascs_repro.pipeline.quotes import baseline_contents, cited_verdicts, quoted_blocks
from dascs_repro.pipeline.studies_overview import STUDIES_SUMMARY, build_studies_summary
from dascs_repro.studies.plan import plan_studies, studies_fingerprint
from dascs_repro.text import value_range

#: Files that may quote a generated summary or cite a verdict.
PAGES = sorted([ROOT / "README.md", ROOT / "config" / "README.md", *(ROOT / "docs").glob("*.md")])


@pytest.fixture(scope="module")
def baseline_dir(tmp_path_factory):
    """summary.md, the Table 2 CSVs and the audit files, written from the baselines as
    `dascs-repro docs sync --from-baselines` writes them."""
    workdir = tmp_path_factory.mktemp("summary")
    assert baseline_contents(ROOT, workdir) == {
        SUMMARY: (workdir / "summary.md").read_text(encoding="utf-8")}
    return workdir


@pytest.fixture(scope="module")
def baseline_summary(baseline_dir):
    return (baseline_dir / "summary.md").read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def baseline_claims(baseline_dir):
    return json.loads((baseline_dir / "paper_audit_claims.json").read_text(encoding="utf-8"))


def test_readme_quotes_the_summary_of_the_baselines(baseline_summary):
    """The README's table is what `make reproduce` writes when its metrics are the
    baselines'. After a change of numbers: `make baselines-update`, then `make docs`
    (or `dascs-repro docs sync --from-baselines`)."""
    quoted = quoted_blocks((ROOT / "README.md").read_text(encoding="utf-8"))
    assert SUMMARY in quoted, "README.md does not quote results/summary.md"
    assert quoted[SUMMARY] == baseline_summary, (
        "README.md's numbers are not those of the baselines: run `make docs` after "
        "`make reproduce` (or `dascs-repro docs sync --from-baselines`) and review the prose")


def test_the_summary_states_table2_and_the_audit(baseline_summary, config):
    """Spot checks against the inputs: the ATE ratio range of `paper` is the range of
    SMRAC/DASCS of the baselines' leg means, and the audit's counts are stated."""
    legs = [f"qe{i}" for i in range(1, 7)]
    means = {c: pd.read_csv(ROOT / "tests" / "baselines" / "paper" / f"{c}.csv")
             .set_index("quantity").loc[legs, "mean_abs"] for c in ("SMRAC", "DASCS")}
    ratio = means["SMRAC"] / means["DASCS"]
    row = next(line for line in baseline_summary.splitlines() if line.startswith("| ATE ratio"))
    assert row.split(" | ")[2] == value_range(ratio)
    assert "| R: RMS of log(ours / paper)" in baseline_summary
    assert re.search(r"The audit finds \d+ inconsistencies of the paper, \d+ major and \d+ minor",
                     baseline_summary)
    for scenario in config["scenarios"]:
        if config["scenarios"][scenario].get("compare_with_paper"):
            assert f"`{scenario}`" in baseline_summary.splitlines()[2]


def test_cited_verdicts_are_the_audits(baseline_claims):
    """Prose cites a verdict as (`claim`, `scenario`[, rule]: verdict); each must be the
    verdict the audit gives on the baselines."""
    verdicts = {(c["id"], v["scenario"], v["settling_rule"]): v["verdict"]
                for c in baseline_claims["claims"] for v in c["verdicts"]}
    cited = [(page, c) for page in PAGES for c in cited_verdicts(page.read_text(encoding="utf-8"))]
    assert cited, "no page cites a verdict"
    for page, c in cited:
        key = (c["claim"], c["scenario"], c["rule"])
        assert key in verdicts, f"{page.name}: {key} is not a verdict of the audit"
        assert verdicts[key] == c["verdict"], (
            f"{page.name} says {key}: {c['verdict']!r}; the audit: {verdicts[key]!r}")


def test_the_studies_quote_was_made_from_the_config_s_plans(config):
    """docs/studies.md quotes results/studies/summary.md, which names the study plans it
    was made from: after a change of gains or studies, `make studies` and `make docs`."""
    text = (ROOT / "docs" / "studies.md").read_text(encoding="utf-8")
    quoted = quoted_blocks(text)
    assert STUDIES_SUMMARY in quoted
    found = re.search(r"study plans (sha256:[0-9a-f]{12})", quoted[STUDIES_SUMMARY])
    plans = plan_studies(config)
    expected = studies_fingerprint({s: list(p.run_configs.values()) for s, p in plans.items()})
    assert found and found.group(1) == expected, (
        f"docs/studies.md quotes studies of plans {found and found.group(1)}; the config's are "
        f"{expected}: run `make studies`, then `make docs`, and review its prose")
    for study in plans:
        assert f"| `{study}`:" in quoted[STUDIES_SUMMARY], study


def test_studies_summary_from_points():
    points = pd.DataFrame({
        "point": ["s-000", "s-000", "s-001", "s-001"], "param:x": [1, 1, 2, 2],
        "controller": ["SMRAC", "DASCS"] * 2, "status": ["ok", "ok", "ok", "failed"],
        "ate_mm": [0.2, 0.1, 0.3, math.nan], "mte_mm": [0.5, 0.6, 0.4, math.nan]})
    claims = pd.DataFrame({"claim": ["mean-errors-lower", "dascs-legs-settle"],
                           "settling_rule": [math.nan, "relative"], "share_holds": [1.0, math.nan]})
    text = build_studies_summary({"s": points}, {"s": claims}, {"s": "a test"}, "sha256:0")
    assert "| `s`: a test | `x` | 2 | at 1 of 1 | 2.00 | 0.833 | DASCS 1 |" in text
    assert "| `mean-errors-lower` | – | 100% |" in text
    assert "| `dascs-legs-settle` | relative | – |" in text


def test_a_verdict_says_what_its_rows_show_and_what_they_need():
    ratio = {"rows": [{"ours": {"ratio": 1.26}}, {"ours": {"ratio": 1.87}}],
             "criterion": "ratio 3.498–3.978"}
    assert rows_brief(ratio) == "ratio 1.26–1.87; needs ratio 3.498–3.978"
    assert rows_brief({**ratio, "criterion": ""}) == "ratio 1.26–1.87"
    # rows that simply hold show nothing, their criterion neither
    holding = {"rows": [{"quantity": "qe1", "ok": True, "ours": {}}], "criterion": "x"}
    assert rows_brief(holding) == ""
