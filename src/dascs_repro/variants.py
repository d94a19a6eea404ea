"""Variants of a scenario: a base scenario with some of its keys set to other values.

A variant is a mapping of dotted key paths (``sample_period``, ``payload.mass``,
``sensor_noise``) to values. Applying it to a scenario replaces the value at each path;
every component before the last must already be a mapping, so a misspelt path is an
error that names it rather than a silently ignored key. The result is then validated as
any scenario is (:func:`dascs_repro.config.validate_config`), which rejects a last
component the schema does not know.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping

from .errors import ConfigError

__all__ = ["apply_overrides"]


def apply_overrides(base: Mapping, overrides: Mapping, where: str) -> dict:
    """A deep copy of ``base`` with each dotted path of ``overrides`` set to its value.

    Parameters
    ----------
    base : mapping
        E.g. a scenario of the config.
    overrides : mapping of str to value
        Dotted paths into ``base`` and their new values (a mapping value replaces the
        whole sub-mapping).
    where : str
        The config key that holds ``overrides``, named in errors.

    Raises
    ------
    ConfigError
        A path whose leading components do not lead to a mapping in ``base``.
    """
    result = copy.deepcopy(dict(base))
    for path, value in overrides.items():
        *parents, last = str(path).split(".")
        node = result
        for depth, part in enumerate(parents):
            if not isinstance(node.get(part), dict):
                prefix = ".".join(parents[:depth + 1])
                raise ConfigError(
                    f"config key `{where}.{path}`: `{prefix}` is not a mapping of the base "
                    f"scenario (it is {node.get(part)!r}), so `{path}` does not exist; "
                    f"known keys there: {', '.join(sorted(node))}")
            node = node[part]
        node[last] = copy.deepcopy(value)
    return result
