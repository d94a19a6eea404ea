"""Figures 8-14 of the paper (Section 4.2) from the simulated time series.

Inputs are time series of the DESIGN.md contract, one per controller. Units on the
axes: time in s, tracking errors q_e (eq. 6) in mm, synchronization errors eps (eq. 7)
as 1000·eps ("×10⁻³", the Table 2 unit of DESIGN.md), positions in mm.

=================================  ===========================================
file stem                          content
=================================  ===========================================
``fig08_sync_errors_both``         eps_1..eps_6, one panel per leg, all controllers
``fig09_sync_errors_DASCS``        eps_1..eps_6 of DASCS
``fig10_sync_errors_SMRAC``        eps_1..eps_6 of SMRAC
``fig11_tracking_errors_DASCS``    q_e1..q_e6 of DASCS
``fig12_tracking_errors_SMRAC``    q_e1..q_e6 of SMRAC
``fig13_xy_tracking``              X-Y path: desired (black dashed), all controllers
``fig14_xyz_tracking``             the same in 3-D (X, Y, Z)
=================================  ===========================================
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from . import plotstyle
from .metrics import EPS_SCALE, LEGS, MM_PER_M, require_columns

__all__ = ["FIGURE_STEMS", "figure_stems", "plot_sync_errors_overlay", "plot_leg_errors",
           "plot_xy_tracking", "plot_xyz_tracking", "make_all_figures"]

#: Per-leg error kinds: column prefix, scale to the plotted unit, axis label.
_KINDS = {
    "eps": ("eps", EPS_SCALE, r"$\varepsilon$ ($\times 10^{-3}$)"),
    "qe": ("qe", MM_PER_M, r"$q_e$ (mm)"),
}
#: Figures that show one controller: (stem, kind, controller).
_PER_CONTROLLER = (
    ("fig09_sync_errors_DASCS", "eps", "DASCS"),
    ("fig10_sync_errors_SMRAC", "eps", "SMRAC"),
    ("fig11_tracking_errors_DASCS", "qe", "DASCS"),
    ("fig12_tracking_errors_SMRAC", "qe", "SMRAC"),
)
#: Every figure file stem, in figure order.
FIGURE_STEMS = ("fig08_sync_errors_both", *(s for s, _, _ in _PER_CONTROLLER),
                "fig13_xy_tracking", "fig14_xyz_tracking")
_POSITIONS = ("x", "y", "z")
_TIME_LABEL = "t (s)"
#: Figure heights (in) at column width.
_GRID_HEIGHT, _LEGS_HEIGHT, _PATH_HEIGHT = 4.2, 2.6, 3.3
#: Ticks per axis of the path figures, and the 3-D view's zoom (fits labels at 3.5 in).
_PATH_TICKS, _ZOOM_3D = 5, 0.85
#: Height (in) of the X-Y error panel under figure 13.
_ERROR_PANEL = 1.4


def plot_sync_errors_overlay(series: Mapping[str, pd.DataFrame],
                             payload_time: float | None) -> Figure:
    """Figure 8: synchronization errors eps_i (eq. 7), one panel per leg, all controllers.

    Parameters
    ----------
    series : mapping of str to DataFrame
        Controller name -> time series (needs ``t``, ``eps1..eps6``); drawn in order,
        DASCS red, SMRAC blue (:func:`~dascs_repro.plotstyle.controller_colors`).
    payload_time : float or None
        Payload instant (s), marked in every panel; None: no marker.
    """
    _check(series, ["t", *_leg_columns("eps")])
    colors = plotstyle.controller_colors(series)
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_GRID_HEIGHT)
        axes = fig.subplots(3, 2, sharex=True)
        for leg, ax in zip(LEGS, axes.flat):
            for name, df in series.items():
                ax.plot(df["t"], df[f"eps{leg}"] * EPS_SCALE, color=colors[name], label=name)
            plotstyle.mark_payload(ax, payload_time, label="payload" if leg == 1 else None)
            ax.set_title(f"leg {leg}")
        fig.supxlabel(_TIME_LABEL, fontsize="medium")
        fig.supylabel(_KINDS["eps"][2], fontsize="medium")
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside upper center", ncols=len(series))
    return fig


def plot_leg_errors(df: pd.DataFrame, controller: str, kind: str,
                    payload_time: float | None) -> Figure:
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
        Payload instant (s), marked; None: no marker.
    """
    if kind not in _KINDS:
        raise ValueError(f"kind must be one of {sorted(_KINDS)}, got {kind!r}")
    prefix, scale, ylabel = _KINDS[kind]
    _check({controller: df}, ["t", *_leg_columns(prefix)])
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_LEGS_HEIGHT)
        ax = fig.subplots()
        for leg, color in zip(LEGS, plotstyle.LEG_COLORS):
            ax.plot(df["t"], df[f"{prefix}{leg}"] * scale, color=color, label=f"leg {leg}")
        plotstyle.mark_payload(ax, payload_time)
        ax.set(xlabel=_TIME_LABEL, ylabel=ylabel, title=controller)
        fig.legend(loc="outside upper center", ncols=len(LEGS) // 2, handlelength=1.5)
    return fig


def plot_xy_tracking(series: Mapping[str, pd.DataFrame],
                     payload_time: float | None = None) -> Figure:
    """Figure 13: X-Y path of the platform (mm), desired vs every controller.

    The desired path is taken from the first series (all runs of a scenario share it).
    Below it, the distance from the desired point in the X-Y plane over time (mm): when
    the errors are far below the circle's radius, the paths alone cannot tell the
    controllers apart, and this panel can.
    """
    return _path_figure(series, three_d=False, payload_time=payload_time)


def plot_xyz_tracking(series: Mapping[str, pd.DataFrame]) -> Figure:
    """Figure 14: the X-Y-Z path of the platform (mm), desired vs every controller."""
    return _path_figure(series, three_d=True)


def figure_stems(controllers) -> list[str]:
    """Stems :func:`make_all_figures` writes for a scenario run with ``controllers``."""
    missing = {stem for stem, _, ctrl in _PER_CONTROLLER if ctrl not in controllers}
    return [stem for stem in FIGURE_STEMS if stem not in missing]


def make_all_figures(series: Mapping[str, pd.DataFrame], out_dir: str | os.PathLike,
                     payload_time: float | None) -> list[Path]:
    """Write figures 8-14 (:data:`FIGURE_STEMS`, each ``.pdf`` and ``.png``) to ``out_dir``.

    Parameters
    ----------
    series : mapping of str to DataFrame
        Controller name -> time series (DESIGN.md contract) of one scenario.
    out_dir : path
        Output folder, created if needed.
    payload_time : float or None
        Payload instant (s) marked on the time plots; None: no marker.

    Returns
    -------
    paths : list of Path
        Files written, in figure order, PDF before PNG.

    Notes
    -----
    Figures 9-12 name a controller; when ``series`` lacks it they are skipped (not
    written) and the others are still made. Figures 8, 13 and 14 overlay every
    controller in ``series``, in its order.
    """
    if not series:
        raise ValueError("make_all_figures needs the time series of at least one controller")
    _check(series, ["t", *_leg_columns("eps"), *_leg_columns("qe"), *_POSITIONS,
                    *(f"{c}_d" for c in _POSITIONS)])
    builders = {"fig08_sync_errors_both": partial(plot_sync_errors_overlay, series, payload_time),
                "fig13_xy_tracking": partial(plot_xy_tracking, series, payload_time),
                "fig14_xyz_tracking": partial(plot_xyz_tracking, series)}
    for stem, kind, ctrl in _PER_CONTROLLER:
        if ctrl in series:
            builders[stem] = partial(plot_leg_errors, series[ctrl], ctrl, kind, payload_time)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for stem in figure_stems(series):
        paths += plotstyle.save(builders[stem](), out_dir / stem)
    return paths


def _path_figure(series: Mapping[str, pd.DataFrame], three_d: bool,
                 payload_time: float | None = None) -> Figure:
    """Desired (black dashed) and actual paths in mm, in the X-Y plane or in 3-D.

    The X-Y figure has a second panel: the X-Y tracking error magnitude over time.
    """
    axes_names = _POSITIONS if three_d else _POSITIONS[:2]
    _check(series, [*axes_names, *(f"{c}_d" for c in axes_names)])
    colors = plotstyle.controller_colors(series)
    first = next(iter(series.values()))
    with plotstyle.style_context():
        fig = plotstyle.new_figure(_PATH_HEIGHT if three_d else _PATH_HEIGHT + _ERROR_PANEL)
        if three_d:
            ax = fig.add_subplot(projection="3d")
        else:
            ax, ax_err = fig.subplots(2, 1, height_ratios=(_PATH_HEIGHT, _ERROR_PANEL))
        ax.plot(*_mm(first, [f"{c}_d" for c in axes_names]), **plotstyle.DESIRED_STYLE,
                label="desired", zorder=3)
        for name, df in series.items():
            ax.plot(*_mm(df, axes_names), color=colors[name], label=name)
        labels = {f"{c}label": f"{c.upper()} (mm)" for c in axes_names}
        ax.set(**labels)
        ax.locator_params(nbins=_PATH_TICKS)
        if three_d:
            ax.set_box_aspect(None, zoom=_ZOOM_3D)   # keeps the Z label inside the figure
        else:
            ax.set_aspect("equal", adjustable="datalim")
            _check(series, ["t"])
            for name, df in series.items():
                dx, dy = (np.subtract(*_mm(df, [f"{c}_d", c])) for c in axes_names)
                ax_err.plot(df["t"], np.hypot(dx, dy), color=colors[name])
            plotstyle.mark_payload(ax_err, payload_time)
            ax_err.set(xlabel=_TIME_LABEL, ylabel="X-Y error (mm)")
        fig.legend(loc="outside upper center", ncols=len(series) + 1)
    return fig


def _mm(df: pd.DataFrame, columns) -> list[np.ndarray]:
    return [df[c].to_numpy(float) * MM_PER_M for c in columns]


def _leg_columns(prefix: str) -> list[str]:
    return [f"{prefix}{leg}" for leg in LEGS]


def _check(series: Mapping[str, pd.DataFrame], columns) -> None:
    for name, df in series.items():
        require_columns(df, columns, f"{name} time series")
