"""Run `make test` and `make test-acceptance`, time them, record their counts and wall
times in docs/test_timing.json and quote them in the README (tests/test_docs.py keeps
the quote, the record and the counts of today equal).

The counts are those of a collection of each selection (which runs no test); the
measured runs leave out the two checks of this record (:data:`RECORD_CHECKS`, which
would fail on the old record while it is being replaced; they take no measurable time).

Usage (from the repository root, the venv built; words after ``--`` go to make):
    .venv/bin/python tools/time_tests.py --conditions "quiet 2-core machine"
    .venv/bin/python tools/time_tests.py --conditions "..." -- VENV=/other/venv
    .venv/bin/python tools/time_tests.py --quote-only     # the record as it is, quoted
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RECORD = ROOT / "docs" / "test_timing.json"
README = ROOT / "README.md"
#: make target -> its pytest marker expression (Makefile, pyproject.toml).
TARGETS = {"test": "not acceptance", "test-acceptance": "acceptance"}
#: The tests of tests/test_docs.py that check this record.
RECORD_CHECKS = ("tests/test_docs.py::test_the_readme_quotes_the_measured_test_runs",
                 "tests/test_docs.py::test_the_measured_runs_counted_the_tests_of_today")
#: pytest's last line, e.g. "===== 820 passed, 9 skipped, 1 deselected in 170.12s (0:02:50) ====="
SUMMARY = re.compile(r"^=+ (.*) in [\d.]+s(?: \([\d:]+\))? =+$", re.MULTILINE)
COUNT = re.compile(r"(\d+) (\w+)")
#: A collection's count: "829/830 tests collected (1 deselected) in 4.2s".
COLLECTED = re.compile(r"^(\d+)/\d+ tests collected", re.MULTILINE)
#: The README's sentence on the two runs: minutes, tests and skips of `make test`, then
#: minutes and tests of `make test-acceptance`.
QUOTE = re.compile(r"(`make test`\s+took\s+\*\*)([\d.]+)(\s+min\*\*\s+\()(\d+)(\s+tests;\s+)(\d+)"
                   r"(\s+skip.*?`make test-acceptance`\s+\*\*)([\d.]+)(\s+min\*\*\s+\()(\d+)"
                   r"(\s+tests\))", re.DOTALL)


def minutes(seconds: float) -> str:
    return f"{seconds / 60:.1f}"


def quoted(record: dict) -> tuple[str, ...]:
    """The numbers the README's sentence gives for ``record``, in :data:`QUOTE`'s order."""
    test, acceptance = record["make test"], record["make test-acceptance"]
    return (minutes(test["wall_time_s"]), str(test["tests"]), str(test["skipped"]),
            minutes(acceptance["wall_time_s"]), str(acceptance["tests"]))


def outcomes(output: str) -> dict[str, int]:
    """Outcome -> number of tests, from pytest's summary line in ``output``."""
    found = SUMMARY.findall(output)
    if not found:
        raise SystemExit("no pytest summary line in the output")
    return {outcome: int(n) for n, outcome in COUNT.findall(found[-1])}


def collected(markers: str) -> int:
    """How many tests the selection ``-m markers`` has now."""
    result = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q",
                             "-p", "no:cacheprovider", "-m", markers], cwd=ROOT,
                            capture_output=True, text=True)
    return int(COLLECTED.search(result.stdout).group(1))


def measure(target: str, make_args=()) -> dict:
    """Run ``make <target>`` (its output passed through) and return its record."""
    deselect = " ".join(f"--deselect {t}" for t in RECORD_CHECKS)
    env = os.environ | {"PYTEST_ADDOPTS": f"{os.environ.get('PYTEST_ADDOPTS', '')} {deselect}"}
    start = time.monotonic()
    proc = subprocess.Popen(["make", target, *make_args], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []
    for line in proc.stdout:
        sys.stdout.write(line)
        lines.append(line)
    if proc.wait():
        raise SystemExit(f"make {target} failed (exit {proc.returncode}): nothing recorded")
    found = outcomes("".join(lines))
    return {"wall_time_s": round(time.monotonic() - start, 1),
            "tests": collected(TARGETS[target]), "skipped": found.get("skipped", 0),
            "outcomes_without_the_record_checks": found}


def quote_in_readme(record: dict) -> None:
    """Set the numbers of the README's sentence (:data:`QUOTE`) to ``record``'s."""
    numbers = iter(quoted(record))
    text = README.read_text(encoding="utf-8")
    if not QUOTE.search(text):
        raise SystemExit("README.md: no sentence `make test` took **… min** (… tests; … skip …)")
    README.write_text(QUOTE.sub(lambda m: "".join(
        part if i % 2 else next(numbers) for i, part in enumerate(m.groups(), 1)), text, count=1),
        encoding="utf-8")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description="Time make test and make test-acceptance; "
                                     "record them in docs/test_timing.json and the README.")
    parser.add_argument("--conditions", help='the machine as measured, e.g. "quiet 2-core machine"')
    parser.add_argument("--quote-only", action="store_true",
                        help="measure nothing: quote the record as it is in the README")
    parser.add_argument("make_args", nargs="*", help="arguments for make (after --)")
    args = parser.parse_args(argv)
    if args.quote_only:
        record = json.loads(RECORD.read_text())
    elif not args.conditions:
        parser.error("--conditions is required to measure")
    else:
        record = {f"make {target}": {"date": datetime.date.today().isoformat(),
                                     "conditions": args.conditions, "cores": os.cpu_count(),
                                     **measure(target, args.make_args)}
                  for target in TARGETS}
        RECORD.write_text(json.dumps(record, indent=2) + "\n")
    quote_in_readme(record)
    print(f"{RECORD.relative_to(ROOT)} quoted in the README")


if __name__ == "__main__":
    main()
