"""The reach check of the config's validation (dascs_repro.config.validation) reads one
period of a repeating trajectory: its findings over a long run are those of every sample."""
from __future__ import annotations

import copy

import numpy as np
import pytest

from dascs_repro.config import validation
from dascs_repro.model.geometry import geometry_from_config

#: A circle off the centre that leaves the legs' stroke on its far side, 0.7 s into its 2 s
#: period.
WIDE = {"type": "circle", "radius": 0.15, "frequency": 0.5, "phase_deg": 180.0,
        "center": [0.15, 0.0, 0.5]}


def _texts(config, sc) -> list[str]:
    leg = config["plant"]["leg"]
    geometry = geometry_from_config(config["plant"]["geometry"])
    return list(validation._reach_texts(geometry, leg["min_length"], leg["max_length"], sc))


def _every_sample(monkeypatch, config, sc) -> list[str]:
    with monkeypatch.context() as m:
        m.setattr(validation, "_distinct_samples",
                  lambda s: max(1, int(round(s["duration"] / s["sample_period"]))))
        return _texts(config, sc)


@pytest.mark.parametrize("trajectory", [WIDE, {**WIDE, "radius": 0.1, "center": [0, 0, 0.5]},
                                        {"type": "rotation", "frequency": 0.5,
                                         "amplitude_deg": [40.0, 5.0, 10.0],
                                         "center": [0.0, 0.0, 0.5]}])
def test_a_long_run_of_a_repeating_path_has_the_findings_of_every_sample(
        config, monkeypatch, trajectory):
    sc = {"trajectory": trajectory, "duration": 30.0, "sample_period": 0.001}
    assert validation._distinct_samples(sc) == 2000
    assert _texts(config, sc) == _every_sample(monkeypatch, config, sc)


def test_the_wide_circle_fails_late_in_its_first_period(config):
    found = _texts(config, {"trajectory": WIDE, "duration": 30.0, "sample_period": 0.001})
    assert len(found) == 1 and "outside the stroke" in found[0]
    time = float(found[0].split(" at t = ")[1].split(" s")[0])
    assert 0.5 < time < 2.0


@pytest.mark.parametrize(("trajectory", "sample_period"),
                         [({**WIDE, "frequency": 0.3}, 0.001),   # 3333.3 samples a period
                          ({"type": "helix", "radius": 0.05, "frequency": 1.0,
                            "vertical_amplitude": 0.03, "vertical_frequency": np.sqrt(2.0),
                            "center": [0.0, 0.0, 0.5]}, 0.001)])
def test_a_path_that_does_not_repeat_on_the_sample_grid_is_read_whole(trajectory, sample_period):
    sc = {"trajectory": trajectory, "duration": 12.0, "sample_period": sample_period}
    assert validation._distinct_samples(sc) == 12000


def test_a_run_shorter_than_a_period_reads_its_own_samples():
    sc = {"trajectory": copy.deepcopy(WIDE), "duration": 0.75, "sample_period": 0.001}
    assert validation._distinct_samples(sc) == 750
