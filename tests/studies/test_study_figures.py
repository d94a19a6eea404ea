"""How a study's metric panels (dascs_repro.studies.figures) draw categories and label
their log axes, on the config's `initial_condition` (desired, rest) and `actuator_lag`
studies with made-up numbers."""

from __future__ import annotations

import pandas as pd
import pytest

from dascs_repro.outputs import plotstyle
from dascs_repro.studies.figures import METRICS, _bracketing_ticks, make_study_figures
from dascs_repro.studies.plan import plan_study
from dascs_repro.studies.summary import param_column

pytestmark = pytest.mark.filterwarnings("error")

#: (ATE mm, ASE 1e-3) per point of a two-point study: the PID's ASE twenty times the
#: adaptive controllers', DASCS's first ASE just below 0.01, the case of issue 39.
NUMBERS = {"SMRAC": [(0.0477, 0.0121), (0.0512, 0.0135)],
           "DASCS": [(0.0313, 0.0094), (0.0341, 0.0113)],
           "PID": [(0.49, 0.181), (0.52, 0.19)]}


def points(plan, numbers) -> pd.DataFrame:
    rows = []
    for i, values in enumerate(plan.values):
        for c in plan.controllers:
            ate, ase = numbers[c][i % len(numbers[c])]
            rows.append({"point": plan.point_name(i),
                         **{param_column(k): values.get(k) for k in plan.keys},
                         "controller": c, "status": "ok", "failure": "", "series": "",
                         "ate_mm": ate * (1 + 0.1 * i), "mte_mm": 12 * ate, "ase": ase,
                         "mse": 9 * ase, "settled": True, "settled_abs": False})
    return pd.DataFrame(rows)


def panels(config, monkeypatch, tmp_path, study):
    plan, spec = plan_study(config, study), config["studies"][study]
    built = {}
    monkeypatch.setattr(plotstyle, "save", lambda fig, stem: built.setdefault("fig", fig) and [])
    make_study_figures(plan, spec, points(plan, NUMBERS), tmp_path)
    fig = built["fig"]
    fig.canvas.draw()
    return [ax for ax in fig.axes if ax.get_ylabel()], points(plan, NUMBERS)


def data_lines(ax):
    return [ln for ln in ax.get_lines() if ln.get_label() in ("SMRAC", "DASCS")]


def test_a_study_of_categories_is_not_joined_by_lines(config, monkeypatch, tmp_path):
    ax = panels(config, monkeypatch, tmp_path, "initial_condition")[0][2]   # a lower one
    assert [t.get_text() for t in ax.get_xticklabels()] == ["desired", "rest"]
    assert {ln.get_linestyle() for ln in data_lines(ax)} == {"None"}
    numeric = panels(config, monkeypatch, tmp_path, "actuator_lag")[0][0]
    assert {ln.get_linestyle() for ln in data_lines(numeric)} == {"-"}


@pytest.mark.parametrize("study", ["initial_condition", "actuator_lag"])
def test_every_point_of_a_log_panel_lies_between_two_labelled_ticks(config, monkeypatch,
                                                                     tmp_path, study):
    found, table = panels(config, monkeypatch, tmp_path, study)
    for ax, metric in zip(found, METRICS):
        assert ax.get_yscale() == "log"
        low, high = ax.get_ylim()
        labelled = [t.get_position()[1] for t in ax.get_yticklabels()
                    if t.get_text() and low <= t.get_position()[1] <= high]
        assert min(labelled) <= table[metric].min() and max(labelled) >= table[metric].max()
        assert len(labelled) >= 3, (metric, labelled)


def test_bracketing_ticks_take_the_sparsest_set_with_three():
    assert _bracketing_ticks(0.0094, 0.19) == [0.005, 0.01, 0.02, 0.05, 0.1, 0.2]
    assert _bracketing_ticks(0.031, 0.052) == [0.02, 0.05, 0.1]
    # too narrow for the sparser sets: the densest, 0.1 apart in the mantissa
    assert _bracketing_ticks(0.031, 0.034) == [0.031, 0.032, 0.033, 0.034]
    assert _bracketing_ticks(1.0, 1.0) == [0.5, 1.0, 2.0]      # one value: its neighbours
