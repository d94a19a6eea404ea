"""The figures' descriptions (figures.yaml): captions against the text, statements about
figures against Table 2, and what the transcription cannot check.

The transcription (paper.md) has every caption but no image. So the audit compares what
a caption says a figure shows with what the text says it shows (our readings,
``shows``), checks that every sentence about a figure names the quantity its caption
names (by the paper's own definitions, ``quantities``: :func:`figure_statements`,
:func:`named_quantities`), tests statements about figures that Table 2's numbers bear on, and lists
the statements about an image (a colour, a time read off a plot, a convergence) that
cannot be checked without it (:func:`unchecked_statements`, in part 1 of the report).
"""

from __future__ import annotations

import re
from decimal import Decimal

from dascs_repro.audit.paper_data import TABLE2_LOCATION, PaperData, to_decimal
from dascs_repro.audit.records import AuditError, Finding, PassedCheck, format_number

__all__ = ["check_figures", "unchecked_statements", "table2_ratio", "figure_statements",
           "named_quantities"]


def check_figures(paper: PaperData) -> list[Finding | PassedCheck]:
    """Captions against the text, the quantities the text names against the captions',
    then the statements of figures.yaml that Table 2 tests."""
    return [*_captions(paper), *_named_quantity_checks(paper), *_table2_statements(paper)]


def figure_statements(paper: PaperData, number: int) -> list[dict]:
    """Every sentence of figures.yaml about Figure ``number``: its descriptions, the
    statements Table 2 tests and those about the image, each once (by quote), as
    ``{location, quote, source}`` (``source``: ``descriptions``, ``table2_statements``
    or ``unchecked``, with the item itself under ``item``)."""
    data, found = paper.figures, {}
    for figure in data.get("figures", []):
        if figure["number"] == number:
            for d in figure["descriptions"]:
                found.setdefault(d["quote"], ("descriptions", d))
    for source in ("table2_statements", "unchecked"):
        for item in data.get(source, []):
            if number in item["figures"]:
                found.setdefault(item["quote"], (source, item))
    return [{"location": item["location"], "quote": quote, "source": source, "item": item}
            for quote, (source, item) in found.items()]


def named_quantities(paper: PaperData, text: str) -> list[dict]:
    """The quantities of figures.yaml ``quantities`` that ``text`` names, by name (any
    case, a plural too) or by one of its symbols (not followed by a letter, digit or
    brace: ``q_i`` is not ``q_{ei}``), in figures.yaml order."""
    lowered = text.lower()
    return [q for q in _quantities(paper)
            if q["name"].lower() in lowered
            or any(re.search(re.escape(s) + r"(?![A-Za-z0-9{])", text) for s in q["symbols"])]


def unchecked_statements(paper: PaperData) -> dict:
    """What the transcription cannot check: ``{"transcription": text, "statements":
    [{figures, location, quote, what, why}]}`` (figures.yaml ``unchecked``)."""
    data = paper.figures
    return {"transcription": data.get("transcription", ""),
            "statements": [dict(item) for item in data.get("unchecked", [])]}


def table2_ratio(paper: PaperData, row: str, statistic: str, higher: str, lower: str) -> Decimal:
    """``higher`` over ``lower`` in Table 2 row ``row``, column group ``statistic``."""
    return (to_decimal(paper.table2_cell(row, f"{higher}_{statistic}"))
            / to_decimal(paper.table2_cell(row, f"{lower}_{statistic}")))


def _captions(paper: PaperData) -> list[Finding | PassedCheck]:
    """A figure the text describes as something other than its caption is one finding,
    with the caption and every description that differs."""
    results = []
    for figure in paper.figures.get("figures", []):
        number, shows = figure["number"], figure["shows"]
        check_id = f"FIG{number}-caption-vs-text"
        caption = f"caption 'Figure {number}. {figure['caption']}' ({figure['caption_location']})"
        differing = [d for d in figure["descriptions"] if d["shows"] != shows]
        if not differing:
            described = "; ".join(f"{d['location']}" for d in figure["descriptions"])
            results.append(PassedCheck(
                check_id, "figures", figure["caption_location"],
                f"Figure {number} shows {shows} by its {caption}"
                + (f", as the text says ({described})" if described else
                   "; the text says nothing else about what it shows")
                + ". The image itself is not in the transcription."))
            continue
        reason = f" {figure['reason']}" if "reason" in figure else ""
        results.append(Finding(
            check_id, "internal",
            "; ".join([figure["caption_location"], *(d["location"] for d in differing)]),
            "; ".join(f"text: {d['shows']}" for d in differing) + f"; caption: {shows}",
            f"one description of what Figure {number} shows",
            f"By its {caption}, Figure {number} shows {shows}; the text says it shows "
            + "; and ".join(f"{d['shows']} ({d['location']}: '{d['quote']}')" for d in differing)
            + f". The transcription has no image to say which is right.{reason}",
            figure.get("severity", "minor")))
    return results


def _quantities(paper: PaperData) -> list[dict]:
    """figures.yaml ``quantities``; AuditError for a definition that does not hold its
    name and one of its symbols (the definition would then define nothing)."""
    quantities = paper.figures.get("quantities", [])
    for q in quantities:
        if q["name"].lower() not in q["quote"].lower() or not any(
                s in q["quote"] for s in q["symbols"]):
            raise AuditError(f"figures.yaml quantity {q['name']!r}: its defining quote "
                             f"({q['location']}) must hold its name and one of its symbols")
    return quantities


def _named_quantity_checks(paper: PaperData) -> list[Finding | PassedCheck]:
    """Each figure whose caption names one of the paper's quantities: every sentence
    about it must name that quantity only. A sentence that names another (by name or
    symbol, :func:`named_quantities`) is one finding per figure, quoting the paper's own
    definition of each quantity."""
    results = []
    for figure in paper.figures.get("figures", []):
        number = figure["number"]
        shown = named_quantities(paper, figure["caption"])
        if not shown:
            continue
        names = {q["name"] for q in shown}
        check_id = f"FIG{number}-named-quantity"
        statements = figure_statements(paper, number)
        wrong = [(s, [q for q in named_quantities(paper, s["quote"]) if q["name"] not in names])
                 for s in statements]
        wrong = [(s, others) for s, others in wrong if others]
        shown_text = " and ".join(_quantity_text(q) for q in shown)
        caption = f"its caption 'Figure {number}. {figure['caption']}'"
        if not wrong:
            results.append(PassedCheck(
                check_id, "figures", figure["caption_location"],
                f"Figure {number} shows the {shown_text} by {caption}; none of the "
                f"{len(statements)} sentences about it names another quantity of the "
                f"paper ({', '.join(q['name'] for q in _quantities(paper))})."))
            continue
        named = list({q["name"]: q for _, others in wrong for q in others}.values())
        # each wrong sentence also names the caption's quantity: the slip is in an aside
        aside = all(names & {q["name"] for q in named_quantities(paper, s["quote"])}
                    for s, _ in wrong)
        results.append(Finding(
            check_id, "internal",
            "; ".join([figure["caption_location"], *(s["location"] for s, _ in wrong)]),
            "; ".join(f"'{s['quote']}' names the "
                      + " and the ".join(f"{q['name']} {q['symbols'][0]}" for q in others)
                      for s, others in wrong),
            f"the {shown_text}, which {caption} names",
            f"By {caption}, Figure {number} shows the "
            f"{' and the '.join(q['name'] + 's ' + q['symbols'][0] for q in shown)}; the text "
            "describing it names the " + " and the ".join(_quantity_text(q) for q in named)
            + f" as what it plots ({'; '.join(s['location'] for s, _ in wrong)}), a different "
            "quantity of the paper. "
            + ("Minor: the same sentence names the caption's quantity too, so its intent is "
               "clear." if aside else "Minor: the caption says which quantity is plotted."),
            "minor"))
    return results


def _quantity_text(q: dict) -> str:
    """A quantity with its symbol and the paper's definition of it."""
    return f"{q['name']}s {q['symbols'][0]} ({q['location']}: '{q['quote']}')"


def _table2_statements(paper: PaperData) -> list[Finding | PassedCheck]:
    """Each statement's rows of Table 2: ``higher`` over ``lower`` must exceed 1, and
    with ``much`` be at least the least ratio the paper itself calls so elsewhere."""
    results = []
    for item in paper.figures.get("table2_statements", []):
        higher, lower = item["higher"], item["lower"]
        much = item.get("much")
        bound, bound_text = Decimal(1), f"{higher} / {lower} above 1"
        if much is not None:
            ratios = [table2_ratio(paper, row, much["statistic"], higher, lower)
                      for row in much["rows"]]
            bound = min(ratios)
            bound_text = (f"{higher} / {lower} at least {format_number(bound)}, the least "
                          f"Table 2 ratio of the {much['statistic']}s of "
                          f"{', '.join(much['rows'])} that the paper calls '{much['quote']}' "
                          f"({much['location']})")
        rows, failing = [], []
        for statistic in item["statistics"]:
            for row in item["rows"]:
                ratio = table2_ratio(paper, row, statistic, higher, lower)
                text = (f"{row} {statistic} {paper.table2_cell(row, f'{higher}_{statistic}')}"
                        f"/{paper.table2_cell(row, f'{lower}_{statistic}')} = "
                        f"{format_number(ratio)}")
                rows.append(text)
                if not (ratio > 1 and ratio >= bound):
                    failing.append(text)
        figures = ("Figure " if len(item["figures"]) == 1 else "Figures ") \
            + ", ".join(map(str, item["figures"]))
        basis = f"Rows and statistics: {item['basis']}."
        if not failing:
            results.append(PassedCheck(
                item["id"], "figures", item["location"],
                f"'{item['statement']}' ({figures}) against {TABLE2_LOCATION}: "
                f"{bound_text} on every row ({'; '.join(rows)}). {basis}"))
            continue
        reason = f" {item['reason']}" if "reason" in item else ""
        results.append(Finding(
            item["id"], "internal", f"{item['location']}; {TABLE2_LOCATION}",
            f"'{item['statement']}'", f"{bound_text}, on the rows it speaks of",
            f"'{item['statement']}' ({figures}) against {TABLE2_LOCATION}: "
            f"{bound_text} fails for {len(failing)} of {len(rows)} values: "
            f"{'; '.join(failing)} (all: {'; '.join(rows)}). {basis}{reason}",
            item.get("severity", "minor")))
    return results
