"""The search harness (dascs_repro.search.harness): results in job order whatever order
the workers finish in, a checkpoint that replays an interrupted search to the same end,
and a progress line that says what is done, the best so far and the time left."""
import hashlib
import io
import json
import math
import time

import numpy as np
import pytest

from dascs_repro.search.executors import LocalPool
from dascs_repro.search.harness import Checkpoint, Progress, Search, config_sections
from dascs_repro.search.tuning import coordinate_search


def _slow_square(x):
    time.sleep(0.05 * (3 - x % 3))  # later jobs finish first
    return x * x


class _Serial:
    """An executor in this process that counts what it ran and can fail after N."""

    def __init__(self, fail_after=math.inf):
        self.ran, self.fail_after = [], fail_after

    def map(self, fn, jobs):
        for job in jobs:
            if len(self.ran) >= self.fail_after:
                raise KeyboardInterrupt("interrupted")
            self.ran.append(job)
            yield fn(job)


def _bowl(point):
    a, b, _ = point
    return (math.log10(a) - math.log10(30.0)) ** 2 + (math.log10(b) - math.log10(0.01)) ** 2


def _search_bowl(search):
    def evaluate_many(points, incumbent_j):
        return search.map(_bowl, [(p["a"], p["b"], incumbent_j) for p in points])

    def candidates(point, key):
        return [{**point, key: point[key] * m} for m in (0.1, 0.3, 3.0, 10.0)]

    return coordinate_search(evaluate_many, {"a": 1.0, "b": 1.0}, ("a", "b"),
                             candidates=candidates)


def test_local_pool_returns_results_in_job_order():
    with LocalPool(2) as pool:
        assert list(pool.map(_slow_square, list(range(6)))) == [x * x for x in range(6)]
    with pytest.raises(ValueError, match="workers = 0"):
        LocalPool(0)


def test_checkpoint_keeps_values_exactly_and_skips_a_line_cut_by_a_crash(tmp_path):
    path = tmp_path / "evaluations.jsonl"
    keep = Checkpoint(path)
    values = {"a": 0.1 + 0.2, "b": math.inf, "c": [1.0 / 3.0, None], "d": {"x": -0.0}}
    for key, value in values.items():
        keep.put(key, value)
    with open(path, "a") as fh:
        fh.write('{"key": "e", "val')  # the process died mid-write
    again = Checkpoint(path)
    assert len(again) == 4
    for key, value in values.items():
        assert again.get(key) == (True, value)
    assert again.get("e") == (False, None)
    assert Checkpoint(None).get("a") == (False, None)
    again.put("e", 2.5)  # the next session's first evaluation: a line of its own
    assert Checkpoint(path).get("e") == (True, 2.5) and len(Checkpoint(path)) == 5


def test_a_key_names_the_function_and_the_whole_job():
    assert Checkpoint.key(_bowl, (1.0, 2.0, 3.0)) == Checkpoint.key(_bowl, (1.0, 2.0, 3.0))
    assert Checkpoint.key(_bowl, (1.0, 2.0, 3.0)) != Checkpoint.key(_bowl, (1.0, 2.0, 3.5))
    assert Checkpoint.key(_bowl, (1.0,)) != Checkpoint.key(_slow_square, (1.0,))


def test_a_key_keeps_its_form_so_that_old_checkpoints_replay():
    """The sha256 (64 hex digits, no prefix) of the sorted-keys JSON of [function, job]:
    a changed form would lose every user's checkpoints."""
    job = {"b": (1.0, 2), "a": None}
    text = json.dumps([f"{_bowl.__module__}.{_bowl.__qualname__}", job], sort_keys=True,
                      default=str)
    assert Checkpoint.key(_bowl, job) == hashlib.sha256(text.encode()).hexdigest()


_CONFIG = {"plant": {"mass": 1.0}, "solver": {"step": 1e-3},
           "tuning": {"growth_check": {"window": 1.0}, "robustness": {"noisy": {}}},
           "animation": {"fps": 30}, "scenarios": {"paper": {"duration": 10.0},
                                                   "other": {"duration": 5.0}}}


def test_a_job_holds_the_sections_it_names_and_of_the_scenarios_those_named():
    part = config_sections(_CONFIG, "plant", "tuning.growth_check", scenarios=["paper"])
    assert part == {"plant": {"mass": 1.0}, "tuning": {"growth_check": {"window": 1.0}},
                    "scenarios": {"paper": {"duration": 10.0}}}
    whole = config_sections(_CONFIG, "solver")
    assert whole == {"solver": {"step": 1e-3}, "scenarios": _CONFIG["scenarios"]}


@pytest.mark.parametrize("section, scenarios, named", [
    ("monte_carlo", None, "monte_carlo"), ("tuning.rate_margin", None, "tuning.rate_margin"),
    ("plant.mass.x", None, "plant.mass.x"), ("plant", ["missing"], "scenarios.missing")])
def test_a_section_not_in_the_config_is_named(section, scenarios, named):
    with pytest.raises(KeyError, match=f"`{named}`"):
        config_sections(_CONFIG, section, scenarios=scenarios)


def test_an_interrupted_search_resumed_from_its_checkpoint_ends_as_an_uninterrupted_one(tmp_path):
    whole_executor = _Serial()
    whole = _search_bowl(Search(whole_executor))
    path = tmp_path / "evaluations.jsonl"
    with pytest.raises(KeyboardInterrupt):  # stopped mid-pass, after 7 evaluations
        _search_bowl(Search(_Serial(fail_after=7), Checkpoint(path)))
    assert len(Checkpoint(path)) == 7
    rest = _Serial()
    resumed_search = Search(rest, Checkpoint(path))
    assert _search_bowl(resumed_search) == whole
    assert (resumed_search.replayed, resumed_search.evaluated) == (7, len(whole_executor.ran) - 7)
    assert rest.ran == whole_executor.ran[7:]  # nothing done twice


def test_jobs_of_one_key_in_a_batch_run_once_and_each_gets_the_result():
    """Two candidates with the same config in one round (the comparison's PID 0 and 35)
    make one run: the later job takes the first one's result, in job order, as a replay."""
    executor, seen = _Serial(), []
    search = Search(executor)
    jobs = [(1.0, 1.0, 0.0), (2.0, 1.0, 0.0), (1.0, 1.0, 0.0), (1.0, 1.0, 0.0)]
    results = search.map(_bowl, jobs, on_result=lambda i, r: seen.append((i, r)))
    assert results == [_bowl(j) for j in jobs]
    assert seen == list(enumerate(results))
    assert executor.ran == jobs[:2]
    assert (search.evaluated, search.replayed) == (2, 2)
    assert len(search.checkpoint) == 2


def test_the_same_record_whatever_the_number_of_workers():
    jobs = [(a, b, math.inf) for a in (1.0, 3.0, 30.0) for b in (0.01, 0.1)]
    with LocalPool(1) as one, LocalPool(2) as two:
        assert Search(one).map(_bowl, jobs) == Search(two).map(_bowl, jobs) == \
            [_bowl(j) for j in jobs]


def test_on_result_sees_every_result_in_job_order(tmp_path):
    checkpoint = Checkpoint(tmp_path / "c.jsonl")
    Search(_Serial(), checkpoint).map(_bowl, [(1.0, 1.0, 0.0)])  # the first is replayed
    seen = []
    Search(_Serial(), checkpoint).map(_bowl, [(1.0, 1.0, 0.0), (2.0, 1.0, 0.0)],
                                      on_result=lambda i, r: seen.append((i, r)))
    assert seen == [(0, _bowl((1.0, 1.0, 0.0))), (1, _bowl((2.0, 1.0, 0.0)))]


def test_progress_says_done_of_total_the_best_and_the_time_left(monkeypatch):
    clock = iter([0.0, 60.0, 120.0, 180.0])
    monkeypatch.setattr(time, "perf_counter", lambda: next(clock))
    stream = io.StringIO()
    progress = Progress(stream)
    progress("stage 1 pass 1, coordinate", 1, 4, "best J 0.5 mm")
    progress("stage 1 pass 1, coordinate", 2, 4, "best J 0.4 mm")
    progress("stage 2 grid", 1, 3)
    first, second, third = stream.getvalue().splitlines()
    assert first == "[  1.0 min] stage 1 pass 1, coordinate: 1/4, best J 0.5 mm, ~3.0 min left in this part"
    assert second.endswith("2/4, best J 0.4 mm, ~2.0 min left in this part")
    assert third == "[  3.0 min] stage 2 grid: 1/3, ~2.0 min left in this part"


def test_a_resumed_part_s_time_left_counts_only_the_units_it_ran(monkeypatch):
    """Replayed units took no time: 200 of 210 replayed, 10 run in 10 min, 290 to go is
    ~290 min, not the ~14 min that a mean over all 210 would say."""
    clock = iter([0.0, 600.0])
    monkeypatch.setattr(time, "perf_counter", lambda: next(clock))
    stream = io.StringIO()
    Progress(stream)("calibration", 210, 500, replayed=200)
    assert stream.getvalue().endswith("210/500, ~290.0 min left in this part\n")


def test_a_part_replayed_so_far_gives_no_time_left(monkeypatch):
    clock = iter([0.0, 1.0])
    monkeypatch.setattr(time, "perf_counter", lambda: next(clock))
    stream = io.StringIO()
    Progress(stream)("calibration", 200, 500, replayed=200)
    assert stream.getvalue() == "[  0.0 min] calibration: 200/500\n"


def test_checkpoint_lines_are_json(tmp_path):
    path = tmp_path / "c.jsonl"
    Search(_Serial(), Checkpoint(path)).map(_bowl, [(1.0, 1.0, 0.0), (2.0, 1.0, 0.0)])
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    assert [set(line) for line in lines] == [{"key", "value"}] * 2
    assert np.isclose(lines[1]["value"], _bowl((2.0, 1.0, 0.0)))
