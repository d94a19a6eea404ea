"""Figures 8-14 (dascs_repro.outputs.paper_figures, dascs_repro.outputs.plotstyle) on short synthetic runs."""

from __future__ import annotations

import matplotlib.colors as mcolors
import numpy as np
import pytest

from dascs_repro.outputs import figure_names, paper_figures, plotstyle
from synthetic_series import make_series, uniform_time

#: A warning (matplotlib's about identical axis limits, say) fails the test that raised it;
#: under xdist (--dist loadgroup) the module's tests share one worker, so that the figures
#: of :func:`written` are drawn once.
pytestmark = [pytest.mark.filterwarnings("error"), pytest.mark.xdist_group("paper_figures")]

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
    return out, paper_figures.make_all_figures(series, out, PAYLOAD)


def names(paths):
    return [p.name for p in paths]


def test_every_file_written(written):
    out, paths = written
    assert names(paths) == [f"{s}.{ext}" for s in ALL_STEMS for ext in ("pdf", "png")]
    assert sorted(p.name for p in out.iterdir()) == sorted(names(paths))  # no temp files
    assert list(figure_names.FIGURE_STEMS) == ALL_STEMS
    for p in paths:
        head = p.read_bytes()[:8]
        assert p.stat().st_size > 1000
        assert head == PNG_MAGIC if p.suffix == ".png" else head.startswith(b"%PDF")


def test_repeat_gives_identical_bytes(series, written, tmp_path):
    out, paths = written
    again = paper_figures.make_all_figures(series, tmp_path, PAYLOAD)
    assert names(again) == names(paths)
    for first, second in zip(paths, again):
        assert first.read_bytes() == second.read_bytes(), first.name


@pytest.mark.parametrize("present, expected", [
    (["SMRAC"], ["fig08_sync_errors_both", "fig10_sync_errors_SMRAC",
                 "fig12_tracking_errors_SMRAC", "fig13_xy_tracking", "fig14_xyz_tracking"]),
    (["PID"], ["context_baseline"]),
    (["SMRAC", "DASCS", "PID"], [*ALL_STEMS, "context_baseline"]),
])
def test_missing_controller_skips_its_figures(present, expected, tmp_path, monkeypatch):
    # Rendering is covered above; here only which figures are built matters, so save()
    # is replaced by a recorder (keeps the test fast).
    built = []

    def record(fig, stem):
        built.append((stem.name, fig))
        return [stem.with_name(f"{stem.name}.{ext}") for ext in ("pdf", "png")]

    monkeypatch.setattr(plotstyle, "save", record)
    paths = paper_figures.make_all_figures({c: run(2.0) for c in present}, tmp_path, PAYLOAD)
    assert [stem for stem, _ in built] == expected
    assert names(paths) == [f"{s}.{ext}" for s in expected for ext in ("pdf", "png")]
    assert figure_names.figure_stems(present) == expected
    titles = {stem: fig.axes[0].get_title() for stem, fig in built}
    assert all(titles[s] == s.rsplit("_", 1)[1] for s in expected if s[3:5] in {"09", "10", "11", "12"})


def test_a_context_controller_by_type_is_drawn_in_the_context_figure_only(tmp_path,
                                                                          monkeypatch):
    """A controller of one's own named in ``context`` is left out of Figures 8-14 like the
    PID, and its legend in the context figure says it is not in the paper."""
    built = {}
    monkeypatch.setattr(plotstyle, "save", lambda fig, stem: built.setdefault(stem.name, fig)
                        and [])
    series = {"SMRAC": run(3.0), "SlidingMode": run(2.0)}
    paper_figures.make_all_figures(series, tmp_path, PAYLOAD, context=["SlidingMode"])
    expected = ["fig08_sync_errors_both", "fig10_sync_errors_SMRAC",
                "fig12_tracking_errors_SMRAC", "fig13_xy_tracking", "fig14_xyz_tracking",
                "context_baseline"]
    assert list(built) == expected
    assert figure_names.figure_stems(series, ["SlidingMode"]) == expected
    assert figure_names.figure_stems(series) == expected[:-1]   # no context: both paper's
    legend = [t.get_text() for t in built["context_baseline"].legends[0].get_texts()]
    assert legend[:2] == ["SMRAC", "SlidingMode (not in the paper)"]
    overlay = [ln.get_label() for ln in data_lines(built["fig08_sync_errors_both"].axes[0])]
    assert overlay == ["SMRAC"]


def data_lines(ax):
    """Plotted curves, without the payload marker (an axvline: x constant)."""
    return [ln for ln in ax.get_lines() if np.ptp(np.asarray(ln.get_xdata(), float)) > 0]


def test_overlay_draws_every_controller(series):
    three = {**series, "PID": run(2.0)}
    fig = paper_figures.plot_sync_errors_overlay(three, PAYLOAD)
    panels = [ax for ax in fig.axes if ax.get_title().startswith("leg")]
    assert [ax.get_title() for ax in panels] == [f"leg {i}" for i in range(1, 7)]
    for ax in panels:
        lines = data_lines(ax)
        assert [ln.get_label() for ln in lines] == ["DASCS", "SMRAC",
                                                    "PID (baseline, not in the paper)"]
        assert len(ax.get_lines()) == len(lines) + 1               # + payload marker
    colors = [mcolors.to_hex(ln.get_color()) for ln in data_lines(panels[0])]
    assert colors[:2] == [plotstyle.CONTROLLER_COLORS["DASCS"], plotstyle.CONTROLLER_COLORS["SMRAC"]]
    assert colors[2] == plotstyle.CONTROLLER_COLORS["PID"]
    # eps plotted as 1000·eps (the unit of the axis label).
    np.testing.assert_array_equal(data_lines(panels[1])[1].get_ydata(),
                                  three["SMRAC"]["eps2"] * 1000)
    assert "10^{-3}" in fig.get_supylabel() and fig.get_supxlabel() == "t (s)"
    legend = [text.get_text() for text in fig.legends[0].get_texts()]
    assert legend == ["DASCS", "SMRAC", "PID (baseline, not in the paper)", "payload, t = 3 s"]


@pytest.mark.parametrize("kind, column, unit", [("eps", "eps3", "10^{-3}"), ("qe", "qe3", "mm")])
def test_leg_errors_units(series, kind, column, unit):
    fig = paper_figures.plot_leg_errors(series["DASCS"], "DASCS", kind, PAYLOAD)
    ax = fig.axes[0]
    assert unit in ax.get_ylabel() and ax.get_xlabel() == "t (s)"
    lines = data_lines(ax)
    assert [ln.get_label() for ln in lines] == [f"leg {i}" for i in range(1, 7)]
    np.testing.assert_array_equal(lines[2].get_ydata(), series["DASCS"][column] * 1000)
    markers = [ln for ln in ax.get_lines() if ln not in lines]
    assert len(markers) == 1 and np.all(np.asarray(markers[0].get_xdata()) == PAYLOAD)


def test_no_payload_no_marker(series):
    ax = paper_figures.plot_leg_errors(series["SMRAC"], "SMRAC", "qe", None).axes[0]
    assert len(ax.get_lines()) == 6 and not ax.texts


def test_paths_in_mm(series):
    ax = paper_figures.plot_xy_tracking(series).axes[0]
    desired, dascs, smrac = ax.get_lines()
    assert desired.get_linestyle() == "--" and mcolors.to_hex(desired.get_color()) == "#000000"
    np.testing.assert_array_equal(smrac.get_xdata(), series["SMRAC"]["x"] * 1000)
    assert ax.get_xlabel() == "X (mm)" and ax.get_ylabel() == "Y (mm)"
    ax3 = paper_figures.plot_xyz_tracking(series).axes[0]
    assert ax3.name == "3d" and ax3.get_zlabel() == "Z − 500 (mm)"   # z_d = 0.5 m
    assert len(ax3.get_lines()) == 3
    # Z drawn as the deviation from z0 = 500 mm, in mm (x, y as in the X-Y figure).
    _, z_smrac = ax3.get_lines()[2].get_data_3d()[1:]
    np.testing.assert_allclose(z_smrac, series["SMRAC"]["z"] * 1000 - 500, rtol=0, atol=1e-9)


def test_figure_14_draws_the_desired_path_over_the_controllers_paths(series):
    """3-D axes order lines by depth unless told not to: Figure 14 orders them by zorder,
    the desired path's above the controllers', with a white edge under its dashes."""
    ax3 = paper_figures.plot_xyz_tracking(series, PAYLOAD).axes[0]
    assert ax3.computed_zorder is False
    desired, *paths = [ln for ln in ax3.get_lines() if ln.get_marker() != "D"]
    assert desired.get_label() == "desired" and desired.get_linestyle() == "--"
    assert all(desired.get_zorder() > ln.get_zorder() for ln in paths)
    assert [type(e).__name__ for e in desired.get_path_effects()] == ["withStroke"]


def test_controller_colors_deterministic():
    names_ = ["PID", "SMRAC", "LQR", "MPC", "DASCS"]
    first, second = plotstyle.controller_colors(names_), plotstyle.controller_colors(names_)
    assert first == second
    assert first == {"PID": "#6e6e6e", "SMRAC": "#1f77b4", "LQR": plotstyle.FALLBACK_COLORS[0],
                     "MPC": plotstyle.FALLBACK_COLORS[1], "DASCS": "#d62728"}
    assert not {"#d62728", "#1f77b4"} & set(plotstyle.FALLBACK_COLORS)


def test_bad_inputs(series, tmp_path):
    with pytest.raises(ValueError, match="at least one controller"):
        paper_figures.make_all_figures({}, tmp_path, PAYLOAD)
    with pytest.raises(ValueError, match="SMRAC time series lacks column.*eps4"):
        paper_figures.make_all_figures({"DASCS": series["DASCS"],
                                  "SMRAC": series["SMRAC"].drop(columns="eps4")}, tmp_path, PAYLOAD)
    assert not list(tmp_path.iterdir())                      # validated before any write
    with pytest.raises(ValueError, match="kind"):
        paper_figures.plot_leg_errors(series["DASCS"], "DASCS", "force", PAYLOAD)


def all_figures(series, monkeypatch, tmp_path, payload=PAYLOAD) -> dict:
    """Every figure make_all_figures builds, by stem, without writing (save recorded);
    its output folder is ``tmp_path``, so that nothing is created where the tests run."""
    built = {}

    def record(fig, stem):
        built[stem.name] = fig
        return []

    monkeypatch.setattr(plotstyle, "save", record)
    paper_figures.make_all_figures(series, tmp_path, payload)
    return built


def test_figures_8_to_14_show_the_papers_controllers_the_context_figure_all(series, monkeypatch,
                                                                           tmp_path):
    """With the PID in the scenario, no figure of 8-14 draws it (its errors, ten times
    theirs, would set every axis); the context figure draws all three on log axes."""
    three = {**series, "PID": run(20.0)}
    built = all_figures(three, monkeypatch, tmp_path)
    assert sorted(built) == sorted([*ALL_STEMS, "context_baseline"])
    pid = plotstyle.legend_label("PID")
    for stem in ALL_STEMS:
        labels = [ln.get_label() for ax in built[stem].axes for ln in ax.get_lines()]
        legend = [t.get_text() for t in built[stem].legends[0].get_texts()]
        assert pid not in labels and pid not in legend, stem
    # Figure 8's ranges are the paper's controllers' own, with nothing clipped.
    eps1 = np.concatenate([series[c]["eps1"] * 1000 for c in ("DASCS", "SMRAC")])
    span = eps1.max() - eps1.min()
    assert built["fig08_sync_errors_both"].axes[0].get_ylim() == pytest.approx(
        (eps1.min() - 0.05 * span, eps1.max() + 0.05 * span), rel=1e-12)
    context = built["context_baseline"]
    assert [ax.get_yscale() for ax in context.axes] == ["log"] * 3
    assert [ax.get_ylabel() for ax in context.axes] == [
        "X-Y error (mm)", r"mean $|q_e|$ (mm)", r"mean $|\varepsilon|$ ($\times 10^{-3}$)"]
    legend = [t.get_text() for t in context.legends[0].get_texts()]
    assert legend == ["DASCS", "SMRAC", pid, "payload, t = 3 s"]
    mean_qe = data_lines(context.axes[1])[2].get_ydata()
    np.testing.assert_allclose(mean_qe, three["PID"][[f"qe{i}" for i in range(1, 7)]].abs()
                               .mean(axis=1) * 1000, rtol=1e-12)
    for ax in context.axes:      # every controller's errors inside the axis (bar the start)
        low, high = ax.get_ylim()
        for line in data_lines(ax):
            y = np.asarray(line.get_ydata(), float)
            assert y.max() < high and np.mean(y >= low) > 0.98


def test_a_leg_without_error_gets_a_range_not_identical_limits():
    """eps4 and eps5 of these runs are zero throughout (legs 4-6 have no error): their
    panels get +-0.05, as matplotlib's autoscaling gives a constant, without a warning
    (the module's pytestmark turns one into a failure)."""
    fig = paper_figures.plot_sync_errors_overlay({"DASCS": run(1.0)}, PAYLOAD)
    assert fig.axes[3].get_ylim() == pytest.approx((-0.05, 0.05))
    assert paper_figures._padded_range(np.full(3, 2.0)) == pytest.approx((1.9, 2.1))


def test_pairs_share_one_y_range(series, monkeypatch, tmp_path):
    """Figures 9/10 and 11/12 have the same y-limits, holding both controllers' data
    (SMRAC's errors are 3x DASCS's here, so fitted limits would differ)."""
    built = all_figures(series, monkeypatch, tmp_path)
    pairs = {"eps": ("fig09_sync_errors_DASCS", "fig10_sync_errors_SMRAC"),
             "qe": ("fig11_tracking_errors_DASCS", "fig12_tracking_errors_SMRAC")}
    for kind, (a, b) in pairs.items():
        lim = built[a].axes[0].get_ylim()
        assert built[b].axes[0].get_ylim() == lim
        columns = [f"{kind}{i}" for i in range(1, 7)]
        values = np.concatenate([series[c][columns].to_numpy().ravel()
                                 for c in ("DASCS", "SMRAC")]) * 1000
        span = values.max() - values.min()
        assert lim == pytest.approx((values.min() - 0.05 * span, values.max() + 0.05 * span),
                                    rel=1e-12)                    # 5 % margin, round-off only
        assert lim == pytest.approx(paper_figures.shared_ylim([series["DASCS"], series["SMRAC"]], kind),
                                    rel=1e-12)
    alone = paper_figures.plot_leg_errors(series["DASCS"], "DASCS", "qe", PAYLOAD).axes[0].get_ylim()
    assert alone != built["fig11_tracking_errors_DASCS"].axes[0].get_ylim()


def test_legs_differ_in_colour_and_line_style(series):
    lines = data_lines(paper_figures.plot_leg_errors(series["DASCS"], "DASCS", "qe", PAYLOAD).axes[0])
    styles = [(mcolors.to_hex(ln.get_color()), str(ln.get_linestyle())) for ln in lines]
    assert len(set(styles)) == 6
    for i, j in ((1, 6), (2, 5)):            # the pairs whose colours were alike
        (ci, si), (cj, sj) = styles[i - 1], styles[j - 1]
        assert ci != cj and si != sj


def test_payload_named_in_legend_never_written_on_the_data(series, monkeypatch, tmp_path):
    """Every figure names the payload mark in its legend; no text is drawn inside any
    axes (these synthetic paths are too far apart for figure 13's note, tested below)."""
    built = all_figures(series, monkeypatch, tmp_path)
    assert sorted(built) == ALL_STEMS
    for stem, fig in built.items():
        legend = [text.get_text() for text in fig.legends[0].get_texts()]
        assert "payload, t = 3 s" in legend, stem
        assert not [t.get_text() for ax in fig.axes for t in ax.texts], stem


@pytest.mark.parametrize("gain, noted", [(0.1, True), (3.0, False)])
def test_xy_figure_notes_coinciding_paths(gain, noted):
    """Max X-Y error 0.1·1.2·sqrt(2) = 0.17 mm is under 1 % of the 200 mm circle: the
    figure says the paths coincide and by how much; 3x the errors (5.1 mm) it does not."""
    df = run(gain)
    texts = [t.get_text() for t in paper_figures.plot_xy_tracking({"DASCS": df}).axes[0].texts]
    worst = np.hypot(df["x_d"] - df["x"], df["y_d"] - df["y"]).max() * 1000
    if noted:
        assert texts == [f"at this scale the paths coincide:\nall lie within {worst:.2g} mm\n"
                         "of the desired one (panel below)"]
    else:
        assert worst > 2.0 and texts == []


def test_payload_point_on_both_paths(series):
    """A diamond on the desired path at t = 3 s: (x, y) = (100, 0) mm on the circle of
    eq. (42), at Z - z0 = 0 in 3-D."""
    ax = paper_figures.plot_xy_tracking(series, PAYLOAD).axes[0]
    point = [ln for ln in ax.get_lines() if ln.get_marker() == "D"]
    assert len(point) == 1
    np.testing.assert_allclose(np.ravel(point[0].get_data()), [100.0, 0.0], atol=1e-9)
    ax3 = paper_figures.plot_xyz_tracking(series, PAYLOAD).axes[0]
    point3 = [ln for ln in ax3.get_lines() if ln.get_marker() == "D"]
    np.testing.assert_allclose(np.ravel(point3[0].get_data_3d()), [100.0, 0.0, 0.0], atol=1e-9)
    assert not [ln for ln in paper_figures.plot_xy_tracking(series).axes[0].get_lines()
                if ln.get_marker() == "D"]


def test_xy_error_panel_is_the_distance_in_the_plane(series):
    ax_err = paper_figures.plot_xy_tracking(series, PAYLOAD).axes[1]
    assert ax_err.get_ylabel() == "X-Y error (mm)"
    assert "distance to the desired point" in ax_err.get_title()
    assert r"\sqrt{\Delta X^2 + \Delta Y^2}" in ax_err.get_title()
    smrac = data_lines(ax_err)[1]
    df = series["SMRAC"]
    np.testing.assert_allclose(smrac.get_ydata(), np.hypot(df["x_d"] - df["x"], df["y_d"] - df["y"])
                               * 1000, rtol=1e-12)             # the same sum, reordered


def test_3d_states_its_vertical_exaggeration_and_has_no_offset(series):
    fig = paper_figures.plot_xyz_tracking(series, PAYLOAD)
    ax = fig.axes[0]
    fig.canvas.draw()
    spans = [np.ptp(lim) for lim in (ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d())]
    factor = (max(spans[0], spans[1]) / 4) / (spans[2] / 3)       # box aspect 4:4:3
    note = ax.get_title()        # above the box: under it is the X label's place
    assert not fig.texts
    assert "Z: deviation from z0 = 500 mm" in note
    shown = float(note.split("vertical scale ")[1].split("×")[0])
    assert shown == pytest.approx(factor, rel=0.05)               # two significant digits
    assert shown > 10                                            # mm errors on a 200 mm circle
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        assert axis.get_major_formatter().get_offset() == ""
