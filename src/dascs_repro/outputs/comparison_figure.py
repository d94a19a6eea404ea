"""The fair comparison's outputs (issue 24), rendered from its table
(``comparison_front.csv``, :mod:`dascs_repro.search.comparison`): the fronts of ATE
against delay margin per family (``fronts.png``/``.pdf``) and each family's best ATE at
matched delay margins (``matched.md``, ``matched.csv``).
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from dascs_repro.atomic import atomic_output
from dascs_repro.outputs.plotstyle import (controller_colors, legend_label, new_figure, save,
                                           style_context)
from dascs_repro.analysis.fronts import VERDICT_MEASURES, matched, verdicts

__all__ = ["fronts_figure", "matched_markdown", "verdicts_markdown", "write_comparison_outputs"]

#: The families that are not in the paper, as the legends and the table say.
NOT_IN_PAPER = ("PID", "PID_FF")


def fronts_figure(table: pd.DataFrame):
    """ATE (mm, log) against delay margin (ms) of every robust candidate with a margin,
    per family; the front joined by a line, the others as open markers."""
    with style_context():
        fig = new_figure(2.8)
        ax = fig.add_subplot()
        families = list(dict.fromkeys(table["controller"]))
        colors = controller_colors(families)
        for family in families:
            rows = table[(table["controller"] == family) & table["robust"]
                         & table["delay_margin_s"].notna()]
            on = rows[rows["on_front"]].sort_values("delay_margin_s")
            off = rows[~rows["on_front"]]
            label = legend_label(family, NOT_IN_PAPER)
            ax.plot(on["delay_margin_s"] * 1e3, on["ate_mm"], "o-", color=colors[family],
                    label=label, markersize=4)
            ax.plot(off["delay_margin_s"] * 1e3, off["ate_mm"], "o", color=colors[family],
                    markerfacecolor="none", markersize=4)
        ax.set_yscale("log")
        ax.set_xlabel("delay margin: largest actuator lag survived, ms")
        ax.set_ylabel("ATE on the paper scenario, mm")
        ax.legend(fontsize="small")
        ax.grid(True, which="both", alpha=0.3)
    return fig


def matched_markdown(best: pd.DataFrame, delay_margins) -> str:
    """The matched-margin table as Markdown: ATE (MTE) in mm per family and margin."""
    head = "| family | " + " | ".join(f"delay margin ≥ {d * 1e3:g} ms" for d in delay_margins)
    lines = [head + " |", "|---" * (len(delay_margins) + 1) + "|"]
    for _, row in best.iterrows():
        name = row["controller"] + (" (not in the paper)" if row["controller"] in NOT_IN_PAPER
                                    else "")
        cells = []
        for d in delay_margins:
            ate = row[f"ate_mm@{d * 1e3:g}ms"]
            cells.append("–" if pd.isna(ate) else
                         f"{ate:.3g} ({row[f'mte_mm@{d * 1e3:g}ms']:.3g}), "
                         f"#{int(row[f'candidate@{d * 1e3:g}ms'])}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return ("Each family's least ATE (its MTE in brackets), mm, on the paper scenario, among "
            "candidates that pass the robustness set with at least that delay margin; "
            "#: the candidate in comparison_front.csv.\n\n" + "\n".join(lines) + "\n")


def verdicts_markdown(table: pd.DataFrame, delay_margins, pairs: dict) -> str:
    """Each verdict pair (name -> {first, other} families) at each margin and measure."""
    lines = []
    for name, pair in pairs.items():
        found = verdicts(table, delay_margins, pair["first"], pair["other"])
        lines += [f"**{name}** ({', '.join(pair['first'])} against {', '.join(pair['other'])}; "
                  "each side's best robust candidate with at least that delay margin; "
                  "ratio: the other's / the first's, above 1 the first is better)", "",
                  "| delay margin ≥ | " + " | ".join(m for m, _, _ in VERDICT_MEASURES) + " |",
                  "|---" * (len(VERDICT_MEASURES) + 1) + "|"]
        for d, rows in found.groupby("delay_margin_s", sort=False):
            cells = [("untested" if r["verdict"] == "untested" else
                      f"{r['verdict']}: {r['first_best_mm']:.3g} ({r['first_family']}) against "
                      f"{r['other_best_mm']:.3g} ({r['other_family']}), ×{r['ratio']:.2f}")
                     for _, r in rows.iterrows()]
            lines.append(f"| {d * 1e3:g} ms | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def write_comparison_outputs(table: pd.DataFrame, delay_margins, out_dir,
                             pairs: dict | None = None) -> None:
    """fronts.png/.pdf, matched.csv and matched.md (with the verdicts of ``pairs``) in
    ``out_dir``."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    save(fronts_figure(table), out_dir / "fronts")
    best = matched(table, delay_margins)
    with atomic_output(out_dir / "matched.csv") as tmp:
        best.to_csv(tmp, index=False)
    with atomic_output(out_dir / "matched.md") as tmp:
        tmp.write_text(matched_markdown(best, delay_margins) + "\n"
                       + verdicts_markdown(table, delay_margins, pairs or {}))
