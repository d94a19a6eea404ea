"""The verdicts' outputs (issue 37 item 6), from the tables of
:mod:`dascs_repro.analysis.verdict_tables`: the win rates with their intervals per level
(``win_rates.png``/``.pdf``, one panel per measure), the Markdown tables
(``verdicts.md``), and the record (``verdicts.json``) beside the runs' tables
(``draws.csv``, ``scenarios.csv``; docs/data-contracts.md)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from dascs_repro.analysis.verdict_tables import MEASURES
from dascs_repro.atomic import atomic_output
from dascs_repro.outputs.plotstyle import COLUMN_WIDTH, new_figure, save, style_context
from dascs_repro.text import markdown_table

__all__ = ["win_rate_figure", "verdicts_markdown", "write_verdicts"]

#: Horizontal spread of the pairs' markers at one level, in level steps.
_SPREAD = 0.6


def win_rate_figure(wins: pd.DataFrame):
    """Per measure a panel: each pair's win rate (first over other) at each level, its
    bootstrap 95 % interval as a bar; 0.5 (even) dashed."""
    levels = list(dict.fromkeys(zip(wins["delay_margin_s"], wins["gain_margin"])))
    pairs = list(dict.fromkeys(zip(wins["first"], wins["other"])))
    offsets = (np.arange(len(pairs)) - (len(pairs) - 1) / 2) * _SPREAD / max(len(pairs), 1)
    with style_context():
        fig = new_figure(1.2 + 1.6 * len(MEASURES), max(COLUMN_WIDTH, 0.55 * len(levels) + 2))
        axes = fig.subplots(len(MEASURES), 1, sharex=True, squeeze=False)[:, 0]
        for ax, measure in zip(axes, MEASURES):
            for k, pair in enumerate(pairs):
                rows = wins[(wins["first"] == pair[0]) & (wins["other"] == pair[1])
                            & (wins["measure"] == measure)]
                x = [levels.index(lv) + offsets[k] for lv in
                     zip(rows["delay_margin_s"], rows["gain_margin"])]
                rate = rows["win_rate"].to_numpy(float)
                err = np.vstack([rate - rows["low"].to_numpy(float),
                                 rows["high"].to_numpy(float) - rate])
                ax.errorbar(x, rate, yerr=err, fmt="o", ms=3, capsize=2, lw=1,
                            label=f"{pair[0]} over {pair[1]}" if ax is axes[0] else None)
            ax.axhline(0.5, color="0.5", ls="--", lw=0.8)
            ax.set_ylim(-0.03, 1.03)
            ax.set_ylabel(f"win rate, {measure}")
            ax.grid(True, axis="y", alpha=0.3)
        axes[-1].set_xticks(range(len(levels)), [f"{d * 1e3:g} ms\n{g:g}" for d, g in levels])
        axes[-1].set_xlim(-0.5, len(levels) - 0.5)
        axes[-1].set_xlabel("matched level: delay margin ≥ (ms), gain margin ≥")
        fig.legend(loc="outside lower center", ncols=2, fontsize="small")
    return fig


def verdicts_markdown(wins: pd.DataFrame, ratios: pd.DataFrame) -> str:
    """Per level a table of the pairs' win rates, failure rates and median ratios over the
    draws, and the ratio on each named scenario."""
    lines = ["Win rate of the first family over the other over the Monte Carlo draws of the "
             "plant (a failed run loses; both failed: a tie), with its bootstrap 95 % "
             "interval; failures: each family's share of failed runs (by the margins' "
             "whole-run verdict); ratio: first / other, the median over the draws both "
             "held, then on each named scenario (below 1: the first is lower; –: a run "
             "failed).", ""]
    names = list(dict.fromkeys(ratios["scenario"])) if len(ratios) else []
    for (d, g), level in wins.groupby(["delay_margin_s", "gain_margin"], sort=False):
        rows = []
        for _, r in level.iterrows():
            on = ratios[(ratios["delay_margin_s"] == d) & (ratios["gain_margin"] == g)
                        & (ratios["first"] == r["first"]) & (ratios["other"] == r["other"])
                        & (ratios["measure"] == r["measure"])].set_index("scenario")["ratio"]
            cells = ["no pick", "", ""] if not r["draws"] else [
                f"{r['win_rate']:.0%} [{r['low']:.0%}, {r['high']:.0%}] of {r['draws']}",
                f"{r['failure_first']:.0%} / {r['failure_other']:.0%}",
                _ratio(r["median_ratio"])]
            rows.append([f"{r['first']} / {r['other']}", _measure(r), *cells,
                         *(_ratio(on.get(n, np.nan)) for n in names)])
        lines += [f"**Delay margin ≥ {d * 1e3:g} ms, gain margin ≥ {g:g}**", ""]
        lines += markdown_table(["first / other", "measure", "win rate [95 %]",
                                 "failures", "median ratio", *names], rows) + [""]
    return "\n".join(lines)


def write_verdicts(draws: pd.DataFrame, scenarios: pd.DataFrame, wins: pd.DataFrame,
                   ratios: pd.DataFrame, record: dict, out_dir) -> list[Path]:
    """draws.csv, scenarios.csv, verdicts.json (``record`` with the two tables),
    verdicts.md and win_rates.png/.pdf in ``out_dir``; the paths written."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name, frame in (("draws.csv", draws), ("scenarios.csv", scenarios)):
        with atomic_output(out_dir / name) as tmp:
            frame.to_csv(tmp, index=False)
        written.append(out_dir / name)
    full = {**record, "win_rates": _records(wins), "scenario_ratios": _records(ratios)}
    with atomic_output(out_dir / "verdicts.json") as tmp:
        tmp.write_text(json.dumps(full, indent=2, sort_keys=True) + "\n")
    with atomic_output(out_dir / "verdicts.md") as tmp:
        tmp.write_text(verdicts_markdown(wins, ratios) + "\n")
    written += [out_dir / "verdicts.json", out_dir / "verdicts.md"]
    return written + save(win_rate_figure(wins), out_dir / "win_rates")


def _measure(row: pd.Series) -> str:
    by = {"ate_mm": "ATE", "mte_mm": "MTE"}[row["picked_by"]]
    return row["measure"] if by == row["measure"] else f"{row['measure']} (picks by {by})"


def _ratio(value) -> str:
    return "–" if pd.isna(value) else f"{value:.2f}"


def _records(frame: pd.DataFrame) -> list[dict]:
    """Rows as JSON objects, NaN as null."""
    return json.loads(frame.to_json(orient="records", double_precision=15))
