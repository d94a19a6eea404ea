"""The Monte Carlo's plant draws (dascs_repro.config.plant_draws, issue 37 item 5): the
same seed gives the same draws and more draws keep the first ones; every value lies in
its configured range; each draw is a variant scenario the config's checks accept; the
ranges are checked with messages naming the key."""
import copy
import re

import pytest

from dascs_repro.config.overrides import variant_scenario
from dascs_repro.config.plant_draws import RANGES, base_problems, plant_draws, range_problems
from dascs_repro.config.validation import validate_config
from dascs_repro.errors import ConfigError
from workflow_helpers import base_config

#: A matched level's delay margin, s (the largest of comparison.matched_delay_margins).
MARGIN = 0.002


@pytest.fixture(scope="module")
def cfg():
    return base_config()


def _draws(cfg, n, seed=1, margin=MARGIN):
    return plant_draws(cfg["monte_carlo"], cfg["scenarios"], n, seed, margin)


def test_the_same_seed_gives_the_same_draws_and_more_draws_keep_the_first(cfg):
    assert _draws(cfg, 20) == _draws(cfg, 20)
    assert _draws(cfg, 30)[:20] == _draws(cfg, 20)
    assert _draws(cfg, 20, seed=2) != _draws(cfg, 20)
    assert len({d["sensor_noise"]["seed"] for d in _draws(cfg, 20)}) == 20


def test_every_value_lies_in_its_range(cfg):
    mc = cfg["monte_carlo"]
    base = cfg["scenarios"][mc["base_scenario"]]["payload"]["inertia"]
    draws = _draws(cfg, 200)
    values = {
        "payload_mass": [d["payload"]["mass"] for d in draws],
        "payload_time": [d["payload"]["time"] for d in draws],
        "payload_inertia_scale": [d["payload"]["inertia"][2] / base[2] for d in draws],
        "friction.coulomb": [d["plant.friction"]["coulomb"] for d in draws],
        "friction.viscous": [d["plant.friction"]["viscous"] for d in draws],
        "actuator.rotor_inertia": [d["plant.actuator"]["rotor_inertia"] for d in draws],
        "sensor_noise.position_std": [d["sensor_noise"]["position_std"] for d in draws],
        "actuator_delay_fraction": [d["plant.actuator_delay"] / MARGIN for d in draws]}
    assert set(values) == set(RANGES)
    for key, drawn in values.items():
        node = mc
        for part in key.split("."):
            node = node[part]
        low, high = node
        # 1e-12: the ratios above are a product divided again (rounding)
        assert low - 1e-12 <= min(drawn) and max(drawn) <= high * (1 + 1e-12), key
        # uniform on [low, high]: 200 draws span most of it (P(miss > 10 %) ~ 2 x 0.9^200)
        assert max(drawn) - min(drawn) > 0.8 * (high - low), key
    for d in draws:
        assert d["sensor_noise"]["velocity_std"] == pytest.approx(
            mc["sensor_noise"]["velocity_ratio"] * d["sensor_noise"]["position_std"], rel=1e-15)


def test_without_a_margin_the_delay_is_the_base_scenarios(cfg):
    assert all("plant.actuator_delay" not in d for d in _draws(cfg, 5, margin=None))


def test_each_draw_is_a_valid_scenario(cfg):
    config = copy.deepcopy(cfg)
    base = config["scenarios"][config["monte_carlo"]["base_scenario"]]
    for k, draw in enumerate(_draws(cfg, 5)):
        config["scenarios"][f"mc-{k:03d}"] = variant_scenario(base, draw, f"draw {k}")
    validate_config(config, step_controllers=False)


def test_no_draw_without_a_draw(cfg):
    with pytest.raises(ConfigError, match="n = 0: must be >= 1"):
        _draws(cfg, 0)


@pytest.mark.parametrize("key, value, message", [
    ("payload_mass", [60.0, 0.0], "config key `monte_carlo.payload_mass` = [60.0, 0.0]: "
     "must be [low, high] with low <= high (kg)"),
    ("friction.coulomb", [5.0, 1.0], "config key `monte_carlo.friction.coulomb` = [5.0, 1.0]"
     ": must be [low, high] with low <= high (N)"),
    ("actuator_delay_fraction", [0.0, 1.5], "config key `monte_carlo.actuator_delay_fraction`"
     " = [0.0, 1.5]: must lie in [0, 1] (a delay inside the level's margin)"),
])
def test_bad_ranges_are_named(cfg, key, value, message):
    assert range_problems(_with(cfg["monte_carlo"], key, value)) == [message]


@pytest.mark.parametrize("key, value, message", [
    ("payload_time", [1.0, 10.0], "config key `monte_carlo.payload_time` = [1.0, 10.0]: "
     "must end before scenarios.paper.duration = 10.0 s"),
    ("base_scenario", "nope", "config key `monte_carlo.base_scenario` = 'nope': must be one "
     "of the scenarios: paper, "),
])
def test_a_base_scenario_that_cannot_be_varied_is_named_before_any_draw(cfg, key, value,
                                                                         message):
    spec = _with(cfg["monte_carlo"], key, value)
    problems = base_problems(spec, cfg["scenarios"])
    assert len(problems) == 1 and problems[0].startswith(message), problems
    with pytest.raises(ConfigError, match=re.escape(message)):
        plant_draws(spec, cfg["scenarios"], 10, 1)


def test_a_base_scenario_without_a_payload_is_refused(cfg):
    scenarios = copy.deepcopy(cfg["scenarios"])
    scenarios["paper"]["payload"] = None
    assert base_problems(cfg["monte_carlo"], scenarios) == [
        "config key `monte_carlo.base_scenario` = 'paper': must be a scenario with a payload "
        "(its inertia is the one payload_inertia_scale scales)"]


def test_the_configured_monte_carlo_is_valid(cfg):
    assert range_problems(cfg["monte_carlo"]) == []
    assert base_problems(cfg["monte_carlo"], cfg["scenarios"]) == []


def _with(spec, key: str, value) -> dict:
    """A copy of ``spec`` with the dotted ``key`` set to ``value``."""
    spec = copy.deepcopy(spec)
    *parents, last = key.split(".")
    node = spec
    for part in parents:
        node = node[part]
    node[last] = value
    return spec
