"""Figures of a study (results/studies/{study}/): each metric against the varied value,
or, for a two-key grid, a heat map of the SMRAC/DASCS ratio.

Failed points are drawn as crosses (at the bottom of a metric panel, over a heat-map
cell); the base scenario's value of the varied key -- the paper's operating point for a
study of ``paper`` -- is marked on each figure.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm
from matplotlib.patches import Rectangle
from matplotlib.ticker import FuncFormatter, LogFormatter, NullFormatter, NullLocator

from dascs_repro.control.contract import is_paper_type
from dascs_repro.outputs import plotstyle
from dascs_repro.text import significant
from dascs_repro.studies.plan import StudyPlan, figure_layout, figure_stems
from dascs_repro.studies.summary import RATIO, param_column

__all__ = ["METRICS", "make_study_figures"]

#: Metric column -> axis label.
METRICS = {"ate_mm": "ATE: mean |q_e| (mm)", "mte_mm": "MTE: max |q_e| (mm)",
           "ase": r"ASE: mean $|\varepsilon|$ ($\times 10^{-3}$)",
           "mse": r"MSE: max $|\varepsilon|$ ($\times 10^{-3}$)"}
#: A range of varied values this wide (max/min of the positive values) gets a log axis.
LOG_RANGE = 20.0
#: Where one metric panel's values span this ratio or more, every metric panel gets a log
#: y axis: a controller several times above the others (the config's PID) would otherwise
#: squash their curves onto the panels' floor.
METRIC_LOG_RANGE = 5.0
#: Keys shown in other units than the config's SI: key -> (factor, unit).
DISPLAY_UNITS = {"sensor_noise.position_std": (1e6, "µm"), "sensor_noise.velocity_std": (1e3, "mm/s"),
                 "sample_period": (1e3, "ms"), "solver.step": (1e3, "ms"),
                 "plant.actuator_time_constant": (1e3, "ms"), "payload.mass": (1.0, "kg"),
                 "payload.time": (1.0, "s"), "plant.platform.mass": (1.0, "kg"),
                 "controllers.DASCS.alpha": (1.0, "1/s"), "controllers.DASCS.beta": (1.0, "m/s"),
                 "plant.friction.coulomb": (1.0, "N"), "plant.friction.viscous": (1.0, "N s/m"),
                 "plant.actuator.rotor_inertia": (1e7, "g cm²")}
#: Mantissas of the candidate colour-bar ticks of a log scale, sparsest first: a colour
#: bar takes the first set that puts at least _MIN_COLORBAR_TICKS inside its range.
_LOG_TICK_MANTISSAS = ((1, 2, 5), (1, 1.5, 2, 3, 5, 7), (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 9),
                       tuple(np.round(np.arange(1.0, 10.0, 0.1), 1)))
_MIN_COLORBAR_TICKS = 4
#: A log metric axis takes the sparsest mantissa set whose ticks around its points (from
#: the one at or below the least to the one at or above the greatest) number this many.
_MIN_AXIS_TICKS = 3
#: Padding of such an axis beyond those two ticks, as a fraction of its decades.
_AXIS_PAD = 0.03
#: Marker size of a category study's points (not joined: no line to follow).
_CATEGORY_MARKER = 5
#: Significant digits of a heat map's cell labels: at least, at most (_label_digits).
_CELL_DIGITS = (2, 4)
_CELL_FONT_SIZE = 5.5
_FAILED_STYLE = {"marker": "x", "linestyle": "none", "markersize": 5, "markeredgewidth": 1.2}
_BASE_STYLE = {"color": "0.3", "linestyle": "--", "linewidth": 0.8}


def make_study_figures(plan: StudyPlan, spec: dict, points: pd.DataFrame,
                       out_dir: str | os.PathLike) -> list[Path]:
    """Write the study's figures to ``out_dir``; returns the files (PDF before PNG)."""
    layout = figure_layout(plan, spec)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    if layout == "grid":
        fig = _ratio_maps(plan, spec, points)
    else:
        fig = _metric_panels(plan, spec, points, layout)
    return plotstyle.save(fig, out_dir / figure_stems(layout)[0])


def _x_key(plan: StudyPlan, spec: dict) -> str:
    """The key drawn on the x axis: the first scalar key of the (first) axis."""
    axis = spec["values"] if "values" in spec else spec["grid"][0] if "grid" in spec \
        else spec["random"]["ranges"]
    scalar = [k for k in axis if not isinstance(plan.values[0].get(k), (list, dict))]
    return (scalar or list(axis))[0]


def _positions(values: list, factor: float = 1.0) -> tuple[np.ndarray, list[str] | None]:
    """Numeric x of each value (times ``factor``), or category positions and their
    labels for strings."""
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return np.asarray(values, dtype=float) * factor, None
    labels = list(dict.fromkeys(map(str, values)))
    return np.array([labels.index(str(v)) for v in values], dtype=float), labels


def _scale_axis(ax, values: np.ndarray, axis: str, even_steps: bool = False,
                log_range: float = LOG_RANGE) -> None:
    """Log (symlog if 0 is a value) where the positive values span ``log_range`` or more,
    ticks labelled as plain numbers (0.2, 1, 10); a symlog axis of values >= 0 starts just
    below 0 (not at -10^0, where matplotlib's margins put it).

    ``even_steps`` (the varied values of a heat map): the symlog's linear part, from 0 to
    the smallest positive value, is as long as the median step between the positive
    values on the log scale, so that 0 sits one ordinary step below them rather than a
    decade.
    """
    finite = values[np.isfinite(values)]
    positive = finite[finite > 0]
    if len(positive) < 2 or _span(values) < log_range:
        return
    setter = ax.set_xscale if axis == "x" else ax.set_yscale
    if np.any(finite <= 0):
        options = {"linthresh": float(positive.min())}
        if even_steps:
            step = float(np.median(np.diff(np.log10(np.unique(positive)))))
            options["linscale"] = step * (1 - 1 / 10)   # matplotlib's linscale_adj = step
        setter("symlog", **options)
        if finite.min() >= 0:
            (ax.set_xlim if axis == "x" else ax.set_ylim)(-0.25 * options["linthresh"], None)
    else:
        setter("log")
    ticks = ax.xaxis if axis == "x" else ax.yaxis
    ticks.set_major_formatter(_PlainLogFormatter())
    ticks.set_minor_formatter(_PlainLogFormatter(labelOnlyBase=False))


class _PlainLogFormatter(LogFormatter):
    """matplotlib's choice of which log ticks get a label, each written as a plain number
    (0.06, 1, 20) where matplotlib writes 6e-01 (it overrides LogFormatter's one
    number-spelling method)."""

    def _num_to_string(self, x, vmin, vmax):
        return f"{x:g}"


def _span(values: np.ndarray) -> float:
    """max/min of the finite positive values (1 with fewer than two)."""
    positive = values[np.isfinite(values) & (values > 0)]
    return float(positive.max() / positive.min()) if len(positive) >= 2 else 1.0


def _base_value(plan: StudyPlan, key: str):
    """The base's value of a varied key; a base without one (null: no noise, no lag) is
    at 0 where 0 is one of the study's values."""
    base = plan.base_values.get(key)
    if base is None and any(v.get(key) == 0 for v in plan.values):
        return 0.0
    return base


def _base_label(spec: dict) -> str:
    return ("the config's value in scenario `paper`" if spec["base"] == "paper"
            else f"the base scenario's ({spec['base']})")


def _metric_panels(plan: StudyPlan, spec: dict, points: pd.DataFrame, layout: str):
    key = _x_key(plan, spec)
    column = param_column(key)
    factor, unit = DISPLAY_UNITS.get(key, (1.0, ""))
    colors = plotstyle.controller_colors(plan.controllers)
    # those not the paper's (the PID, one's own), by type, say so in the legend
    context = {c for (_, c), rc in plan.run_configs.items()
               if not is_paper_type(rc["controller_config"]["type"])}
    with plotstyle.style_context():
        fig = plotstyle.new_figure(4.4, width=2 * plotstyle.COLUMN_WIDTH)
        axes = fig.subplots(2, 2, sharex=True)
        x_all, labels = _positions(points[column].tolist(), factor)
        log_y = max(_span(points[metric].to_numpy(float)) for metric in METRICS) >= METRIC_LOG_RANGE
        for ax, (metric, label) in zip(axes.flat, METRICS.items()):
            for k, controller in enumerate(plan.controllers):
                rows = points[points["controller"] == controller]
                x, _ = _positions(rows[column].tolist(), factor) if labels is None else (
                    np.array([labels.index(str(v)) for v in rows[column]], float), None)
                y = rows[metric].to_numpy(float)
                ok = rows["status"].to_numpy() == "ok"
                name = plotstyle.legend_label(controller, context)
                if layout == "random":
                    ax.plot(x[ok], y[ok], "o", color=colors[controller], markersize=3,
                            label=name)
                else:
                    order = np.argsort(x[ok], kind="stable")
                    means = pd.Series(y[ok][order]).groupby(x[ok][order]).mean()
                    # categories (strings) have no order between them: markers only
                    ax.plot(means.index, means.to_numpy(), "o" if labels else "o-",
                            color=colors[controller],
                            markersize=_CATEGORY_MARKER if labels else 3, label=name)
                    if len(means) < ok.sum():  # replicates (seeds): every run as a dot
                        ax.plot(x[ok], y[ok], ".", color=colors[controller], alpha=0.5)
                if (~ok).any():  # each controller's crosses on their own height
                    ax.plot(x[~ok], np.full((~ok).sum(), 0.03 + 0.045 * k),
                            color=colors[controller], transform=ax.get_xaxis_transform(),
                            label=f"{controller} failed", **_FAILED_STYLE)
            ax.set_ylabel(label)
            if log_y:
                _scale_axis(ax, points[metric].to_numpy(float), "y", log_range=1.0)
                _label_every_point(ax, points[metric].to_numpy(float))
            base = _base_value(plan, key)
            shown = base if labels is not None or base is None else base * factor
            _mark_base(ax, shown, labels, _base_label(spec))
        for ax in axes[1]:
            ax.set_xlabel(_axis_label(key) + (" (random samples)" if layout == "random" else ""))
            if labels is not None:
                ax.set_xticks(range(len(labels)), labels)
                ax.set_xlim(-0.5, len(labels) - 0.5)
        if labels is None:
            _scale_axis(axes[0, 0], x_all, "x")
        fig.suptitle(f"Study {plan.name}: {spec['description']}", fontsize="medium")
        handles, names = _unique_legend(axes)
        fig.legend(handles, names, loc="outside lower center", ncols=min(len(names), 4))
    return fig


def _mark_base(ax, base, labels, label: str) -> None:
    if base is None:
        return
    if labels is not None:
        if str(base) not in labels:
            return
        base = labels.index(str(base))
    if isinstance(base, (int, float)) and math.isfinite(base):
        ax.axvline(base, label=label, **_BASE_STYLE)


def _axis_label(key: str, note: str = "") -> str:
    """``key (unit)``, with ``note`` (the scale) beside the unit: ``key (1/s; log scale)``."""
    inside = "; ".join(filter(None, (DISPLAY_UNITS.get(key, (1.0, ""))[1], note)))
    return f"{key} ({inside})" if inside else key


def _tick(key: str, value) -> str:
    return f"{value * DISPLAY_UNITS.get(key, (1.0, ''))[0]:g}"


def _unique_legend(axes):
    handles, names = [], []
    for ax in axes.flat:
        for h, n in zip(*ax.get_legend_handles_labels()):
            if n not in names:
                handles.append(h)
                names.append(n)
    return handles, names


def _ratio_maps(plan: StudyPlan, spec: dict, points: pd.DataFrame):
    """Heat maps over the grid: SMRAC/DASCS ratio of ATE and of ASE (or, without both
    controllers, the first controller's ATE and ASE); failed cells crossed.

    Each axis places the varied values at their true spacing (linear, or log where they
    span :data:`LOG_RANGE` or more, symlog when 0 is one of them), each cell reaching
    halfway to its neighbours; the cells print their value with as many digits as tell
    them apart (:func:`_label_digits`), and the colour bar has labelled ticks across its
    range (:func:`_colorbar_ticks`).
    """
    axis_keys = [next(iter(axis)) for axis in spec["grid"]]
    rows_values = _sorted_values(spec["grid"][0][axis_keys[0]])
    col_values = _sorted_values(spec["grid"][1][axis_keys[1]])
    by_point = {c: points[points["controller"] == c].set_index("point") for c in plan.controllers}
    ratio = set(RATIO) <= set(plan.controllers)
    with plotstyle.style_context():
        fig = plotstyle.new_figure(3.4, width=2 * plotstyle.COLUMN_WIDTH)
        axes = fig.subplots(1, 2)
        for ax, metric in zip(axes, ("ate_mm", "ase")):
            grid = np.full((len(rows_values), len(col_values)), np.nan)
            failed = np.zeros(grid.shape, bool)
            for index, values in enumerate(plan.values):
                i = rows_values.index(values[axis_keys[0]])
                j = col_values.index(values[axis_keys[1]])
                name = plan.point_name(index)
                if ratio:
                    a, b = (by_point[c].loc[name] for c in RATIO)
                    grid[i, j] = a[metric] / b[metric]
                    failed[i, j] = "failed" in (a["status"], b["status"])
                else:
                    r = by_point[plan.controllers[0]].loc[name]
                    grid[i, j], failed[i, j] = r[metric], r["status"] == "failed"
            finite = grid[np.isfinite(grid) & (grid > 0) & ~failed]
            if ratio and finite.size:
                bound = max(finite.max(), 1 / finite.min())
                norm = LogNorm(1 / bound, bound)
                cmap = "RdBu"
            else:
                norm = LogNorm(finite.min(), finite.max()) if finite.size else None
                cmap = "viridis"
            x, x_edges, x_note = _axis_cells(ax, "x", axis_keys[1], col_values)
            y, y_edges, y_note = _axis_cells(ax, "y", axis_keys[0], rows_values)
            shown = np.ma.masked_invalid(np.where(failed, np.nan, grid))
            image = ax.pcolormesh(x_edges, y_edges, shown, cmap=cmap, norm=norm)
            digits = _label_digits(grid[np.isfinite(grid) & ~failed])
            for i in range(grid.shape[0]):
                for j in range(grid.shape[1]):
                    if failed[i, j]:
                        ax.plot(x[j], y[i], color="black", **_FAILED_STYLE)
                    elif np.isfinite(grid[i, j]):
                        dark = sum(image.to_rgba(grid[i, j])[:3]) < 1.5
                        ax.text(x[j], y[i], significant(grid[i, j], digits), ha="center",
                                va="center", fontsize=_CELL_FONT_SIZE,
                                color="white" if dark else "black")
            base = [_base_value(plan, k) for k in axis_keys]
            if base[0] in rows_values and base[1] in col_values:
                i, j = rows_values.index(base[0]), col_values.index(base[1])
                ax.add_patch(Rectangle((x_edges[j], y_edges[i]), x_edges[j + 1] - x_edges[j],
                                       y_edges[i + 1] - y_edges[i], fill=False,
                                       edgecolor="black", linewidth=1.6,
                                       label=f"{_base_label(spec)} (framed)"))
            ax.set_xticks(x, [_tick(axis_keys[1], v) for v in col_values])
            ax.set_yticks(y, [_tick(axis_keys[0], v) for v in rows_values])
            ax.xaxis.set_minor_locator(NullLocator())
            ax.yaxis.set_minor_locator(NullLocator())
            ax.set(xlabel=_axis_label(axis_keys[1], x_note),
                   ylabel=_axis_label(axis_keys[0], y_note))
            ax.grid(False)
            what = "ATE" if metric == "ate_mm" else "ASE"
            ax.set_title(f"{RATIO[0]}/{RATIO[1]} {what} ratio (> 1: DASCS better)" if ratio
                         else f"{plan.controllers[0]} {what}")
            bar = fig.colorbar(image, ax=ax, shrink=0.9)
            if norm is not None:
                bar.set_ticks(_colorbar_ticks(norm.vmin, norm.vmax))
            bar.ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            bar.ax.yaxis.set_minor_formatter(NullFormatter())
        fig.suptitle(f"Study {plan.name}: {spec['description']} (x: failed)", fontsize="medium")
        handles, names = _unique_legend(np.asarray(axes))
        if handles:
            fig.legend(handles, names, loc="outside lower center")
    return fig


def _sorted_values(values: list) -> list:
    """A grid axis's distinct values, in increasing order when they are numbers."""
    distinct = list(dict.fromkeys(values))
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in distinct):
        return sorted(distinct)
    return distinct


def _axis_cells(ax, axis: str, key: str, values: list) -> tuple[np.ndarray, np.ndarray, str]:
    """Where the cells of one grid axis go: the values' positions (data coordinates, in
    the key's display unit), the cells' edges, and a note on the scale for the label.

    Numbers keep their true spacing: the axis is linear, or log (symlog when 0 is among
    them: 0 one median step below the smallest positive value) where they span
    :data:`LOG_RANGE` or more (:func:`_scale_axis`); each edge lies halfway, on that scale, between two
    values, and the outer cells are as wide as their neighbours' half-gaps. Strings (and
    a single value) get evenly spaced cells.
    """
    factor = DISPLAY_UNITS.get(key, (1.0, ""))[0]
    positions, labels = _positions(values, factor)
    if labels is not None or len(values) < 2:
        positions = np.arange(len(values), dtype=float)
        return positions, np.arange(len(values) + 1, dtype=float) - 0.5, ""
    _scale_axis(ax, positions, axis, even_steps=True)
    scale = ax.get_xscale() if axis == "x" else ax.get_yscale()
    transform = (ax.xaxis if axis == "x" else ax.yaxis).get_transform()
    t = transform.transform(positions)
    mids = (t[1:] + t[:-1]) / 2
    edges_t = np.concatenate([[2 * t[0] - mids[0]], mids, [2 * t[-1] - mids[-1]]])
    edges = transform.inverted().transform(edges_t)
    note = {"linear": "", "log": "log scale",
            "symlog": f"log scale above {positions[positions > 0].min():g}"}[scale]
    (ax.set_xlim if axis == "x" else ax.set_ylim)(edges[0], edges[-1])
    return positions, edges, note


def _label_digits(values: np.ndarray, most: int = _CELL_DIGITS[1]) -> int:
    """Significant digits of the cell labels: the fewest (from :data:`_CELL_DIGITS`)
    that print every two values differing at ``most`` digits differently."""
    distinct = {significant(v, most) for v in values}
    for digits in range(_CELL_DIGITS[0], most):
        if len({significant(float(v), digits) for v in distinct}) == len(distinct):
            return digits
    return most


def _label_every_point(ax, values: np.ndarray) -> None:
    """A log y axis labelled so that every point can be read: major ticks (plain
    numbers, minor ticks unlabelled) from :func:`_bracketing_ticks` of the finite positive
    ``values``, the axis reaching just beyond the outer two. A symlog axis (0 among the
    values) keeps matplotlib's ticks."""
    positive = values[np.isfinite(values) & (values > 0)]
    if ax.get_yscale() != "log" or not positive.size:
        return
    ticks = _bracketing_ticks(float(positive.min()), float(positive.max()))
    pad = _AXIS_PAD * math.log10(ticks[-1] / ticks[0])
    ax.set_yticks(ticks, [f"{t:g}" for t in ticks])
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_ylim(ticks[0] / 10**pad, ticks[-1] * 10**pad)


def _bracketing_ticks(low: float, high: float) -> list[float]:
    """The ticks of the sparsest of :data:`_LOG_TICK_MANTISSAS` from its last tick at or
    below ``low`` to its first at or above ``high`` (a tick's neighbours too where both
    are that tick), if they are at least :data:`_MIN_AXIS_TICKS`; else those of the
    densest."""
    for mantissas in _LOG_TICK_MANTISSAS:
        ticks = _mantissa_ticks(mantissas, low, high)
        first = max(i for i, t in enumerate(ticks) if t <= low)
        last = min(i for i, t in enumerate(ticks) if t >= high)
        if first == last:
            first, last = first - 1, last + 1
        inside = ticks[first:last + 1]
        if len(inside) >= _MIN_AXIS_TICKS:
            break
    return inside


def _mantissa_ticks(mantissas, vmin: float, vmax: float) -> list[float]:
    """Every m 10^e (m of ``mantissas``) from the decade below ``vmin`` to the one above
    ``vmax``, rounded to 3 digits, increasing."""
    decades = range(math.floor(math.log10(vmin)) - 1, math.ceil(math.log10(vmax)) + 1)
    return sorted({float(f"{m * 10.0**e:.3g}") for e in decades for m in mantissas})


def _colorbar_ticks(vmin: float, vmax: float) -> list[float]:
    """Ticks of a log colour bar: the sparsest of :data:`_LOG_TICK_MANTISSAS` that puts
    at least :data:`_MIN_COLORBAR_TICKS` inside [vmin, vmax]; a range too narrow for any
    gets that many evenly spaced on the log scale, rounded to 2 digits."""
    for mantissas in _LOG_TICK_MANTISSAS:
        ticks = [v for v in _mantissa_ticks(mantissas, vmin, vmax) if vmin <= v <= vmax]
        if len(ticks) >= _MIN_COLORBAR_TICKS:
            return ticks
    even = np.geomspace(vmin, vmax, _MIN_COLORBAR_TICKS)
    return sorted({float(f"{v:.2g}") for v in even if vmin <= float(f"{v:.2g}") <= vmax})
