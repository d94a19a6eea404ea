"""The stability margins (dascs_repro.search.stability_margins): the bisection brackets a
known edge to the tolerance from either side, reports a range that never failed or never
survived, and the margin command measures every controller alike."""
import math

import pytest

from dascs_repro.search.stability_margins import BRACKET_FACTOR, MAX_BRACKET_STEPS, Bisection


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
