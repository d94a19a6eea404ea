"""docs/data-contracts.md against the code that defines each contract: the time-series
and metrics columns it lists are the columns the pipeline writes."""
import re

from dascs_repro.analysis.effort_metrics import EFFORT_COLUMNS, EFFORT_QUANTITIES
from dascs_repro.analysis.metrics import METRIC_COLUMNS, QUANTITIES
from dascs_repro.run.series import TIME_SERIES_COLUMNS
from dascs_repro.studies.summary import POINT_COLUMNS
from workflow_helpers import ROOT

DOC = (ROOT / "docs" / "data-contracts.md").read_text()


def _section(title: str) -> str:
    return DOC.split(f"## {title}")[1].split("\n## ")[0]


def _expand(cell: str, stats=("max_abs", "mean_abs", "rms")) -> list[str]:
    """`qd1..qd6` -> qd1 ... qd6; `*_before` -> max_abs_before ...; words split on space
    and comma."""
    names = []
    for word in re.findall(r"`([^`]+)`", cell):
        for part in re.split(r"[ ,]+", word):
            ranged = re.fullmatch(r"([a-z_]+)1\.\.\1?6", part) or re.fullmatch(r"([a-z_]+)1\.\.[a-z_]+6", part)
            if ranged:
                names += [f"{ranged.group(1)}{i}" for i in range(1, 7)]
            elif part.startswith("*_"):
                names += [f"{s}{part[1:]}" for s in stats]
            elif part:
                names.append(part)
    return names


def _first_cells(section: str) -> list[str]:
    return [line.split("|")[1] for line in section.splitlines()
            if line.startswith("| `")]


def test_the_time_series_columns_are_the_documented_ones_in_order():
    documented = [n for cell in _first_cells(_section("Time series")) for n in _expand(cell)]
    assert documented == list(TIME_SERIES_COLUMNS)


def test_the_metrics_columns_and_quantities_are_the_documented_ones():
    section = _section("Metrics")
    documented = [n for cell in _first_cells(section) for n in _expand(cell)]
    assert documented == list(METRIC_COLUMNS)
    assert "`X Y Z qe1..qe6 eps1..eps6`" in section
    assert _expand("`X Y Z qe1..qe6 eps1..eps6`") == list(QUANTITIES)


def test_the_effort_columns_and_quantities_are_the_documented_ones():
    section = _section("Control effort")
    documented = [n for cell in _first_cells(section) for n in _expand(cell)]
    assert documented == list(EFFORT_COLUMNS)
    assert "`force_hf1..force_hf6 gain_k0 gain_k1`" in section
    assert _expand("`force_hf1..force_hf6 gain_k0 gain_k1`") == list(EFFORT_QUANTITIES)


def test_the_study_points_columns_are_named():
    section = _section("Studies")
    for column in POINT_COLUMNS:
        assert f"`{column}`" in section, column
