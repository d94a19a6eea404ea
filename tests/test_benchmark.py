"""The benchmark's premises (benchmarks/run_benchmark.py; its timings are never asserted).

Its controller share is 1 - open/closed, which is fair only if the open-loop replay of
the recorded forces is the same motion as the closed loop; its sweep must be a valid
config of eight distinct runs.
"""
import copy
import importlib.util

import pytest

from dascs_repro.config import validate_config
from dascs_repro.simulate import run_closed_loop, run_config
from dascs_repro.solver import newton_statistics

from conftest import ROOT

_spec = importlib.util.spec_from_file_location("run_benchmark",
                                               ROOT / "benchmarks" / "run_benchmark.py")
benchmark = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(benchmark)


@pytest.mark.slow
def test_open_loop_replay_repeats_the_closed_loop_motion(config):
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"]["duration"] = 3.2  # through the payload at 3 s
    rc = run_config(cfg, "paper", "DASCS")
    series, meta = run_closed_loop(rc)
    forces = series[benchmark.FORCE_COLUMNS].to_numpy()
    # same forces at the same steps, same payload event: the same Newton path ...
    stats = newton_statistics(benchmark.open_loop_replay(rc, forces))
    assert stats == {k: meta["solver_statistics"][k] for k in stats} and stats["steps"] == 3201
    # ... and the same state to the last bit: the replay stopped one sample early ends
    # where the closed loop's last row starts
    short = rc | {"duration": 3.2 - rc["sample_period"]}
    q_end = benchmark.open_loop_replay(short, forces[:-1]).read_state().q
    assert q_end.tolist() == series[[f"q{i}" for i in range(1, 7)]].iloc[-1].tolist()


def test_sweep_is_a_valid_config_of_eight_distinct_runs(config):
    sweep = benchmark.sweep_config(config)
    validate_config(sweep)
    scenarios = sweep["scenarios"]
    assert len(scenarios) * len(scenarios["sweep0"]["controllers"]) == 8
    assert len({sc["payload"]["time"] for sc in scenarios.values()}) == 4
    assert "paper" in config["scenarios"] and "paper" not in scenarios  # input untouched
