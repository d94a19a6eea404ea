"""Docs that do not drift: every repository path a doc cites exists, and the README's
test count and times are those of the measured run in docs/test_timing.json, whose
count is that of the default selection now.

Cited paths: in README.md, config/README.md and docs/*.md, a backticked path under one
of :data:`TRACKED` (relative to the repository) or the target of a Markdown link
(relative to the doc). A pattern (``{scenario}``, ``*``, ``<name>``, ``…``) must match
at least one file. What a run generates (:data:`GENERATED`) is not in a clone and is
left to docs/data-contracts.md.
"""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import pytest

from dascs_repro.config.schema_check import schema
from workflow_helpers import ROOT

DOCS = sorted([ROOT / "README.md", ROOT / "config" / "README.md",
               *(ROOT / "docs").glob("*.md")])
#: Top folders of the repository whose files a doc may cite in code (backticks or a
#: code block).
TRACKED = ("src", "tests", "docs", "config", "workflow", "benchmarks", "examples", "tools",
           "profiles", ".ci", ".github")
#: What a run or a tool generates (docs/data-contracts.md; mutmut's mutants/, the
#: benchmarks' records).
GENERATED = ("results/", "paper_figures/", "logs/", ".snakemake/", "mutants/", "report.html",
             "benchmarks/out/")
#: A fenced code block, and a code span (inside one paragraph): every path in them is
#: checked (a command's arguments too).
FENCE = re.compile(r"^```.*?^```", re.MULTILINE | re.DOTALL)
CODE_SPAN = re.compile(r"`((?:[^`\n]|\n(?!\s*\n))+)`")
#: A path under :data:`TRACKED` (a pattern's placeholders included).
TRACKED_PATH = re.compile(r"(?<![\w/.-])((?:%s)/[\w./{},*<>…-]*)"
                          % "|".join(re.escape(t) for t in TRACKED))
LINKED = re.compile(r"\]\(([^)\s]+)\)")
#: A command's output argument: the file it writes need not exist before it runs, nor
#: where a later command of the same block reads it.
OUTPUT_ARGUMENT = re.compile(r"--out[ =](\S+)")
#: Placeholders of a cited pattern: ``{scenario}``, ``{csv,md,tex}``, ``<name>``, ``…``.
PLACEHOLDER = re.compile(r"\{[^}]*\}|<[^>]*>|…")
#: The tool that measures `make test` and `make test-acceptance`, records them in
#: docs/test_timing.json and quotes them in the README.
_spec = importlib.util.spec_from_file_location("time_tests", ROOT / "tools" / "time_tests.py")
time_tests = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(time_tests)

def cited_paths(text: str, folder: Path) -> list[str]:
    """Paths the Markdown ``text`` of a doc in ``folder`` cites, relative to the
    repository root."""
    code = [*FENCE.findall(text), *CODE_SPAN.findall(FENCE.sub("", text))]
    paths = [p.rstrip(".,") for block in code for p in TRACKED_PATH.findall(block)
             if p not in OUTPUT_ARGUMENT.findall(block)]
    for target in LINKED.findall(text):
        target = target.split("#")[0]
        if target and "://" not in target and not target.startswith("mailto:"):
            resolved = (folder / target).resolve()
            if resolved.is_relative_to(ROOT):
                paths.append(resolved.relative_to(ROOT).as_posix())
    return [p for p in paths if not p.startswith(GENERATED)]


def exists(path: str) -> bool:
    pattern = PLACEHOLDER.sub("*", path).rstrip("/")
    if "*" in pattern:
        return any(ROOT.glob(pattern))
    return (ROOT / pattern).exists()


@pytest.mark.parametrize("doc", DOCS, ids=lambda d: d.relative_to(ROOT).as_posix())
def test_every_path_a_doc_cites_exists(doc):
    cited = dict.fromkeys(cited_paths(doc.read_text(encoding="utf-8"), doc.parent))
    assert [p for p in cited if not exists(p)] == []


def test_a_stale_path_is_found():
    """The check above can fail: a test file that moved and a link to a missing doc, a
    missing input of a command; a generated file and a command's output are not checked."""
    text = ("see `tests/test_config.py` and [this](missing.md), not `results/x.csv`;\n"
            "```\ndascs-repro calibrate --record docs/gone.json --out docs/new.json\n"
            "dascs-repro calibration-spread --records docs/new.json --out results/s.json\n"
            "```\n")
    assert [p for p in cited_paths(text, ROOT / "docs") if not exists(p)] == [
        "docs/gone.json", "tests/test_config.py", "docs/missing.md"]


def test_config_readme_names_every_section_of_the_config():
    """config/README.md's table has a row for every top-level key of config/schema.yaml."""
    rows = re.findall(r"^\| (`.+?`) \|", (ROOT / "config" / "README.md").read_text(encoding="utf-8"),
                      re.MULTILINE)
    named = {key for row in rows for key in re.findall(r"`(\w+)`", row)}
    assert set(schema()["properties"]) - named == set()

def test_the_readme_quotes_the_measured_test_runs():
    found = time_tests.QUOTE.search((ROOT / "README.md").read_text(encoding="utf-8"))
    assert found, "README.md: no `make test` took **… min** (… tests; … skip …) sentence"
    assert found.groups()[1::2] == time_tests.quoted(json.loads(time_tests.RECORD.read_text()))


def default_selection(request) -> tuple[int, int]:
    """How many tests `make test` runs and how many acceptance tests it leaves out: this
    session's own counts if it is that selection or every test (`make test ACCEPTANCE=1`,
    CI's), else those of two collections (which run no test)."""
    config = request.config
    whole = (config.args_source is pytest.Config.ArgsSource.TESTPATHS
             and not config.option.keyword and not config.option.deselect)
    if whole and config.option.markexpr == "not acceptance":
        reporter = config.pluginmanager.get_plugin("terminalreporter")
        return len(request.session.items), len(reporter.stats.get("deselected", []))
    if whole and config.option.markexpr == "":
        acceptance = sum(1 for item in request.session.items
                         if item.get_closest_marker("acceptance"))
        return len(request.session.items) - acceptance, acceptance
    return time_tests.collected("not acceptance"), time_tests.collected("acceptance")


def test_the_measured_runs_counted_the_tests_of_today(request):
    """The record's counts are those of `make test`'s selection and of the acceptance
    tests it deselects, today: a test added or removed since the measurement fails
    here until `tools/time_tests.py` is run again."""
    record = json.loads(time_tests.RECORD.read_text())
    assert (record["make test"]["tests"], record["make test-acceptance"]["tests"]) == \
        default_selection(request)
