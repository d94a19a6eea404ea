"""Figures 8-14 of the paper (Section 4.2) from the simulated time series.

Inputs are time series of docs/data-contracts.md, one per controller. Units on the
axes: time in s, tracking errors q_e (eq. 6) in mm, synchronization errors eps (eq. 7)
as 1000·eps ("×10⁻³", the Table 2 unit), positions in mm.

=================================  ===========================================
file stem                          content
=================================  ===========================================
``fig08_sync_errors_both``         eps_1..eps_6, one panel per leg, the paper's controllers
``fig09_sync_errors_DASCS``        eps_1..eps_6 of DASCS
``fig10_sync_errors_SMRAC``        eps_1..eps_6 of SMRAC (same y-range as 9)
``fig11_tracking_errors_DASCS``    q_e1..q_e6 of DASCS
``fig12_tracking_errors_SMRAC``    q_e1..q_e6 of SMRAC (same y-range as 11)
``fig13_xy_tracking``              X-Y path: desired (black dashed), the paper's
                                   controllers; below it the X-Y error over time
``fig14_xyz_tracking``             X, Y and Z - z0 (deviation from the path's mean
                                   height z0) in 3-D, with its vertical exaggeration
``context_baseline``               not in the paper: every controller of the scenario,
                                   a context controller (the PID) among them, on log
                                   axes: X-Y error, mean |q_e| and mean |eps| over time
=================================  ===========================================

Figures 8-14 show the paper's controllers only (DASCS and SMRAC), as the paper does; a
context controller (one whose type is not the paper's: the PID, a controller of one's
own; :data:`~dascs_repro.outputs.figure_names.DEFAULT_CONTEXT` when the caller does not
say) may have errors ten times
theirs and would set every axis, so it is shown beside them in the context figure
alone, whose log axes hold all of them.

The payload instant is a dotted vertical line on the time plots and a diamond on the
desired path of figures 13 and 14, both named in the legend.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib import patheffects
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple

from dascs_repro.analysis.metrics import EPS_SCALE, LEGS, MM_PER_M, require_columns
from dascs_repro.outputs import plotstyle
from dascs_repro.outputs.figure_names import (CONTEXT_STEM, DEFAULT_CONTEXT,
                                              PER_CONTROLLER_FIGURES, figure_stems,
                                              paper_controllers)

__all__ = ["paper_series", "shared_ylim", "plot_sync_errors_overlay", "plot_leg_errors", "plot_xy_tracking",
           "plot_xyz_tracking", "plot_context", "make_all_figures"]

#: Columns of a legend of controllers at column width (more entries wrap to a new row).
_CONTROLLER_LEGEND_COLUMNS = 2
#: Per-leg error kinds: column prefix, scale to the plotted unit, axis label.
_KINDS = {
    "eps": ("eps", EPS_SCALE, r"$\varepsilon$ ($\times 10^{-3}$)"),
    "qe": ("qe", MM_PER_M, r"$q_e$ (mm)"),
}
_POSITIONS = ("x", "y", "z")
_TIME_LABEL = "t (s)"
#: Figure heights (in) at column width.
_GRID_HEIGHT, _LEGS_HEIGHT, _PATH_HEIGHT = 4.2, 2.8, 3.3
#: Ticks per axis of the path figures, and the 3-D view's zoom (fits labels at 3.5 in).
_PATH_TICKS, _ZOOM_3D = 5, 0.9
#: Height (in) of the X-Y error panel under figure 13.
_ERROR_PANEL = 1.5
#: Height (in) of the context figure, its floor of the log axes (a percentile of each
#: controller's errors) and the headroom over the largest error (a factor).
_CONTEXT_HEIGHT, _CONTEXT_FLOOR_PERCENTILE, _LOG_HEADROOM = 4.4, 1.0, 1.5
#: Box aspect (x, y, z) of the 3-D axes, matplotlib's default 4:4:3 made explicit: the
#: vertical exaggeration printed on figure 14 is computed from it.
_BOX_3D = (4.0, 4.0, 3.0)
#: Figure 14's desired path: drawn over the controllers' paths (3-D axes sort lines by
#: depth otherwise, and the DASCS path, a few hundredths of a millimetre from it, hid it)
#: with a white edge that keeps its dashes visible on the red and blue lines.
_DESIRED_HALO = [patheffects.withStroke(linewidth=2.8, foreground="white")]
_DESIRED_3D_WIDTH = 1.3
#: Height of figure 14's note in axes coordinates: just above the tilted box.
_NOTE_3D_HEIGHT = 0.96
#: Rounding (mm) of the reference height z0 subtracted from Z in figure 14.
_Z0_ROUNDING_MM = 0.1
#: Fraction of the data range added above and below a shared y-range (matplotlib's
#: default ``axes.ymargin``).
_Y_MARGIN = 0.05
#: Legend columns of figures 9-12 (six legs and the payload); the path figures put every
#: entry in one row.
_LEG_LEGEND_COLUMNS = 4
#: Figure 13 says that the paths coincide when they all stay within this fraction of the
#: path's extent from the desired one (1 %: 1 mm on the 200 mm circle, under a line width).
_COINCIDE_FRACTION = 0.01


def plot_sync_errors_overlay(series: Mapping[str, pd.DataFrame],
                             payload_time: float | None) -> Figure:
    """Figure 8: synchronization errors eps_i (eq. 7), one panel per leg, every controller
    of ``series``.

    Parameters
    ----------
    series : mapping of str to DataFrame
        Controller name -> time series (needs ``t``, ``eps1..eps6``); drawn in order,
        DASCS red, SMRAC blue (:func:`~dascs_repro.outputs.plotstyle.controller_colors`).
        :func:`make_all_figures` passes the paper's controllers only.
    payload_time : float or None
        Payload instant (s), marked in every panel and named in the legend; None: no
        marker.

    Each panel has its own y-range, fitted to its data.
    """
    _check(series, ["t", *_leg_columns("eps")])
    colors = plotstyle.controller_colors(series)
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_GRID_HEIGHT)
        axes = fig.subplots(3, 2, sharex=True)
        for leg, ax in zip(LEGS, axes.flat):
            for name, df in series.items():
                ax.plot(df["t"], df[f"eps{leg}"] * EPS_SCALE, color=colors[name],
                        label=plotstyle.legend_label(name))
            plotstyle.mark_payload(ax, payload_time, legend=leg == 1)
            ax.set_ylim(_padded_range(np.concatenate(
                [df[f"eps{leg}"].to_numpy(float) * EPS_SCALE for df in series.values()])))
            ax.set_title(f"leg {leg}")
        fig.supxlabel(_TIME_LABEL, fontsize="medium")
        fig.supylabel(_KINDS["eps"][2], fontsize="medium")
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside upper center",
                   ncols=min(len(labels), _CONTROLLER_LEGEND_COLUMNS))
    return fig


def plot_leg_errors(df: pd.DataFrame, controller: str, kind: str,
                    payload_time: float | None,
                    ylim: tuple[float, float] | None = None) -> Figure:
    """Figures 9-12: the six legs' errors of one controller.

    Parameters
    ----------
    df : DataFrame
        Time series (needs ``t`` and ``eps1..eps6`` or ``qe1..qe6``).
    controller : str
        Name, shown as the title.
    kind : {"eps", "qe"}
        ``"eps"``: synchronization errors (eq. 7) as 1000·eps (figures 9, 10);
        ``"qe"``: tracking errors q_d - q (eq. 6) in mm (figures 11, 12).
    payload_time : float or None
        Payload instant (s), marked and named in the legend; None: no marker.
    ylim : (float, float) or None
        y-range in the plotted unit (:func:`shared_ylim`); None: fitted to ``df``.

    Notes
    -----
    Legs are told apart by colour and line style
    (:data:`~dascs_repro.outputs.plotstyle.LEG_STYLES`).
    """
    if kind not in _KINDS:
        raise ValueError(f"kind must be one of {sorted(_KINDS)}, got {kind!r}")
    prefix, scale, ylabel = _KINDS[kind]
    _check({controller: df}, ["t", *_leg_columns(prefix)])
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_LEGS_HEIGHT)
        ax = fig.subplots()
        for leg, style in zip(LEGS, plotstyle.LEG_STYLES):
            ax.plot(df["t"], df[f"{prefix}{leg}"] * scale, **style, label=f"leg {leg}")
        plotstyle.mark_payload(ax, payload_time)
        ax.set(xlabel=_TIME_LABEL, ylabel=ylabel, title=controller)
        if ylim is not None:
            ax.set_ylim(ylim)
        fig.legend(loc="outside upper center", ncols=_LEG_LEGEND_COLUMNS, handlelength=2.2)
    return fig


def shared_ylim(frames, kind: str) -> tuple[float, float]:
    """One y-range (plotted unit) holding the six legs' ``kind`` errors of every frame.

    The range of the data plus :data:`_Y_MARGIN` of it on each side, as matplotlib's own
    autoscaling would give for all frames in one axes.
    """
    prefix, scale, _ = _KINDS[kind]
    return _padded_range(np.concatenate([df[_leg_columns(prefix)].to_numpy(float).ravel()
                                         * scale for df in frames]))


def _padded_range(values: np.ndarray) -> tuple[float, float]:
    """The range of ``values`` plus :data:`_Y_MARGIN` of it on each side.

    A constant v (a leg whose error is zero throughout) has no range: it gets
    v ± :data:`_Y_MARGIN` · |v| (± :data:`_Y_MARGIN` around 0), as matplotlib expands a
    singular range, rather than identical limits (a singular axis and a warning).
    """
    lo, hi = float(values.min()), float(values.max())
    if hi == lo:
        pad = _Y_MARGIN * (abs(lo) or 1.0)
    else:
        pad = _Y_MARGIN * (hi - lo)
    return lo - pad, hi + pad


def plot_xy_tracking(series: Mapping[str, pd.DataFrame],
                     payload_time: float | None = None) -> Figure:
    """Figure 13: X-Y path of the platform (mm), desired vs every controller.

    The desired path is taken from the first series (all runs of a scenario share it);
    the payload instant is a diamond on it. Below the path, the X-Y error over time: the
    distance from the desired point in the X-Y plane, sqrt(dx^2 + dy^2) (mm). When the
    errors are far below the circle's radius, the paths alone cannot tell the
    controllers apart, and this panel can.
    """
    columns = ["t", "x", "y", "x_d", "y_d"]
    _check(series, columns)
    colors = plotstyle.controller_colors(series)
    first = next(iter(series.values()))
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_PATH_HEIGHT + _ERROR_PANEL)
        ax, ax_err = fig.subplots(2, 1, height_ratios=(_PATH_HEIGHT, _ERROR_PANEL))
        _draw_paths(ax, series, colors, {"x": _to_mm, "y": _to_mm})
        ax.set(xlabel="X (mm)", ylabel="Y (mm)")
        ax.set_aspect("equal", adjustable="datalim")
        point = _payload_point(ax, first, payload_time, {"x": _to_mm, "y": _to_mm})
        errors = {name: _xy_error_mm(df) for name, df in series.items()}
        for name, df in series.items():
            ax_err.plot(df["t"], errors[name], color=colors[name])
        _note_coinciding_paths(ax, first, max(float(e.max()) for e in errors.values()))
        line = plotstyle.mark_payload(ax_err, payload_time, legend=False)
        ax_err.set(xlabel=_TIME_LABEL, ylabel="X-Y error (mm)")
        ax_err.set_title(r"distance to the desired point, $\sqrt{\Delta X^2 + \Delta Y^2}$",
                         fontsize="medium")
        if point is not None:   # the line of the lower panel joins the diamond's entry
            point.append(line)
        _path_legend(fig, ax, point, payload_time)
    return fig


def plot_xyz_tracking(series: Mapping[str, pd.DataFrame],
                      payload_time: float | None = None) -> Figure:
    """Figure 14: the path in 3-D: X, Y (mm) and Z - z0 (mm), desired vs every controller.

    z0 is the desired path's mean height (the circle's 500 mm), rounded to 0.1 mm: the
    deviations of Z are a few tenths of a millimetre on a 500 mm height, so Z is drawn
    as a deviation, and the figure states how much the vertical scale exaggerates it
    against X and Y. The payload instant is a diamond on the desired path. The desired
    path is drawn over the controllers' paths, with a white edge, so that it stays
    visible where a path follows it closely.
    """
    _check(series, [*_POSITIONS, *(f"{c}_d" for c in _POSITIONS), "t"])
    colors = plotstyle.controller_colors(series)
    first = next(iter(series.values()))
    z0 = _rounded(first["z_d"].to_numpy(float).mean() * MM_PER_M, _Z0_ROUNDING_MM)
    scales = {"x": _to_mm, "y": _to_mm, "z": lambda values: _to_mm(values) - z0}
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_PATH_HEIGHT)
        # zorder, not depth, orders the lines: the desired path is drawn last (on top)
        ax = fig.add_subplot(projection="3d", computed_zorder=False)
        desired = _draw_paths(ax, series, colors, scales)
        desired.set(path_effects=_DESIRED_HALO, linewidth=_DESIRED_3D_WIDTH)
        point = _payload_point(ax, first, payload_time, scales)
        ax.set(xlabel="X (mm)", ylabel="Y (mm)", zlabel=f"Z − {z0:g} (mm)")
        ax.set_box_aspect(_BOX_3D, zoom=_ZOOM_3D)   # zoom keeps the Z label inside
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.get_major_formatter().set_useOffset(False)   # no "+4.999e2" over a label
        # The note sits above the box, in the axes' own margin (the box, tilted, leaves
        # room there), not under it, where the X label is.
        ax.set_title(f"Z: deviation from z0 = {z0:g} mm, vertical scale "
                     f"{_exaggeration(ax):s}× the horizontal", fontsize="small",
                     y=_NOTE_3D_HEIGHT)
        _path_legend(fig, ax, point, payload_time)
    return fig


def plot_context(series: Mapping[str, pd.DataFrame], payload_time: float | None = None,
                 context=DEFAULT_CONTEXT) -> Figure:
    """The context figure (not in the paper): every controller of ``series``, a context
    one (the PID) among them, on log axes that hold errors of different orders at once.

    Three panels over time: the X-Y error sqrt(dx^2 + dy^2) (mm, as under Figure 13), the
    mean over the legs of |q_e| (mm, eq. 6) and of |eps| (as 1000·eps, eq. 7). Each
    panel's lower limit is the decade below the smallest controller's 1st percentile, so
    that the first samples, where every error starts from zero, do not stretch the axis
    down to round-off; they lie below it. The legend says which of them (``context``)
    are not the paper's.
    """
    _check(series, ["t", "x", "y", "x_d", "y_d", *_leg_columns("qe"), *_leg_columns("eps")])
    colors = plotstyle.controller_colors(series)
    panels = (
        ("X-Y error (mm)", _xy_error_mm),
        (r"mean $|q_e|$ (mm)",
         lambda df: np.abs(df[_leg_columns("qe")].to_numpy(float)).mean(axis=1) * MM_PER_M),
        (r"mean $|\varepsilon|$ ($\times 10^{-3}$)",
         lambda df: np.abs(df[_leg_columns("eps")].to_numpy(float)).mean(axis=1) * EPS_SCALE),
    )
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_CONTEXT_HEIGHT)
        axes = fig.subplots(len(panels), 1, sharex=True)
        for k, (ax, (label, values)) in enumerate(zip(axes, panels)):
            curves = {name: values(df) for name, df in series.items()}
            for name, df in series.items():
                ax.plot(df["t"], curves[name], color=colors[name],
                        label=plotstyle.legend_label(name, context))
            ax.set_yscale("log")
            floors = [np.percentile(v[v > 0], _CONTEXT_FLOOR_PERCENTILE)
                      for v in curves.values() if np.any(v > 0)]
            top = max((float(v.max()) for v in curves.values()), default=1.0)
            if floors and top > 0:
                ax.set_ylim(10.0 ** np.floor(np.log10(min(floors))), top * _LOG_HEADROOM)
            ax.set_ylabel(label)
            plotstyle.mark_payload(ax, payload_time, legend=k == 0)
        axes[-1].set_xlabel(_TIME_LABEL)
        handles, labels = axes[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside upper center",
                   ncols=min(len(labels), _CONTROLLER_LEGEND_COLUMNS))
    return fig




def paper_series(series: Mapping[str, pd.DataFrame],
                 context=DEFAULT_CONTEXT) -> dict[str, pd.DataFrame]:
    """The time series of the paper's controllers (:func:`paper_controllers`), in order."""
    return {name: series[name] for name in paper_controllers(series, context)}






def make_all_figures(series: Mapping[str, pd.DataFrame], out_dir: str | os.PathLike,
                     payload_time: float | None, context=DEFAULT_CONTEXT) -> list[Path]:
    """Write figures 8-14 and the context figure (:func:`figure_stems`, each ``.pdf`` and
    ``.png``) to ``out_dir``.

    Parameters
    ----------
    series : mapping of str to DataFrame
        Controller name -> time series (docs/data-contracts.md) of one scenario.
    out_dir : path
        Output folder, created if needed.
    payload_time : float or None
        Payload instant (s) marked on the time plots and paths; None: no marker.
    context : collection of str
        The controllers that are not the paper's (drawn in the context figure only).

    Returns
    -------
    paths : list of Path
        Files written, in figure order, PDF before PNG.

    Notes
    -----
    Figures 8-14 show the paper's controllers only (:func:`paper_series`), as the paper
    does; a context controller (the PID) is drawn in the context figure
    (:func:`plot_context`) beside them. Figures 9-12 name a controller; when ``series``
    lacks it they are skipped (not written) and the others are still made. Figures of one
    kind (9-10, 11-12) share one y-range (:func:`shared_ylim`). Figures 8, 13 and 14
    overlay the paper's controllers in ``series``, in its order.
    """
    if not series:
        raise ValueError("make_all_figures needs the time series of at least one controller")
    _check(series, ["t", *_leg_columns("eps"), *_leg_columns("qe"), *_POSITIONS,
                    *(f"{c}_d" for c in _POSITIONS)])
    paper = paper_series(series, context)
    builders = {"fig08_sync_errors_both": partial(plot_sync_errors_overlay, paper, payload_time),
                "fig13_xy_tracking": partial(plot_xy_tracking, paper, payload_time),
                "fig14_xyz_tracking": partial(plot_xyz_tracking, paper, payload_time),
                CONTEXT_STEM: partial(plot_context, series, payload_time, context)}
    shown = [(stem, kind, ctrl) for stem, kind, ctrl in PER_CONTROLLER_FIGURES if ctrl in paper]
    for stem, kind, ctrl in shown:
        ylim = shared_ylim([series[c] for _, k, c in shown if k == kind], kind)
        builders[stem] = partial(plot_leg_errors, series[ctrl], ctrl, kind, payload_time, ylim)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for stem in figure_stems(series, context):
        paths += plotstyle.save(builders[stem](), out_dir / stem)
    return paths


def _draw_paths(ax, series: Mapping[str, pd.DataFrame], colors: dict, scales: dict):
    """Desired path (black dashed, from the first series, over the others: zorder 3) and
    each controller's path; returns the desired path's line.

    ``scales``: position column -> function from metres to the plotted value.
    """
    first = next(iter(series.values()))
    (desired,) = ax.plot(*(scale(first[f"{c}_d"]) for c, scale in scales.items()),
                         **plotstyle.DESIRED_STYLE, label="desired", zorder=3)
    for name, df in series.items():
        ax.plot(*(scale(df[c]) for c, scale in scales.items()), color=colors[name],
                label=plotstyle.legend_label(name))
    ax.locator_params(nbins=_PATH_TICKS)
    return desired


def _xy_error_mm(df: pd.DataFrame) -> np.ndarray:
    """Distance from the desired point in the X-Y plane, sqrt(dx^2 + dy^2), mm."""
    dx, dy = (df[f"{c}_d"].to_numpy(float) - df[c].to_numpy(float) for c in ("x", "y"))
    return np.hypot(dx, dy) * MM_PER_M


def _note_coinciding_paths(ax, df: pd.DataFrame, worst_mm: float) -> None:
    """Say so in the middle of the X-Y plot when the paths cannot be told apart there:
    their largest distance from the desired path is under :data:`_COINCIDE_FRACTION` of
    the path's extent."""
    extent = max(np.ptp(_to_mm(df[f"{c}_d"])) for c in ("x", "y"))
    if worst_mm < _COINCIDE_FRACTION * extent:
        ax.text(0.5, 0.5, f"at this scale the paths coincide:\nall lie within {worst_mm:.2g} mm"
                "\nof the desired one (panel below)", transform=ax.transAxes, ha="center",
                va="center", fontsize="small", color="0.3")


def _payload_point(ax, df: pd.DataFrame, payload_time: float | None,
                   scales: dict) -> list | None:
    """Diamond on the desired path at the first sample at or after the payload instant.

    Returns ``[line]`` (the legend entry's artists), or None without a payload.
    """
    if payload_time is None:
        return None
    k = min(int(np.searchsorted(df["t"].to_numpy(float), payload_time)), len(df) - 1)
    at = [scale(df[f"{c}_d"].to_numpy(float)[k:k + 1]) for c, scale in scales.items()]
    return ax.plot(*at, **plotstyle.PAYLOAD_POINT_STYLE)


def _path_legend(fig: Figure, ax, point: list | None, payload_time: float | None) -> None:
    """Figure legend: desired, the controllers, and the payload marks as one entry."""
    handles, labels = ax.get_legend_handles_labels()
    if point is not None:
        handles.append(tuple(point))
        labels.append(plotstyle.payload_label(payload_time))
    fig.legend(handles, labels, loc="outside upper center",
               ncols=min(len(labels), _CONTROLLER_LEGEND_COLUMNS),
               columnspacing=1.2, handlelength=1.8,
               handler_map={tuple: HandlerTuple(ndivide=None)})


def _exaggeration(ax) -> str:
    """How many times the vertical scale (mm per unit of box) exceeds the horizontal one,
    from the axes' limits and box aspect, to two significant digits."""
    spans = [np.ptp(lim) for lim in (ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d())]
    horizontal = max(spans[0] / _BOX_3D[0], spans[1] / _BOX_3D[1])
    factor = horizontal / (spans[2] / _BOX_3D[2])
    return f"{float(f'{factor:.2g}'):g}"


def _rounded(value: float, step: float) -> float:
    return round(round(value / step) * step, 10)


def _to_mm(values) -> np.ndarray:
    return np.asarray(values, float) * MM_PER_M


def _leg_columns(prefix: str) -> list[str]:
    return [f"{prefix}{leg}" for leg in LEGS]


def _check(series: Mapping[str, pd.DataFrame], columns) -> None:
    for name, df in series.items():
        require_columns(df, columns, f"{name} time series")
