"""Every optional key of config/schema.yaml states its ``default:`` (the catalog's
parameter table is built from them), except the keys listed here, each with the reason it
has none: a value that is required by another key's value (a trajectory's or a
controller's type), or a key whose absence is not a value but turns a feature off or
leaves the base unchanged. A new optional key must either get a default or join a
reason below."""

from __future__ import annotations

from dascs_repro.config.schema_check import schema

#: Reason -> the optional keys without a default (dotted, ``*`` for any name).
NO_DEFAULT = {
    "required by the trajectory's type (validation names the type and the key)": [
        "scenarios.*.trajectory.radius", "scenarios.*.trajectory.frequency",
        "scenarios.*.trajectory.vertical_amplitude",
        "scenarios.*.trajectory.vertical_frequency",
        "scenarios.*.trajectory.amplitude_deg"],
    "required by the controller's type": [
        "$defs.built_in_controller.type", "$defs.built_in_controller.alpha",
        "$defs.built_in_controller.beta", "$defs.built_in_controller.kp",
        "$defs.built_in_controller.ki", "$defs.built_in_controller.kd"],
    "absent: the base config's value, unchanged": [
        "scenarios.*.joint_layout", "scenarios.*.overrides", "studies.*.controllers",
        "studies.*.fixed", "comparison.samples_by_family", "margins.solver.restart_each_step"],
    "absent: the feature is off (its command or rule refuses to run, naming the key)": [
        "tuning", "margins", "comparison", "studies", "monte_carlo", "comparison.baseline_pick",
        "comparison.refine", "comparison.verdicts", "comparison.by_hand", "comparison.variants",
        "margins.start_from_frequency_domain", "margins.judge.stop_early"],
    "one of the comparison's protocols: exactly one of samples and effort is given": [
        "comparison.samples", "comparison.effort"],
    "one of a study's axis kinds: exactly one is given": [
        "studies.*.values", "studies.*.grid", "studies.*.random", "studies.*.random.log"],
}


def optional_without_default(node: dict, path: str = "") -> list[str]:
    """Dotted paths of the properties under ``node`` that are not ``required`` and have
    no ``default``."""
    found = []
    required = set(node.get("required", []))
    for name, child in node.get("properties", {}).items():
        here = f"{path}.{name}".lstrip(".")
        if name not in required and "default" not in child:
            found.append(here)
        found += optional_without_default(child, here)
    if isinstance(node.get("additionalProperties"), dict):
        found += optional_without_default(node["additionalProperties"], f"{path}.*".lstrip("."))
    for key in ("anyOf", "allOf", "oneOf"):
        for alternative in node.get(key, []):
            found += optional_without_default(alternative, path)
    return found


def test_every_optional_key_has_a_default_or_a_stated_reason():
    found = optional_without_default(schema()) + [
        f"$defs.{name}.{path}" for name, definition in schema()["$defs"].items()
        for path in optional_without_default(definition)]
    listed = [key for keys in NO_DEFAULT.values() for key in keys]
    assert sorted(set(found)) == sorted(listed)


def test_a_new_optional_key_without_default_is_found():
    node = {"type": "object", "required": ["a"],
            "properties": {"a": {"type": "number"}, "b": {"type": "number", "default": 1},
                           "c": {"type": "object", "properties": {"d": {"type": "number"}}}}}
    assert optional_without_default(node) == ["c", "c.d"]
