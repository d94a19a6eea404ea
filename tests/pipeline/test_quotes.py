"""The quotes of generated files in the README and docs/ (dascs_repro.pipeline.quotes):
copied in by `docs sync`, checked by `docs check`, and the prose beside them stamped with
the digest of the quote it was read against."""

from __future__ import annotations

import hashlib
import re
import subprocess
import sys

from conftest import ROOT
from dascs_repro.pipeline.front_page import SUMMARY
from dascs_repro.pipeline.quotes import (BEGIN, END, check_docs, digest, quoted_blocks,
                                         stale_quotes, sync_docs, sync_quotes)

#: Files that may quote a generated summary.
PAGES = sorted([ROOT / "README.md", ROOT / "config" / "README.md", *(ROOT / "docs").glob("*.md")])
_STAMP = re.compile(r"<!-- prose checked against: (?P<path>\S+) (?P<digest>sha256:[0-9a-f]{12}) -->")


def test_prose_was_checked_against_the_current_summaries():
    """A page whose prose reads a generated summary says which one it read
    (<!-- prose checked against: {path} sha256:... -->): when the numbers change, the
    test fails until someone has read the prose against the new ones and updated it."""
    quotes = {}
    for page in PAGES:
        quotes.update(quoted_blocks(page.read_text(encoding="utf-8")))
    stamps = [(page, m) for page in PAGES for m in _STAMP.finditer(page.read_text(encoding="utf-8"))]
    assert {m["path"] for _, m in stamps} >= {SUMMARY}, "no page's prose names its summary"
    for page, m in stamps:
        assert m["path"] in quotes, f"{page.name}: {m['path']} is quoted nowhere"
        now = digest(quotes[m["path"]])
        assert m["digest"] == now, (
            f"{page.relative_to(ROOT)}: its prose was checked against {m['path']} "
            f"{m['digest']}, which is now {now}: read the prose against the new numbers, "
            "correct it, then set the stamp to the new digest")


def test_sync_and_check_quotes(tmp_path):
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "summary.md").write_text("new\n")
    quote = BEGIN.format(path=SUMMARY) + "\nold\n" + END.format(path=SUMMARY)
    text = f"before\n{quote}\nafter\n" + BEGIN.format(path="results/none.md") + "\nx\n" \
        + END.format(path="results/none.md") + "\n"
    assert stale_quotes(text, tmp_path) == [SUMMARY]
    synced = sync_quotes(text, tmp_path)
    assert quoted_blocks(synced) == {SUMMARY: "new\n", "results/none.md": "x\n"}
    assert synced.startswith("before\n") and "\nafter\n" in synced
    assert stale_quotes(synced, tmp_path) == []
    assert sync_quotes(text, tmp_path, {SUMMARY: "given\n"}).count("given\n") == 1


def test_docs_check_exits_1_on_a_stale_quote(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "summary.md").write_text("new\n")
    (tmp_path / "README.md").write_text(BEGIN.format(path=SUMMARY) + "\nold\n"
                                        + END.format(path=SUMMARY) + "\n")
    command = [sys.executable, "-m", "dascs_repro", "docs"]
    check = subprocess.run([*command, "check", "--root", str(tmp_path)], capture_output=True,
                           text=True)
    assert check.returncode == 1 and "README.md quotes results/summary.md" in check.stdout
    subprocess.run([*command, "sync", "--root", str(tmp_path)], check=True, capture_output=True)
    assert subprocess.run([*command, "check", "--root", str(tmp_path)]).returncode == 0


def test_sync_docs_and_check_docs_name_what_they_did(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "summary.md").write_text("new\n")
    quote = BEGIN.format(path=SUMMARY) + "\nold\n" + END.format(path=SUMMARY) + "\n"
    unknown = BEGIN.format(path="results/none.md") + "\nx\n" + END.format(path="results/none.md")
    (tmp_path / "README.md").write_text(quote)
    (tmp_path / "docs" / "a.md").write_text(unknown + "\n")
    assert check_docs(tmp_path) == (["results/none.md"],
                                    ["README.md quotes results/summary.md, which has changed"])
    assert check_docs(tmp_path, {SUMMARY: "old\n"}) == (["results/none.md"], [])
    assert sync_docs(tmp_path) == ["README.md: updated from results/summary.md"]
    assert sync_docs(tmp_path) == []
    assert check_docs(tmp_path) == (["results/none.md"], [])


def test_digest_is_sha256_of_the_quote_in_12_hex_digits():
    assert digest("new\n") == "sha256:" + hashlib.sha256(b"new\n").hexdigest()[:12]
