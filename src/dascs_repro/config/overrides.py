"""Variants of a scenario: a base scenario with some of its keys set to other values.

A variant is a mapping of dotted key paths to values. A path that starts with one of
:data:`CONFIG_SECTIONS` (``plant.platform.mass``, ``controllers.DASCS.beta``) is a value
of the config that the scenario changes for its own runs: it goes into the scenario's
``overrides``, which :func:`config_for` applies. Any other path is a key of the scenario
(``sample_period``, ``payload.mass``, ``sensor_noise``). Setting a path replaces the value
there; every component before the last must already be a mapping, so a misspelt path is
an error that names it rather than a silently ignored key. The result is then validated
as any scenario is (:func:`dascs_repro.config.validation.validate_config`), which also rejects a
last component the schema does not know.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping

from dascs_repro.errors import ConfigError

__all__ = ["CONFIG_SECTIONS", "apply_overrides", "variant_scenario", "config_for"]

#: Top-level config sections a scenario may override for its own runs.
CONFIG_SECTIONS = ("plant", "solver", "controllers")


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
                    f"config key `{where}.{path}`: `{prefix}` is not a mapping (it is "
                    f"{node.get(part)!r}), so `{path}` does not exist; known keys there: "
                    f"{', '.join(sorted(node))}")
            node = node[part]
        node[last] = copy.deepcopy(value)
    return result


def variant_scenario(base: Mapping, values: Mapping, where: str) -> dict:
    """``base`` with ``values`` set: scenario keys in place, config keys into ``overrides``.

    A variant is not the paper's experiment, even of a base that is: its
    ``compare_with_paper`` is false unless ``values`` sets it.
    """
    config_keys = {k: v for k, v in values.items() if str(k).split(".")[0] in CONFIG_SECTIONS}
    scenario = apply_overrides({**base, "compare_with_paper": False},
                               {k: v for k, v in values.items() if k not in config_keys}, where)
    if config_keys:
        scenario["overrides"] = {**scenario.get("overrides", {}), **config_keys}
    return scenario


def config_for(config: Mapping, scenario: Mapping, where: str = "overrides") -> dict:
    """The config a scenario's runs use: ``config`` with the scenario's ``overrides``.

    The sections the overrides set are copies; the others are ``config``'s own, as they
    all are without overrides (a study plans hundreds of runs: copying its whole config
    for each was most of a Snakemake parse).
    """
    overrides = scenario.get("overrides") or {}
    sections = {str(k).split(".")[0] for k in overrides}
    outside = [k for k in overrides if str(k).split(".")[0] not in CONFIG_SECTIONS]
    if outside:
        raise ConfigError(f"config key `{where}.{outside[0]}`: a scenario may override only "
                          f"values under {', '.join(CONFIG_SECTIONS)}")
    return {**config, **apply_overrides({s: config[s] for s in sections}, overrides, where)}
