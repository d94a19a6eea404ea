"""The comparison's config checked before any run (:mod:`dascs_repro.search.comparison`):
its families, keys, ranges, variants, verdict pairs, points by hand, skipped members and
its protocol (``samples`` of issue 24 or ``effort`` of issue 37); and a comparison
section read from a file of its own (config/comparison_equal_effort.yaml)."""

from __future__ import annotations

from dascs_repro.config.loading import read_yaml
from dascs_repro.config.overrides import apply_overrides
from dascs_repro.config.resolve import controller_names
from dascs_repro.config.schema_check import check_schema
from dascs_repro.errors import ConfigError
from dascs_repro.search.effort import check_effort

__all__ = ["with_comparison", "check_comparison"]


def with_comparison(config: dict, path) -> dict:
    """``config`` with its ``comparison`` section replaced by the one of the YAML file at
    ``path`` (a file of that one key, e.g. config/comparison_equal_effort.yaml), checked
    against the schema."""
    found = read_yaml(path)
    if not isinstance(found, dict) or set(found) != {"comparison"}:
        raise ConfigError(f"{path}: must hold one key, `comparison` (found: "
                          f"{', '.join(found) if isinstance(found, dict) else found!r})")
    merged = {**config, "comparison": found["comparison"]}
    check_schema(merged)
    return merged


def check_comparison(config: dict) -> None:
    """Refuse, before any run, a comparison whose family is not a controller of the
    config nor a variant of one, whose key does not lead to a value of the config, whose
    range is not low < high, or whose sample counts, verdicts, points by hand or
    refinement name no family, or whose skipped member is not one of the robustness set;
    one with both or neither of ``samples`` and ``effort``, an ``effort`` that
    :func:`~dascs_repro.search.effort.check_effort` refuses, or a variant whose name is
    a controller's, whose controller is none, or whose fixed keys lead nowhere."""
    for section in ("comparison", "margins", "tuning"):
        if section not in config:
            raise ConfigError(f"the config has no `{section}` section (config/config.yaml "
                              "shows one)")
    spec = config["comparison"]
    known = controller_names(config)
    if "effort" in spec:
        check_effort(spec)
    elif "samples" not in spec:
        raise ConfigError("config key `comparison`: give exactly one of `samples` (the "
                          "samples and refinement of issue 24) and `effort` (equal effort, "
                          "issue 37)")
    for name, variant in spec.get("variants", {}).items():
        where = f"comparison.variants.{name}"
        if name in known:
            raise ConfigError(f"config key `{where}`: {name!r} is a controller of "
                              "`controllers`; a variant needs a name of its own")
        if variant["controller"] not in known:
            raise ConfigError(f"config key `{where}.controller`: {variant['controller']!r} "
                              f"is not a controller of `controllers` (known: "
                              f"{', '.join(known)})")
        apply_overrides(config, variant["fixed"], f"{where}.fixed")
    for controller, params in spec["families"].items():
        where = f"comparison.families.{controller}"
        if controller not in known and controller not in spec.get("variants", {}):
            raise ConfigError(f"config key `{where}`: {controller!r} is not a controller of "
                              f"`controllers` (known: {', '.join(known)}) nor of "
                              "`comparison.variants`")
        for name, param in params.items():
            low, high = param["range"]
            if not low < high:
                raise ConfigError(f"config key `{where}.{name}.range`: low {low} must be "
                                  f"below high {high}")
            for key in param["keys"]:
                _check_key(config, key, f"{where}.{name}.keys")
    for controller in spec.get("samples_by_family", {}):
        _check_family(spec, controller, f"comparison.samples_by_family.{controller}")
    for name, pair in spec.get("verdicts", {}).items():
        for side in ("first", "other"):
            for family in pair[side]:
                _check_family(spec, family, f"comparison.verdicts.{name}.{side}")
    for family in spec.get("refine", {}).get("families", []):
        _check_family(spec, family, "comparison.refine.families")
    members = config["tuning"]["robustness"]
    for name in spec["skip_members"]:
        if name not in members:
            raise ConfigError(f"config key `comparison.skip_members`: {name!r} is not a member "
                              f"of `tuning.robustness` (members: {', '.join(members)})")
    for k, point in enumerate(spec.get("by_hand", [])):
        where = f"comparison.by_hand[{k}]"
        _check_family(spec, point["controller"], f"{where}.controller")
        for key in point["overrides"]:
            _check_key(config, key, f"{where}.overrides")


def _check_family(spec: dict, family: str, where: str) -> None:
    if family not in spec["families"]:
        raise ConfigError(f"config key `{where}`: {family!r} is not a family of "
                          "`comparison.families`")


def _check_key(config: dict, key: str, where: str) -> None:
    node = config
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise ConfigError(f"config key `{where}`: {key!r} is not a key of the config")
        node = node[part]
