"""What a rerun of the fair comparison changed (issue 36 item 6: the verdicts before and
after, each one that changed and why), from two of its tables
(:mod:`dascs_repro.search.comparison`, ``comparison_front.csv``): every verdict of
:func:`~dascs_repro.analysis.fronts.verdicts` in both, with the candidates each side's
best is, and the margins of every candidate that both tables hold."""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from dascs_repro.analysis.fronts import VERDICT_MEASURES, best_candidate, verdicts
from dascs_repro.text import markdown_table, significant

__all__ = ["IDENTITY", "margin_changes", "verdict_changes", "diff_page"]

#: A candidate is the same in both tables when these agree (its family, its number and
#: the config values it sets: a refinement may number its ends differently).
IDENTITY = ["controller", "candidate", "overrides"]
_MEASURED = ["robust", "ate_mm", "delay_margin_s", "gain_margin"]


def margin_changes(before: pd.DataFrame, after: pd.DataFrame) -> pd.DataFrame:
    """Each candidate both tables hold (by :data:`IDENTITY`): whether it is robust, its
    ATE and its two margins, ``_before`` and ``_after``, in the order of ``after``."""
    return after[IDENTITY + _MEASURED].merge(before[IDENTITY + _MEASURED], on=IDENTITY,
                                             suffixes=("_after", "_before"))


def verdict_changes(before: pd.DataFrame, after: pd.DataFrame, pairs: Mapping,
                    delay_margins, gain_margins) -> pd.DataFrame:
    """Per pair of ``pairs`` (name -> {first, other}: families), gain margin, delay margin
    and measure: the verdict, ratio and both sides' best candidates (``FAMILY/number``)
    in each table, whether the verdict changed, and why (:func:`_why`)."""
    rows = []
    for name, pair in pairs.items():
        sides = {"first": pair["first"], "other": pair["other"]}
        old, new = (verdicts(t, delay_margins, pair["first"], pair["other"], gain_margins)
                    for t in (before, after))
        for (_, o), (_, n) in zip(old.iterrows(), new.iterrows()):
            column = dict((m, c) for m, c, _ in VERDICT_MEASURES)[n["measure"]]
            picks = {when: {side: _pick(table, families, column, n["delay_margin_s"],
                                        n["gain_margin"]) for side, families in sides.items()}
                     for when, table in (("before", before), ("after", after))}
            changed = (o["verdict"], _rounded(o["ratio"])) != (n["verdict"], _rounded(n["ratio"]))
            rows.append({
                "pair": name, "gain_margin": n["gain_margin"],
                "delay_margin_s": n["delay_margin_s"], "measure": n["measure"],
                "verdict_before": o["verdict"], "ratio_before": o["ratio"],
                "picks_before": _picks_text(picks["before"]),
                "verdict_after": n["verdict"], "ratio_after": n["ratio"],
                "picks_after": _picks_text(picks["after"]),
                "verdict_changed": o["verdict"] != n["verdict"], "changed": changed,
                "why": _why(picks, after, n) if changed else ""})
    return pd.DataFrame(rows)


def _pick(table: pd.DataFrame, families, column: str, delay: float, gain: float) -> str | None:
    best = best_candidate(table, families, column, delay, gain)
    return None if best is None else f"{best['controller']}/{int(best['candidate'])}"


def _picks_text(picks: Mapping) -> str:
    return " against ".join(p or "none" for p in (picks["first"], picks["other"]))


def _rounded(ratio) -> str:
    return significant(ratio, missing="–")


def _why(picks: Mapping, after: pd.DataFrame, level: pd.Series) -> str:
    """Each side whose best changed: its best before, and what the rerun measured of it
    (its margins, or that it is no longer robust or no longer in the table), then its
    best after; the same bests: their values moved."""
    reasons = []
    for side in ("first", "other"):
        old, new = picks["before"][side], picks["after"][side]
        if old == new:
            continue
        reasons.append(f"{old or 'none'} → {new or 'none'}"
                       + (f" ({old}: {_measured(after, old)})" if old else ""))
    return "; ".join(reasons) or "the same bests, their values moved"


def _measured(table: pd.DataFrame, label: str) -> str:
    """What ``table`` holds of candidate ``label`` (``FAMILY/number``): its margins."""
    family, number = label.split("/")
    rows = table[(table["controller"] == family) & (table["candidate"] == int(number))]
    if rows.empty:
        return "not in the rerun"
    row = rows.iloc[0]
    if not row["robust"]:
        return "not robust in the rerun"
    return (f"delay margin {_ms(row['delay_margin_s'])}, gain margin "
            f"{significant(row['gain_margin'], missing='–')}")


def _ms(seconds) -> str:
    return "–" if pd.isna(seconds) else significant(seconds * 1e3) + " ms"


def diff_page(before: pd.DataFrame, after: pd.DataFrame, pairs: Mapping, delay_margins,
              gain_margins, names: tuple[str, str]) -> str:
    """The Markdown page: the verdicts that changed (and how many did not), then every
    robust candidate's margins in both tables; ``names`` are the two tables' paths."""
    changes = verdict_changes(before, after, pairs, delay_margins, gain_margins)
    changed = changes[changes["changed"]]
    lines = ["# The comparison's rerun against the committed run", "",
             f"Before: `{names[0]}`; after: `{names[1]}`. Of {len(changes)} verdicts (pair, "
             "gain margin, delay margin, measure), "
             f"{int(changes['verdict_changed'].sum())} changed their word and "
             f"{len(changed) - int(changes['verdict_changed'].sum())} only their ratio; "
             f"{len(changes) - len(changed)} are the same.", ""]
    lines += markdown_table(
        ["pair", "gain margin ≥", "delay margin ≥", "measure", "before", "after", "why"],
        [[r["pair"], significant(r["gain_margin"]), _ms(r["delay_margin_s"]), r["measure"],
          _verdict_text(r, "before"), _verdict_text(r, "after"), r["why"]]
         for _, r in changed.iterrows()])
    margins = margin_changes(before, after)
    margins = margins[margins["robust_before"] | margins["robust_after"]]
    lines += ["", "## The margins of the candidates both runs hold", "",
              f"{len(margins)} candidates robust in either run:", ""]
    lines += markdown_table(
        ["candidate", "robust", "delay margin", "gain margin", "ATE, mm"],
        [[f"{r['controller']}/{int(r['candidate'])}",
          f"{_yes(r['robust_before'])} → {_yes(r['robust_after'])}",
          f"{_ms(r['delay_margin_s_before'])} → {_ms(r['delay_margin_s_after'])}",
          f"{significant(r['gain_margin_before'], missing='–')} → "
          f"{significant(r['gain_margin_after'], missing='–')}",
          f"{significant(r['ate_mm_before'], missing='–')} → "
          f"{significant(r['ate_mm_after'], missing='–')}"]
         for _, r in margins.iterrows()])
    return "\n".join(lines) + "\n"


def _verdict_text(row: pd.Series, when: str) -> str:
    ratio = row[f"ratio_{when}"]
    ratio = "" if pd.isna(ratio) else f" ×{significant(ratio)}"
    return f"{row[f'verdict_{when}']}{ratio} ({row[f'picks_{when}']})"


def _yes(flag) -> str:
    return "yes" if flag else "no"
