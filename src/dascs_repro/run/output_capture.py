"""Send a block's console output, Python's and compiled code's alike, to a log file.

Exudyn prints its messages from C++ and through Python's ``sys.stdout`` (its failure
banner is silenced during a run, :func:`dascs_repro.model.solver.solve`). A job whose
failure is expected (the literal-layout probe of :mod:`dascs_repro.analysis.probe`) keeps
whatever is printed in its log with :func:`output_to`, which moves both the Python
streams and the process's file descriptors 1 and 2.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator
from typing import TextIO

__all__ = ["output_to"]

#: File descriptors of standard output and standard error.
_STD_FDS = (1, 2)


@contextlib.contextmanager
def output_to(stream: TextIO) -> Iterator[None]:
    """Within the block, everything written to stdout or stderr goes to ``stream``.

    Parameters
    ----------
    stream : text file
        An open file with a file descriptor (e.g. a job's log opened for writing).

    Notes
    -----
    Python's ``sys.stdout``/``sys.stderr`` are replaced by ``stream``, and descriptors 1
    and 2 are duplicated onto its descriptor (:func:`os.dup2`), so writes of compiled code
    land there too, in the order they are made. Python's and C's buffers are flushed on
    entry and exit, so nothing written before the block lands in the log or the other
    way round. Both are restored on exit, also after an exception.
    """
    _flush_all(sys.stdout, sys.stderr)
    saved_fds = {fd: os.dup(fd) for fd in _STD_FDS}
    saved_streams = sys.stdout, sys.stderr
    try:
        for fd in _STD_FDS:
            os.dup2(stream.fileno(), fd)
        sys.stdout = sys.stderr = stream
        yield
    finally:
        _flush_all(stream)
        sys.stdout, sys.stderr = saved_streams
        for fd, copy in saved_fds.items():
            os.dup2(copy, fd)
            os.close(copy)


def _flush_all(*streams) -> None:
    """Flush the given Python streams, then every C stdio output buffer."""
    for stream in streams:
        stream.flush()
    ctypes.CDLL(None).fflush(None)
