"""The benchmark's premises (benchmarks/run_benchmark.py; its timings are never asserted).

Its controller share is 1 - open/closed, which is fair only if the open-loop replay of
the recorded forces is the same motion as the closed loop; its sweep must be a valid
config of eight distinct runs.
"""
import copy
import importlib.util
import json
import sys

import pytest

from dascs_repro.config.validation import validate_config
from dascs_repro.config.resolve import run_config
from dascs_repro.run.closed_loop import run_closed_loop
from dascs_repro.model.solver import newton_statistics

from conftest import ROOT
from workflow_helpers import make_repo, snakemake

_spec = importlib.util.spec_from_file_location("run_benchmark",
                                               ROOT / "benchmarks" / "run_benchmark.py")
benchmark = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(benchmark)


@pytest.mark.exudyn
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


@pytest.mark.workflow
def test_the_sweep_parses_as_a_workflow(config, tmp_path):
    """A config without the `paper` scenario (the sweep's) builds its DAG: the rules of
    the paper's circle (frequency check, animation, article) are simply absent."""
    repo = make_repo(tmp_path / "repo", benchmark.sweep_config(config))
    result = snakemake(repo, "metrics_all", "--cores", "1", "-n", "--quiet", "all")
    assert "simulate" in result.stdout and "frequency" not in result.stdout


def fake_results(closed_s: float = 1.9, share: float = 0.16, step_us: float = 6.4) -> dict:
    """A results dict of the benchmark's shape (README's numbers, DASCS as given)."""
    def one(closed, share_, step):
        return {"closed_loop_s": {"min": closed, "median": closed}, "controller_share": share_,
                "closed_over_open": closed / 1.57,
                "open_loop_s": {"min": 1.57, "median": 1.6}, "controller_step_us": step,
                "read_state_us": 11.2, "set_forces_us": 5.3, "newton_iterations_per_step": 4.38,
                "peak_memory_mb": 164.0, "write_run_s": {"min": 0.51, "median": 0.52}}
    return {"controllers": {"SMRAC": one(1.4, 0.12, 6.4), "DASCS": one(closed_s, share, step_us)},
            "pipeline_from_clean_s": 10.1,
            "sweep8": {"cores1_s": 32.0, "cores2_s": 18.3, "parallel_efficiency": 32.0 / 36.6}}


def test_table_prints_every_target_with_its_verdict():
    table = benchmark.format_table(fake_results())
    rows = {line.split("  ")[0]: line for line in table.splitlines()}
    assert table.splitlines()[0].endswith("target")
    assert rows["closed over open loop"].endswith("<= 1.1 x open loop: not met (DASCS)")
    assert rows["controller + state exchange share"].rstrip().endswith("16.0 %")  # no target
    assert rows["controller step alone (us, six legs)"].endswith("<= 20 us: met")
    assert rows["default snakemake --cores 2 from clean (s)"].endswith("<= 30 s: met")
    assert rows["parallel efficiency on 2 cores"].endswith(">= 85 %: met")   # 87.4 %
    assert rows["Newton iterations per step"].rstrip().endswith("4.38")     # no target
    assert sum("target" in line or ": met" in line or "not met" in line
               for line in table.splitlines()) == 1 + 4


def test_headline_keys_and_the_study_against_its_closed_loop_floor():
    r = fake_results()
    assert benchmark.headline(r) == {"closed_over_open": {"SMRAC": 1.4 / 1.57, "DASCS": 1.9 / 1.57},
                                     "solver_s": {"SMRAC": 1.57, "DASCS": 1.57}}
    r["study"] = {"runs": 40, "wall_s": 50.0, "floor_s": 31.4, "ratio": 50.0 / 31.4,
                  "closed_loop_two_at_once_s": 2.2, "ratio_two_at_once": 50.0 / 44.0,
                  "closed_loop_floor_s": 40.0, "ratio_closed_loop": 1.25, "breakdown_s": {}}
    assert benchmark.headline(r)["study_over_floor"] == 1.25
    table = benchmark.format_table(r)
    assert "study: wall over closed-loop floor" in table and "<= 1.2 x closed-loop floor: not met" in table


def test_verdict_at_and_beyond_the_bound():
    assert benchmark.verdict("controller_step", {"A": 20.0, "B": 10.0}) == "<= 20 us: met"  # the bound counts
    assert benchmark.verdict("efficiency", {"": 0.8}) == ">= 85 %: not met"
    assert benchmark.verdict("closed_over_open", {"A": 1.1, "B": 1.2}) == "<= 1.1 x open loop: not met (B)"


def test_the_readme_quotes_the_recorded_benchmark():
    """README's performance sentence gives docs/benchmark.json's numbers (`--record`)."""
    found = benchmark.README_QUOTE.search((ROOT / "README.md").read_text(encoding="utf-8"))
    assert found, "README.md: no 'a 10 s run costs **…–…×** the solver alone' sentence"
    assert found.groups() == benchmark.quoted(json.loads(benchmark.RECORD.read_text()))


_spec_settings = importlib.util.spec_from_file_location("solver_settings",
                                                        ROOT / "benchmarks" / "solver_settings.py")
solver_settings = importlib.util.module_from_spec(_spec_settings)
_spec_settings.loader.exec_module(solver_settings)


def test_every_solver_variant_names_settings_that_exist(config):
    """Each candidate of benchmarks/solver_settings.py changes a key of the config's
    solver block (one the schema allows, if optional) or an existing Exudyn setting (a
    typo would time the configured solver)."""
    import exudyn as exu

    from dascs_repro.config.schema_check import schema
    keys = set(schema()["properties"]["solver"]["properties"])
    assert set(config["solver"]) <= keys
    for name, (_, overrides, direct, _) in solver_settings.VARIANTS.items():
        assert set(overrides) <= keys, name
        for path in direct:
            target = exu.SimulationSettings()
            *parents, leaf = path.split(".")
            for part in parents:
                target = getattr(target, part)
            assert hasattr(target, leaf), f"{name}: {path}"


_spec_restart = importlib.util.spec_from_file_location("restart_cost",
                                                       ROOT / "benchmarks" / "restart_cost.py")
restart_cost = importlib.util.module_from_spec(_spec_restart)
_spec_restart.loader.exec_module(restart_cost)


@pytest.mark.exudyn
def test_the_restart_breakdown_times_the_consistent_solve_in_a_short_run(tmp_path, monkeypatch):
    """benchmarks/restart_cost.py on a 20 ms run: the profiled time of the consistent-
    acceleration solve inside the restarted run (a renamed call would be timed as 0 s),
    the three runs' CPU times, and the solve alone with and without the velocities,
    written to its JSON."""
    out = tmp_path / "restart_cost.json"
    monkeypatch.setattr(sys, "argv", ["restart_cost.py", "--duration", "0.02", "--out", str(out)])
    restart_cost.main()
    record = json.loads(out.read_text())
    assert record["steps"] == 20
    assert record["consistent_solve_in_run_s"] > 0
    assert set(record["consistent_acceleration_solve_s"]) == {"with_velocities_s", "velocities_zero_s"}
    assert set(record["cpu_s"]) == {"restarted", "configured", "restarted_step_by_step"}
    assert all(s > 0 for s in record["cpu_s"].values())