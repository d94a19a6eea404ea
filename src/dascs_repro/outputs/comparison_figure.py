"""The fair comparison's outputs (issue 24), rendered from its table
(``comparison_front.csv``, :mod:`dascs_repro.search.comparison`): the fronts of ATE
against delay margin per family (``fronts.png``/``.pdf``) and each family's best ATE at
matched delay and gain margins, with the verdicts (``matched.md``, ``matched.csv``).
A table of the equal-effort comparison (issue 37: columns ``on_front_mte`` and
``effort_hf_n``) also gets the fronts of MTE (``fronts_mte.png``/``.pdf``) and the
matched tables picked by MTE, the nominal effort beside each pick.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

from dascs_repro.atomic import atomic_output
from dascs_repro.outputs.plotstyle import (COLUMN_WIDTH, controller_colors, legend_label,
                                           new_figure, save, style_context)
from dascs_repro.analysis.fronts import VERDICT_MEASURES, matched, verdicts
from dascs_repro.text import markdown_table

__all__ = ["fronts_figure", "matched_markdown", "verdicts_markdown", "write_comparison_outputs"]

#: The families that are not in the paper, as the legends and the table say.
NOT_IN_PAPER = ("PID", "PID_FF")
#: The legend's words for the filled and the hollow markers.
_FRONT_TEXT = "filled, joined: the family's front"
_BEATEN_TEXT = "hollow: one of the family has a lower ATE\nand a larger margin"
#: measure -> its name and its front's column in the table.
MEASURES = {"ate_mm": ("ATE", "on_front"), "mte_mm": ("MTE", "on_front_mte")}
#: A family's legend entry when its front is a single candidate.
_ONE_POINT = ", front of one point"
#: Mantissas of the labelled ATE ticks (mm).
_ATE_TICK_MANTISSAS = (1.0, 2.0, 5.0)
#: The delay margin's axis: the committed run of issue 24 measured a first-order lag; an
#: equal-effort table (with ``on_front_mte``, issue 37) comes from the rerun on issue
#: 36's transport delay.
_DELAY_LABEL = {False: "delay margin: largest actuator lag survived for 60 s, ms",
                True: "delay margin: largest transport delay survived, ms"}
#: Labelled delay margins of the figure, ms.
_DELAY_TICKS_MS = (0.5, 1, 1.5, 2, 3, 5, 10, 20, 30, 50)


def fronts_figure(table: pd.DataFrame, gain_margin: float = 1.0, measure: str = "ate_mm"):
    """``measure`` (:data:`MEASURES`: ATE or MTE, mm, log) against delay margin (ms) of
    every robust candidate with a margin, per family; the front
    (:func:`~dascs_repro.analysis.fronts.front`) as filled markers
    joined by a line, the candidates it beats as hollow markers (the legend says which
    is which); a front of one point is named so in its family's legend entry. A black
    square around the config's own point, a black cross on those whose gain margin is
    below ``gain_margin``."""
    measure_name, on_front = MEASURES[measure]
    with style_context():
        fig = new_figure(3.6, width=1.5 * COLUMN_WIDTH)
        ax = fig.add_subplot()
        families = list(dict.fromkeys(table["controller"]))
        colors = controller_colors(families)
        shown = table[table["robust"] & table["delay_margin_s"].notna()]
        for family in families:
            rows = shown[shown["controller"] == family]
            on = rows[rows[on_front]].sort_values("delay_margin_s")
            off = rows[~rows[on_front]]
            label = legend_label(family, NOT_IN_PAPER)
            if len(on) == 1:
                label += _ONE_POINT
            ax.plot(on["delay_margin_s"] * 1e3, on[measure], "o-", color=colors[family],
                    label=label, markersize=4)
            ax.plot(off["delay_margin_s"] * 1e3, off[measure], "o", color=colors[family],
                    markerfacecolor="none", markersize=4)
        for text, face in ((_FRONT_TEXT, "black"),
                           (_BEATEN_TEXT.replace("ATE", measure_name), "none")):
            ax.plot([], [], "o", color="black", markerfacecolor=face, markersize=4,
                    label=text)
        own = shown[shown["candidate"] == 0]
        ax.plot(own["delay_margin_s"] * 1e3, own[measure], "s", markersize=8,
                markerfacecolor="none", markeredgecolor="black", linestyle="none",
                label="the config's point (candidate 0)")
        weak = shown[shown["gain_margin"] < gain_margin]
        if gain_margin > 1.0 and len(weak):
            ax.plot(weak["delay_margin_s"] * 1e3, weak[measure], "x", color="black",
                    markersize=4, linestyle="none", label=f"gain margin below {gain_margin:g}")
        for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y")):
            getattr(ax, f"set_{name}scale")("log")
            axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            axis.set_minor_formatter(NullFormatter())
        # 1, 2 and 5 of every decade labelled: the ATEs span 0.02-10 mm
        ax.yaxis.set_major_locator(LogLocator(subs=_ATE_TICK_MANTISSAS))
        ax.set_xticks([t for t in _DELAY_TICKS_MS if t <= 1.1 * shown["delay_margin_s"].max() * 1e3])
        ax.set_xlabel(_DELAY_LABEL["on_front_mte" in table])
        ax.set_ylabel(f"{measure_name} on the paper scenario, mm")
        ax.grid(True, which="both", alpha=0.3)
        fig.legend(loc="outside lower center", ncols=2, fontsize="small")
    return fig


def matched_markdown(table: pd.DataFrame, delay_margins, gain_margins=(1.0,),
                     measure: str = "ate_mm") -> str:
    """The matched-margin tables as Markdown, one per gain margin: ATE (MTE) in mm per
    family and delay margin of the candidate of least ``measure``; with the table's
    ``effort_hf_n``, that candidate's nominal effort beside."""
    effort = "effort_hf_n" in table
    picked = "ATE" if measure == "ate_mm" else f"{MEASURES[measure][0]} (its ATE first)"
    beside = "its MTE in brackets" + (
        "; then its nominal effort, the largest leg's RMS force above the effort cut-off, N"
        if effort else "")
    lines = [f"Each family's least {picked} ({beside}), mm, on the paper scenario, among "
             "candidates that pass the robustness set with at least that delay margin and "
             "gain margin (1: none asked); #: the candidate in comparison_front.csv.", ""]
    for g in gain_margins:
        rows = []
        for _, row in matched(table, delay_margins, g, measure).iterrows():
            cells = []
            for d in delay_margins:
                at = f"{d * 1e3:g}ms"
                ate = row[f"ate_mm@{at}"]
                extra = "" if not effort or pd.isna(ate) else \
                    f"; {_effort_of(table, row['controller'], row[f'candidate@{at}']):.3g} N"
                cells.append("–" if pd.isna(ate) else
                             f"{ate:.3g} ({row[f'mte_mm@{at}']:.3g}{extra}), "
                             f"#{int(row[f'candidate@{at}'])}")
            rows.append([legend_label(row["controller"], NOT_IN_PAPER), *cells])
        lines += markdown_table([f"family, gain margin ≥ {g:g}",
                                 *(f"delay margin ≥ {d * 1e3:g} ms" for d in delay_margins)],
                                rows) + [""]
    return "\n".join(lines)


def _effort_of(table: pd.DataFrame, family: str, candidate) -> float:
    row = table[(table["controller"] == family) & (table["candidate"] == int(candidate))]
    return float(row["effort_hf_n"].iloc[0])


def verdicts_markdown(table: pd.DataFrame, delay_margins, pairs: dict,
                      gain_margins=(1.0,)) -> str:
    """Each verdict pair (name -> {first, other} families) at each pair of margins and
    for each measure."""
    lines = []
    for name, pair in pairs.items():
        found = verdicts(table, delay_margins, pair["first"], pair["other"], gain_margins)
        lines += [f"**{name}** ({', '.join(pair['first'])} against {', '.join(pair['other'])}; "
                  "each side's best robust candidate with at least those margins; "
                  "ratio: the other's / the first's, above 1 the first is better)", ""]
        table_rows = []
        for (g, d), rows in found.groupby(["gain_margin", "delay_margin_s"], sort=False):
            cells = [("untested" if r["verdict"] == "untested" else
                      f"{r['verdict']}: {r['first_best_mm']:.3g} ({r['first_family']}) against "
                      f"{r['other_best_mm']:.3g} ({r['other_family']}), ×{r['ratio']:.2f}")
                     for _, r in rows.iterrows()]
            table_rows.append([f"{g:g}, {d * 1e3:g} ms", *cells])
        lines += markdown_table(["gain margin ≥, delay margin ≥",
                                 *(m for m, _, _ in VERDICT_MEASURES)], table_rows) + [""]
    return "\n".join(lines)


def write_comparison_outputs(table: pd.DataFrame, delay_margins, out_dir,
                             pairs: dict | None = None, gain_margins=(1.0,)) -> None:
    """fronts.png/.pdf (crossing the candidates below the least gain margin that asks
    something, above 1), matched.csv (one row per family and gain margin) and matched.md
    (with the verdicts of ``pairs``) in ``out_dir``; with the table's ``on_front_mte``,
    also fronts_mte.png/.pdf and matched.md's tables picked by MTE."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    marked = min((g for g in gain_margins if g > 1.0), default=1.0)
    save(fronts_figure(table, marked), out_dir / "fronts")
    measures = [m for m, (_, column) in MEASURES.items() if column in table]
    for measure in measures[1:]:
        save(fronts_figure(table, marked, measure), out_dir / f"fronts_{measure[:3]}")
    best = pd.concat([matched(table, delay_margins, g) for g in gain_margins],
                     ignore_index=True)
    with atomic_output(out_dir / "matched.csv") as tmp:
        best.to_csv(tmp, index=False)
    with atomic_output(out_dir / "matched.md") as tmp:
        tmp.write_text("\n".join(matched_markdown(table, delay_margins, gain_margins, m)
                                 for m in measures) + "\n"
                       + verdicts_markdown(table, delay_margins, pairs or {}, gain_margins))
