"""The stability margins (dascs_repro.search.stability_margins): the bisection brackets a
known edge to the tolerance from either side, reports a range that never failed or never
survived, and the margin command measures every controller alike."""
import copy
import io
import math

import pytest

from dascs_repro.search.stability_margins import (BRACKET_FACTOR, MAX_BRACKET_STEPS, Bisection,
                                                  stability_margins)


def _bisect(edge: float, start: float, tolerance: float = 0.05) -> Bisection:
    """Run a bisection against a loop that survives every value below ``edge``."""
    b = Bisection(start, tolerance)
    while not b.done:
        value = b.next_value()
        b.record(value, "" if value < edge else f"unstable at {value}")
    return b


@pytest.mark.parametrize("edge, start", [(3.7e-3, 1e-3), (1.3e-4, 1e-3), (1.0, 1.0),
                                         (2.345, 1.0)])
def test_the_margin_brackets_the_edge_to_the_tolerance(edge, start):
    b = _bisect(edge, start)
    low, high = b.result()["bracket"]
    assert low < edge <= high and high / low <= 1.05
    assert b.result()["margin"] == low
    # a log-scale search: bracket steps, then about log2(log 2 / log 1.05) = 4 halvings
    assert len(b.runs) <= 2 + abs(math.log(edge / start, BRACKET_FACTOR)) + 5


def test_a_range_that_never_fails_or_never_survives_is_reported_as_such():
    never_fails = _bisect(math.inf, 1.0)
    assert never_fails.result()["beyond_range"] and never_fails.result()["bracket"][1] is None
    assert never_fails.result()["margin"] == BRACKET_FACTOR ** (MAX_BRACKET_STEPS - 1)
    always_fails = _bisect(0.0, 1.0)
    assert always_fails.result()["margin"] is None
    assert len(always_fails.runs) == MAX_BRACKET_STEPS


@pytest.mark.exudyn
def test_the_pid_has_a_gain_margin_and_fails_above_it_by_instability(config):
    """On 1 s of the paper scenario a soft PID (the tuning's stage 3: kp = ki = 111330,
    kd = 354) survives 17.4 x its force and fails at 18.2 x, its forces oscillating at
    250 Hz (measured): a finite gain margin, found to 5 %, and the run above it fails as a
    sampled loop with too much gain does."""
    cfg = copy.deepcopy(config)
    cfg["controllers"]["PID"].update(kp=111330.0, ki=111330.0, kd=354.0)
    cfg["margins"]["duration"] = 1.0
    result = stability_margins(cfg, ["PID"], ["gain"], workers=2, stream=io.StringIO())
    found = result["margins"]["PID"]["gain"]
    low, high = found["bracket"]
    assert 4.0 < low < high <= 1.05 * low and found["margin"] == low
    above = [r["failure"] for r in found["runs"] if r["value"] == high][0]
    assert "control loop unstable" in above or "leg stroke limit" in above, above
    assert result["settings"]["keys"] == {"gain": "plant.actuator_gain"}
