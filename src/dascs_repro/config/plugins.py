"""A controller of one's own (``type: python:<module>:<Class>``): loading its class,
checking it against the contract of :mod:`dascs_repro.control.contract` before any job
runs, and hashing its file so that editing it reruns its runs.

The module is imported from the repository root (the directory the workflow runs in) or
``PYTHONPATH``. :func:`contract_problems` judges the entry without building it (module,
class, signatures, ``gains``, ``params`` against ``schema()``); :func:`output_problems`
builds it, prepares it as the run does and steps it once; :func:`controller_source` is
the module's file and hash. ``docs/controllers.md`` walks through an example.
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import inspect
import json
import os
import sys
from pathlib import Path

import jsonschema
import numpy as np

from dascs_repro.config.motion_plan import prepared
from dascs_repro.control.contract import (INIT_ARGS, PYTHON_PREFIX, STEP_ARGS, ContractError,
                                          checked_forces, recorded_gains)
from dascs_repro.model.geometry import geometry_from_config
from dascs_repro.model.trajectories import desired_leg_motion, desired_pose

__all__ = ["load_class", "controller_source", "contract_problems", "output_problems"]


def load_class(kind: str) -> type:
    """The class a ``python:<module>:<Class>`` type names (raises :class:`ContractError`)."""
    module_name, class_name = _split(kind)
    module = _import(module_name)
    cls = getattr(module, class_name, None)
    if not inspect.isclass(cls):
        found = sorted(n for n, v in vars(module).items()
                       if inspect.isclass(v) and v.__module__ == module.__name__)
        raise ContractError(f"module {module_name} has no class {class_name} (its classes: "
                            f"{', '.join(found) or 'none'})")
    return cls


def controller_source(kind: str) -> dict:
    """Module, file (relative to the repository root when inside it) and sha256 of the
    file of a ``python:`` type: what a run of it records, and what reruns it."""
    module_name, _ = _split(kind)
    path = Path(_import(module_name).__file__).resolve()
    shown = os.path.relpath(path, Path.cwd()) if path.is_relative_to(Path.cwd()) else str(path)
    return {"module": module_name, "file": Path(shown).as_posix(),
            "sha256": _file_hash(path, path.stat().st_mtime_ns)}


def contract_problems(kind: str, params: dict) -> list[tuple[str | None, str]]:
    """What keeps an entry from the contract without building it: the module, the class,
    the signatures of ``__init__`` and ``step``, ``gains``, ``schema`` and ``params``
    against that schema. Each problem is (key, reason): key None for the type, else the
    dotted path of the parameter at fault ("" for the parameters as a whole). An empty
    list when the entry keeps the contract."""
    try:
        return list(_contract_problems(kind, json.dumps(params, sort_keys=True)))
    except ContractError as err:
        return [(None, str(err))]


def output_problems(kind: str, params: dict, rc: dict) -> list[str]:
    """What is wrong with building the controller with ``rc``'s sample period, preparing
    it as the run does (:func:`~dascs_repro.config.motion_plan.prepared`) and stepping it
    once on the desired motion of t = 0 (measured = desired): an exception, or forces
    that are not :data:`~dascs_repro.control.contract.N_FORCES` finite numbers
    (:func:`~dascs_repro.control.contract.checked_forces`).

    ``rc`` holds what of a run config the run reads for it: ``plant``, ``trajectory``,
    ``duration`` and ``sample_period``.
    """
    keys = ("plant", "trajectory", "duration", "sample_period")
    return list(_output_problems(kind, json.dumps([params, {k: rc[k] for k in keys}],
                                                  sort_keys=True)))


def _split(kind: str) -> tuple[str, str]:
    parts = kind.removeprefix(PYTHON_PREFIX).split(":")
    if not kind.startswith(PYTHON_PREFIX) or len(parts) != 2 or not all(parts):
        raise ContractError(f"{kind!r} is not of the form python:<module>:<Class>")
    return parts[0], parts[1]


def _import(module_name: str):
    """Import ``module_name`` with the repository root (the working directory) first on
    the path, before ``PYTHONPATH`` and the installed packages (as ``python -m`` would)."""
    root = str(Path.cwd())
    if root not in sys.path:
        sys.path.insert(0, root)
    try:
        return importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name == module_name or module_name.startswith(f"{err.name}."):
            raise ContractError(f"no module named {module_name} importable from the "
                                f"repository root ({root}) or PYTHONPATH") from None
        raise ContractError(f"importing {module_name} failed: {type(err).__name__}: {err}") \
            from None
    except Exception as err:  # the module's own code: a syntax error, an exception, ...
        raise ContractError(f"importing {module_name} failed: {type(err).__name__}: {err}") \
            from None


@functools.lru_cache(maxsize=64)
def _file_hash(path: Path, mtime_ns: int) -> str:
    """sha256 of a file's bytes (cached per modification time)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


@functools.lru_cache(maxsize=256)
def _contract_problems(kind: str, params_json: str) -> tuple[tuple[str | None, str], ...]:
    """Cached by type and parameters: the points of a study share an entry."""
    cls = load_class(kind)
    problems = [(None, p) for method, args in (("__init__", INIT_ARGS), ("step", STEP_ARGS))
                if (p := _signature_problem(cls, method, args))]
    if "gains" in _defined(cls) and not callable(getattr(cls, "gains")):
        problems.append((None, f"{cls.__name__}.gains must be a method returning a dict of "
                               "arrays"))
    if "schema" in _defined(cls):
        problems += _schema_problems(cls, json.loads(params_json))
    return tuple(problems)


def _defined(cls: type) -> set[str]:
    """Names the class or one of its bases defines (not ``object``'s)."""
    return {n for base in cls.__mro__[:-1] for n in vars(base)}


def _signature_problem(cls: type, method: str, args: tuple[str, ...]) -> str | None:
    function = getattr(cls, method, None)
    wanted = f"{cls.__name__}.{method}(self, {', '.join(args)})"
    if method == "step" and not callable(function):
        return f"{cls.__name__} has no method step; the contract needs {wanted}"
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):  # a built-in without a signature: judged when built
        return None
    try:
        signature.bind(None, *args)
    except TypeError:
        shown = (f"{cls.__name__}{inspect.signature(cls)}" if method == "__init__"
                 else f"{cls.__name__}.{method}{signature}")
        return f"{shown} cannot be called as {wanted}"
    return None


def _schema_problems(cls: type, params: dict) -> list[tuple[str | None, str]]:
    try:
        schema = cls.schema()
        jsonschema.Draft202012Validator.check_schema(schema)
    except jsonschema.SchemaError as err:
        return [(None, f"{cls.__name__}.schema() is not a valid JSON schema: {err.message}")]
    except Exception as err:
        return [(None, f"{cls.__name__}.schema() must be callable on the class (a "
                       "staticmethod or classmethod) and return a JSON schema; it raised "
                       f"{type(err).__name__}: {err}")]
    errors = jsonschema.Draft202012Validator(schema).iter_errors(params)
    return [(".".join(map(str, e.absolute_path)), f"{e.message} ({cls.__name__}.schema())")
            for e in sorted(errors, key=lambda e: list(map(str, e.absolute_path)))]


@functools.lru_cache(maxsize=256)
def _output_problems(kind: str, key: str) -> tuple[str, ...]:
    """Cached by type, parameters and run: the points of a study share a first step."""
    params, rc = json.loads(key)
    sample_period = rc["sample_period"]
    cls = load_class(kind)
    try:
        controller = cls(params, sample_period)
    except Exception as err:
        return (f"{cls.__name__}(params, sample_period = {sample_period}) raised "
                f"{type(err).__name__}: {err}",)
    try:
        prepared(controller, rc)
    except Exception as err:
        return (f"prepare(plan) raised {type(err).__name__}: {err} before the first sample",)
    t = 0.0
    geometry = geometry_from_config(rc["plant"]["geometry"])
    qd, qd_dot, qd_ddot = (x[0] for x in desired_leg_motion(
        geometry, *desired_pose(rc["trajectory"], np.full(1, t))))
    try:
        forces = checked_forces(controller.step(t, qd.copy(), qd_dot.copy(), qd, qd_dot,
                                                qd_ddot))
    except ContractError as err:
        return (f"{err} at the first sample (t = {t} s)",)
    except Exception as err:
        return (f"step raised {type(err).__name__}: {err} at the first sample (t = {t} s)",)
    if not np.all(np.isfinite(forces)):
        return (f"step returned non-finite forces {forces.tolist()} at the first sample "
                f"(t = {t} s)",)
    try:
        recorded_gains(controller)
    except Exception as err:
        return (f"gains() after the first sample does not give a dict of arrays of numbers "
                f"({type(err).__name__}: {err})",)
    return ()
