"""Rescore mutmut's survivors against today's tests, without mutmut: each survivor's
mutated function (from the ``mutants/`` folder a ``make mutation`` run left) replaces the
original in a copy of the tracked files, and the given tests run there; a survivor that
makes them fail is KILLED by a test written after mutmut scored it.

mutmut 3.8.1 reruns every mutant a new test covers, so the verdicts of a long run go
stale as soon as a test is added for one of its survivors (docs/mutation.md). This
replays only the survivors, each in a few seconds.

Usage (from the repository root, inside the project venv; the tests' pytest arguments,
then ``--`` and the survivors' names as ``mutmut results`` prints them)::

    .venv/bin/python tools/rescore_survivors.py src/dascs_repro/run/closed_loop.py \\
        tests/run/test_closed_loop.py -m "not slow" -- x__check_state__mutmut_8

Exit code 1 if the tests fail unmutated (nothing is rescored) or a survivor survives.
"""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def function(tree: ast.Module, name: str) -> ast.FunctionDef:
    """The module-level function or the method of a class called ``name``."""
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name == name:
            return node
        if isinstance(node, ast.ClassDef):
            for member in node.body:
                if isinstance(member, ast.FunctionDef) and member.name == name:
                    return member
    raise SystemExit(f"no function {name!r} found")


def original_name(mutant: str) -> str:
    """mutmut's mutant name -> the function it mutates: ``x_f__mutmut_3`` -> ``f``,
    ``xǁClassǁmethod__mutmut_3`` -> ``method``."""
    stem = mutant.rsplit(".", 1)[-1].split("__mutmut_")[0]
    return stem.split("ǁ")[-1] if "ǁ" in stem else stem[2:]


def mutated_source(source: str, mutants_source: str, mutant: str) -> str:
    """``source`` with the function ``mutant`` mutates replaced by the mutant's body
    (renamed, re-indented; decorators kept)."""
    short = mutant.rsplit(".", 1)[-1]
    name = original_name(short)
    new = function(ast.parse(mutants_source), short)
    old = function(ast.parse(source), name)
    body = ast.get_source_segment(mutants_source, new, padded=True)
    body = body.replace(f"def {short}(", f"def {name}(", 1)
    indent = " " * old.col_offset
    body = "\n".join(indent + line[new.col_offset:] if line.strip() else line
                     for line in body.splitlines()) + "\n"
    lines = source.splitlines(keepends=True)
    return "".join(lines[:old.lineno - 1]) + body + "".join(lines[old.end_lineno:])


def run_tests(copy: Path, tests: list[str]) -> tuple[int, str]:
    """pytest ``tests`` in ``copy``, stopping at the first failure: (exit code, last line)."""
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider",
                           *tests], cwd=copy, capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(copy / "src"),
                               "MPLBACKEND": "Agg"})
    lines = done.stdout.strip().splitlines()
    return done.returncode, lines[-1] if lines else done.stderr.strip()[-200:]


def main(argv: list[str]) -> int:
    if "--" not in argv or argv.index("--") < 2 or argv[-1] == "--":
        print(__doc__)
        return 2
    cut = argv.index("--")
    module, tests, names = argv[0], argv[1:cut], argv[cut + 1:]
    source = (ROOT / module).read_text(encoding="utf-8")
    mutants_source = (ROOT / "mutants" / module).read_text(encoding="utf-8")
    tracked = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                             check=True).stdout.decode().split("\0")
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp)
        for name in filter(None, tracked):
            (copy / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(ROOT / name, copy / name)
        code, last = run_tests(copy, tests)
        print(f"unmutated: {'passes' if code == 0 else 'FAILS'} ({last})", flush=True)
        if code:
            return 1
        survived = 0
        for name in names:
            (copy / module).write_text(mutated_source(source, mutants_source, name),
                                            encoding="utf-8")
            code, last = run_tests(copy, tests)
            survived += code == 0
            print(f"{name}: {'KILLED' if code else 'SURVIVED'} ({last})", flush=True)
        (copy / module).write_text(source, encoding="utf-8")
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
