"""Console output of a block into a log (dascs_repro.output_capture), and the probe's
one console line (dascs_repro.probe.probe_summary)."""

from __future__ import annotations

import subprocess
import sys

from dascs_repro.probe import probe_summary

#: A child process writing to stdout and stderr through Python, through the raw file
#: descriptors, and through C stdio (buffered: only a flush puts it out), before, inside
#: and after the block.
CHILD = r"""
import ctypes, os, sys
from dascs_repro.output_capture import output_to
libc = ctypes.CDLL(None)
print("py-out before"); print("py-err before", file=sys.stderr)
log = open(sys.argv[1], "w")
with output_to(log):
    print("py-out inside"); print("py-err inside", file=sys.stderr)
    os.write(1, b"fd1 inside\n"); os.write(2, b"fd2 inside\n")
    libc.printf(b"c-stdio inside\n")
try:
    with output_to(log):
        print("py-out before the error")
        raise RuntimeError("inside")
except RuntimeError:
    pass
print("py-out after"); os.write(2, b"fd2 after\n")
libc.printf(b"c-stdio after\n")
"""


def test_everything_inside_goes_to_the_log_and_nothing_else(tmp_path):
    log = tmp_path / "job.log"
    result = subprocess.run([sys.executable, "-c", CHILD, str(log)], capture_output=True,
                            text=True, check=True)
    assert sorted(log.read_text().splitlines()) == sorted(
        ["py-out inside", "py-err inside", "fd1 inside", "fd2 inside", "c-stdio inside",
         "py-out before the error"])
    assert result.stdout.splitlines() == ["py-out before", "py-out after", "c-stdio after"]
    assert result.stderr.splitlines() == ["py-err before", "fd2 after"]


def test_probe_summary_is_one_line_naming_the_outcome():
    failed = {"SMRAC": {"status": "failed", "detail": "solver failure"},
              "DASCS": {"status": "failed", "detail": "solver failure"}}
    line = probe_summary(failed, "logs/audit/literal_layout_probe.log")
    assert line == ("literal-layout probe: SMRAC, DASCS failed, as the audit expects "
                    "(UNSTATED-joint-layout); the solver's messages are in "
                    "logs/audit/literal_layout_probe.log")
    mixed = {"SMRAC": {"status": "completed", "metrics": []}, **{"DASCS": failed["DASCS"]}}
    line = probe_summary(mixed, "x.log")
    assert "DASCS failed" in line and "SMRAC completed" in line and "\n" not in line
    assert "no run" in probe_summary({}, "x.log")
