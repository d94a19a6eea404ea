"""Profiles of the calibration (issue 38 item 2): the grid, the refits on a synthetic
objective, the bounds flagged, the checkpoint keys, the command line's refusals and the
figure. No test here runs Exudyn."""
import contextlib
import json
import math

import numpy as np
import pytest

from dascs_repro.analysis.metrics import QUANTITIES
from dascs_repro.outputs.table2 import read_paper_table2
from dascs_repro.search import calibration, calibration_profile
from dascs_repro.search.calibration import FAILED_RESIDUAL
from dascs_repro.search.calibration_profile import (
    WIDENED, check_profile, on_bound, profile, profile_grid, profile_points, refit_space)
from dascs_repro.search.calibration_space import ALL_PARAMETERS, RESULT, Parameter
from conftest import PAPER_DIR, ROOT

DRIVE_RECORD = json.loads((ROOT / "docs" / "calibration_drives_record.json").read_text())
#: The synthetic refit's free parameter: its optimum is beta / 10, inside [0.5, 50]
#: for beta <= 500.
FREE = (Parameter("k1_initial", 0.5, 50.0, "synthetic"),)


def _synthetic(point):
    """R = 0.5 + 0.1 log(beta / 100)^2 + log(k1 / (beta / 10))^2, failing at beta > 2000."""
    if point["beta"] > 2000.0:
        return FAILED_RESIDUAL
    return (0.5 + 0.1 * math.log(point["beta"] / 100.0) ** 2
            + math.log(point["k1_initial"] / (point["beta"] / 10.0)) ** 2)


class _SyntheticEvaluator:
    """The calibration evaluator's interface (``many``, ``history``) on :func:`_synthetic`."""

    def __init__(self):
        self.history = []

    def many(self, points, stage, cells=None):
        values = [_synthetic(p) for p in points]
        self.history += [{"stage": stage, "point": p, "residual": v, "ratios": None}
                         for p, v in zip(points, values)]
        return values


def _profile_r(beta):
    """The exact profile of :func:`_synthetic` over FREE's range."""
    k1 = min(max(beta / 10.0, FREE[0].low), FREE[0].high)
    return _synthetic({"beta": beta, "k1_initial": k1})


def test_the_grid_is_log_spaced_with_both_ends():
    grid = profile_grid(10.0, 1000.0, 5)
    assert grid[0] == pytest.approx(10.0) and grid[-1] == pytest.approx(1000.0)
    assert np.allclose(np.diff(np.log(grid)), math.log(10.0) / 2)


def test_the_refits_recover_a_known_profile_and_flag_a_bound():
    """At each beta the refit finds min over k1 of R: the parabola in log beta, and past
    beta = 500 (k1 wants beta / 10 > 50) the bound's penalty, with k1 flagged there."""
    ev = _SyntheticEvaluator()
    grid = [10.0, 100.0, 1000.0, 5000.0]
    points = profile_points(ev, {"beta": 1.0, "k1_initial": 3.0, "sample_period": 0.002},
                            "beta", grid, FREE, 40)
    assert [p["value"] for p in points] == grid
    for p in points[:3]:
        assert p["residual"] == pytest.approx(_profile_r(p["value"]), abs=2e-3)
        assert not p["failed"] and p["parameters"]["beta"] == p["value"]
        assert p["parameters"]["sample_period"] == 0.002     # the choices kept
        assert 0 < p["evaluations"] <= 40
    assert points[2]["residual"] > _profile_r(500.0)          # the bound costs R
    assert [p["on_bound"] for p in points[:3]] == [{}, {}, {"k1_initial": "high"}]
    assert points[3]["failed"] and points[3]["residual"] == FAILED_RESIDUAL
    assert points[3]["within_goal"] is None
    assert len(ev.history) == sum(p["evaluations"] for p in points)


def test_the_drive_fit_sits_on_two_bounds_and_the_refits_widen_them():
    """The committed drive fit: beta on its high bound, the viscous friction on its low
    one; the refit ranges of a profile widen both (and the reflected mass), and leave
    the profiled parameter out."""
    space = tuple(p for p in ALL_PARAMETERS if p.name in DRIVE_RECORD["parameters"])
    assert on_bound(DRIVE_RECORD["best"], space) == {"beta": "high", "viscous": "low"}
    for name in ("beta", "reflected_mass"):
        free = refit_space(DRIVE_RECORD, name)
        assert name not in {p.name for p in free}
        assert len(free) == len(space) - 1
        assert not set(on_bound(DRIVE_RECORD["best"], free)) - {name}
        for p in free:
            if p.name in WIDENED:
                assert (p.low, p.high) == WIDENED[p.name]


def test_a_record_without_the_parameter_is_refused():
    no_drive = json.loads((ROOT / "docs" / "calibration_record.json").read_text())
    with pytest.raises(ValueError, match="--profile = 'reflected_mass'"):
        refit_space(no_drive, "reflected_mass")


@pytest.mark.parametrize("args, key", [
    (("gamma", 9, None, 30), "--profile"), (("beta", 1, None, 30), "--points"),
    (("beta", 9, (0.0, 10.0), 30), "--range"), (("beta", 9, (10.0, 5.0), 30), "--range"),
    (("beta", 9, None, 0), "--evaluations")])
def test_a_bad_request_is_refused_naming_its_argument(args, key):
    with pytest.raises(ValueError, match=f"^{key} = "):
        check_profile(*args)


def test_the_default_ranges_reach_well_past_the_calibration():
    assert check_profile("beta", 9, None, 30) == (10.0, 1000.0)
    assert check_profile("reflected_mass", 2, None, 1)[1] > 60.0


class _Serial:
    def map(self, fn, jobs):
        return map(fn, jobs)


#: The jobs :func:`_paper_run` ran.
RAN = []


def _paper_run(args):
    """A `calibration._run` giving the paper's Table 2 times exp((log beta / 100)^2)."""
    RAN.append(args)
    _, values, controller = args
    table = read_paper_table2(PAPER_DIR / "table2.csv").set_index("quantity")
    factor = math.exp(math.log(values.get("controllers.DASCS.beta", 100.0) / 100.0) ** 2)
    return {"quantity": list(QUANTITIES),
            **{col: [float(table.at[q, f"{controller}_{s}"]) * factor for q in QUANTITIES]
               for s, col in (("max", "max_abs"), ("mean", "mean_abs"))}}


def _profile(monkeypatch, config, checkpoint, name="beta"):
    monkeypatch.setattr(calibration, "_run", _paper_run)
    monkeypatch.setattr(calibration_profile, "open_executor",
                        lambda *a, **k: contextlib.nullcontext(_Serial()))
    return profile(config, read_paper_table2(PAPER_DIR / "table2.csv"), DRIVE_RECORD, name,
                   [30.0, 300.0], 3, checkpoint=checkpoint, stream=open("/dev/null", "w"))


def _keys(path):
    return [json.loads(line)["key"] for line in path.read_text().splitlines()]


def _edited(config, section, value):
    return {**config, section: value}


def test_a_profile_runs_the_calibration_s_evaluations_through_the_harness(
        monkeypatch, config, tmp_path):
    """Each grid value's evaluations go through the checkpoint (two jobs each: SMRAC,
    DASCS) and a rerun replays them all; the record holds each point's refit."""
    result = _profile(monkeypatch, config, tmp_path / "a.jsonl")
    assert len(_keys(tmp_path / "a.jsonl")) == 2 * 2 * 3
    assert [p["value"] for p in result["points"]] == [30.0, 300.0]
    assert all(p["evaluations"] == 3 and not p["failed"] for p in result["points"])
    assert result["points"][0]["residual"] == pytest.approx(math.log(0.3) ** 2, rel=1e-4)
    assert result["start"] == DRIVE_RECORD["best"] and result["profiled"] == "beta"
    assert result["widened"]["viscous"] == [1.0, 1000.0]
    ran = len(RAN)
    again = _profile(monkeypatch, config, tmp_path / "a.jsonl")
    assert len(RAN) == ran and again["points"] == result["points"]   # all replayed


def test_a_profile_of_a_record_written_before_records_named_their_result(monkeypatch, config,
                                                                        tmp_path):
    """docs/calibration_record.json, the fit without drives, names no result (it predates
    the field): its profile's start is of calibration_space.RESULT, not a KeyError after
    every run."""
    monkeypatch.setattr(calibration, "_run", _paper_run)
    monkeypatch.setattr(calibration_profile, "open_executor",
                        lambda *a, **k: contextlib.nullcontext(_Serial()))
    unnamed = {k: v for k, v in DRIVE_RECORD.items() if k != "result"}
    result = profile(config, read_paper_table2(PAPER_DIR / "table2.csv"), unnamed, "beta",
                     [30.0], 1, checkpoint=tmp_path / "c.jsonl", stream=open("/dev/null", "w"))
    assert result["start_result"] == RESULT


@pytest.mark.parametrize("section, value", [
    ("animation", {}), ("studies", {}), ("monte_carlo", {}), ("margins", {}),
    ("comparison", {})])
def test_an_unrelated_edit_keeps_a_profile_s_checkpoint_keys(monkeypatch, config, tmp_path,
                                                            section, value):
    _profile(monkeypatch, config, tmp_path / "a.jsonl")
    _profile(monkeypatch, _edited(config, section, value), tmp_path / "b.jsonl")
    assert _keys(tmp_path / "a.jsonl") == _keys(tmp_path / "b.jsonl")


def test_an_edit_the_runs_read_changes_a_profile_s_checkpoint_keys(monkeypatch, config,
                                                                  tmp_path):
    platform = config["plant"]["platform"]
    plant = {**config["plant"], "platform": {**platform, "mass": 1.01 * platform["mass"]}}
    _profile(monkeypatch, config, tmp_path / "a.jsonl")
    _profile(monkeypatch, _edited(config, "plant", plant), tmp_path / "b.jsonl")
    assert not set(_keys(tmp_path / "a.jsonl")) & set(_keys(tmp_path / "b.jsonl"))


def test_the_command_line_refuses_a_bad_profile_before_any_run(monkeypatch, tmp_path,
                                                               capsys):
    from dascs_repro.cli import main

    monkeypatch.setattr(calibration.Evaluator, "many",
                        lambda *a, **k: pytest.fail("an evaluation ran"))
    base = ["calibration-profile", "--out", str(tmp_path / "p.json"),
            "--config", str(ROOT / "config" / "config.yaml")]
    for extra, key in ((["--profile", "gamma"], "--profile = 'gamma'"),
                       (["--profile", "beta", "--points", "1"], "--points = 1"),
                       (["--profile", "beta", "--range=-1,10"], "--range = -1,10"),
                       (["--profile", "reflected_mass", "--record",
                         str(ROOT / "docs" / "calibration_record.json")],
                        "--profile = 'reflected_mass': the calibration record")):
        assert main(base + extra) == 2
        assert key in capsys.readouterr().err
    assert not (tmp_path / "p.json").exists()


def test_the_figure_draws_every_point(tmp_path):
    from dascs_repro.outputs.calibration_profile_figure import profile_figure
    from dascs_repro.outputs.plotstyle import save

    record = {"profiled": "beta", "robust": False, "evaluations_per_point": 3,
              "start": {"beta": 100.0}, "start_residual": 0.83,
              "start_result": "paper_drives_calibrated",
              "points": [{"value": 10.0, "residual": 1.2, "failed": False, "on_bound": {}},
                         {"value": 100.0, "residual": 0.8, "failed": False,
                          "on_bound": {"viscous": "low"}},
                         {"value": 1000.0, "residual": 10.0, "failed": True, "on_bound": {}}]}
    fig = profile_figure(record)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log"
    lines = {line.get_label(): line for line in ax.get_lines()}
    assert list(lines["refitted"].get_ydata()) == [1.2, 0.8]
    assert list(lines["a refitted value on its bound: viscous"].get_xdata()) == [100.0]
    assert list(lines["failed (1)"].get_xdata()) == [1000.0]
    assert all(p.stat().st_size > 0 for p in save(fig, tmp_path / "profile"))
