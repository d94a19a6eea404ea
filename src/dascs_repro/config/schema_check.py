"""``config/schema.yaml`` applied to a config, with messages a user can act on: the key,
the value, what the schema allows and its description of the key, and the closest known
key for a misspelt one (``docs/bad_inputs.md``)."""

from __future__ import annotations

import difflib
import functools
import json
import math
import pickle
from pathlib import Path

import jsonschema
import yaml

from dascs_repro.errors import ConfigError

__all__ = ["FAST_LOADER", "SCHEMA_PATH", "schema", "check_schema", "config_key", "shown", "did_you_mean"]

#: libyaml's safe loader (PyYAML's C parser, ten times faster than PyYAML's own) where
#: PyYAML was built with it, else PyYAML's own.
FAST_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
#: The schema every config is checked against.
SCHEMA_PATH = Path(__file__).resolve().parents[3] / "config" / "schema.yaml"
#: Longest value shown in a message.
_MAX_SHOWN = 80
_BOUNDS = (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="),
           ("exclusiveMaximum", "<"))


@functools.cache
def schema() -> dict:
    """config/schema.yaml, read once (callers do not modify it)."""
    with open(SCHEMA_PATH) as fh:
        return yaml.load(fh, Loader=FAST_LOADER)  # noqa: S506 - a safe loader


@functools.cache
def _validator() -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(schema())


@functools.cache
def _top_validator() -> jsonschema.Draft202012Validator:
    """The default schema's top level alone: its sections accept anything."""
    root = schema()
    sections = dict.fromkeys(root["properties"], True)
    return _validator().evolve(schema={**root, "properties": sections})


def check_schema(config, root: dict | None = None) -> None:
    """Raise :class:`ConfigError` with a message per violation of the schema ``root``
    (default: ``config/schema.yaml``) by ``config``.

    Against the default schema a mapping's top-level sections are checked one by one and
    each section's messages are remembered, so the variants of a scenario, which share
    the base config's plant, solver, controllers and metrics, re-check only what they
    change; the messages are those of one check of the whole config.
    """
    if root is None or root is schema():
        messages = _default_messages(config)
    else:
        validator = jsonschema.Draft202012Validator(root)
        messages = _messages(validator.iter_errors(config), root, validator)
    if messages:
        raise ConfigError("\n".join(dict.fromkeys(messages)))


def _messages(errors, root: dict, validator) -> list[str]:
    """The messages of ``errors``, in the order of their keys' paths."""
    errors = sorted(errors, key=lambda e: list(map(str, e.absolute_path)))
    return [m for e in errors for m in _schema_messages(e, root, validator)]


def _default_messages(config) -> list[str]:
    """:func:`_messages` of ``config`` against the default schema: the top level's own
    keywords (type, required and unknown keys) first, then each section in name order,
    as sorting the errors of one whole check by path puts them."""
    root, validator = schema(), _validator()
    top = list(_top_validator().iter_errors(config))
    for error in top:
        error.schema = root  # the schema they are about (e.g. its sections' descriptions)
    messages = _messages(top, root, validator)
    if isinstance(config, dict):
        for name in sorted(root["properties"].keys() & config.keys()):
            messages += _section_messages(name, config[name])
    return messages


#: Messages of a section's value, by section name and :func:`_fingerprint` of the value.
_SECTION_MESSAGES: dict = {}
#: Entries :data:`_SECTION_MESSAGES` holds at most (it is emptied when full).
_MAX_REMEMBERED = 4096


def _section_messages(name: str, value) -> list[str]:
    """The messages of top-level section ``name`` = ``value`` (paths from the config's
    top), remembered."""
    key = (name, _fingerprint(value))
    if key not in _SECTION_MESSAGES:
        if len(_SECTION_MESSAGES) >= _MAX_REMEMBERED:
            _SECTION_MESSAGES.clear()
        validator = _validator()
        errors = list(validator.descend(value, schema()["properties"][name], path=name,
                                        schema_path=name))
        for error in errors:
            error.schema_path.appendleft("properties")
        _SECTION_MESSAGES[key] = tuple(_messages(errors, schema(), validator))
    return list(_SECTION_MESSAGES[key])


def _fingerprint(value) -> bytes:
    """A key equal for two values only if they have the same types and the same contents
    in the same order (``1``, ``1.0`` and ``True`` differ, as for the schema; so do a list
    and a tuple): their pickle. Two equal values may still get two keys (pickle marks an
    object met twice in one value), which only costs a second check."""
    return pickle.dumps(value, protocol=5)


def _schema_messages(error: jsonschema.ValidationError, root: dict, validator) -> list[str]:
    path = list(error.absolute_path)
    key = config_key(path)
    node = _node_at(root, path)
    if error.validator == "anyOf":
        # Report the alternative of the value's own type (e.g. a payload mapping with a bad
        # mass) rather than "is not valid under any of the given schemas".
        for i, alternative in enumerate(error.validator_value):
            alt = _resolve(alternative, root)
            if "type" in alt and validator.is_type(error.instance, alt["type"]):
                inner = [e for e in error.context if e.relative_schema_path[0] == i]
                if alt["type"] in ("object", "array") and inner:
                    return [m for e in inner for m in _schema_messages(e, root, validator)]
    if error.validator == "additionalProperties" and error.validator_value is False:
        allowed = sorted(_resolve(error.schema, root).get("properties", {}))
        return [f"config key `{config_key([*path, extra])}`: unknown key{did_you_mean(extra, allowed)};"
                f" `{key}` takes: {', '.join(allowed)}"
                for extra in sorted(set(error.instance) - set(allowed))]
    if error.validator == "required":
        properties = _resolve(error.schema, root).get("properties", {})
        missing = [(name, properties.get(name, {})) for name in error.validator_value
                   if name not in error.instance]
        return [f"config key `{config_key([*path, name])}` is missing: required, "
                f"{_allowed(child, root)}{_about(child, root)}" for name, child in missing]
    if "propertyNames" in error.absolute_schema_path:
        return [f"config key `{key}` has an entry named {error.instance!r}: names must match "
                f"{error.validator_value} (they become file names and Snakemake wildcards)"]
    return [f"config key `{key}` = {shown(error.instance)}: must be {_allowed(node, root)}"
            f"{_about(node, root)}"]


def config_key(path) -> str:
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "<top level>"


def shown(value) -> str:
    """A config value as YAML would spell it (JSON, and .nan/.inf), shortened."""
    if isinstance(value, float) and not math.isfinite(value):
        return ".nan" if math.isnan(value) else (".inf" if value > 0 else "-.inf")
    text = json.dumps(value, default=str)
    return text if len(text) <= _MAX_SHOWN else text[:_MAX_SHOWN - 3] + "..."


def did_you_mean(word: str, allowed) -> str:
    close = difflib.get_close_matches(word, allowed, n=1)
    return f" (did you mean `{close[0]}`?)" if close else ""


def _resolve(node: dict, root: dict) -> dict:
    """``node`` with its ``$ref`` (``#/$defs/...``) merged in; local keys win."""
    while isinstance(node, dict) and "$ref" in node:
        target = root
        for part in node["$ref"].lstrip("#/").split("/"):
            target = target[part]
        node = {**target, **{k: v for k, v in node.items() if k != "$ref"}}
    return node if isinstance(node, dict) else {}


def _node_at(root: dict, path) -> dict:
    """Schema node of the config value at ``path`` (through anyOf's mapping/list branch)."""
    node = root
    for part in path:
        node = _resolve(node, root)
        if "anyOf" in node:
            wanted = "array" if isinstance(part, int) else "object"
            node = next((_resolve(a, root) for a in node["anyOf"]
                         if _resolve(a, root).get("type") == wanted), {})
        # a conditional mapping's keys (a built-in controller's) may sit in its `else`
        properties = {**_resolve(node.get("else", {}), root).get("properties", {}),
                      **node.get("properties", {})}
        if isinstance(part, int):
            node = node.get("items", {})
        elif part in properties:
            node = properties[part]
        else:
            extra = node.get("additionalProperties")
            node = extra if isinstance(extra, dict) else {}
    return node


def _allowed(node: dict, root: dict) -> str:
    """What a schema node allows, in words: "a number > 0", "null or a number > 0", ..."""
    node = _resolve(node, root)
    if "anyOf" in node:
        return " or ".join(_allowed(a, root) for a in node["anyOf"])
    if "enum" in node:
        return "one of " + ", ".join(map(shown, node["enum"]))
    kind = node.get("type")
    if kind == "number":
        bounds = [f"{op} {node[k]}" for k, op in _BOUNDS if k in node]
        return "a finite number" + (" " + " and ".join(bounds) if bounds else "")
    if kind == "array":
        lo, hi = node.get("minItems"), node.get("maxItems")
        count = (f"{lo}" if lo is not None and lo == hi else f"{lo} to {hi}" if lo and hi
                 else f"at least {lo}" if lo else f"at most {hi}" if hi else "any number of")
        items = "item" if (lo, hi) == (1, 1) or (lo == 1 and hi is None) else "items"
        unique = ", all different" if node.get("uniqueItems") else ""
        return f"a list of {count} {items}{unique}, each {_allowed(node.get('items', {}), root)}"
    if kind == "object":
        required = node.get("required", [])
        if node.get("minProperties"):
            n = node["minProperties"]
            return f"a mapping with at least {n} {'entry' if n == 1 else 'entries'}"
        return "a mapping" + (f" with keys {', '.join(required)}" if required else "")
    if kind == "string" and "pattern" in node:
        return f"a string matching {node['pattern']}"
    return {"null": "null", "boolean": "true or false", "string": "a string"}.get(kind, "valid")


def _about(node: dict, root: dict) -> str:
    """The schema's description of a value, in parentheses (none for the whole config)."""
    description = None if node is root else _resolve(node, root).get("description")
    return f" ({' '.join(description.split())})" if description else ""
