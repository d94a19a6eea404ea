"""Loading and validating the pipeline configuration before any simulation starts.

:func:`validate_config` applies ``config/schema.yaml`` (types, ranges, unknown keys) and
then the checks a schema cannot express: time steps that fit together, a payload inside
the run, a Hurwitz reference model, trajectories the manipulator can reach within its
legs' stroke, and a non-singular geometry. Every error is a :class:`ConfigError` whose
message names the key, the value and what is allowed.
"""

from __future__ import annotations

from pathlib import Path

import jsonschema
import numpy as np
import yaml

from .geometry import geometry_from_config, leg_jacobian, leg_lengths
from .reference_model import lyapunov_matrix, reference_matrix
from .trajectories import desired_pose

__all__ = ["ConfigError", "SCHEMA_PATH", "load_config", "validate_config", "TRAJECTORY_KEYS"]

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "config" / "schema.yaml"
#: Keys each trajectory type needs beyond ``type`` and ``center``.
TRAJECTORY_KEYS = {
    "circle": ("radius", "frequency"),
    "helix": ("radius", "frequency", "vertical_amplitude", "vertical_frequency"),
    "rotation": ("frequency", "amplitude_deg"),
}
#: Leg-Jacobian condition number above which a pose counts as singular.
MAX_CONDITION_NUMBER = 1e4
#: Relative tolerance for "is a whole multiple of".
MULTIPLE_TOLERANCE = 1e-9


class ConfigError(ValueError):
    """An invalid configuration; the message names the key."""


def load_config(path) -> dict:
    """Read a YAML config and validate it (raises :class:`ConfigError`)."""
    with open(path) as fh:
        config = yaml.safe_load(fh)
    validate_config(config)
    return config


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "<top level>"


def _schema_message(error: jsonschema.ValidationError) -> str:
    key = _key(error.absolute_path)
    schema = error.schema if isinstance(error.schema, dict) else {}
    if error.validator == "additionalProperties":
        allowed = sorted(schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        hint = f" (allowed: {', '.join(allowed)})" if allowed else ""
        return f"config key `{key}`: unknown key(s) {', '.join(map(repr, extra))}{hint}"
    if error.validator == "required":
        return f"config key `{key}`: {error.message}"
    if error.validator == "enum":
        return f"config key `{key}` = {error.instance!r}: must be one of {error.validator_value}"
    if error.validator in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
        bound = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=",
                 "exclusiveMaximum": "<"}[error.validator]
        return f"config key `{key}` = {error.instance!r}: must be {bound} {error.validator_value}"
    if error.validator == "type":
        return f"config key `{key}` = {error.instance!r}: must be of type {error.validator_value}"
    if error.validator == "anyOf":
        reasons = "; ".join(sorted({e.message for e in error.context}))
        return f"config key `{key}` = {error.instance!r}: {reasons}"
    return f"config key `{key}` = {error.instance!r}: {error.message}"


def _check_schema(config) -> None:
    with open(SCHEMA_PATH) as fh:
        schema = yaml.safe_load(fh)
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.absolute_path)))
    if errors:
        raise ConfigError("\n".join(_schema_message(e) for e in errors))


def _is_multiple(value: float, unit: float) -> bool:
    ratio = value / unit
    return abs(ratio - round(ratio)) <= MULTIPLE_TOLERANCE * max(1.0, ratio)


def _check_controllers(config) -> None:
    controllers = config["controllers"]
    common = controllers["common"]
    rm = common["reference_model"]
    try:
        lyapunov_matrix(reference_matrix(rm["omega"], rm["zeta"]),
                        np.asarray(common["lyapunov_Q"], dtype=float))
    except ValueError as err:
        raise ConfigError(f"config key `controllers.common`: {err}") from None
    for name, block in controllers.items():
        if name != "common" and block["type"] == "dascs":
            for key in ("alpha", "beta"):
                if key not in block:
                    raise ConfigError(f"config key `controllers.{name}.{key}`: required for a "
                                      "controller of type dascs (a number >= 0)")


def _check_scenario(config, name: str, sc: dict) -> None:
    where = f"scenarios.{name}"
    step = config["solver"]["step"]
    ts, duration = sc["sample_period"], sc["duration"]
    if step > ts or not _is_multiple(ts, step):
        raise ConfigError(f"config key `{where}.sample_period` = {ts}: must be a whole multiple "
                          f">= 1 of solver.step = {step}")
    if duration < ts or not _is_multiple(duration, ts):
        raise ConfigError(f"config key `{where}.duration` = {duration}: must be a whole multiple "
                          f">= 1 of sample_period = {ts}")
    known = [c for c in config["controllers"] if c != "common"]
    for c in sc["controllers"]:
        if c not in known:
            raise ConfigError(f"config key `{where}.controllers` names {c!r}: not a controller "
                              f"of `controllers` (known: {', '.join(known)})")
    payload = sc["payload"]
    if payload is not None and not 0 <= payload["time"] < duration:
        raise ConfigError(f"config key `{where}.payload.time` = {payload['time']}: must be in "
                          f"[0, duration = {duration}) s")
    trajectory = sc["trajectory"]
    for key in TRAJECTORY_KEYS[trajectory["type"]]:
        if key not in trajectory:
            raise ConfigError(f"config key `{where}.trajectory.{key}`: required for a "
                              f"{trajectory['type']} trajectory")
    _check_reachable(config, where, sc)


def _check_reachable(config, where: str, sc: dict) -> None:
    """Desired leg lengths positive, inside the stroke, and far from singular poses."""
    geometry_cfg = dict(config["plant"]["geometry"])
    if "joint_layout" in sc:
        geometry_cfg["joint_layout"] = sc["joint_layout"]
    geometry = geometry_from_config(geometry_cfg)
    leg = config["plant"]["leg"]
    t = np.arange(int(round(sc["duration"] / sc["sample_period"]))) * sc["sample_period"]
    pose, _, _ = desired_pose(sc["trajectory"], t)
    q = leg_lengths(geometry, pose)
    lo, hi = leg["min_length"], leg["max_length"]
    bad = np.argwhere((q < lo) | (q > hi))
    if bad.size:
        k, i = bad[0]
        raise ConfigError(
            f"config key `{where}.trajectory`: desired length of leg {i + 1} is {q[k, i]:.4f} m "
            f"at t = {t[k]:.3f} s, outside the stroke [plant.leg.min_length, "
            f"plant.leg.max_length] = [{lo}, {hi}] m (eq. 7 needs q_d > 0)")
    cond = np.linalg.cond(leg_jacobian(geometry, pose))
    worst = int(np.argmax(cond))
    if not np.isfinite(cond[worst]) or cond[worst] > MAX_CONDITION_NUMBER:
        raise ConfigError(
            f"config key `{where}.trajectory`: leg Jacobian is singular at t = {t[worst]:.3f} s "
            f"(condition number {cond[worst]:.3g} > {MAX_CONDITION_NUMBER:g}); check "
            "plant.geometry")


def validate_config(config) -> None:
    """Raise :class:`ConfigError` naming the first offending key(s); return None if valid."""
    _check_schema(config)
    leg = config["plant"]["leg"]
    if leg["min_length"] >= leg["max_length"]:
        raise ConfigError(f"config key `plant.leg.min_length` = {leg['min_length']}: must be "
                          f"< plant.leg.max_length = {leg['max_length']}")
    _check_controllers(config)
    for name, sc in config["scenarios"].items():
        _check_scenario(config, name, sc)
