"""Rescore mutmut's survivors against today's tests, without mutmut: each survivor's
mutated function (from the ``mutants/`` folder a ``make mutation`` run left) replaces the
original in a copy of the tracked files, and the given tests run there; a survivor that
makes them fail (pytest's exit code 1) is KILLED by a test written after mutmut scored it.

mutmut reruns every mutant it is named, so asking it to rescore a survivor reruns its
statistics and its whole selection of tests; this replays only the survivors, each in
seconds to a minute. A survivor whose function has changed since its mutants were made
(``tools/mutmut_state.py``) is refused: its mutant is of other code.

Usage (from the repository root, inside the project venv; the tests' pytest arguments,
then ``--`` and the survivors' names as ``mutmut results`` prints them)::

    .venv/bin/python tools/rescore_survivors.py src/dascs_repro/run/closed_loop.py \\
        tests/run/test_closed_loop.py -m "not slow" -- x__check_state__mutmut_8

Exit code 1 if the tests fail unmutated (nothing is rescored), a survivor survives or a
test run errs (collection error, no test, timeout: neither killed nor survived).
"""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from mutmut_state import ROOT, find, qualified, source_of, stale_functions

#: A run of the tests on one mutant longer than this is stopped (s): an endless loop.
TIMEOUT = 600


def mutated_source(source: str, mutants_source: str, mutant: str) -> str:
    """``source`` with the function ``mutant`` mutates (that method of that class, or that
    module-level function) replaced by the mutant's body, renamed; decorators kept."""
    cls, name = qualified(mutant)
    new = find(ast.parse(mutants_source), cls, mutant.rsplit(".", 1)[-1])
    old = find(ast.parse(source), cls, name)
    if new is None or old is None:
        raise SystemExit(f"{mutant}: no such mutant in mutants/ or function in src/")
    body = source_of(mutants_source, new, name)
    indent = " " * old.col_offset
    body = "\n".join(indent + line if line.strip() else line for line in body.splitlines())
    lines = source.splitlines(keepends=True)
    return "".join(lines[:old.lineno - 1]) + body + "\n" + "".join(lines[old.end_lineno:])


def run_tests(copy: Path, tests: list[str]) -> tuple[str, str]:
    """pytest ``tests`` in ``copy``, stopping at the first failure: ("passes", "fails" or
    "errs": a collection error, no test, a timeout), and pytest's last line."""
    try:
        done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p",
                               "no:cacheprovider", *tests], cwd=copy, capture_output=True,
                              text=True, timeout=TIMEOUT,
                              env={**os.environ, "PYTHONPATH": str(copy / "src"),
                                   "MPLBACKEND": "Agg"})
    except subprocess.TimeoutExpired:
        return "errs", f"no end within {TIMEOUT} s"
    lines = done.stdout.strip().splitlines()
    outcome = {0: "passes", 1: "fails"}.get(done.returncode, "errs")
    return outcome, lines[-1] if lines else done.stderr.strip()[-200:]


def main(argv: list[str]) -> int:
    if "--" not in argv or argv.index("--") < 2 or argv[-1] == "--":
        print(__doc__)
        return 2
    cut = argv.index("--")
    path, tests, names = argv[0], argv[1:cut], argv[cut + 1:]
    module = path.removeprefix("src/dascs_repro/").removesuffix(".py").replace("/", ".")
    source = (ROOT / path).read_text(encoding="utf-8")
    mutants_source = (ROOT / "mutants" / path).read_text(encoding="utf-8")
    stale = stale_functions(module)
    tracked = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                             check=True).stdout.decode().split("\0")
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp)
        for name in filter(None, tracked):
            (copy / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(ROOT / name, copy / name)
        outcome, last = run_tests(copy, tests)
        print(f"unmutated: {outcome} ({last})", flush=True)
        if outcome != "passes":
            return 1
        verdicts = {"fails": "KILLED", "passes": "SURVIVED", "errs": "NOT RESCORED"}
        unsure = 0
        for name in names:
            if name.rsplit(".", 1)[-1].split("__mutmut_")[0] in stale:
                print(f"{name}: NOT RESCORED (its function changed since its mutants were "
                      "made)", flush=True)
                unsure += 1
                continue
            (copy / path).write_text(mutated_source(source, mutants_source, name),
                                     encoding="utf-8")
            outcome, last = run_tests(copy, tests)
            unsure += outcome != "fails"
            print(f"{name}: {verdicts[outcome]} ({last})", flush=True)
    return 1 if unsure else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
