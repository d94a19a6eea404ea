"""Text output shared by every layer: numbers to significant digits, Markdown tables and
the sha256 tags the records carry.

Each generated page prints its numbers through :func:`significant`, in one of three styles
kept as its arguments: Table 2's (the default: trailing zeros kept, scientific notation
outside 1e-4 to 1e6), the summaries' (:data:`PLAIN`: never in exponent form, every integer
digit kept, ``–`` for a missing value) and the audit's texts (Python's general format,
``g``: trailing zeros dropped, scientific notation from ``digits`` integer digits on).
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Iterable, Mapping, Sequence

__all__ = ["DIGITS", "PLAIN", "ALIGN", "significant", "value_range", "markdown_table",
           "sha256_digest"]

#: Significant digits of the generated tables and summaries.
DIGITS = 3
#: The summaries' numbers (``results/summary.md``): fixed point, integer digits kept
#: (1234 -> ``1234``), ``–`` for None and non-finite values.
PLAIN = {"scientific": None, "round_integers": False, "missing": "–"}
#: A Markdown column's alignment -> its separator cell.
ALIGN = {None: "---", "left": ":---", "right": "---:"}


def significant(value: float | None, digits: int = DIGITS, *,
                scientific: tuple[int, int] | None = (-4, 6), trailing_zeros: bool = True,
                round_integers: bool = True, missing: str | None = None) -> str:
    """``value`` to ``digits`` significant digits.

    Parameters
    ----------
    value : float or None
    digits : int
        Significant digits, counted on the rounded value (9.996 -> ``10.0``).
    scientific : (int, int) or None
        Decimal exponents (low, high): below low or from high on, scientific notation
        (``1.23e-05``); None: never.
    trailing_zeros : bool
        Keep them (0.09 -> ``0.0900``); False drops them and a bare decimal point, and a
        negative zero prints ``-0``: with ``scientific=(-4, digits)``, Python's ``g``.
    round_integers : bool
        Round integer digits beyond ``digits`` (1234 -> ``1230``); False keeps them
        (``1234``).
    missing : str or None
        What None and non-finite values print as; None: ``str(value)`` (``nan``, ``inf``).

    Examples: 0.08257 -> ``0.0826``, 111.4 -> ``111``, 0 -> ``0``.
    """
    if value is None or not math.isfinite(value):
        return str(value) if missing is None else missing
    if value == 0:
        return "-0" if not trailing_zeros and math.copysign(1.0, value) < 0 else "0"
    rounded = float(f"{value:.{digits}g}")
    exponent = math.floor(math.log10(abs(rounded)))
    if scientific is not None and not scientific[0] <= exponent < scientific[1]:
        mantissa, power = f"{rounded:.{digits - 1}e}".split("e")
        return (mantissa if trailing_zeros else _strip_zeros(mantissa)) + "e" + power
    if exponent >= digits and not round_integers:
        return f"{value:.0f}"
    text = f"{rounded:.{max(digits - 1 - exponent, 0)}f}"
    return text if trailing_zeros else _strip_zeros(text)


def value_range(values: Iterable, digits: int = DIGITS, unit: str = "",
                style: Mapping = PLAIN) -> str:
    """``low–high`` of the finite ``values`` by :func:`significant` (``style``: its
    keywords, by default the summaries'), one value if both print alike, ``–`` if none
    is finite."""
    finite = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    if not finite:
        return "–"
    low, high = (significant(v, digits, **style) for v in (min(finite), max(finite)))
    return (low if low == high else f"{low}–{high}") + unit


def markdown_table(header: Sequence[str], rows: Iterable[Sequence[str]],
                   align: Sequence[str | None] | None = None) -> list[str]:
    """The lines of a GitHub Markdown table: ``| a | b |``, its separator, one per row.

    Parameters
    ----------
    header : sequence of str
    rows : iterable of sequences of str
        The cells as printed (a ``|`` inside a cell is the caller's to escape).
    align : sequence of {None, "left", "right"}, optional
        Per column (:data:`ALIGN`); default: none stated.
    """
    separators = [ALIGN[a] for a in (align or [None] * len(header))]
    return [_row(header), "|" + "".join(f"{s}|" for s in separators),
            *(_row(r) for r in rows)]


def sha256_digest(value, *, prefix: str = "sha256:", digits: int | None = None,
                  json_options: Mapping | None = None) -> str:
    """``prefix`` and the sha256 hex digest of ``value``, cut to ``digits`` hex digits.

    Parameters
    ----------
    value : str or JSON-serializable
        Hashed as its UTF-8 text; with ``json_options``, its JSON first
        (``json.dumps(value, **json_options)``).
    prefix : str
        Before the digest (``""``: none).
    digits : int, optional
        Hex digits kept (default: all 64).
    json_options : mapping, optional
        Keywords of :func:`json.dumps`, e.g. ``{"sort_keys": True, "separators": (",", ":")}``.
    """
    text = value if json_options is None else json.dumps(value, **json_options)
    return prefix + hashlib.sha256(text.encode()).hexdigest()[:digits]


def _row(cells: Sequence[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def _strip_zeros(number: str) -> str:
    return number.rstrip("0").rstrip(".") if "." in number else number
