"""Run `make test` and `make test-acceptance`, time them, and record their counts and
wall times in docs/test_timing.json, which the README quotes (tests/test_docs.py keeps
the quote, the record and the default selection's count equal).

Usage (from the repository root, the venv built; words after ``--`` go to make):
    .venv/bin/python tools/time_tests.py --conditions "quiet 2-core machine"
    .venv/bin/python tools/time_tests.py --only test --conditions "..." -- VENV=/other/venv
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
TARGETS = ("test", "test-acceptance")
#: pytest's last line, e.g. "===== 820 passed, 9 skipped, 1 deselected in 170.12s (0:02:50) ====="
SUMMARY = re.compile(r"^=+ (.*) in [\d.]+s(?: \([\d:]+\))? =+$", re.MULTILINE)
COUNT = re.compile(r"(\d+) (\w+)")
#: Words of the summary that count no test of the selection.
NOT_TESTS = {"deselected", "warning", "warnings"}


def counts(output: str) -> dict[str, int]:
    """Outcome -> number of tests, from pytest's summary line in ``output``."""
    found = SUMMARY.findall(output)
    if not found:
        raise SystemExit("no pytest summary line in the output")
    return {outcome: int(n) for n, outcome in COUNT.findall(found[-1])}


def measure(target: str, make_args=()) -> dict:
    """Run ``make <target>`` (its output passed through) and return its record."""
    start = time.monotonic()
    proc = subprocess.Popen(["make", target, *make_args], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    lines = []
    for line in proc.stdout:
        sys.stdout.write(line)
        lines.append(line)
    if proc.wait():
        raise SystemExit(f"make {target} failed (exit {proc.returncode}): nothing recorded")
    found = counts("".join(lines))
    return {"wall_time_s": round(time.monotonic() - start, 1),
            "tests": sum(n for outcome, n in found.items() if outcome not in NOT_TESTS),
            **found}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description="Time make test and make test-acceptance; "
                                     "record them in docs/test_timing.json.")
    parser.add_argument("--only", choices=TARGETS, help="measure this target alone")
    parser.add_argument("--conditions", required=True,
                        help='the machine as measured, e.g. "quiet 2-core machine"')
    parser.add_argument("make_args", nargs="*", help="arguments for make (after --)")
    args = parser.parse_args(argv)
    record = json.loads(RECORD.read_text()) if RECORD.exists() else {}
    for target in [args.only] if args.only else TARGETS:
        record[f"make {target}"] = {
            "date": datetime.date.today().isoformat(), "conditions": args.conditions,
            "cores": os.cpu_count(), **measure(target, args.make_args)}
    RECORD.write_text(json.dumps(record, indent=2) + "\n")
    print(f"wrote {RECORD.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
