"""Quotes of the generated files in the README and ``docs/``: ``dascs-repro docs sync``
(``make docs``) and ``docs check`` (``make docs-check``).

The pages of :data:`QUOTING` quote generated files (``results/summary.md``,
:mod:`dascs_repro.pipeline.front_page`; ``results/studies/summary.md``,
:mod:`dascs_repro.pipeline.studies_overview`) between two markers (:data:`BEGIN`,
:data:`END`): :func:`sync_docs` copies each file's current content in, :func:`check_docs`
says which quote differs, and the tests keep the quotes equal to what the pipeline
writes. A page's prose says which quote it was checked against (:func:`digest`) and cites
the audit's verdicts in a form a test reads (:func:`cited_verdicts`).
"""

from __future__ import annotations

import os
import re
import tempfile
from collections.abc import Mapping
from pathlib import Path

from dascs_repro.analysis.comparison_claims import COMMITTED_RUN
from dascs_repro.audit.records import VERDICTS
from dascs_repro.config.loading import load_config
from dascs_repro.pipeline.front_page import SUMMARY, summary_of_baselines
from dascs_repro.text import sha256_digest

__all__ = ["BEGIN", "END", "QUOTING", "quoted_blocks", "sync_quotes", "stale_quotes",
           "digest", "cited_verdicts", "quoting_files", "baseline_contents", "sync_docs",
           "check_docs"]

#: The markers around a quote of a generated file, ``{path}`` relative to the repository.
BEGIN = "<!-- generated: {path} (do not edit; `make docs` copies it in) -->"
END = "<!-- end of {path} -->"
_QUOTE = re.compile(r"<!-- generated: (?P<path>\S+) \(do not edit; `make docs` copies it in\) -->\n"
                    r"(?P<body>.*?)<!-- end of (?P=path) -->", re.S)
#: The files that quote generated ones: the front page and the docs/ pages.
QUOTING = ("README.md", "docs/*.md")


def quoted_blocks(text: str) -> dict[str, str]:
    """Generated path -> the quote of it in ``text`` (between :data:`BEGIN` and :data:`END`)."""
    return {m["path"]: m["body"] for m in _QUOTE.finditer(text)}


def sync_quotes(text: str, root: str | os.PathLike = ".",
                contents: Mapping[str, str] | None = None) -> str:
    """``text`` with every quote replaced by the current content of its file under
    ``root`` (or ``contents[path]``); a quote whose file does not exist is left as it is."""
    def replace(m: re.Match) -> str:
        body = _generated(m["path"], root, contents)
        if body is None:
            return m[0]
        return BEGIN.format(path=m["path"]) + "\n" + body + END.format(path=m["path"])
    return _QUOTE.sub(replace, text)


def stale_quotes(text: str, root: str | os.PathLike = ".",
                 contents: Mapping[str, str] | None = None) -> list[str]:
    """Paths whose quote in ``text`` differs from the file under ``root`` (or
    ``contents[path]``); a file that does not exist is not stale: it has not been
    generated here."""
    stale = []
    for path, body in quoted_blocks(text).items():
        current = _generated(path, root, contents)
        if current is not None and current != body:
            stale.append(path)
    return stale


def digest(text: str) -> str:
    """sha256 (12 hex digits) of a quote: what a page's prose says it was checked against."""
    return sha256_digest(text, digits=12)


#: A verdict cited in prose: (`claim-id`, `scenario`[, relative|absolute]: <verdict>).
_CITED = re.compile(r"\(`(?P<claim>[a-z0-9-]+)`, `(?P<scenario>[A-Za-z0-9_-]+)`"
                    r"(?:, (?P<rule>relative|absolute))?: (?P<verdict>"
                    + "|".join(map(re.escape, VERDICTS)) + r")\)")


def cited_verdicts(text: str) -> list[dict]:
    """Every verdict cited in ``text`` in the form (`claim`, `scenario`[, rule]: verdict),
    which a test checks against the audit's."""
    return [m.groupdict() for m in _CITED.finditer(text)]


def quoting_files(root: str | os.PathLike) -> list[Path]:
    """The pages of :data:`QUOTING` under ``root``, sorted."""
    return sorted({p for pattern in QUOTING for p in Path(root).glob(pattern)})


def baseline_contents(root: str | os.PathLike,
                      workdir: str | os.PathLike | None = None) -> dict[str, str]:
    """``{SUMMARY: text}``: ``results/summary.md`` as the pipeline writes it from the
    metrics of ``tests/baselines`` under ``root``, with its config, paper data,
    calibration record and committed comparison run
    (:func:`~dascs_repro.pipeline.front_page.summary_of_baselines`), without a run; its
    Table 2 and audit files are written under ``workdir`` (default: a temporary folder)."""
    from dascs_repro.audit.runner import CALIBRATION_RECORD   # the audit: imported to run

    root = Path(root)
    with tempfile.TemporaryDirectory() as tmp:
        return {SUMMARY: summary_of_baselines(
            load_config(root / "config" / "config.yaml"), root / "tests" / "baselines",
            root / "config" / "paper", tmp if workdir is None else workdir,
            root / COMMITTED_RUN, calibration=root / CALIBRATION_RECORD)}


def sync_docs(root: str | os.PathLike, contents: Mapping[str, str] | None = None) -> list[str]:
    """Copy the current generated files (or ``contents[path]``) into every page of
    :data:`QUOTING` under ``root`` (:func:`sync_quotes`); one line per page changed,
    naming the files it quotes."""
    root, updated = Path(root), []
    for path in quoting_files(root):
        text = path.read_text(encoding="utf-8")
        new = sync_quotes(text, root, contents)
        if new != text:
            path.write_text(new, encoding="utf-8")
            updated.append(f"{path.relative_to(root)}: updated from "
                           + ", ".join(sorted(quoted_blocks(text))))
    return updated


def check_docs(root: str | os.PathLike,
               contents: Mapping[str, str] | None = None) -> tuple[list[str], list[str]]:
    """(the quoted files neither generated under ``root`` nor in ``contents``, whose
    quotes are not checked; one line per page and quote that differs from its file)."""
    root = Path(root)
    pages = {path: path.read_text(encoding="utf-8") for path in quoting_files(root)}
    stale = [f"{path.relative_to(root)} quotes {p}, which has changed"
             for path, text in pages.items() for p in stale_quotes(text, root, contents)]
    missing = sorted({p for text in pages.values() for p in quoted_blocks(text)
                      if not (root / p).is_file() and p not in (contents or {})})
    return missing, stale


def _generated(path: str, root: str | os.PathLike, contents: Mapping[str, str] | None):
    """The current text of generated ``path``: ``contents[path]`` if given, else the
    file under ``root``, else None (not generated here)."""
    if contents and path in contents:
        return contents[path]
    file = Path(root) / path
    return file.read_text(encoding="utf-8") if file.is_file() else None
