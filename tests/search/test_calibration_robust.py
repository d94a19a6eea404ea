"""Robust fits (`dascs-repro calibrate --robust`, issue 38 item 6): the tuning's
robustness set as a constraint, with a stubbed evaluation (no Exudyn)."""
import contextlib
import io
import math

import pytest

from dascs_repro.analysis.metrics import QUANTITIES
from dascs_repro.outputs.table2 import read_paper_table2
from dascs_repro.search import calibration
from dascs_repro.search.calibration import FAILED_RESIDUAL, Evaluator, robust_sections
from dascs_repro.search.harness import Progress, Search
from dascs_repro.search.objective import MemberResult
from conftest import PAPER_DIR

#: The stubbed set fails DASCS's noise member where alpha exceeds this.
FRAGILE_ALPHA = 10.0


@pytest.fixture(scope="module")
def paper_table():
    return read_paper_table2(PAPER_DIR / "table2.csv")


class _Serial:
    def map(self, fn, jobs):
        return map(fn, jobs)


def _paper_run(paper_table):
    """A `calibration._run` giving the paper's Table 2 at every point (R = 0), failing
    (None) where k1(0) > 1000 N s/m."""
    table = paper_table.set_index("quantity")

    def run(args):
        _, values, controller = args
        if values["controllers.common.initial_gains.k1"] > 1000.0:
            return None
        return {"quantity": list(QUANTITIES),
                **{col: [float(table.at[q, f"{controller}_{s}"]) for q in QUANTITIES]
                   for s, col in (("max", "max_abs"), ("mean", "mean_abs"))}}
    return run


def _stub_evaluate(calls):
    """`objective.evaluate` on a robustness config: DASCS fails its noise member where
    alpha > FRAGILE_ALPHA; every other run passes. Each call is recorded."""
    def evaluate(cfg, controller):
        alpha = cfg["scenarios"]["paper"]["overrides"]["controllers.DASCS.alpha"]
        calls.append((controller, alpha, sorted(cfg["tuning"]["robustness"])))
        if controller == "DASCS" and alpha > FRAGILE_ALPHA:
            return math.inf, [MemberResult("nominal", 0.1),
                              MemberResult("noise_double_sample_period", math.inf, "diverged")]
        return 0.1, [MemberResult("nominal", 0.1)]
    return evaluate


def _point(alpha, k1=30.0):
    return {"alpha": alpha, "beta": 2.0, "k1_initial": k1, "sample_period": 0.002}


def test_a_point_failing_a_member_counts_as_failed(monkeypatch, config, paper_table):
    """Of three points that fit the paper exactly: the one failing DASCS's noise member
    gets FAILED_RESIDUAL and says why; one failing its nominal run is never run on the
    set; the set is the config's own (tuning.robustness), and the cost is in the
    progress line."""
    calls, out = [], io.StringIO()
    monkeypatch.setattr(calibration, "_run", _paper_run(paper_table))
    monkeypatch.setattr(calibration, "evaluate", _stub_evaluate(calls))
    ev = Evaluator(config, paper_table, Search(_Serial()), Progress(out), 3, robust=True)
    values = ev.many([_point(5.0), _point(20.0), _point(5.0, k1=2000.0)], "coarse")
    assert values == [0.0, FAILED_RESIDUAL, FAILED_RESIDUAL]
    robust = [h["robust"] for h in ev.history]
    assert robust[0] == {"SMRAC": "", "DASCS": ""}
    assert robust[1] == {"SMRAC": "", "DASCS": "noise_double_sample_period: diverged"}
    assert robust[2] is None                        # failed nominally: not checked
    assert ev.history[1]["ratios"] is not None      # its nominal fit is kept
    assert len(calls) == 4 and ev.checked == 2
    assert {tuple(c[2]) for c in calls} == {tuple(sorted(config["tuning"]["robustness"]))}
    members = len(config["tuning"]["robustness"])
    assert (f"robust: each point that runs adds {members} members x 2 controllers"
            in out.getvalue())


def test_without_robust_the_set_is_never_run(monkeypatch, config, paper_table):
    calls = []
    monkeypatch.setattr(calibration, "_run", _paper_run(paper_table))
    monkeypatch.setattr(calibration, "evaluate", _stub_evaluate(calls))
    ev = Evaluator(config, paper_table, Search(_Serial()), Progress(io.StringIO()), 1)
    assert ev.many([_point(20.0)], "coarse") == [0.0]
    assert not calls and "robust" not in ev.history[0]


def test_a_robust_calibration_ends_on_a_point_that_passes(monkeypatch, config, paper_table):
    """The whole search with the stub: its best point passes the set (alpha <= 10), its
    record is named robust, and every point above FRAGILE_ALPHA that ran counts failed."""
    calls = []
    monkeypatch.setattr(calibration, "_run", _paper_run(paper_table))
    monkeypatch.setattr(calibration, "evaluate", _stub_evaluate(calls))
    monkeypatch.setattr(calibration, "open_executor",
                        lambda *a, **k: contextlib.nullcontext(_Serial()))
    record = calibration.calibrate(config, paper_table, robust=True,
                                   budget={"coarse": 8, "local": 6, "scan_per_direction": 0},
                                   stream=io.StringIO())
    assert record["robust"] and record["result"] == "paper_calibrated_robust"
    assert record["best"]["alpha"] <= FRAGILE_ALPHA and record["best_residual"] == 0.0
    fragile = [h for h in record["history"] if h["point"]["alpha"] > FRAGILE_ALPHA
               and h["ratios"] is not None]
    assert fragile and all(h["residual"] == FAILED_RESIDUAL for h in fragile)


def test_the_set_must_vary_the_calibrated_scenario(config):
    other = {**config, "tuning": {**config["tuning"], "scenario": "paper_drives"}}
    with pytest.raises(ValueError, match="`tuning.scenario`"):
        robust_sections(other)
    assert set(robust_sections(config)["tuning"]) == {"growth_check", "scenario", "robustness"}


def test_the_command_line_passes_robust(monkeypatch, tmp_path):
    from conftest import ROOT
    from dascs_repro.cli import main

    seen = []
    monkeypatch.setattr(calibration, "calibrate",
                        lambda config, paper, **kw: seen.append(kw) or 1 / 0)
    base = ["calibrate", "--config", str(ROOT / "config" / "config.yaml"),
            "--out", str(tmp_path / "c.json")]
    for extra, expected in ((["--robust"], True), ([], False)):
        with pytest.raises(ZeroDivisionError):
            main(base + extra)
        assert seen[-1]["robust"] is expected
