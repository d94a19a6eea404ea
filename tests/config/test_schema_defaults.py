"""The schema's defaults are the code's: every ``default:`` of config/schema.yaml is the
value the code takes when the key is absent. The config is
validated, not filled (nothing copies the schema's defaults into it), so the code keeps
its fallbacks: every ``.get("<key>", <fallback>)`` of such a key in the package and the
workflow must have the schema's default as its fallback, and each default must be read
so: a non-null one by at least one such ``.get``, a null one by a ``.get("<key>")``."""

from __future__ import annotations

import ast
import re

import pytest

from dascs_repro.config.schema_check import schema
from workflow_helpers import ROOT

#: Where the code reads config keys: the package, the workflow's rules and scripts, the
#: benchmarks.
CODE_FILES = sorted([*(ROOT / "src" / "dascs_repro").rglob("*.py"),
                     *(ROOT / "workflow").rglob("*.smk"), *(ROOT / "workflow").rglob("*.py"),
                     *(ROOT / "benchmarks").rglob("*.py")])
#: ``.get("key")`` or ``.get("key", fallback)`` with a literal fallback.
GET = re.compile(r'\.get\("(\w+)"(?:, ([^()]+?))?\)')
#: The fallback of a ``.get`` that gives none.
NONE_GIVEN = object()


def schema_defaults(node: dict, path: str = "") -> dict[str, object]:
    """Dotted path (``*`` for any name) -> ``default`` of every schema node that has one."""
    found = {path: node["default"]} if "default" in node else {}
    for name, child in node.get("properties", {}).items():
        found |= schema_defaults(child, f"{path}.{name}".lstrip("."))
    if isinstance(node.get("additionalProperties"), dict):
        found |= schema_defaults(node["additionalProperties"], f"{path}.*".lstrip("."))
    for key in ("anyOf", "allOf", "oneOf"):
        for alternative in node.get(key, []):
            found |= schema_defaults(alternative, path)
    return found


def fallbacks(key: str, files=CODE_FILES) -> list[object]:
    """The fallback of every ``.get`` of ``key`` in ``files`` (:data:`NONE_GIVEN` where
    the ``.get`` gives none)."""
    return [ast.literal_eval(fallback) if fallback else NONE_GIVEN
            for path in files
            for name, fallback in GET.findall(path.read_text(encoding="utf-8")) if name == key]


def problems(default, found: list) -> list[str]:
    """What is wrong with the fallbacks ``found`` of a key whose schema default is
    ``default`` (a ``.get`` without a fallback also reads run configs, which hold every
    key: it counts only for a null default)."""
    explicit = [f for f in found if f is not NONE_GIVEN]
    wrong = [f"fallback {f!r}" for f in explicit
             if f != default or isinstance(f, bool) != isinstance(default, bool)]
    if default is None:
        return wrong if found else ["no .get reads it"]
    return wrong if explicit else ["no .get gives it as the fallback"]


DEFAULTS = schema_defaults(schema()) | {
    f"$defs.{name}.{path}": value for name, definition in schema()["$defs"].items()
    for path, value in schema_defaults(definition).items()}


def test_the_schema_states_the_defaults_the_descriptions_give():
    assert DEFAULTS == {
        "$defs.built_in_controller.coupling_reading": "consistent",
        "$defs.built_in_controller.model_error": None,
        "$defs.built_in_controller.model_error.platform_mass": 1.0,
        "$defs.built_in_controller.model_error.platform_inertia": 1.0,
        "$defs.built_in_controller.model_error.leg_mass": 1.0,
        "$defs.built_in_controller.model_drive": None,
        "plant.actuator_gain": None, "plant.actuator_delay": None, "plant.friction": None,
        "plant.actuator": None, "solver.restart_each_step": False, "margins.solver": {},
        "scenarios.*.trajectory.phase_deg": 0, "scenarios.*.sensor_noise": None,
        "scenarios.*.record_failure": False, "scenarios.*.compare_with_paper": False,
        "animation": {}, "animation.error_magnification": 50, "study_batch_size": 10,
        "monte_carlo.scenarios": {
            "paper": {"base": "paper"}, "paper_drives": {"base": "paper_drives"},
            "helix": {"base": "paper", "set": {"trajectory.type": "helix",
                                               "trajectory.vertical_amplitude": 0.05,
                                               "trajectory.vertical_frequency": 0.5}},
            "rest": {"base": "paper", "set": {"initial_condition": "rest"}}},
        "monte_carlo.scenarios.*.set": {},
        "monte_carlo.pairs": [["DASCS", "SMRAC"], ["DASCS", "DASCS_beta0"], ["DASCS", "PID_FF"],
                              ["DASCS", "PID_FF_model_error"], ["DASCS", "PID"], ["SMRAC", "PID"]],
        "monte_carlo.levels": None}


@pytest.mark.parametrize("path", DEFAULTS)
def test_every_schema_default_is_the_code_s_fallback(path):
    found = fallbacks(path.rsplit(".", 1)[-1])
    assert problems(DEFAULTS[path], found) == [], (path, DEFAULTS[path])


def test_a_different_or_missing_fallback_is_found(tmp_path):
    """The check above can fail: a second fallback, a default no ``.get`` gives, a
    boolean default read as a number."""
    extra = tmp_path / "extra.py"
    extra.write_text('size = config.get("study_batch_size", 12)\n'
                     'fail = sc.get("record_failure", 0)\n')
    files = [*CODE_FILES, extra]
    assert problems(10, fallbacks("study_batch_size", files)) == ["fallback 12"]
    assert problems(False, fallbacks("record_failure", files)) == ["fallback 0"]
    assert problems(3, fallbacks("no_such_key")) == ["no .get gives it as the fallback"]
    assert problems(None, fallbacks("no_such_key")) == ["no .get reads it"]
