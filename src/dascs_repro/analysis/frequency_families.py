"""Which controllers the frequency-domain check covers, by type (issue 36, item 5): the
fixed-gain loops, analysed as they are, and the paper's adaptive ones, frozen at the
gains of a run (:mod:`dascs_repro.analysis.frozen_gains`). Light on imports, so that
the workflow can name them while it builds the DAG.
"""

from __future__ import annotations

from dascs_repro.control.contract import PAPER_TYPES

__all__ = ["FIXED_GAIN_TYPES", "ADAPTIVE_TYPES", "fixed_gain_names", "adaptive_names"]

#: Controller types whose loop is a fixed-gain PID on (q, q') (PID_FF adds a
#: feedforward outside the loop).
FIXED_GAIN_TYPES = ("pid", "pid_feedforward")
#: Controller types with the adaptive law of eqs. (15)/(25): the paper's.
ADAPTIVE_TYPES = PAPER_TYPES


def fixed_gain_names(config: dict) -> list[str]:
    """The config's controllers of a type in :data:`FIXED_GAIN_TYPES`, in its order (the
    first is the one whose crossover the report's RGA is taken at)."""
    return _of_types(config, FIXED_GAIN_TYPES)


def adaptive_names(config: dict) -> list[str]:
    """The config's controllers of a type in :data:`ADAPTIVE_TYPES`, in its order."""
    return _of_types(config, ADAPTIVE_TYPES)


def _of_types(config: dict, types: tuple[str, ...]) -> list[str]:
    return [name for name, entry in config["controllers"].items()
            if isinstance(entry, dict) and entry.get("type") in types]
