"""Held-out fits (`dascs-repro calibrate --fit-on`, issue 38 item 1), on a synthetic
objective: the search runs in this process, each point's Table 2 a smooth function of
its parameters, so that what the fit sees can be changed cell by cell."""
import contextlib
import json
import math

import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis.metrics import QUANTITIES
from dascs_repro.outputs.table2 import read_paper_table2
from dascs_repro.search import calibration
from dascs_repro.search.calibration_space import (CONTROLLERS, SPLITS, evaluation_count,
                                                  table_cells)
from dascs_repro.search.objective import MemberResult
from conftest import PAPER_DIR

TINY = {"coarse": 6, "local": 10, "scan_per_direction": 1}
#: The synthetic optimum: ours = paper when these keys of the variant have these values.
OPTIMUM = {"controllers.common.adaptation_rate_scale": 0.1,
           "controllers.common.initial_gains.k1": 30.0,
           "controllers.DASCS.alpha": 5.0, "controllers.DASCS.beta": 2.0}


@pytest.fixture(scope="module")
def paper_table():
    return read_paper_table2(PAPER_DIR / "table2.csv")


class _Serial:
    """An executor that runs each job here, in order (the fake run is not importable
    by a worker process)."""

    def map(self, fn, jobs):
        return map(fn, jobs)


def _fake_run(paper_table, held_out=(), held_out_factor=1.0):
    """A `calibration._run` whose values are the paper's times exp of a distance of the
    point's log-values from OPTIMUM (SMRAC's independent of alpha and beta, as in the
    plant), and the cells ``held_out`` times ``held_out_factor`` as well; every maximum
    at the payload when k1(0) > 30 N s/m, else at the start."""
    table = paper_table.set_index("quantity")
    held = set(held_out)

    def run(args):
        _, values, controller = args
        keys = [k for k in OPTIMUM if controller == "DASCS" or ".DASCS." not in k]
        offset = sum((k + 1) * math.log(values[key] / OPTIMUM[key]) ** 2 / 4
                     for k, key in enumerate(keys))
        out = {"quantity": list(QUANTITIES)}
        for stat, column in (("max", "max_abs"), ("mean", "mean_abs")):
            out[column] = [float(table.at[q, f"{controller}_{stat}"]) * math.exp(offset)
                           * (held_out_factor if (q, f"{controller}_{stat}") in held else 1.0)
                           for q in QUANTITIES]
        phase = "payload" if values["controllers.common.initial_gains.k1"] > 30.0 else "start"
        out["t_max_phase"] = [phase] * len(QUANTITIES)
        return out

    return run


def _calibrate(monkeypatch, config, paper_table, run, **kwargs):
    monkeypatch.setattr(calibration, "_run", run)
    monkeypatch.setattr(calibration, "open_executor",
                        lambda *a, **k: contextlib.nullcontext(_Serial()))
    monkeypatch.setattr(calibration, "evaluate",
                        lambda cfg, c: (0.1, [MemberResult("nominal", 0.1)]))
    return calibration.calibrate(config, paper_table, budget=TINY, stream=open("/dev/null", "w"),
                                 **kwargs)


def _rms_log(ratios):
    return float(np.sqrt(np.mean(np.log(np.asarray(ratios, float)) ** 2)))


def test_the_splits_partition_table2_as_the_issue_says():
    """(a) the means of X, Y, Z and q_e fitted, the maxima and eps rows held out; (b)
    SMRAC's 30 fitted with every parameter but alpha, beta, then alpha, beta on DASCS's
    means; DASCS's maxima never fitted."""
    means, smrac = SPLITS["means"], SPLITS["smrac"]
    assert len(table_cells()) == 60
    assert len(means.fitted()) == 18 and len(means.held_out()) == 42
    assert all(c.endswith("_mean") and not q.startswith("eps") for q, c in means.fitted())
    assert {c for _, c in smrac.stages[0].cells} == {"SMRAC_max", "SMRAC_mean"}
    assert set(smrac.held_out()) == set(table_cells(controllers=("DASCS",),
                                                    statistics=("max",)))
    space = calibration.space(False)
    assert "alpha" not in {p.name for p in smrac.stages[0].free(space)}
    assert [p.name for p in smrac.stages[1].free(space)] == ["alpha", "beta"]
    assert evaluation_count(TINY, False, smrac) == evaluation_count(TINY) + TINY["local"]


@pytest.mark.parametrize("name", ["means", "smrac"])
def test_the_fit_never_sees_the_held_out_cells(monkeypatch, config, paper_table, name):
    """Scaling the held-out cells by e^5 leaves the search's path (every point, and R of
    every evaluation but the final one over all 60) unchanged; the held-out R is that of
    the held-out cells alone at the best point."""
    held = SPLITS[name].held_out()
    plain = _calibrate(monkeypatch, config, paper_table, _fake_run(paper_table),
                       fit_on=name)
    moved = _calibrate(monkeypatch, config, paper_table,
                       _fake_run(paper_table, held, math.exp(5.0)), fit_on=name)
    assert [h["point"] for h in plain["history"]] == [h["point"] for h in moved["history"]]
    assert [h["residual"] for h in plain["history"] if h["stage"] != "best"] == \
        [h["residual"] for h in moved["history"] if h["stage"] != "best"]
    assert plain["best"] == moved["best"]
    for record in (plain, moved):
        ratios = pd.DataFrame(record["ratios"])
        assert record["held_out"]["cells"] == len(held)
        assert record["held_out"]["residual"] == pytest.approx(
            _rms_log([ratios.at[q, c] for q, c in held]), rel=1e-5)   # ratios kept to 6 decimals
        assert record["fitted"]["residual"] == pytest.approx(
            _rms_log([ratios.at[q, c] for q, c in SPLITS[name].fitted()]), rel=1e-5)
        assert record["best_residual"] == pytest.approx(record["all"]["residual"], rel=1e-12)
        assert record["result"] == f"paper_calibrated_fit_on_{name}"
    # the held-out cells moved by e^5 and nothing else did
    assert moved["fitted"] == plain["fitted"]
    assert moved["held_out"]["residual"] > plain["held_out"]["residual"] + 1.0
    assert moved["held_out"]["within_goal"] == 0


def test_a_later_stage_moves_only_its_parameters_on_its_cells(monkeypatch, config,
                                                               paper_table):
    """Split (b): the points of stage 2 differ from stage 1's best in alpha and beta
    only, and its R is DASCS's means alone (it moves toward the synthetic optimum)."""
    record = _calibrate(monkeypatch, config, paper_table, _fake_run(paper_table),
                        fit_on="smrac")
    first = [h for h in record["history"] if h["stage"] == "local 1"]
    second = [h for h in record["history"] if h["stage"] == "local 2"]
    assert first and second
    start = second[0]["point"]
    for entry in second:
        assert {k for k in entry["point"] if entry["point"][k] != start[k]} <= {"alpha", "beta"}
        ratios = pd.DataFrame(entry["ratios"])
        assert entry["residual"] == pytest.approx(_rms_log(
            [ratios.at[q, "DASCS_mean"] for q in QUANTITIES]), rel=1e-5)
    assert min(h["residual"] for h in second) <= second[0]["residual"]
    assert [s["parameters"] for s in record["split"]["stages"]][1] == ["alpha", "beta"]
    assert record["reported"]["DASCS"]["cells"] == 30


def test_without_a_split_the_fit_is_over_all_sixty(monkeypatch, config, paper_table):
    """No --fit-on: every R of the search is over the 60 values and the record has none
    of a split's keys."""
    record = _calibrate(monkeypatch, config, paper_table, _fake_run(paper_table))
    for entry in record["history"]:
        ratios = pd.DataFrame(entry["ratios"])
        assert entry["residual"] == pytest.approx(_rms_log(ratios.to_numpy()), rel=1e-5)
    assert not {"fit_on", "split", "held_out", "fitted", "all"} & set(record)
    assert record["result"] == "paper_calibrated"
    assert {h["stage"] for h in record["history"]} >= {"coarse", "local", "best"}


def test_the_null_model_searches_the_gains_over_the_catalog_drive(monkeypatch, config,
                                                                  paper_table):
    """`--null-model` (issue 38 item 4): no drive parameter in its space or its points,
    the coarse samples of the fit without drives (same seed), and every run on the
    drive of scenario paper_drives as the config states it."""
    from dascs_repro.config.resolve import run_config
    from dascs_repro.config.validation import variant_errors
    from dascs_repro.search.calibration_space import (DRIVE_PARAMETERS, RESULT_NULL,
                                                      calibrated_scenario, variant_values)

    seen = []
    fake = _fake_run(paper_table)

    def run(args):
        seen.append(args[1])
        return fake(args)

    record = _calibrate(monkeypatch, config, paper_table, run, null_model=True)
    ideal = _calibrate(monkeypatch, config, paper_table, fake)
    drive_names = {p.name for p in DRIVE_PARAMETERS}
    assert not drive_names & set(record["parameters"])
    catalog = config["scenarios"]["paper_drives"]["overrides"]
    assert seen and all(v["plant.friction"] == catalog["plant.friction"]
                        and v["plant.actuator"] == catalog["plant.actuator"] for v in seen)
    assert not any(k.startswith(("plant.friction.", "plant.actuator.")) for v in seen for k in v)
    coarse = [h["point"] for h in record["history"] if h["stage"] == "coarse"]
    assert [{k: v for k, v in p.items() if k != "drive"} for p in coarse] == \
        [h["point"] for h in ideal["history"] if h["stage"] == "coarse"]
    assert all(h["point"]["drive"] == "paper_drives" and not drive_names & set(h["point"])
               for h in record["history"])
    assert record["result"] == RESULT_NULL
    # the record's scenario runs the catalog plant, exactly paper_drives'
    assert variant_errors(config, "paper", record["scenario_values"], "calibration") == []
    full = {**config, "scenarios": {**config["scenarios"],
                                    RESULT_NULL: calibrated_scenario(config, record)}}
    assert run_config(full, RESULT_NULL, "DASCS")["plant"]["friction"] == \
        run_config(config, "paper_drives", "DASCS")["plant"]["friction"]
    assert run_config(full, RESULT_NULL, "SMRAC")["plant"]["actuator"] == \
        run_config(config, "paper_drives", "SMRAC")["plant"]["actuator"]
    with pytest.raises(ValueError, match="not both"):
        calibration.calibrate(config, paper_table, drives=True, null_model=True)
    with pytest.raises(ValueError, match="searches it too"):
        variant_values(config, {"drive": "paper_drives", "coulomb": 10.0})


def test_the_command_line_passes_the_split_and_the_null_model(monkeypatch, tmp_path, capsys):
    """`calibrate --fit-on NAME`, `--null-model` reach the search; an unknown split and
    `--drives --null-model` are refused before any run."""
    from conftest import ROOT
    from dascs_repro.cli import main

    seen = []
    monkeypatch.setattr(calibration, "calibrate",
                        lambda config, paper, **kw: seen.append(kw) or 1 / 0)
    base = ["calibrate", "--paper", str(PAPER_DIR / "table2.csv"),
            "--config", str(ROOT / "config" / "config.yaml"), "--out", str(tmp_path / "c.json")]
    for extra, expected in ((["--fit-on", "means"], ("means", False)),
                            (["--null-model"], (None, True)), ([], (None, False))):
        with pytest.raises(ZeroDivisionError):
            main(base + extra)
        assert (seen[-1]["fit_on"], seen[-1]["null_model"]) == expected
    with pytest.raises(SystemExit):
        main(base + ["--fit-on", "maxima"])
    assert "invalid choice: 'maxima'" in capsys.readouterr().err
    assert main(base + ["--drives", "--null-model"]) == 2
    assert "--drives searches the drive and --null-model fixes it" in capsys.readouterr().err
    assert len(seen) == 3


def test_each_evaluation_records_where_its_maxima_fall(monkeypatch, config, paper_table):
    """The history's ``maxima`` (per controller and row kind, the phases' counts), and
    the audit's best evaluation whose maxima all come at the payload, with its R over
    all 60."""
    from dascs_repro.audit.calibration_record import payload_maxima_fit

    record = _calibrate(monkeypatch, config, paper_table, _fake_run(paper_table))
    for entry in record["history"]:
        k1 = entry["point"]["k1_initial"]
        phase = "payload" if k1 > 30.0 else "start"
        assert entry["maxima"] == {c: {"qe": {phase: 6}, "eps": {phase: 6}}
                                   for c in CONTROLLERS}
    found = payload_maxima_fit(record)
    payload = [h for h in record["history"] if h["point"]["k1_initial"] > 30.0]
    assert found["with_phases"] == len(record["history"])
    assert found["evaluations"] == len(payload) > 0
    best = min(payload, key=lambda h: _rms_log(pd.DataFrame(h["ratios"]).to_numpy()))
    assert found["best"]["point"] == best["point"]
    assert found["best"]["residual"] == pytest.approx(
        _rms_log(pd.DataFrame(best["ratios"]).to_numpy()), rel=1e-12)
    assert found["closest"] == {**found["best"], "at_payload": 12, "maxima": 12}
    # one leg of DASCS's each at the start instead: none has all at the payload, and the
    # closest is the best of those with 11 of 12
    for entry in payload:
        entry["maxima"]["DASCS"]["qe"] = {"payload": 5, "start": 1}
    found = payload_maxima_fit(record)
    assert (found["evaluations"], found["best"]) == (0, None)
    assert (found["closest"]["point"], found["closest"]["at_payload"]) == (best["point"], 11)
    # a record without phases (older checkpoints, or the committed records) finds none
    for entry in record["history"]:
        entry.pop("maxima")
    assert payload_maxima_fit(record) == {"evaluations": 0, "with_phases": 0, "best": None,
                                          "closest": None}


def test_the_command_line_reads_where_a_records_maxima_fall(monkeypatch, config, paper_table,
                                                             tmp_path, capsys):
    """`calibration-maxima --records`: per record, its best point's phases and the
    evaluations at the payload, read from the record alone (no run)."""
    from dascs_repro.cli import main

    record = _calibrate(monkeypatch, config, paper_table, _fake_run(paper_table))
    path, out = tmp_path / "record.json", tmp_path / "maxima.json"
    path.write_text(json.dumps(record))
    monkeypatch.setattr(calibration, "calibrate", lambda *a, **kw: 1 / 0)
    assert main(["calibration-maxima", "--records", str(path), "--out", str(out)]) in (0, None)
    report = json.loads(out.read_text())[str(path)]
    best = next(e for e in record["history"] if e["point"] == record["best"])
    assert report["best_point"] == best["maxima"]
    assert report["evaluations"] > 0 and report["closest"]["at_payload"] == 12
    printed = capsys.readouterr().out
    assert f"best point R = {record['best_residual']:.4f}" in printed
    assert f"{report['evaluations']} of {len(record['history'])} evaluations" in printed


def _split_ratios(stage1, stage2, held):
    """ours / paper as a history keeps them ({column: {quantity: value}}): the smrac
    split's stage-1 cells (SMRAC's 30) exp(stage1), its stage-2 cells (DASCS's means)
    exp(stage2), its held-out cells (DASCS's maxima) exp(held)."""
    split = SPLITS["smrac"]
    logs = {**dict.fromkeys(split.stages[0].cells, stage1),
            **dict.fromkeys(split.stages[1].cells, stage2),
            **dict.fromkeys(split.held_out(), held)}
    ratios = {}
    for (q, column), log in logs.items():
        ratios.setdefault(column, {})[q] = math.exp(log)
    return ratios


def test_a_held_out_fit_s_stable_fit_ranks_every_point_by_one_objective(monkeypatch,
                                                                        config):
    """Each stage of a split records R over its own cells: the stage-2 point below has
    R 0 over DASCS's means while SMRAC is off by e. The stable fit ranks every point by R
    over all 45 fitted values instead (and never by the 15 held out), and reports the
    winner's held-out R and count."""
    from dascs_repro.search import calibration_margin
    from dascs_repro.search.calibration import _coarse_points

    split = SPLITS["smrac"]
    a, b, c, d = _coarse_points(4, 1)
    record = {"fit_on": "smrac", "split": {
        "stages": [{"cells": [list(x) for x in stage.cells]} for stage in split.stages],
        "held_out": [list(x) for x in split.held_out()]}, "history": [
        {"stage": "local 2", "point": a, "residual": 0.0, "ratios": _split_ratios(1.0, 0.0, 0.0)},
        {"stage": "local 1", "point": b, "residual": 0.3, "ratios": _split_ratios(0.3, 0.3, 2.0)},
        {"stage": "best", "point": c, "residual": 0.4 * math.sqrt(45 / 60),
         "ratios": _split_ratios(0.4, 0.4, 0.0)},
        {"stage": "coarse", "point": d, "residual": calibration.FAILED_RESIDUAL, "ratios": None}]}
    checked = []
    monkeypatch.setattr(calibration_margin, "_passes",
                        lambda args: checked.append(args) or "")
    monkeypatch.setattr(calibration_margin, "open_executor",
                        lambda *a, **k: contextlib.nullcontext(_Serial()))
    result = calibration_margin.stable_fit(config, record, workers=3,
                                           stream=open("/dev/null", "w"))
    assert "45 fitted values" in result["ranked_by"]
    assert [e["stage"] for e in result["candidates"]] == ["local 1", "best", "local 2"]
    assert [e["residual"] for e in result["candidates"]] == pytest.approx(
        [0.3, 0.4, math.sqrt(30 / 45)], rel=1e-6)   # the history's 6 digits
    assert len(checked) == 3
    assert result["passed"]["point"] == b
    assert result["passed"]["held_out"] == {"residual": pytest.approx(2.0, rel=1e-6),
                                            "cells": 15, "within_goal": 0}


def test_a_fit_on_all_sixty_ranks_its_points_by_their_residual():
    from dascs_repro.search.calibration_margin import ranking

    name, rank = ranking({"history": []})
    assert name == "R over the 60 Table 2 values"
    assert rank({"residual": 0.25, "ratios": None}) == 0.25


def test_the_command_line_runs_a_records_best_point_again(monkeypatch, config, paper_table,
                                                          tmp_path, capsys):
    """`calibration-maxima --records R --run-best` runs R's best point as its calibrated
    scenario (the one the record becomes) and reports each leg's maximum; without
    --records, --run-best is refused."""
    from conftest import ROOT
    from dascs_repro.analysis import maxima_timing
    from dascs_repro.cli import main
    from dascs_repro.search.calibration_space import calibrated_scenario

    record = _calibrate(monkeypatch, config, paper_table, _fake_run(paper_table))
    path, out = tmp_path / "record.json", tmp_path / "maxima.json"
    path.write_text(json.dumps(record))
    asked = []

    def metrics(cfg, scenario, controllers, metrics_dir=None):
        asked.append((cfg["scenarios"][scenario], list(controllers), metrics_dir))
        rows = list(maxima_timing.LEG_ROWS)
        return {c: pd.DataFrame({"quantity": rows, "max_abs": 1.0, "t_max": 0.1,
                                 "t_max_phase": "start", "max_abs_before": 1.0,
                                 "max_abs_after": 0.5}) for c in controllers}

    monkeypatch.setattr(maxima_timing, "scenario_metrics", metrics)
    args = ["calibration-maxima", "--config", str(ROOT / "config" / "config.yaml"),
            "--records", str(path), "--run-best", "--out", str(out)]
    assert main(args) in (0, None)
    assert asked == [(calibrated_scenario(config, record), list(CONTROLLERS), None)]
    legs = json.loads(out.read_text())[str(path)]["best_point_legs"]
    assert len(legs) == len(CONTROLLERS) * 12
    assert "its best point run again (leg maxima per phase" in capsys.readouterr().out
    assert main(["calibration-maxima", "--run-best", "--out", str(out)]) == 2
    assert "--run-best runs the best points of --records" in capsys.readouterr().err



def test_the_best_points_maxima_are_those_of_its_own_evaluation():
    """`best_point_maxima` reads the evaluation at the record's best point, not another;
    None where that evaluation recorded no phases."""
    from dascs_repro.audit.calibration_record import best_point_maxima

    history = [{"point": {"alpha": a}, "maxima": {"DASCS": {"qe": {phase: 6}}}}
               for a, phase in ((1.0, "start"), (2.0, "payload"), (3.0, "steady motion"))]
    record = {"best": {"alpha": 2.0}, "history": history}
    assert best_point_maxima(record) == {"DASCS": {"qe": {"payload": 6}}}
    del history[1]["maxima"]
    assert best_point_maxima(record) is None
