"""Figures 8-14 (dascs_repro.figures, dascs_repro.plotstyle) on short synthetic runs."""

from __future__ import annotations

import matplotlib.colors as mcolors
import numpy as np
import pytest

from dascs_repro import figures, plotstyle
from synthetic_series import make_series, uniform_time

PAYLOAD = 3.0
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
ALL_STEMS = ["fig08_sync_errors_both", "fig09_sync_errors_DASCS", "fig10_sync_errors_SMRAC",
             "fig11_tracking_errors_DASCS", "fig12_tracking_errors_SMRAC",
             "fig13_xy_tracking", "fig14_xyz_tracking"]


def run(gain: float):
    """500 samples (5 s at 10 ms): a decaying step at the payload plus a wobble."""
    t = uniform_time(5.0, 0.01)
    e = gain * (np.where(t >= PAYLOAD, 1e-3 * np.exp(-(t - PAYLOAD) / 0.3), 0.0)
                + 2e-4 * np.sin(7 * t))
    return make_series(t, {"qe1": e, "qe2": -0.8 * e, "qe3": 0.5 * e,
                           "X": e, "Y": -e, "Z": 0.3 * e})


@pytest.fixture(scope="module")
def series():
    return {"DASCS": run(1.0), "SMRAC": run(3.0)}


@pytest.fixture(scope="module")
def written(series, tmp_path_factory):
    out = tmp_path_factory.mktemp("figs")
    return out, figures.make_all_figures(series, out, PAYLOAD)


def names(paths):
    return [p.name for p in paths]


def test_every_file_written(written):
    out, paths = written
    assert names(paths) == [f"{s}.{ext}" for s in ALL_STEMS for ext in ("pdf", "png")]
    assert sorted(p.name for p in out.iterdir()) == sorted(names(paths))  # no temp files
    assert list(figures.FIGURE_STEMS) == ALL_STEMS
    for p in paths:
        head = p.read_bytes()[:8]
        assert p.stat().st_size > 1000
        assert head == PNG_MAGIC if p.suffix == ".png" else head.startswith(b"%PDF")


def test_repeat_gives_identical_bytes(series, written, tmp_path):
    out, paths = written
    again = figures.make_all_figures(series, tmp_path, PAYLOAD)
    assert names(again) == names(paths)
    for first, second in zip(paths, again):
        assert first.read_bytes() == second.read_bytes(), first.name


@pytest.mark.parametrize("present, expected", [
    (["SMRAC"], ["fig08_sync_errors_both", "fig10_sync_errors_SMRAC",
                 "fig12_tracking_errors_SMRAC", "fig13_xy_tracking", "fig14_xyz_tracking"]),
    (["PID"], ["fig08_sync_errors_both", "fig13_xy_tracking", "fig14_xyz_tracking"]),
])
def test_missing_controller_skips_its_figures(present, expected, tmp_path, monkeypatch):
    # Rendering is covered above; here only which figures are built matters, so save()
    # is replaced by a recorder (keeps the test fast).
    built = []

    def record(fig, stem):
        built.append((stem.name, fig))
        return [stem.with_name(f"{stem.name}.{ext}") for ext in ("pdf", "png")]

    monkeypatch.setattr(plotstyle, "save", record)
    paths = figures.make_all_figures({c: run(2.0) for c in present}, tmp_path, PAYLOAD)
    assert [stem for stem, _ in built] == expected
    assert names(paths) == [f"{s}.{ext}" for s in expected for ext in ("pdf", "png")]
    titles = {stem: fig.axes[0].get_title() for stem, fig in built}
    assert all(titles[s] == s.rsplit("_", 1)[1] for s in expected if s[3:5] in {"09", "10", "11", "12"})


def data_lines(ax):
    """Plotted curves, without the payload marker (an axvline: x constant)."""
    return [ln for ln in ax.get_lines() if np.ptp(np.asarray(ln.get_xdata(), float)) > 0]


def test_overlay_draws_every_controller(series):
    three = {**series, "PID": run(2.0)}
    fig = figures.plot_sync_errors_overlay(three, PAYLOAD)
    panels = [ax for ax in fig.axes if ax.get_title().startswith("leg")]
    assert [ax.get_title() for ax in panels] == [f"leg {i}" for i in range(1, 7)]
    for ax in panels:
        lines = data_lines(ax)
        assert [ln.get_label() for ln in lines] == ["DASCS", "SMRAC", "PID"]
        assert len(ax.get_lines()) == len(lines) + 1               # + payload marker
    colors = [mcolors.to_hex(ln.get_color()) for ln in data_lines(panels[0])]
    assert colors[:2] == [plotstyle.CONTROLLER_COLORS["DASCS"], plotstyle.CONTROLLER_COLORS["SMRAC"]]
    assert colors[2] == plotstyle.FALLBACK_COLORS[0]
    # eps plotted as 1000·eps (the unit of the axis label).
    np.testing.assert_array_equal(data_lines(panels[1])[1].get_ydata(),
                                  three["SMRAC"]["eps2"] * 1000)
    assert "10^{-3}" in fig.get_supylabel() and fig.get_supxlabel() == "t (s)"
    assert len(fig.legends[0].get_texts()) == 3


@pytest.mark.parametrize("kind, column, unit", [("eps", "eps3", "10^{-3}"), ("qe", "qe3", "mm")])
def test_leg_errors_units(series, kind, column, unit):
    fig = figures.plot_leg_errors(series["DASCS"], "DASCS", kind, PAYLOAD)
    ax = fig.axes[0]
    assert unit in ax.get_ylabel() and ax.get_xlabel() == "t (s)"
    lines = data_lines(ax)
    assert [ln.get_label() for ln in lines] == [f"leg {i}" for i in range(1, 7)]
    np.testing.assert_array_equal(lines[2].get_ydata(), series["DASCS"][column] * 1000)
    markers = [ln for ln in ax.get_lines() if ln not in lines]
    assert len(markers) == 1 and np.all(np.asarray(markers[0].get_xdata()) == PAYLOAD)


def test_no_payload_no_marker(series):
    ax = figures.plot_leg_errors(series["SMRAC"], "SMRAC", "qe", None).axes[0]
    assert len(ax.get_lines()) == 6 and not ax.texts


def test_paths_in_mm(series):
    ax = figures.plot_xy_tracking(series).axes[0]
    desired, dascs, smrac = ax.get_lines()
    assert desired.get_linestyle() == "--" and mcolors.to_hex(desired.get_color()) == "#000000"
    np.testing.assert_array_equal(smrac.get_xdata(), series["SMRAC"]["x"] * 1000)
    assert ax.get_xlabel() == "X (mm)" and ax.get_ylabel() == "Y (mm)"
    ax3 = figures.plot_xyz_tracking(series).axes[0]
    assert ax3.name == "3d" and ax3.get_zlabel() == "Z (mm)"
    assert len(ax3.get_lines()) == 3


def test_controller_colors_deterministic():
    names_ = ["PID", "SMRAC", "LQR", "DASCS"]
    first, second = plotstyle.controller_colors(names_), plotstyle.controller_colors(names_)
    assert first == second
    assert first == {"PID": plotstyle.FALLBACK_COLORS[0], "SMRAC": "#1f77b4",
                     "LQR": plotstyle.FALLBACK_COLORS[1], "DASCS": "#d62728"}
    assert not {"#d62728", "#1f77b4"} & set(plotstyle.FALLBACK_COLORS)


def test_bad_inputs(series, tmp_path):
    with pytest.raises(ValueError, match="at least one controller"):
        figures.make_all_figures({}, tmp_path, PAYLOAD)
    with pytest.raises(ValueError, match="SMRAC time series lacks column.*eps4"):
        figures.make_all_figures({"DASCS": series["DASCS"],
                                  "SMRAC": series["SMRAC"].drop(columns="eps4")}, tmp_path, PAYLOAD)
    assert not list(tmp_path.iterdir())                      # validated before any write
    with pytest.raises(ValueError, match="kind"):
        figures.plot_leg_errors(series["DASCS"], "DASCS", "force", PAYLOAD)
