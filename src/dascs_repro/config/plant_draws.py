"""Monte Carlo over plant uncertainty (issue 37 item 5): seeded draws of the plant a
family's pick is run on, each as the dotted values of a variant of a base scenario
(:func:`~dascs_repro.config.overrides.variant_scenario`, validated as any scenario).

Every quantity is drawn uniformly from its ``[low, high]`` of the config's
``monte_carlo`` section: the payload's mass, landing time (rounded to the base
scenario's control samples, where the run adds a payload) and a scale on the base
scenario's payload inertia; the drives' friction (Coulomb and viscous parts, the tanh
scale fixed) and rotor inertia (the reflected mass rotor_inertia (2 pi / lead)^2, the
lead fixed); the sensor noise's position standard deviation (the rate's a fixed multiple
of it, each draw its own noise seed); and the actuator delay as a fraction of a delay
margin the caller gives (a matched level's). The payload's centre-of-mass offset is not
drawn: the plant adds a payload at the platform's centre of mass only
(:meth:`dascs_repro.model.plant.StewartPlant.add_payload`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from dascs_repro.errors import ConfigError

__all__ = ["RANGES", "range_problems", "base_problems", "plant_draws"]

#: The drawn quantities: their path in the ``monte_carlo`` section -> unit.
RANGES = {
    "payload_mass": "kg",
    "payload_time": "s",
    "payload_inertia_scale": "times the base scenario's payload inertia",
    "friction.coulomb": "N",
    "friction.viscous": "N s/m",
    "actuator.rotor_inertia": "kg m^2",
    "sensor_noise.position_std": "m",
    "actuator_delay_fraction": "of the delay margin",
}
#: Noise seeds are drawn below this bound (numpy's seeds are any nonnegative integer).
SEED_BOUND = 2**31


def range_problems(spec: Mapping, where: str = "monte_carlo") -> list[str]:
    """What is wrong with the ranges of a ``monte_carlo`` section (the schema has checked
    their types: pairs of numbers >= 0): each low <= high and a delay fraction of at
    most 1. The base scenario is checked when the draws are made (:func:`plant_draws`):
    a config whose scenarios are cut short for a test need not carry a Monte Carlo."""
    problems = []
    for key, unit in RANGES.items():
        low, high = _range(spec, key)
        if low > high:
            problems.append(f"config key `{where}.{key}` = [{low}, {high}]: must be "
                            f"[low, high] with low <= high ({unit})")
    if _range(spec, "actuator_delay_fraction")[1] > 1.0:
        problems.append(f"config key `{where}.actuator_delay_fraction` = "
                        f"{list(_range(spec, 'actuator_delay_fraction'))}: must lie in "
                        "[0, 1] (a delay inside the level's margin)")
    return problems


def base_problems(spec: Mapping, scenarios: Mapping, where: str = "monte_carlo") -> list[str]:
    """What keeps ``spec``'s base scenario from being varied: it must be one of
    ``scenarios``, carry a payload and last past the latest landing."""
    name = spec["base_scenario"]
    base = scenarios.get(name)
    if base is None:
        return [f"config key `{where}.base_scenario` = {name!r}: must be one of the "
                f"scenarios: {', '.join(scenarios)}"]
    problems = []
    if not isinstance(base.get("payload"), Mapping):
        problems.append(f"config key `{where}.base_scenario` = {name!r}: must be a scenario "
                        "with a payload (its inertia is the one payload_inertia_scale scales)")
    if _range(spec, "payload_time")[1] >= base["duration"]:
        problems.append(f"config key `{where}.payload_time` = {list(_range(spec, 'payload_time'))}"
                        f": must end before scenarios.{name}.duration = {base['duration']} s")
    return problems


def plant_draws(spec: Mapping, scenarios: Mapping, n: int, seed: int,
                delay_margin: float | None = None) -> list[dict]:
    """``n`` draws of the plant, each the dotted values of a variant of the base scenario.

    Parameters
    ----------
    spec : mapping
        The config's ``monte_carlo`` section (checked: :func:`range_problems`).
    scenarios : mapping
        The config's scenarios; ``spec["base_scenario"]`` is the one the draws vary (its
        payload's inertia is the one scaled).
    n : int
        Number of draws, >= 1.
    seed : int
        Seed of the draws: the same seed gives the same draws, and draw k is the same for
        every ``n`` > k (each draw has its own stream of ``SeedSequence(seed)``).
    delay_margin : float or None
        The level's delay margin, s: ``plant.actuator_delay`` is drawn as
        ``actuator_delay_fraction`` of it; None: the base scenario's delay is kept.

    Raises
    ------
    ConfigError
        ``n`` < 1, or a base scenario the draws cannot vary (:func:`base_problems`).

    Returns
    -------
    list of dict
        Per draw: ``payload`` (mass, time, inertia), ``plant.friction``,
        ``plant.actuator``, ``sensor_noise`` and, with a margin, ``plant.actuator_delay``.
    """
    problems = base_problems(spec, scenarios) + (
        [] if n >= 1 else [f"plant_draws: n = {n}: must be >= 1 draw"])
    if problems:
        raise ConfigError("\n".join(problems))
    base_scenario = scenarios[spec["base_scenario"]]
    return [_draw(spec, base_scenario, np.random.default_rng(stream), delay_margin)
            for stream in np.random.SeedSequence(seed).spawn(n)]


def _draw(spec: Mapping, base_scenario: Mapping, rng, delay_margin) -> dict:
    """One draw from its own generator: draw k depends on the seed and k only, so that
    more draws keep the first ones."""
    value = {key: float(rng.uniform(*_range(spec, key))) for key in RANGES}
    inertia = np.asarray(base_scenario["payload"]["inertia"], dtype=float)
    ts = float(base_scenario["sample_period"])
    position_std = value["sensor_noise.position_std"]
    draw = {
        "payload": {"mass": value["payload_mass"],
                    "time": round(value["payload_time"] / ts) * ts,   # a control sample
                    "inertia": (value["payload_inertia_scale"] * inertia).tolist()},
        "plant.friction": {"coulomb": value["friction.coulomb"],
                           "viscous": value["friction.viscous"],
                           "velocity_scale": float(spec["friction"]["velocity_scale"])},
        "plant.actuator": {"rotor_inertia": value["actuator.rotor_inertia"],
                           "screw_lead": float(spec["actuator"]["screw_lead"])},
        "sensor_noise": {"position_std": position_std,
                         "velocity_std": float(spec["sensor_noise"]["velocity_ratio"])
                         * position_std,
                         "seed": int(rng.integers(0, SEED_BOUND))},
    }
    if delay_margin is not None:
        draw["plant.actuator_delay"] = value["actuator_delay_fraction"] * delay_margin
    return draw


def _range(spec: Mapping, key: str) -> tuple[float, float]:
    """The ``[low, high]`` at the dotted ``key`` of ``spec``."""
    node = spec
    for part in key.split("."):
        node = node[part]
    low, high = node
    return float(low), float(high)
