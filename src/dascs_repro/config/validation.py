"""Validating the pipeline configuration before any simulation starts.

:func:`validate_config` applies ``config/schema.yaml`` (types, ranges, unknown keys;
:mod:`dascs_repro.config.schema_check`) and then the checks a schema cannot express:
finite numbers, a leg stroke that fits the leg bodies, a Lyapunov weight Q that is
positive definite (eq. 24), time steps that fit together, a payload inside the run and on
a control sample, trajectory keys that match their type, the paper's experiment in a
scenario that declares ``compare_with_paper``, trajectories the manipulator can reach
(legs inside their stroke, platform above the base, leg Jacobian far from singular), a
pre-payload window for the settling band when it is relative to it, every scenario a
study, the tuning's robustness set or the margins' conditions generate, and every
controller of one's own
(``type: python:<module>:<Class>``) against the contract of
:mod:`dascs_repro.control.contract` (:mod:`dascs_repro.config.plugins`): its module and
class, their signatures, its parameters against its ``schema()``, and six finite forces
from its first step, after ``prepare`` as the run calls it, in each scenario that runs it
(unless ``step_controllers`` is false: a Snakemake job's re-parse steps no user code).
Every error is a :class:`ConfigError`
whose message names the key, the value and what is allowed; ``docs/bad_inputs.md`` lists
the cases.
"""

from __future__ import annotations

import functools
import json
import math

import numpy as np

from dascs_repro.config.overrides import config_for, variant_scenario
from dascs_repro.config.plant_draws import range_problems
from dascs_repro.config.plugins import contract_problems, output_problems
from dascs_repro.config.resolve import compares_with_paper, controller_names
from dascs_repro.config.schema_check import check_schema, config_key, did_you_mean, schema, shown
from dascs_repro.config.study_points import point_values
from dascs_repro.control.contract import is_external
from dascs_repro.control.reference_model import check_lyapunov_inputs, reference_matrix
from dascs_repro.control.registry import controller_params
from dascs_repro.errors import ConfigError
from dascs_repro.model.geometry import condition_number, geometry_from_config, leg_vectors
from dascs_repro.model.trajectories import desired_pose, period

__all__ = ["TRAJECTORY_KEYS", "TRAJECTORY_OPTIONAL_KEYS", "MAX_CONDITION_NUMBER",
           "PAPER_EXPERIMENT", "validate_config", "variant_errors"]

#: Keys each trajectory type needs beyond ``type`` and ``center``.
TRAJECTORY_KEYS = {
    "circle": ("radius", "frequency"),
    "helix": ("radius", "frequency", "vertical_amplitude", "vertical_frequency"),
    "rotation": ("frequency", "amplitude_deg"),
}
#: Keys each trajectory type may take; any other key would be silently ignored.
TRAJECTORY_OPTIONAL_KEYS = {"circle": ("phase_deg",), "helix": ("phase_deg",), "rotation": ()}
#: Condition number of the leg Jacobian (rotational columns scaled by the platform
#: radius, as :func:`dascs_repro.model.geometry.condition_number`) above which a pose counts as
#: singular. The literal joint layout has 30.6 at home, the conventional one 2.46.
MAX_CONDITION_NUMBER = 1e4
#: What DASCS's alpha and beta may be, per controller type.
DASCS_BOUNDS = {"dascs": "> 0", "dascs_ablation": ">= 0"}
#: The paper's words that make alpha and beta positive.
PAPER_SIGN_CONSTRAINTS = {
    "alpha": 'after eq. (13): "alpha is a positive constant"',
    "beta": 'after eq. (8): "beta is a positive coupling parameter"',
}
#: The experiment Section 4.2 states, which a scenario with ``compare_with_paper: true``
#: must have: key below the scenario -> (value, where the paper states it). What the
#: paper leaves open (sample period, duration, initial condition, payload inertia, ...)
#: may differ. An absent ``phase_deg`` is 0, as eq. (42) has it.
PAPER_EXPERIMENT = {
    "trajectory.type": ("circle", "eq. 42"),
    "trajectory.radius": (0.1, "m, eq. 42"),
    "trajectory.frequency": (1.0, "Hz, eq. 42: cos(2 pi t)"),
    "trajectory.center": ([0.0, 0.0, 0.5], "m, eq. 42"),
    "trajectory.phase_deg": (0.0, "deg, eq. 42: x(0) = 0.1 m, y(0) = 0"),
    "payload.mass": (40.0, "kg, Section 4.2"),
    "payload.time": (3.0, "s, Section 4.2"),
}
#: Relative tolerance for "is a whole multiple of".
MULTIPLE_TOLERANCE = 1e-9
#: Placeholder name of a scenario variant while the schema checks it (its messages then
#: name the config key that defines the variant instead).
_VARIANT = "__variant__"


def validate_config(config, step_controllers: bool = True) -> None:
    """Raise :class:`ConfigError` naming every offending key; return None if valid.

    Schema errors are reported first (all of them); the checks that need a schema-valid
    config run only then, and report every error they find. Without ``step_controllers``
    no controller of one's own is built and stepped (its module is still imported and
    its entry checked against its class).
    """
    check_schema(config)
    errors = list(_non_finite(config, ()))
    if not errors:
        errors += [*_leg_errors(config["plant"]["leg"]), *_controller_errors(config),
                   *_external_errors(config, _external(config), ""),
                   *_metrics_errors(config["metrics"])]
        scenario_errors = {name: list(_scenario_errors(config, name, sc,
                                                       step_controllers=step_controllers))
                           for name, sc in config["scenarios"].items()}
        errors += [e for found in scenario_errors.values() for e in found]
        # the variants of a bad scenario would repeat its errors: judge them once it is valid
        if "tuning" in config and not scenario_errors.get(config["tuning"]["scenario"]):
            errors += _tuning_errors(config, config["tuning"], step_controllers)
        if "margins" in config and not scenario_errors.get(config["margins"]["scenario"]):
            errors += _margins_errors(config, config["margins"], step_controllers)
        for name, spec in config.get("studies", {}).items():
            if not scenario_errors.get(spec["base"]):
                errors += _study_errors(config, name, spec, step_controllers)
        if "monte_carlo" in config:
            errors += range_problems(config["monte_carlo"])
    if errors:
        raise ConfigError("\n".join(errors))


def _non_finite(value, path):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _non_finite(v, (*path, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _non_finite(v, (*path, i))
    elif isinstance(value, float) and not math.isfinite(value):
        yield f"config key `{config_key(path)}` = {shown(value)}: must be a finite number"


def _leg_errors(leg: dict):
    lo, hi = leg["min_length"], leg["max_length"]
    body = max(leg["cylinder_length"], leg["piston_length"])
    reach = leg["cylinder_length"] + leg["piston_length"]
    if lo >= hi:
        yield (f"config key `plant.leg.min_length` = {lo}: must be < plant.leg.max_length = "
               f"{hi} m")
    if lo < body:
        yield (f"config key `plant.leg.min_length` = {lo}: must be >= max(cylinder_length, "
               f"piston_length) = {body} m (a shorter leg would push the piston through the "
               "base joint or the cylinder through the platform joint)")
    if hi > reach:
        yield (f"config key `plant.leg.max_length` = {hi}: must be <= cylinder_length + "
               f"piston_length = {reach:g} m (a longer leg would pull the piston out of the "
               "cylinder)")


def _controller_errors(config):
    controllers = config["controllers"]
    common = controllers["common"]
    rm = common["reference_model"]
    try:
        check_lyapunov_inputs(reference_matrix(rm["omega"], rm["zeta"]), common["lyapunov_Q"])
    except ValueError:  # the schema makes D Hurwitz (omega, zeta > 0), so Q is at fault
        yield (f"config key `controllers.common.lyapunov_Q` = {shown(common['lyapunov_Q'])}: "
               "must be a symmetric positive definite 2x2 matrix (Q of eq. 24)")
    for name in controller_names(config):
        block = controllers[name]
        if block["type"] in ("pid", "pid_feedforward"):
            for key in ("kp", "ki", "kd"):
                if key not in block:
                    yield (f"config key `controllers.{name}.{key}` is missing: required for a "
                           f"controller of type {block['type']}, a finite number >= 0")
        if block.get("model_error") is not None and block["type"] != "pid_feedforward":
            yield (f"config key `controllers.{name}.model_error`: only a controller of type "
                   f"pid_feedforward has a model to be wrong, not {block['type']}")
        if block.get("model_drive") is not None and block["type"] != "pid_feedforward":
            yield (f"config key `controllers.{name}.model_drive`: only a controller of type "
                   f"pid_feedforward has a model of the drives, not {block['type']}")
        if not block["type"].startswith("dascs"):
            continue
        for key in ("alpha", "beta"):
            where = f"controllers.{name}.{key}"
            if key not in block:
                yield (f"config key `{where}` is missing: required for a controller of type "
                       f"{block['type']}, a finite number {DASCS_BOUNDS[block['type']]}")
            elif block["type"] == "dascs" and block[key] <= 0:
                yield (f"config key `{where}` = {shown(block[key])}: must be > 0 for a "
                       f"controller of type dascs ({PAPER_SIGN_CONSTRAINTS[key]}); an ablation "
                       "with alpha = 0 or beta = 0 is `type: dascs_ablation`")


def _external(config) -> list[str]:
    """Names of the controllers of one's own (``type: python:...``)."""
    return [name for name in controller_names(config)
            if is_external(config["controllers"][name]["type"])]


def _entry(config, name: str) -> tuple[str, dict]:
    """A controller's type and parameters (its entry's other keys)."""
    block = config["controllers"][name]
    return block["type"], controller_params(block, None)


def _external_errors(config, names, prefix: str):
    """The contract problems of controllers of one's own, as config-key messages."""
    for name in names:
        kind, params = _entry(config, name)
        for key, problem in contract_problems(kind, params):
            if key is None:  # the type: the module, the class, their signatures
                where = f"`controllers.{name}.type` = {shown(kind)}"
            else:            # a parameter its schema() refuses ("": the parameters)
                where = f"`{config_key(['controllers', name, *filter(None, key.split('.'))])}`"
            yield f"{prefix}config key {where}: controller {name}: {problem}"


def _first_step_errors(config, where: str, sc: dict, names):
    """Build each controller of one's own that ``sc`` runs, prepare it as the run does
    and step it once, on the desired motion of t = 0 (measured = desired): six finite
    forces, or the reason (:func:`~dascs_repro.config.plugins.output_problems`)."""
    run = {"plant": _plant(config, sc), **{k: sc[k] for k in ("trajectory", "duration",
                                                              "sample_period")}}
    for name in names:
        for problem in output_problems(*_entry(config, name), run):
            yield (f"config key `controllers.{name}` (run by `{where}`): controller {name}: "
                   f"{problem}")


def _plant(config, sc: dict) -> dict:
    """The plant a scenario's runs simulate: its own ``joint_layout``, if it has one
    (as :func:`~dascs_repro.config.resolve.run_config` resolves it)."""
    geometry = dict(config["plant"]["geometry"])
    if "joint_layout" in sc:
        geometry["joint_layout"] = sc["joint_layout"]
    return {**config["plant"], "geometry": geometry}


def _metrics_errors(metrics: dict):
    window, span = metrics["envelope_window"], metrics["trend_span"]
    if span < window or not _is_multiple(span, window) or round(span / window) < 2:
        yield (f"config key `metrics.trend_span` = {span}: must be a whole multiple >= 2 of "
               f"metrics.envelope_window = {window} s (the envelope trend needs >= 2 windows)")


def _is_multiple(value: float, unit: float) -> bool:
    ratio = value / unit
    return abs(ratio - round(ratio)) <= MULTIPLE_TOLERANCE * max(1.0, ratio)


def _scenario_errors(config, name: str, sc: dict, where: str | None = None,
                     step_controllers: bool = True):
    """Every check of one scenario (named ``where`` in the messages, by default
    ``scenarios.<name>``) on the config its ``overrides`` make; the controllers of one's
    own it runs are stepped only with ``step_controllers``."""
    where = where or f"scenarios.{name}"
    base = config
    if sc.get("overrides"):
        config, errors = _overridden_config(config, sc, f"{where}.overrides")
        if errors:
            yield from errors
            return
    timing_ok = _timing_fits(sc)
    trajectory_ok = not _missing_trajectory_keys(sc["trajectory"])
    yield from _sample_period_errors(config["solver"]["step"], where, sc)
    yield from _duration_errors(where, sc)
    yield from _scenario_controller_errors(config, where, sc)
    if sc["payload"] is not None and timing_ok:
        yield from _payload_errors(config["metrics"], where, sc)
    if compares_with_paper(sc):
        yield from _paper_experiment_errors(where, sc)
    yield from _trajectory_errors(where, sc["trajectory"])
    if trajectory_ok:
        yield from _reach_errors(config, where, sc)
    own = [c for c in _external(config) if c in sc["controllers"]]
    # an entry the overrides change is checked again; an unchanged one was, at the top
    changed = [c for c in own if config["controllers"][c] != base["controllers"].get(c)]
    yield from _external_errors(config, changed, f"{where}.overrides: ")
    if step_controllers and trajectory_ok and timing_ok:
        yield from _first_step_errors(config, where, sc, [
            c for c in own if not contract_problems(*_entry(config, c))])


def _timing_fits(sc: dict) -> bool:
    """Whether the duration is a whole multiple >= 1 of the sample period."""
    duration, ts = sc["duration"], sc["sample_period"]
    return duration >= ts and _is_multiple(duration, ts)


def _sample_period_errors(step: float, where: str, sc: dict):
    """The sample period must be a whole multiple >= 1 of the solver step."""
    ts = sc["sample_period"]
    if step > ts or not _is_multiple(ts, step):
        yield (f"config keys `{where}.sample_period` = {ts} and `solver.step` = {step}: the "
               "sample period must be a whole multiple >= 1 of the solver step (s); change "
               "one of them")


def _duration_errors(where: str, sc: dict):
    """The duration must be a whole multiple >= 1 of the sample period."""
    if not _timing_fits(sc):
        yield (f"config keys `{where}.duration` = {sc['duration']} and `{where}.sample_period` "
               f"= {sc['sample_period']}: the duration must be a whole multiple >= 1 of the "
               "sample period (s); change one of them")


def _scenario_controller_errors(config, where: str, sc: dict):
    """The scenario's controllers must be entries of ``controllers``."""
    known = controller_names(config)
    for c in sc["controllers"]:
        if c not in known:
            yield (f"config key `{where}.controllers` names {c!r}{did_you_mean(c, known)}: "
                   f"must name controllers of `controllers` (known: {', '.join(known)})")


def _payload_errors(metrics: dict, where: str, sc: dict):
    """The payload falls on a control sample inside the run, and after the settling hold
    when the settling band is measured before it."""
    t_p, duration, ts = sc["payload"]["time"], sc["duration"], sc["sample_period"]
    last = duration - ts
    if not (t_p <= last + MULTIPLE_TOLERANCE * ts and _is_multiple(t_p, ts)):
        yield (f"config key `{where}.payload.time` = {t_p}: must be a control sample time "
               f"k * sample_period in [0, {last:g}] s (duration = {duration} s, "
               f"sample_period = {ts} s)")
    if metrics["settling_reference"] == "pre_payload" and t_p < metrics["settling_hold"]:
        yield (f"config key `{where}.payload.time` = {t_p}: must be >= metrics.settling_hold "
               f"= {metrics['settling_hold']} s when metrics.settling_reference is "
               "pre_payload (the settling band is measured over that long before the "
               "payload); or set metrics.settling_reference: absolute")


def _missing_trajectory_keys(trajectory: dict) -> list[str]:
    """The keys its type needs (:data:`TRAJECTORY_KEYS`) that a trajectory lacks."""
    return [k for k in TRAJECTORY_KEYS[trajectory["type"]] if k not in trajectory]


def _trajectory_errors(where: str, trajectory: dict):
    """Every key its type needs, and none it does not take."""
    kind = trajectory["type"]
    for k in _missing_trajectory_keys(trajectory):
        yield f"config key `{where}.trajectory.{k}` is missing: required for a {kind} trajectory"
    takes = {"type", "center", *TRAJECTORY_KEYS[kind], *TRAJECTORY_OPTIONAL_KEYS[kind]}
    for k in sorted(set(trajectory) - takes):
        yield (f"config key `{where}.trajectory.{k}`: not used by a {kind} trajectory (it "
               f"takes: {', '.join(sorted(takes))}); delete it or change `type`")


def _overridden_config(config, sc: dict, where: str) -> tuple[dict, list[str]]:
    """The config a scenario with ``overrides`` runs with, and the errors of its
    overridden values (each message prefixed with ``where``)."""
    try:
        overridden = config_for(config, sc, where)
        check_schema(_probe(overridden, {k: v for k, v in sc.items() if k != "overrides"}),
                      schema())
    except ConfigError as err:
        return config, [f"{where}: {line}" for line in str(err).splitlines()]
    errors = [*_leg_errors(overridden["plant"]["leg"]), *_controller_errors(overridden)]
    return overridden, [f"{where}: {line}" for line in errors]


def _probe(config, scenario: dict) -> dict:
    """A config of the sections a scenario's runs read and this one scenario (named
    :data:`_VARIANT`): what the schema must accept of a variant, without the config's
    other scenarios, studies and tuning (validated once, not once per variant)."""
    return {**{k: config[k] for k in ("plant", "solver", "controllers", "metrics")},
            "scenarios": {_VARIANT: scenario}}


def _unknown_base(section: str, base: str, config) -> str:
    """The message for ``{section}.scenario`` naming no scenario of the config."""
    known = list(config["scenarios"])
    return (f"config key `{section}.scenario` = {base!r}{did_you_mean(base, known)}: must "
            f"name a scenario of `scenarios` (known: {', '.join(known)})")


def _tuning_errors(config, tuning: dict, step_controllers: bool):
    """Every robustness member must turn the tuning scenario into a valid scenario."""
    base = tuning["scenario"]
    if base not in config["scenarios"]:
        yield _unknown_base("tuning", base, config)
        return
    for member, overrides in tuning["robustness"].items():
        yield from variant_errors(config, base, overrides, f"tuning.robustness.{member}",
                                  step_controllers)


def _margins_errors(config, margins: dict, step_controllers: bool):
    """Every margin condition, with the margin runs' duration, must turn the margins'
    scenario into a valid scenario. A margin run computes no Table 2 metrics, so its
    variants are checked with ``metrics.settling_reference`` absolute (a payload from
    t = 0 needs no pre-payload window)."""
    base = margins["scenario"]
    if base not in config["scenarios"]:
        yield _unknown_base("margins", base, config)
        return
    runs = {**config, "metrics": {**config["metrics"], "settling_reference": "absolute"}}
    for name, overrides in margins["conditions"].items():
        yield from variant_errors(runs, base, {**overrides, "duration": margins["duration"]},
                                  f"margins.conditions.{name}", step_controllers)


def _study_errors(config, name: str, spec: dict, step_controllers: bool):
    """A study's base, controllers and way of varying, then every point as a scenario."""
    where = f"studies.{name}"
    known = list(config["scenarios"])
    if spec["base"] not in known:
        yield (f"config key `{where}.base` = {spec['base']!r}{did_you_mean(spec['base'], known)}"
               f": must name a scenario of `scenarios` (known: {', '.join(known)})")
        return
    controllers = controller_names(config)
    for c in spec.get("controllers", []):
        if c not in controllers:
            yield (f"config key `{where}.controllers` names {c!r}{did_you_mean(c, controllers)}: "
                   f"must name controllers of `controllers` (known: {', '.join(controllers)})")
    ways = [w for w in ("values", "grid", "random") if w in spec]
    if len(ways) != 1:
        yield (f"config key `{where}`: must have exactly one of values, grid, random "
               f"(has {', '.join(ways) or 'none'})")
        return
    axes = [spec["values"]] if "values" in spec else spec.get("grid", [])
    for k, axis in enumerate(axes):
        lengths = {key: len(v) for key, v in axis.items()}
        if len(set(lengths.values())) > 1:
            label = f"{where}.values" if "values" in spec else f"{where}.grid[{k}]"
            yield (f"config key `{label}`: the keys of an axis move together, so their lists "
                   f"must have one length (they have {lengths})")
            return
    if "random" in spec:
        random = spec["random"]
        for key, (low, high) in random["ranges"].items():
            if not low < high or (key in random.get("log", []) and low <= 0):
                yield (f"config key `{where}.random.ranges.{key}` = {[low, high]}: must be "
                       f"[low, high] with low < high{' and low > 0 (log)' if key in random.get('log', []) else ''}")
        for key in random.get("log", []):
            if key not in random["ranges"]:
                yield f"config key `{where}.random.log` names {key!r}, which is not in its ranges"
    fixed = spec.get("fixed", {})
    errors = []
    for point in point_values(spec):
        errors += variant_errors(config, spec["base"], {**fixed, **point}, where,
                                 step_controllers)
    yield from dict.fromkeys(errors)  # one message for a defect every point shares


def variant_errors(config, base: str, overrides: dict, where: str,
                   step_controllers: bool = True) -> list[str]:
    """Errors of scenario ``base`` with ``overrides`` applied
    (:func:`~dascs_repro.config.overrides.variant_scenario`), each naming ``where``
    (``step_controllers``: as :func:`validate_config`)."""
    try:
        scenario = variant_scenario(config["scenarios"][base], overrides, where)
    except ConfigError as err:
        return [str(err)]
    try:
        check_schema(_probe(config, scenario), schema())
    except ConfigError as err:
        return [line.replace(f"scenarios.{_VARIANT}", where) for line in str(err).splitlines()]
    return list(_scenario_errors(config, _VARIANT, scenario, where, step_controllers))


def _paper_experiment_errors(where: str, sc: dict):
    """Keys of a ``compare_with_paper`` scenario that differ from :data:`PAPER_EXPERIMENT`.

    An absent key is skipped: a required one is reported by the other checks, and the
    only optional one, ``phase_deg``, is then 0.
    """
    why = (f"in a scenario with `{where}.compare_with_paper: true`, which reproduces the "
           f"paper's experiment; set it to false to compare the controllers with each other")
    if sc["payload"] is None:
        mass, time = PAPER_EXPERIMENT["payload.mass"][0], PAPER_EXPERIMENT["payload.time"][0]
        yield (f"config key `{where}.payload` = null: must be the paper's payload, {mass:g} kg "
               f"at t = {time:g} s (Section 4.2), {why}")
    for key, (value, source) in PAPER_EXPERIMENT.items():
        block, leaf = key.split(".")
        if sc[block] is not None and leaf in sc[block] and sc[block][leaf] != value:
            yield (f"config key `{where}.{key}` = {shown(sc[block][leaf])}: must be "
                   f"{shown(value)} ({source}) {why}")


def _reach_errors(config, where: str, sc: dict):
    """Desired poses at every control sample: legs in stroke, above the base, not singular."""
    geometry_cfg = _plant(config, sc)["geometry"]
    leg = config["plant"]["leg"]
    inputs = {key: sc[key] for key in ("trajectory", "duration", "sample_period")}
    found = _reach_problems(json.dumps([geometry_cfg, leg["min_length"], leg["max_length"], inputs],
                                       sort_keys=True))
    yield from (f"config key `{where}.trajectory`: {problem}" for problem in found)


def _distinct_samples(sc: dict) -> int:
    """The control samples of a run whose desired poses differ: all of them, or one period's
    when the trajectory repeats after a whole number of samples (its later samples repeat
    the first period's poses, so each problem's first occurrence lies in that period)."""
    samples = max(1, int(round(sc["duration"] / sc["sample_period"])))
    repeat = period(sc["trajectory"])
    if repeat is None:
        return samples
    per_period = repeat / sc["sample_period"]
    whole = abs(per_period - round(per_period)) <= 1e-9 * per_period
    return min(samples, int(round(per_period))) if whole else samples


@functools.lru_cache(maxsize=256)
def _reach_problems(inputs_json: str) -> tuple[str, ...]:
    """The reachability problems of a trajectory (cached: the points of a study share it)."""
    geometry_cfg, lo, hi, sc = json.loads(inputs_json)
    return tuple(_reach_texts(geometry_from_config(geometry_cfg), lo, hi, sc))


def _reach_texts(geometry, lo: float, hi: float, sc: dict):
    t = np.arange(_distinct_samples(sc)) * sc["sample_period"]
    pose, _, _ = desired_pose(sc["trajectory"], t)
    s = leg_vectors(geometry, pose)
    q = np.linalg.norm(s, axis=-1)
    below = np.argwhere(s[..., 2] <= 0)
    if below.size:
        k, i = below[0]
        yield (f"platform joint of leg {i + 1} is at "
               f"z = {s[k, i, 2]:.4f} m at t = {t[k]:.3f} s: the platform must stay above "
               "the base plane (z > 0)")
    outside = np.argwhere((q < lo) | (q > hi))
    if outside.size:
        k, i = outside[0]
        yield (f"desired length of leg {i + 1} is "
               f"{q[k, i]:.4f} m at t = {t[k]:.3f} s, outside the stroke [plant.leg.min_length, "
               f"plant.leg.max_length] = [{lo}, {hi}] m (eq. 7 divides by q_d > 0)")
    cond = condition_number(geometry, pose)
    worst = int(np.argmax(cond))
    if cond[worst] > MAX_CONDITION_NUMBER:
        yield (f"leg Jacobian is singular at t = "
               f"{t[worst]:.3f} s (condition number {cond[worst]:.3g} > "
               f"{MAX_CONDITION_NUMBER:g}); check plant.geometry")
