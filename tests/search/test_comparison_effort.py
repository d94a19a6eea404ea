"""The comparison under equal effort (issue 37 items 1, 2 and 4): the budget rule, the
variants, the multistart phase on a synthetic plant, the rerun's section
(config/comparison_equal_effort.yaml) and a tiny run through the harness."""

from __future__ import annotations

import copy
import json
import math
import re

import pandas as pd
import pytest

from conftest import ROOT
from dascs_repro.errors import ConfigError
from dascs_repro.search.comparison import (EFFORT_COLUMNS, candidates, check_comparison,
                                           compare, runs_as, with_comparison)
from dascs_repro.search.effort import budgets
from dascs_repro.search.equal_effort import refine_with_effort

RERUN = ROOT / "config" / "comparison_equal_effort.yaml"
#: The issue's levels: delay margins 1 to 2 ms by 0.25 ms, each without and with 6 dB.
ISSUE_LEVELS = {(d * 1e-3, g) for d in (1.0, 1.25, 1.5, 1.75, 2.0) for g in (1.0, 2.0)}


@pytest.fixture(scope="module")
def rerun(config):
    return with_comparison(config, RERUN)


def test_the_rerun_section_is_valid_and_is_the_issue_s_protocol(rerun):
    check_comparison(rerun)
    spec = rerun["comparison"]
    effort = spec["effort"]
    assert {(round(d, 8), g) for d, g in effort["levels"]} == {
        (round(d, 8), g) for d, g in ISSUE_LEVELS}
    assert effort["objectives"] == ["ate_mm", "mte_mm"] and effort["starts"] >= 3
    assert spec["by_hand"] == []
    families = spec["families"]
    # DASCS turns SMRAC's knobs (k0(0), k1(0), sigma, the rate scale) and its own
    for name, param in families["SMRAC"].items():
        assert families["DASCS"][name] == families["DASCS_beta0"][name] == param
    assert {"alpha", "beta"} <= set(families["DASCS"]) and "beta" not in families["DASCS_beta0"]
    assert families["DASCS"]["beta"]["range"][1] > 10.0     # the last run's bound, widened
    assert runs_as(spec, "DASCS_beta0") == ("DASCS", {
        "controllers.DASCS.type": "dascs_ablation", "controllers.DASCS.beta": 0.0})
    assert runs_as(spec, "PID_FF_model_error")[0] == "PID_FF"
    assert set(families) == {"SMRAC", "DASCS", "DASCS_beta0", "PID", "PID_FF",
                             "PID_FF_model_error"}


def test_the_rerun_s_budgets_are_equal_by_the_rule_and_there_are_no_points_by_hand(rerun):
    spec = rerun["comparison"]
    effort = spec["effort"]
    assert effort["rule"] == "per_parameter"
    found = candidates(rerun)
    for family, budget in budgets(spec).items():
        d = len(spec["families"][family])
        assert (budget.parameters, budget.samples, budget.evaluations) == (
            d, effort["samples"] * d, effort["evaluations"] * d)
        own = [c for c in found if c.controller == family]
        # no config point but the baseline pick's references' (the paper's controllers as
        # configured): a PID's was tuned by hand, a variant's is its controller's
        config_point = ["config"] if family in spec["baseline_pick"]["references"] else []
        assert [c.source for c in own] == config_point + ["sample"] * budget.samples
        assert [c.index for c in own] == list(range(1 - len(config_point), budget.samples + 1))
        assert budget.evaluations >= effort["starts"] * (2 * d + 2)


def test_an_equal_rule_gives_every_family_the_same_numbers(rerun):
    spec = copy.deepcopy(rerun["comparison"])
    spec["effort"].update(rule="equal", evaluations=60)
    assert {(b.samples, b.evaluations) for b in budgets(spec).values()} == {(6, 60)}


def _with_effort(config):
    cfg = copy.deepcopy(config)
    spec = cfg["comparison"]
    for key in ("samples", "samples_by_family", "refine"):
        spec.pop(key)
    spec.update(by_hand=[], effort={
        "rule": "per_parameter", "samples": 2, "evaluations": 12, "starts": 3,
        "best_starts": 1, "fresh_starts": 20, "seed": 7, "levels": [[0.001, 1.0]],
        "objectives": ["ate_mm"],
        "first_step": 2.0, "last_step": 1.4, "min_gain": 0.02, "max_moves": 5,
        "check_batch": 2})
    return cfg


@pytest.mark.parametrize("change, message", [
    (lambda c: c.update(samples=3), "`comparison.samples`: not allowed beside "
     "`comparison.effort`"),
    (lambda c: c.update(by_hand=[{"controller": "PID", "note": "",
                                  "overrides": {"controllers.PID.kp": 1.0}}]),
     "`comparison.by_hand`: must be empty beside `comparison.effort`"),
    (lambda c: c.pop("effort"), "give exactly one of `samples`"),
    (lambda c: c["effort"].update(evaluations=5), "family 'SMRAC' gets 20 points per level, "
     "fewer than 30 (3 starts x 10 moves of one poll)"),
    (lambda c: c["effort"].update(best_starts=4), "`comparison.effort.best_starts` = 4"),
    (lambda c: c.update(variants={"PID": {"controller": "PID", "fixed": {"x": 1}, "note": ""}}),
     "`comparison.variants.PID`: 'PID' is a controller"),
    (lambda c: c.update(variants={"V": {"controller": "LQR", "fixed": {"x": 1}, "note": ""}}),
     "`comparison.variants.V.controller`: 'LQR' is not a controller"),
    (lambda c: c.update(variants={"V": {"controller": "PID", "note": "",
                                        "fixed": {"controllers.PID.kp.x": 1.0}}}),
     "`comparison.variants.V.fixed.controllers.PID.kp.x`"),
    (lambda c: c["families"].update(W={"kp": {"keys": ["controllers.PID.kp"],
                                               "range": [1.0, 2.0]}}),
     "'W' is not a controller of `controllers`"),
])
def test_a_bad_effort_or_variant_is_refused_before_any_run(config, change, message):
    cfg = _with_effort(config)
    check_comparison(cfg)
    change(cfg["comparison"])
    with pytest.raises(ConfigError, match=re.escape(message)):
        check_comparison(cfg)


def test_a_variant_s_candidates_run_its_controller_with_its_values(rerun):
    from dascs_repro.search.comparison import _candidate_run
    cfg, controller = _candidate_run(rerun, "DASCS_beta0", {"controllers.DASCS.alpha": 7.0})
    dascs = cfg["controllers"]["DASCS"]
    assert controller == "DASCS" and (dascs["type"], dascs["beta"], dascs["alpha"]) == (
        "dascs_ablation", 0.0, 7.0)
    cfg, controller = _candidate_run(rerun, "PID_FF_model_error", {})
    assert controller == "PID_FF" and cfg["controllers"]["PID_FF"]["model_error"] == {
        "platform_mass": 1.2, "platform_inertia": 1.2, "leg_mass": 0.8}
    cfg, controller = _candidate_run(rerun, "DASCS", {})
    assert controller == "DASCS" and cfg["controllers"]["DASCS"]["type"] == "dascs"


def test_a_config_point_is_no_start_of_the_equal_effort_search():
    """The baseline pick's references keep their config point under effort (the pick is
    made against its margins), but no multistart starts from it."""
    from dascs_repro.search.equal_effort import coarse_starts
    table = pd.DataFrame([
        {"controller": "SMRAC", "candidate": 0, "source": "config", "robust": True,
         "ate_mm": 0.01, "delay_margin_s": 0.003, "gain_margin": 3.0, "overrides": "{}"},
        {"controller": "SMRAC", "candidate": 1, "source": "sample", "robust": True,
         "ate_mm": 0.02, "delay_margin_s": 0.003, "gain_margin": 3.0, "overrides": "{}"}])
    starts = list(coarse_starts(table, "SMRAC", 0.001, 1.0, "ate_mm", 2, lambda row: {}, 1))
    assert [s.origin for s in starts] == ["best coarse SMRAC/1"]


def test_under_effort_a_candidate_s_jobs_hold_only_its_own_controller(config, rerun):
    """An edit to another controller's values keeps an equal-effort candidate's config
    (its jobs' keys); a refinement's point runs with the config of the candidate it would
    be, so that its margin checks are the jobs a bisection of it makes. The committed
    protocol's candidates keep the whole `controllers` section, as its checkpoint was
    keyed."""
    from dascs_repro.search.comparison import _candidate_run, _Refinement
    point = {"controllers.DASCS.alpha": 7.0}
    cfg, _ = _candidate_run(rerun, "DASCS_beta0", point)
    assert set(cfg["controllers"]) == {"common", "DASCS"}
    edited = copy.deepcopy(rerun)
    edited["controllers"]["PID"]["kp"] *= 2
    assert _candidate_run(edited, "DASCS_beta0", point)[0] == cfg
    refinement = _Refinement(rerun, None, "DASCS_beta0", 0.001, 1.0, None, (0, 1))
    assert refinement._config(refinement.point_of(pd.Series(
        {"overrides": json.dumps(point)}))) == cfg
    committed, _ = _candidate_run(config, "DASCS", {})
    assert set(committed["controllers"]) == set(config["controllers"])
    edited = copy.deepcopy(config)
    edited["controllers"]["PID"]["kp"] *= 2
    assert _candidate_run(edited, "DASCS", {})[0] != committed


def test_a_comparison_file_must_hold_one_section(config, tmp_path):
    (tmp_path / "c.yaml").write_text("comparison: {}\nmargins: {}\n")
    with pytest.raises(ConfigError, match="must hold one key, `comparison`"):
        with_comparison(config, tmp_path / "c.yaml")


class _Plant:
    """A synthetic probe: a family's measure is a log-bowl of its parameters; every point
    holds."""

    def __init__(self, spec, family, measured):
        self.params = spec["families"][family]
        self.ranges = {n: tuple(p["range"]) for n, p in self.params.items()}
        self.measured = measured

    def value(self, point):
        return 1.0 + sum(math.log(v / math.sqrt(low * high)) ** 2
                         for v, (low, high) in zip(point.values(), self.ranges.values()))

    def point_of(self, row):
        given = json.loads(row["overrides"])
        return {n: given[p["keys"][0]] for n, p in self.params.items()}

    def overrides(self, point):
        return {k: v for n, v in point.items() for k in self.params[n]["keys"]}

    def errors(self, points):
        self.measured.extend(points)
        return [self.value(p) for p in points]

    def holds(self, points):
        return [True] * len(points)

    def report(self, text):
        pass


def test_every_family_spends_its_budget_from_three_different_starts(config):
    """refine_with_effort on the synthetic probe: per family, level and objective, the
    searches' points are the family's budget by the rule but less than one poll, from at
    least three different starts (the best coarse candidate first, then random ones),
    each search at least a poll; the fresh points measured to find starts are counted
    beside; each search says where its end meets a range bound
    (tests/search/test_refinement_multistart.py checks it)."""
    cfg = _with_effort(config)
    spec = cfg["comparison"]
    spec["effort"].update(objectives=["ate_mm", "mte_mm"], levels=[[0.001, 1.0], [0.002, 2.0]])
    rows = []
    for c in candidates(cfg):
        plant = _Plant(spec, c.controller, [])
        point = plant.point_of(pd.Series({"overrides": json.dumps(c.overrides)})) \
            if c.overrides else None
        value = plant.value(point) if point else None
        rows.append({"controller": c.controller, "candidate": c.index,
                     "overrides": json.dumps(c.overrides, sort_keys=True), "robust": bool(point),
                     "ate_mm": value, "mte_mm": value, "delay_margin_s": 0.003,
                     "gain_margin": 3.0})
    measured = {}
    ends, record = refine_with_effort(
        spec, pd.DataFrame(rows),
        lambda family, *_: _Plant(spec, family, measured.setdefault(family, [])),
        lambda *args: None)
    allotted = budgets(spec)
    assert len(record) == len(spec["families"]) * 2 * 2 == len(ends)
    for entry in record:
        budget = allotted[entry["family"]].evaluations
        poll = 2 * len(spec["families"][entry["family"]]) + 2
        assert entry["budget"] == budget == entry["used"] + entry["unspent"]
        assert 0 <= entry["unspent"] < poll
        assert all(s["evaluations"] >= poll for s in entry["searches"])
        starts = [json.dumps(s["start"], sort_keys=True) for s in entry["searches"]]
        assert len(starts) >= 3 and len(set(starts)) == len(starts)
        assert entry["searches"][0]["origin"].startswith("best coarse")
        assert all(s["origin"].startswith(("random coarse", "random point"))
                   for s in entry["searches"][1:])
        assert all(set(s["on_bound"]) <= set(spec["families"][entry["family"]])
                   for s in entry["searches"])
    for family, points in measured.items():
        entries = [e for e in record if e["family"] == family]
        assert len(points) == sum(e["used"] + e["screened"] for e in entries)


def test_the_record_names_each_family_s_budget_use_and_its_ends_on_a_bound(config):
    from dascs_repro.search.comparison import Candidate, _effort_used
    spec = _with_effort(config)["comparison"]
    found = [Candidate("PID", 1, {"x": 1.0}, "sample")]
    searches = [{"on_bound": []}, {"on_bound": ["kd"]}]
    refinement = [{"family": "PID", "delay_margin_s": 0.001, "gain_margin": 2.0,
                   "objective": "mte_mm", "used": 33, "unspent": 3, "screened": 4,
                   "checks": 5, "best": 1, "searches": searches}]
    used = _effort_used(spec, found, refinement)["families"]
    assert used["PID"] == {"parameters": 3, "samples_budget": 6, "samples": 1, "config": 0,
                           "by_hand": 0,
                           "evaluations_budget": 36, "evaluations": {"1 ms, 2, mte_mm": 33},
                           "unspent": {"1 ms, 2, mte_mm": 3}, "screened": 4,
                           "best_on_bound": {"1 ms, 2, mte_mm": ["kd"]}, "checks": 5,
                           "starts": 2}
    assert used["SMRAC"]["evaluations"] == {} and used["SMRAC"]["starts"] == 0


@pytest.mark.acceptance
def test_a_tiny_equal_effort_comparison_through_the_harness(config, tmp_path):
    """One family, DASCS with beta = 0 on alpha (a variant: its runs are DASCS's with the
    variant's values), one level, refined for MTE (the ATE path is test_comparison.py's
    refinement), 0.3 s runs: the table has the MTE front and the effort, the record the
    family's budget spent (but less than a poll) from three starts, and the search's end
    is a candidate measured like the others, with the level's margin and an MTE no worse
    than its start's. About 20 s on 2 quiet cores (one poll per search, one move checked at a
    time); the budget rule across families is the synthetic test's above."""
    cfg = _with_effort(config)
    cfg["scenarios"]["paper"].update(duration=0.3)
    cfg["tuning"]["robustness"] = {"nominal": {}, "rest_start": {"initial_condition": "rest"}}
    cfg["margins"].update(duration=0.3, tolerance=1.0, conditions={"landing": {}})
    spec = cfg["comparison"]
    spec.update(verdicts={}, skip_members=["rest_start"], variants={"DASCS_beta0": {
        "controller": "DASCS", "note": "beta = 0", "fixed": {
            "controllers.DASCS.type": "dascs_ablation", "controllers.DASCS.beta": 0.0}}},
        families={"DASCS_beta0": {"alpha": spec["families"]["DASCS"]["alpha"]}})
    spec["effort"].update(samples=1, objectives=["mte_mm"], levels=[[0.0005, 1.0]],
                          last_step=1.9, max_moves=1, check_batch=1)
    check_comparison(cfg)
    table, record = compare(cfg, workers=2, checkpoint=tmp_path / "c.jsonl")
    assert list(table.columns) == EFFORT_COLUMNS
    assert table["effort_hf_n"].notna().all()
    effort = record["effort"]
    assert effort["rule"] == "per_parameter" and list(effort["families"]) == ["DASCS_beta0"]
    for family, used in effort["families"].items():
        assert used["parameters"] == 1 and used["samples"] == used["samples_budget"] == 1
        assert used["by_hand"] == 0 and used["starts"] >= 3
        assert used["evaluations_budget"] == 12
        assert all(0 <= used["unspent"][level] < 4 and spent + used["unspent"][level] == 12
                   for level, spent in used["evaluations"].items())
        assert set(used["best_on_bound"]) <= set(used["evaluations"])
        assert all(names == ["alpha"] for names in used["best_on_bound"].values())
    for entry in record["refinement"]:
        label = entry["result"]
        family, index = label.split("/")
        row = table[(table["controller"] == family) & (table["candidate"] == int(index))]
        assert len(row) == 1 and row.iloc[0]["robust"]
        assert row.iloc[0]["delay_margin_s"] >= 0.0005
        best = entry["searches"][entry["best"]]
        assert row.iloc[0]["mte_mm"] == best["mte_mm"] <= best["start_mte_mm"]
        assert entry["objective"] == "mte_mm"
        assert entry["used"] + entry["unspent"] == entry["budget"]
    assert (table["source"] != "by hand").all()
