"""Margin bisections started around a predicted margin (dascs_repro.search.margin_starts,
Bisection.around): a right prediction is bracketed in two runs, a wrong one still to the
tolerance and over the default start's range; the predictions are the fixed-gain loops'
frequency-domain margins over the plants each condition's run sees."""
import copy
import math

import pytest

from dascs_repro.search.margin_starts import predicted_margins
from dascs_repro.search.stability_margins import (BRACKET_FACTOR, MAX_BRACKET_STEPS, Bisection,
                                                  margin_settings)


def _run(b: Bisection, edge: float) -> Bisection:
    """Run ``b`` against a loop that survives every value below ``edge``."""
    while not b.done:
        value = b.next_value()
        b.record(value, "" if value < edge else f"unstable at {value}")
    return b


@pytest.mark.parametrize("edge", [2.3e-3, 1.0, 4.7])
@pytest.mark.parametrize("off", [1.0, 1.02, 0.98])
def test_a_right_prediction_is_bracketed_in_two_runs(edge, off):
    b = _run(Bisection.around(edge * off, 0.05), edge)
    low, high = b.result()["bracket"]
    assert low < edge <= high <= 1.05 * low * (1 + 1e-12)
    assert len(b.runs) == 2 and b.result()["predicted"] == edge * off


@pytest.mark.parametrize("off", [0.05, 0.3, 0.9, 1.2, 3.0, 20.0])
def test_a_wrong_prediction_still_brackets_the_edge_to_the_tolerance(off):
    edge = 3.7e-3
    b = _run(Bisection.around(edge * off, 0.05), edge)
    low, high = b.result()["bracket"]
    assert low < edge <= high <= 1.05 * low * (1 + 1e-12) and b.result()["margin"] == low
    # the bracket's factor squares each step up to 2: a wrong prediction costs at most a
    # few runs more than the default search (factor 2) from the same first value
    default = _run(Bisection(b.start, 0.05), edge)
    assert len(b.runs) <= len(default.runs) + 4


def test_a_prediction_reaches_as_far_as_the_default_start():
    reach = BRACKET_FACTOR ** (MAX_BRACKET_STEPS - 1)
    for edge in (math.inf, 0.0):
        predicted, default = (_run(Bisection.around(1.0, 0.05), edge),
                              _run(Bisection(1.0, 0.05), edge))
        for b in (predicted, default):
            values = [v for v, _ in b.runs]
            assert max(values) / min(values) >= reach * (1 - 1e-12)
        assert len(default.runs) == MAX_BRACKET_STEPS
    assert _run(Bisection.around(1.0, 0.05), math.inf).result()["beyond_range"]
    assert _run(Bisection.around(1.0, 0.05), 0.0).result()["margin"] is None


def test_the_record_names_the_predicted_starts_only_where_they_were_used(config):
    spec = config["margins"]
    assert margin_settings(spec, ("gain",), predicted=True)[
        "start_from_frequency_domain"] == spec["start_from_frequency_domain"]
    assert "start_from_frequency_domain" not in margin_settings(spec, ("gain",))
    spec = {k: v for k, v in spec.items() if k != "start_from_frequency_domain"}
    assert "start_from_frequency_domain" not in margin_settings(spec, ("gain",), True)


@pytest.mark.exudyn
def test_the_fixed_gain_loops_are_predicted_over_the_plants_their_runs_see(config):
    """The PID's margins under each condition, from the plant linearised at one pose:
    the payload raises every margin of this kd-limited loop, so the landing (both plants)
    takes the no-payload one; an adaptive loop and a config without the key get none."""
    cfg = copy.deepcopy(config)
    cfg["margins"]["start_from_frequency_domain"] = {"poses": 1}
    margins = ("delay", "lag", "gain")
    found = predicted_margins({"P": (cfg, "PID"), "S": (cfg, "SMRAC")}, margins)
    assert {k for k in found} == {("P", m, c) for m in margins for c in cfg["margins"][
        "conditions"]}
    for m in margins:
        light, heavy = found[("P", m, "no_payload")], found[("P", m, "payload_from_start")]
        assert 0 < light < heavy and found[("P", m, "landing")] == light
    # the config's PID: a gain margin of a few (docs/frequency.md), delays of ms
    assert 1.5 < found[("P", "gain", "no_payload")] < 10
    assert 2e-4 < found[("P", "delay", "no_payload")] < found[("P", "lag", "no_payload")]
    del cfg["margins"]["start_from_frequency_domain"]
    assert predicted_margins({"P": (cfg, "PID")}, margins) == {}
