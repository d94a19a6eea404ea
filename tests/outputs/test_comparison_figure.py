"""The fair comparison's fronts figure (dascs_repro.outputs.comparison_figure) on a small
synthetic table: what its markers mean, a front of one point, its labelled ATE ticks."""

from __future__ import annotations

import pandas as pd
import pytest

from dascs_repro.outputs import comparison_figure

pytestmark = pytest.mark.filterwarnings("error")


def table() -> pd.DataFrame:
    """SMRAC: a front of two candidates and one beaten; DASCS: a front of one point and
    one beaten (delay margins in s, ATE in mm from 0.021 to 0.9)."""
    rows = [("SMRAC", 0, 0.002, 0.05, True), ("SMRAC", 1, 0.004, 0.3, True),
            ("SMRAC", 2, 0.003, 0.9, False), ("DASCS", 0, 0.0035, 0.021, True),
            ("DASCS", 1, 0.0025, 0.06, False)]
    return pd.DataFrame([{"controller": c, "candidate": k, "robust": True,
                          "delay_margin_s": d, "ate_mm": a, "on_front": f, "gain_margin": 2.0}
                         for c, k, d, a, f in rows])


@pytest.fixture(scope="module")
def figure():
    fig = comparison_figure.fronts_figure(table())
    fig.canvas.draw()
    return fig


def test_the_legend_says_what_filled_and_hollow_markers_are(figure):
    texts = [t.get_text() for t in figure.legends[0].get_texts()]
    assert comparison_figure._FRONT_TEXT in texts and comparison_figure._BEATEN_TEXT in texts
    handles = dict(zip(texts, figure.legends[0].legend_handles))
    assert handles[comparison_figure._FRONT_TEXT].get_markerfacecolor() == "black"
    assert handles[comparison_figure._BEATEN_TEXT].get_markerfacecolor() == "none"


def test_a_front_of_one_point_is_named_and_drawn(figure):
    texts = [t.get_text() for t in figure.legends[0].get_texts()]
    assert "DASCS, front of one point" in texts and "SMRAC" in texts
    ax = figure.axes[0]
    (dascs_front,) = [ln for ln in ax.get_lines() if ln.get_label() == "DASCS, front of one point"]
    assert list(dascs_front.get_xdata()) == [3.5] and list(dascs_front.get_ydata()) == [0.021]


def test_the_ate_axis_labels_1_2_and_5_of_each_decade(figure):
    """The least ATE, 0.021 mm, lies above a labelled tick (0.02), not below the lowest
    label as with 0.1 and 1 only."""
    ax = figure.axes[0]
    low, high = ax.get_ylim()
    labelled = [t.get_position()[1] for t in ax.get_yticklabels() if t.get_text()
                and low <= t.get_position()[1] <= high]
    assert labelled[:3] == pytest.approx([0.02, 0.05, 0.1])
    assert min(labelled) <= 0.021
