"""The stability margins (dascs_repro.search.stability_margins): the bisection brackets a
known edge to the tolerance from either side, reports a range that never failed or never
survived, every margin is bisected under each operating condition and the least reported,
a value survives only if it survives every condition, and the margin command measures
every controller alike."""
import copy
import io
import math

import numpy as np
import pytest

from dascs_repro.search import stability_margins as sm
from dascs_repro.search.harness import Progress, Search
from dascs_repro.search.stability_margins import (BRACKET_FACTOR, MAX_BRACKET_STEPS, Bisection,
                                                  bisect_margins, stability_margins, survives)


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


class _Edges:
    """A search whose loop survives every value below its condition's edge (no run)."""

    def __init__(self, edges: dict):
        self.edges, self.jobs, self.replayed = edges, [], 0

    def map(self, fn, jobs, on_result=None):
        jobs = list(jobs)
        self.jobs += jobs
        results = ["" if value < self.edges[condition] else f"unstable at {value}"
                   for _, _, _, value, condition in jobs]
        for i, result in enumerate(results):
            on_result(i, result)
        return results


def test_each_condition_is_bisected_and_the_least_is_the_margin(config):
    spec = config["margins"]
    assert list(spec["conditions"]) == ["no_payload", "payload_from_start", "landing"]
    edges = {"no_payload": 3.1e-3, "payload_from_start": 5.0e-3, "landing": 1.3e-3}
    search, lines = _Edges(edges), io.StringIO()
    found = bisect_margins({"A": (config, "PID")}, ("lag",), spec, search,
                           Progress(lines), "lag margins")["A"]["lag"]
    # a line per run of each round (the first: one run per condition), then the round's
    first = [value >= edges[condition] for *_, value, condition in search.jobs[:3]]
    text = lines.getvalue()
    for k in (1, 2, 3):
        assert f"lag margins, round 1's runs: {k}/3, {sum(first[:k])} failed" in text
    assert "lag margins: 0/3, round 1" in text
    assert found["condition"] == "landing" and set(found["conditions"]) == set(edges)
    for condition, edge in edges.items():
        low, high = found["conditions"][condition]["bracket"]
        assert low < edge <= high <= (1 + spec["tolerance"]) * low
    assert found["margin"] == found["conditions"]["landing"]["margin"] < 1.3e-3
    assert found["runs"] == found["conditions"]["landing"]["runs"]
    assert {job[4] for job in search.jobs} == set(edges)
    assert {job[2] for job in search.jobs} == {"plant.actuator_time_constant"}


def test_only_the_predicted_bisections_start_around_their_prediction(config):
    spec = config["margins"]
    search = _Edges({c: 2.0 for c in spec["conditions"]})
    found = bisect_margins({"A": (config, "PID")}, ("gain",), spec, search,
                           Progress(io.StringIO()),
                           predicted={("A", "gain", "landing"): 2.02})["A"]["gain"]
    first = {}
    for job in search.jobs:
        first.setdefault(job[4], job[3])
    assert first["landing"] == pytest.approx(2.02 / math.sqrt(1 + spec["tolerance"]))
    assert first["no_payload"] == first["payload_from_start"] == spec["gain"]["start"]
    assert found["conditions"]["landing"]["predicted"] == 2.02
    assert "predicted" not in found["conditions"]["no_payload"]
    assert len(found["conditions"]["landing"]["runs"]) == 2


def test_a_condition_where_even_the_smallest_value_fails_has_the_least_margin(config):
    edges = {"no_payload": 0.0, "payload_from_start": 5.0e-3, "landing": 1.3e-3}
    found = bisect_margins({"A": (config, "PID")}, ("lag",), config["margins"],
                           _Edges(edges), Progress(io.StringIO()))["A"]["lag"]
    assert found["margin"] is None and found["condition"] == "no_payload"


class _Verdicts:
    """An executor judging each margin run by its condition's edge (no run), every run
    failing, the configured loop's (stability_margins.NOMINAL) too, under the conditions
    ``configured_fails`` (a drifting integrator fails at any value); it counts the runs
    it makes."""

    def __init__(self, edges: dict, configured_fails=()):
        self.edges, self.configured_fails, self.ran = edges, set(configured_fails), []

    def map(self, fn, jobs):
        for job in jobs:
            self.ran.append(job)
            _, _, key, value, condition = job
            if condition in self.configured_fails:
                yield "int_qe drifts"
            elif (key, value) == sm.NOMINAL:
                yield ""
            else:
                yield "" if value < self.edges[condition] else f"unstable at {value}"


def test_a_loop_failing_as_configured_has_no_margin_without_a_walk_down(config):
    """Under `landing` the loop fails as configured (its integral drifts): its first value
    fails, the configured loop is run once for both margins (the same job: one run) and
    fails, so both margins are None there after one value each; where the first value
    fails but the configured loop holds (no_payload's low edge), the bisection goes on
    down as before, the configured loop's verdict recorded beside its runs."""
    spec = config["margins"]
    edges = {"no_payload": 0.2e-3, "payload_from_start": 5.0e-3, "landing": 5.0e-3}
    executor = _Verdicts(edges, configured_fails={"landing"})
    found = bisect_margins({"A": (config, "PID")}, ("lag", "delay"), spec, Search(executor),
                           Progress(io.StringIO()))["A"]
    for margin in ("lag", "delay"):
        landing = found[margin]["conditions"]["landing"]
        assert landing["margin"] is None and len(landing["runs"]) == 1
        assert landing["nominal"] == {"failure": "int_qe drifts"}
        assert found[margin]["margin"] is None and found[margin]["condition"] == "landing"
        low = found[margin]["conditions"]["no_payload"]
        assert low["nominal"] == {"failure": ""} and low["margin"] < 0.2e-3 <= low["bracket"][1]
        assert "nominal" not in found[margin]["conditions"]["payload_from_start"]
    configured = [job for job in executor.ran if (job[2], job[3]) == sm.NOMINAL]
    assert sorted(job[4] for job in configured) == ["landing", "no_payload"]


def test_a_gain_margin_starting_as_configured_needs_no_second_run_to_stop(config):
    """The gain margin's start, a factor 1, is the configured loop's run: failing there,
    the bisection stops on the checkpointed verdict, one run in all."""
    spec = {**config["margins"], "gain": {**config["margins"]["gain"], "start": 1.0}}
    executor = _Verdicts({c: 2.0 for c in spec["conditions"]}, configured_fails={"landing"})
    found = bisect_margins({"A": (config, "PID")}, ("gain",), spec, Search(executor),
                           Progress(io.StringIO()))["A"]["gain"]["conditions"]["landing"]
    assert found["margin"] is None and found["runs"] == [{"value": 1.0,
                                                          "failure": "int_qe drifts"}]
    assert sum(job[4] == "landing" for job in executor.ran) == 1


def _result(margin, failed):
    return {"margin": margin, "bracket": [margin, failed], "beyond_range": failed is None,
            "runs": []}


def test_a_value_verified_under_every_condition_is_credited_where_nothing_below_failed():
    """A refinement checked the point at 1.5 ms under every condition; its bisections
    stopped at 1.477 ms (the edge within 5 %), 1.6 ms, and, in one condition, at a failure
    of 1.45 ms (the loop not monotonic there: that failure stands). The credited margin
    is the least again."""
    found = sm.least_margin({"a": _result(1.477e-3, 1.54e-3), "b": _result(1.6e-3, 1.66e-3),
                             "c": _result(None, 2.0e-3)})
    credited = sm.with_verified(found, 1.5e-3)
    assert credited["conditions"]["a"]["margin"] == 1.5e-3
    assert credited["conditions"]["a"]["bracket"] == [1.5e-3, 1.54e-3]
    assert credited["conditions"]["a"]["verified"] == 1.5e-3
    assert credited["conditions"]["b"]["margin"] == 1.6e-3
    assert "verified" not in credited["conditions"]["b"]
    assert credited["conditions"]["c"]["margin"] == 1.5e-3  # nothing at or below 1.5 failed
    assert credited["margin"] == 1.5e-3 and credited["condition"] == "a"
    stands = sm.with_verified(sm.least_margin({"a": _result(1.4e-3, 1.45e-3)}), 1.5e-3)
    assert stands["margin"] == 1.4e-3 and "verified" not in stands["conditions"]["a"]


def test_a_value_survives_only_if_it_survives_every_condition(config, monkeypatch):
    """Without a condition, survives judges every condition in config order and names
    the first that fails; with one, only that one, unnamed."""
    judged = []

    def fake(config, controller, key, value, condition):
        judged.append(condition)
        return "max |q_e| above the bound" if condition == "payload_from_start" else ""

    monkeypatch.setattr(sm, "condition_failure", fake)
    job = (config, "PID", "plant.actuator_gain", 2.0)
    assert survives(job) == "payload_from_start: max |q_e| above the bound"
    assert judged == ["no_payload", "payload_from_start"]
    assert survives((*job, "landing")) == ""
    assert survives((*job, "payload_from_start")) == "max |q_e| above the bound"


@pytest.mark.parametrize("solver", [{}, {"restart_each_step": True}])
def test_a_margin_run_takes_the_margins_solver_over_the_config_s(config, monkeypatch, solver):
    """``margins.solver`` (the config's: the integrator restarted) reaches the margin
    run's solver settings over ``solver``, and only there: the config is not changed."""
    seen = []

    class Stop(Exception):
        pass

    def judged(rc, window, **kwargs):
        seen.append(rc["solver"])
        raise Stop

    monkeypatch.setattr(sm, "judged_run", judged)
    cfg = copy.deepcopy(config)
    cfg["margins"]["solver"] = solver
    before = copy.deepcopy(cfg["solver"])
    with pytest.raises(Stop):
        sm.condition_failure(cfg, "PID", "plant.actuator_gain", 2.0, "no_payload")
    assert seen == [{**before, **solver}] and cfg["solver"] == before
    assert config["margins"]["solver"] == {"restart_each_step": True}


@pytest.mark.exudyn
@pytest.mark.acceptance
def test_the_pid_has_a_gain_margin_and_fails_above_it_by_its_whole_run(config):
    """On 1 s of the paper scenario without a payload a soft PID (the tuning's stage 3:
    kp = ki = 111330, kd = 354) holds 16 x its force and fails at 16.7 x, its error above
    the 5 mm bound in its first window (measured: 13.6 mm; 17.4 x, which the old rule
    of the last two windows credited, has 16 mm; 19 x stops, its forces oscillating at
    231 Hz): a finite gain margin, found to 5 %, and every run above it fails. Measured
    with one generalized-alpha run (``margins.solver`` {}) from ``margins.gain.start``:
    restarted, the loop above its margin stops on a 500 Hz oscillation before its error
    reaches the bound."""
    cfg = copy.deepcopy(config)
    cfg["controllers"]["PID"].update(kp=111330.0, ki=111330.0, kd=354.0)
    cfg["margins"].update(duration=1.0, conditions={"no_payload": {"payload": None}},
                          solver={})
    del cfg["margins"]["start_from_frequency_domain"]  # the path measured: from gain.start
    result = stability_margins(cfg, ["PID"], ["gain"], workers=2, stream=io.StringIO())
    found = result["margins"]["PID"]["gain"]
    low, high = found["bracket"]
    assert 4.0 < low < high <= 1.05 * low and found["margin"] == low
    assert found["condition"] == "no_payload"
    above = [r["failure"] for r in found["runs"] if r["value"] == high][0]
    assert above.startswith("max |q_e|") and "above the 5 mm bound" in above, above
    assert all(r["failure"] for r in found["runs"] if r["value"] > low)
    assert result["settings"]["keys"] == {"gain": "plant.actuator_gain"}
    assert result["settings"]["conditions"] == {"no_payload": {"payload": None}}


def test_a_margin_run_stops_once_its_beginning_settles_a_failure(config):
    """``margins.judge.stop_early``: the watch of every margin run answers with the
    failure of the windows ending ``guard`` s before its last sample, and not before;
    without the key, the runs go to their end."""
    judge = config["margins"]["judge"]
    watch = sm.early_stop(judge, config["metrics"]["effort_cutoff_hz"])
    assert watch.every == judge["stop_early"]["every"] == 2.0
    t = np.arange(0.0, 6.0, 1e-3)
    qe = np.repeat(np.where(t >= 3.3, 7e-3, 1e-5)[:, None], 6, axis=1)
    force = np.full((len(t), 6), 300.0)
    settled = watch.check(t, qe, force)
    assert settled.startswith("max |q_e| 7 mm above the 5 mm bound in the window at "
                              "t = 3.1-3.6 s"), settled
    early = t < 4.0  # the failing window ends 0.6 s before the last sample, within the guard
    assert watch.check(t[early], qe[early], force[early]) == ""
    assert sm.early_stop({k: v for k, v in judge.items() if k != "stop_early"}, 50.0) is None


@pytest.mark.exudyn
@pytest.mark.acceptance
def test_a_failing_margin_run_stops_early_with_its_whole_run_s_verdict(config):
    """The config's PID at a 1.5 ms delay, one generalized-alpha run (its margin there is
    below 1.5 ms; restarted it is 1.81 ms), 4.5 s without a payload: its forces oscillate
    above the bound from the window at 1.6 s. With ``stop_early`` the run stops at its
    check at 4 s with the verdict the whole run gets at its end, the same window and
    values (its 'largest' is the run's so far)."""
    cfg = copy.deepcopy(config)
    cfg["margins"].update(duration=4.5, solver={})
    job = (cfg, "PID", "plant.actuator_delay", 0.0015, "no_payload")
    stopped = sm.condition_failure(*job)
    del cfg["margins"]["judge"]["stop_early"]
    whole = sm.condition_failure(*job)
    assert whole.startswith("the forces' RMS above 50 Hz") and "at t = 1.6-2.1 s" in whole
    head = "scenario 'paper-margin-no_payload', controller 'PID': stopped at t = 3.9990 s: "
    assert stopped.startswith(head), stopped
    assert stopped[len(head):].split(" (largest")[0] == whole.split(" (largest")[0]
