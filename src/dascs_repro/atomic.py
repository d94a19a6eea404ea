"""Atomic file output: a crash or error never leaves a partial file that looks valid."""

from __future__ import annotations

import contextlib
import os
import secrets
import tempfile
from collections.abc import Iterator
from pathlib import Path

__all__ = ["atomic_output"]

#: Mode asked for when the temporary file is created; the process umask is taken off it
#: by the operating system, as for any file a program opens for writing (0644 under
#: umask 022).
_CREATE_MODE = 0o666
#: Random bytes in a temporary name (16 hex digits), and how many names to try.
_NAME_BYTES = 8
_NAME_TRIES = tempfile.TMP_MAX


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success rename it onto ``path``.

    On any exception the temporary file is removed and ``path`` is left untouched. Writers
    must not infer the format from the temporary name's suffix (``.tmp``). Nest two of
    them to write a pair of files: a failure in either leaves neither. The file gets the
    permissions of any newly created file (0666 less the umask), not the 0600 of
    :func:`tempfile.mkstemp`.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = _create_beside(path)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def _create_beside(path: Path) -> Path:
    """Create an empty, new ``.{name}.{random}.tmp`` file in ``path``'s folder."""
    for _ in range(_NAME_TRIES):
        tmp = path.parent / f".{path.name}.{secrets.token_hex(_NAME_BYTES)}.tmp"
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, _CREATE_MODE)
        except FileExistsError:
            continue
        os.close(fd)
        return tmp
    raise FileExistsError(f"no free temporary name beside {path} after {_NAME_TRIES} tries")
