"""The figure of a calibration profile (issue 38 item 2): R against the profiled value,
every other parameter refitted at each (:mod:`dascs_repro.search.calibration_profile`).
"""

from __future__ import annotations

from dascs_repro.outputs.plotstyle import COLUMN_WIDTH, new_figure, style_context

__all__ = ["LABELS", "profile_figure"]

#: Axis labels of the profiled parameters.
LABELS = {"beta": "DASCS β, m/s", "reflected_mass": "reflected mass per leg, kg"}


def profile_figure(record: dict):
    """R at each grid value of a profile ``record`` (log abscissa): the points that ran
    as filled circles joined by a line, those whose refit ends with a parameter on its
    range's bound as open circles named in the legend, those that failed as crosses at
    the top; the calibration record's point as a star, at its record's R (that of the
    config it was fitted on).

    Returns
    -------
    matplotlib.figure.Figure
    """
    name = record["profiled"]
    ran = [p for p in record["points"] if not p["failed"]]
    with style_context():
        fig = new_figure(2.6, width=1.4 * COLUMN_WIDTH)
        ax = fig.subplots()
        ax.set_xscale("log")
        ax.plot([p["value"] for p in ran], [p["residual"] for p in ran], "o-", color="#0072b2",
                markersize=4, label="refitted")
        bounded = [p for p in ran if p["on_bound"]]
        if bounded:
            names = sorted({k for p in bounded for k in p["on_bound"]})
            ax.plot([p["value"] for p in bounded], [p["residual"] for p in bounded], "o",
                    markersize=7, markerfacecolor="none", color="#d55e00",
                    label="a refitted value on its bound: " + ", ".join(names))
        failed = [p["value"] for p in record["points"] if p["failed"]]
        if failed:
            ax.plot(failed, [1.0] * len(failed), "x", color="black",
                    transform=ax.get_xaxis_transform(), clip_on=False,
                    label=f"failed ({len(failed)})")
        ax.plot([record["start"][name]], [record["start_residual"]], "*", color="#d62728",
                markersize=9, label=f"{record['start_result']} (R of its record)")
        ax.set_xlabel(LABELS.get(name, name))
        ax.set_ylabel("R (RMS log ours / paper)")
        robust = ", robust" if record["robust"] else ""
        ax.set_title(f"profile of {name}: {record['evaluations_per_point']} evaluations "
                     f"per point{robust}")
        ax.legend(loc="best")
    return fig
