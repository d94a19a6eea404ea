"""The workflow's gate: a bad configuration stops Snakemake before any job, readably.

Snakemake prints a :class:`~snakemake.exceptions.WorkflowError` raised in a Snakefile
with a traceback line of the raising frame (``File ".../common.smk", line 23, in
<module>``), and its own YAML parser names neither line nor column. So the gate prints
the message itself, on stderr, and ends the process with status 1 (:data:`EXIT_STATUS`):
the console shows the message and nothing else.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterable

from dascs_repro.config.loading import read_yaml
from dascs_repro.config.validation import validate_config
from dascs_repro.errors import ConfigError

__all__ = ["EXIT_STATUS", "HEADER", "refuse_unreadable_yaml", "refuse_invalid_config"]

#: Exit status of a refused configuration (Snakemake's own for a workflow error).
EXIT_STATUS = 1
#: First line of every refusal.
HEADER = "invalid configuration, no job was started:"


def refuse_unreadable_yaml(path: str | os.PathLike) -> None:
    """Stop if ``path`` exists and is not valid YAML (or repeats a key); else return.

    For the Snakefile, before its ``configfile:`` directive: the message names the
    file, the line, the column and the problem (:func:`~dascs_repro.config.loading.read_yaml`).
    A missing file is left to Snakemake, which reports it.
    """
    if os.path.exists(path):
        _refuse_on_error(read_yaml, path)


def refuse_invalid_config(configfiles: Iterable[str | os.PathLike], config: dict,
                          step_controllers: bool = True) -> None:
    """Stop if a config file repeats a key or the merged ``config`` is invalid.

    ``configfiles`` are the files Snakemake merged into ``config`` (the directive's and
    any ``--configfile``); YAML keeps the last of two equal keys silently, so each file is
    read again by :func:`~dascs_repro.config.loading.read_yaml`. ``config`` is then checked by
    :func:`~dascs_repro.config.validation.validate_config`, which steps the controllers of
    one's own only with ``step_controllers`` (the Snakefile passes
    ``workflow.is_main_process``: a job's re-parse, on a cluster node or in a remote job,
    steps no user code; the main process checked it before any job ran).
    """
    for path in configfiles:
        _refuse_on_error(read_yaml, path)
    _refuse_on_error(validate_config, config, step_controllers)


def _refuse_on_error(check, *args) -> None:
    try:
        check(*args)
    except ConfigError as err:
        print(f"{HEADER}\n{err}", file=sys.stderr, flush=True)
        raise SystemExit(EXIT_STATUS) from None
