"""Atomic output (dascs_repro.atomic): all or nothing, with the permissions of any new file."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from dascs_repro.atomic import atomic_output


@pytest.fixture
def umask():
    """Set the process umask for one test and restore it afterwards."""
    previous = os.umask(0o022)
    yield os.umask
    os.umask(previous)


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.mark.parametrize("mask", [0o022, 0o077, 0o002, 0o027])
def test_file_mode_follows_the_umask(tmp_path, umask, mask):
    """0666 less the umask, as open() gives: 0644 under 022, 0600 under 077."""
    umask(mask)
    target = tmp_path / "out" / "table.csv"
    with atomic_output(target) as tmp:
        assert mode(tmp) == 0o666 & ~mask        # already while the writer works
        tmp.write_text("a,b\n1,2\n")
    assert target.read_text() == "a,b\n1,2\n"
    assert mode(target) == 0o666 & ~mask
    plain = tmp_path / "plain.txt"
    plain.write_text("x")                        # the reference: an ordinary new file
    assert mode(target) == mode(plain)


def test_replaces_an_existing_file_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "fig.png"
    target.write_bytes(b"old")
    with atomic_output(target) as tmp:
        assert tmp.parent == target.parent and tmp.name.startswith(".fig.png.")
        tmp.write_bytes(b"new")
    assert target.read_bytes() == b"new"
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]


def test_failure_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "metrics.csv"
    target.write_text("old")
    with pytest.raises(RuntimeError, match="writer failed"):
        with atomic_output(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("writer failed")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["metrics.csv"]


def test_nested_pair_is_all_or_nothing(tmp_path):
    first, second = tmp_path / "a.csv.gz", tmp_path / "a.json"
    with pytest.raises(ValueError):
        with atomic_output(first) as t1, atomic_output(second) as t2:
            t1.write_text("series")
            t2.write_text("meta")
            raise ValueError
    assert not list(tmp_path.iterdir())
    with atomic_output(first) as t1, atomic_output(second) as t2:
        t1.write_text("series")
        t2.write_text("meta")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv.gz", "a.json"]
