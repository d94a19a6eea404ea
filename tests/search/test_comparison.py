"""The fair comparison (issue 24): candidates, fronts, matched margins, a tiny run."""

from __future__ import annotations

import copy
import json
import math
import re

import pandas as pd
import pytest

from dascs_repro.errors import ConfigError
from dascs_repro.analysis.fronts import front, matched
from dascs_repro.search.comparison import (COLUMNS, Candidate, _credit_levels, _Refinement,
                                           candidate_config, candidates, check_comparison,
                                           compare)
from dascs_repro.search.stability_margins import least_margin


def test_candidates_are_the_config_point_then_seeded_samples_inside_the_log_ranges(config):
    found = candidates(config)
    families = config["comparison"]["families"]
    spec = config["comparison"]
    sizes = {f: spec.get("samples_by_family", {}).get(f, spec["samples"]) for f in families}
    assert len(found) == sum(n + 1 for n in sizes.values()) + len(spec.get("by_hand", []))
    assert found == candidates(copy.deepcopy(config))          # seeded
    for controller, params in families.items():
        n = sizes[controller]
        own = [(c.index, c.overrides) for c in found if c.controller == controller]
        assert own[0] == (0, {}) and [i for i, _ in own][:n + 1] == list(range(n + 1))
        for _, overrides in own[1:n + 1]:
            for param in params.values():
                values = {overrides[k] for k in param["keys"]}
                assert len(values) == 1                        # one value for all its keys
                low, high = param["range"]
                assert low <= values.pop() <= high
    # a candidate's config has its values, and nothing else moved
    assert found[1].source == "sample" and found[1].label == f"{found[1].controller}/1"
    overrides = found[1].overrides
    cfg = candidate_config(config, overrides)
    key = next(iter(overrides))
    node = cfg
    for part in key.split("."):
        node = node[part]
    assert node == overrides[key] and cfg["plant"] == config["plant"]



@pytest.mark.parametrize("section, edit, kept", [
    ("monte_carlo", lambda c: c["monte_carlo"].update(draws=7), True),
    ("animation", lambda c: c["animation"].update(fps=99), True),
    ("comparison", lambda c: c["comparison"].update(samples=3), True),
    ("another scenario", lambda c: c["scenarios"]["paper_drives"].update(duration=2.0), True),
    ("plant", lambda c: c["plant"]["platform"].update(mass=c["plant"]["platform"]["mass"] + 1),
     False),
    ("margins", lambda c: c["margins"].update(duration=30.0), False),
    ("the tuning's scenario", lambda c: c["scenarios"][c["tuning"]["scenario"]].update(
        duration=5.0), False),
])
def test_a_candidate_s_job_changes_exactly_with_what_its_runs_read(config, section, edit, kept):
    """Its checkpoint key (harness.Checkpoint.key) is of its config: hours of a comparison
    survive an edit to a section its runs never read, and no edit to one they read."""
    overrides = candidates(config)[1].overrides
    edited = copy.deepcopy(config)
    edit(edited)
    same = (json.dumps(candidate_config(config, overrides), sort_keys=True)
            == json.dumps(candidate_config(edited, overrides), sort_keys=True))
    assert same is kept, section

def test_points_by_hand_follow_their_family_samples(config):
    cfg = copy.deepcopy(config)
    point = {"controllers.PID.kp": 1.0e6, "controllers.PID.kd": 3.5e3}
    cfg["comparison"]["by_hand"] = [{"controller": "PID", "overrides": point, "note": "x"}]
    check_comparison(cfg)
    pid = [c for c in candidates(cfg) if c.controller == "PID"]
    n = cfg["comparison"]["samples_by_family"]["PID"]
    assert pid[-1] == Candidate("PID", n + 1, point, "by hand") and len(pid) == n + 2
    plain = copy.deepcopy(config)
    plain["comparison"]["by_hand"] = []
    assert [c for c in candidates(cfg) if c.source != "by hand"] == candidates(plain)


@pytest.mark.parametrize("change, message", [
    (lambda c: c["families"].update(Nobody={"kp": {"keys": ["controllers.PID.kp"],
                                                    "range": [1.0, 2.0]}}),
     "`comparison.families.Nobody`: 'Nobody' is not a controller"),
    (lambda c: c["families"]["PID"]["kp"].update(keys=["controllers.PID.kq"]),
     "'controllers.PID.kq' is not a key of the config"),
    (lambda c: c["families"]["PID"]["kp"].update(range=[5.0, 1.0]),
     "`comparison.families.PID.kp.range`: low 5.0 must be below high 1.0"),
    (lambda c: c.update(by_hand=[{"controller": "PID", "overrides": {"controllers.PID.kx": 1.0},
                                  "note": ""}]),
     "`comparison.by_hand[0].overrides`: 'controllers.PID.kx' is not a key"),
    (lambda c: c.update(verdicts={"x": {"first": ["DASCS"], "other": ["LQR"]}}),
     "`comparison.verdicts.x.other`: 'LQR' is not a family"),
    (lambda c: c.update(skip_members=["lag"]),
     "`comparison.skip_members`: 'lag' is not a member of `tuning.robustness`"),
    (lambda c: c.update(by_hand=[{"controller": "Nobody", "overrides": {}, "note": ""}]),
     "`comparison.by_hand[0].controller`: 'Nobody' is not a family"),
])
def test_a_bad_family_is_refused_before_any_run(config, change, message):
    cfg = copy.deepcopy(config)
    change(cfg["comparison"])
    with pytest.raises(ConfigError, match=re.escape(message)):
        check_comparison(cfg)


def _table(rows, gain_margin=2.0):
    """A comparison table; every candidate with a delay margin has ``gain_margin``."""
    table = pd.DataFrame(rows, columns=["controller", "candidate", "robust", "ate_mm",
                                        "mte_mm", "delay_margin_s"])
    table["gain_margin"] = table["delay_margin_s"].notna() * gain_margin
    table.loc[table["delay_margin_s"].isna(), "gain_margin"] = None
    return table


def test_the_front_keeps_the_candidates_no_other_beats_in_both_ate_and_margin():
    table = _table([
        ("A", 0, True, 0.10, 1.0, 1e-3),    # front: least ATE
        ("A", 1, True, 0.20, 1.0, 2e-3),    # front: largest margin
        ("A", 2, True, 0.25, 1.0, 1.5e-3),  # beaten by 1 in both
        ("A", 3, False, 0.01, 1.0, None),   # not robust
        ("A", 4, True, 0.10, 1.0, 1e-3),    # a tie with 0: neither beats the other
        ("B", 0, True, 0.30, 1.0, 0.5e-3),  # its own family's front
    ])
    assert front(table).tolist() == [True, True, False, False, True, True]


def test_matched_margins_take_the_least_ate_at_or_above_each_margin():
    table = _table([("A", 0, True, 0.10, 0.5, 1e-3), ("A", 1, True, 0.20, 0.7, 2e-3),
                    ("A", 2, False, 0.01, 0.1, 3e-3), ("B", 0, True, 0.30, 0.9, 0.5e-3)])
    best = matched(table, [0.5e-3, 1.5e-3]).set_index("controller")
    assert best.loc["A", "ate_mm@0.5ms"] == 0.10 and best.loc["A", "ate_mm@1.5ms"] == 0.20
    assert best.loc["A", "mte_mm@1.5ms"] == 0.7 and best.loc["A", "candidate@1.5ms"] == 1
    assert best.loc["B", "ate_mm@0.5ms"] == 0.30 and pd.isna(best.loc["B", "ate_mm@1.5ms"])
    # asking a gain margin of 3: A's candidate 0 (gain margin 2) drops out, #1 (4) stays
    table.loc[1, "gain_margin"] = 4.0
    best = matched(table, [0.5e-3], gain_margin=3.0).set_index("controller")
    assert best.loc["A", "candidate@0.5ms"] == 1 and pd.isna(best.loc["B", "ate_mm@0.5ms"])


def _bisected(margin, failed):
    return least_margin({"landing": {"margin": margin, "bracket": [margin, failed],
                                     "beyond_range": False, "runs": []}})


def test_a_refined_end_is_credited_with_the_level_its_search_checked_it_at():
    """PID/40, refined at 1.5 ms and gain 2 and checked there, bisected at 1.48 ms and 2.1:
    credited 1.5 ms (its bisection stopped within the tolerance below the edge) and 2.1;
    reported again at 1.6 ms, not credited with it (1.55 ms failed). An end that did not
    move (its start, not new) and one whose bisection failed at 1.45 ms keep their
    bisected margins."""
    margins = {"PID/40": {"delay": _bisected(1.48e-3, 1.55e-3), "gain": _bisected(2.1, 2.2)},
               "PID/3": {"delay": _bisected(1.48e-3, 1.55e-3), "gain": _bisected(2.1, 2.2)},
               "PID/41": {"delay": _bisected(1.40e-3, 1.45e-3), "gain": _bisected(2.1, 2.2)}}
    refinement = [{"family": "PID", "delay_margin_s": 1.5e-3, "gain_margin": 2.0, "result": r}
                  for r in ("PID/40", "PID/3", "PID/41")]
    refinement.append({"family": "PID", "delay_margin_s": 1.2e-3, "gain_margin": 1.0,
                       "start": None})
    _credit_levels(margins, refinement, ["PID/40", "PID/41"])
    assert margins["PID/40"]["delay"]["margin"] == 1.5e-3
    assert margins["PID/40"]["gain"]["margin"] == 2.1
    assert margins["PID/3"]["delay"]["margin"] == 1.48e-3
    assert margins["PID/41"]["delay"]["margin"] == 1.40e-3
    _credit_levels(margins, [{"family": "PID", "delay_margin_s": 1.6e-3, "gain_margin": 1.0,
                              "result": "PID/40"}], ["PID/40"])
    assert margins["PID/40"]["delay"]["margin"] == 1.5e-3  # 1.55 ms failed: 1.6 not credited


@pytest.mark.slow
def test_a_tiny_comparison_measures_every_candidate_and_the_margins_of_the_robust(config,
                                                                                tmp_path):
    """Two PID candidates and two of a controller from outside the package (the
    sliding-mode example of issue 28, a family by config alone) on 0.4 s runs: the table
    has every column, a robust candidate has both margins and errors from its nominal
    run, and a rerun over the checkpoint gives the same table."""
    cfg = copy.deepcopy(config)
    cfg["scenarios"]["paper"].update(duration=0.4)
    cfg["tuning"]["robustness"] = {"nominal": {}, "rest_start": {"initial_condition": "rest"}}
    # one payload condition: the worst of several is tests/search/test_stability_margins.py's
    cfg["margins"].update(duration=0.4, tolerance=0.5, conditions={"landing": {}},
                          start_from_frequency_domain={"poses": 1})
    sliding = {"k": {"keys": ["controllers.SlidingMode.k"], "range": [300.0, 3000.0]}}
    families = {"PID": cfg["comparison"]["families"]["PID"], "SlidingMode": sliding}
    refine = {"families": ["PID"], "levels": [[0.0005, 1.0]], "first_step": 2.0,
              "last_step": 1.9, "min_gain": 0.02, "max_moves": 1, "check_batch": 2}
    cfg["comparison"].update(samples=1, samples_by_family={}, families=families,
                             skip_members=["rest_start"], by_hand=[], verdicts={},
                             refine=refine)
    check_comparison(cfg)
    table, record = compare(cfg, workers=1, checkpoint=tmp_path / "c.jsonl")
    # phase 4: the PID's best refined by one move at most, a candidate if it moved
    [search] = record["refinement"]
    refined = table[table["source"] == "refined"]
    assert search["moves"] == len(refined) <= 1 and search["family"] == "PID"
    start = table[(table["controller"] == "PID")
                  & (table["candidate"] == int(search["start"].split("/")[1]))].iloc[0]
    for _, row in refined.iterrows():
        assert row["robust"] and row["delay_margin_s"] >= 0.0005 and row["gain_margin"] >= 1
        assert row["ate_mm"] == search["ate_mm"] < 0.98 * start["ate_mm"]
        assert f"PID/{row['candidate']}" == search["result"]
    on = table[table["on_front"]]
    assert len(on) >= 1 and set(record["front_check"]) == {
        f"{c}/{i}" for c, i in zip(on["controller"], on["candidate"])}
    table = table[table["source"] != "refined"].reset_index(drop=True)
    assert list(table.columns) == COLUMNS and len(table) == 4
    assert table["controller"].tolist() == ["PID", "PID", "SlidingMode", "SlidingMode"]
    robust = table[table["robust"]]
    assert len(robust) >= 1
    for _, row in robust.iterrows():
        assert row["delay_margin_s"] > 0 and row["gain_margin"] > 0
        assert 0 < row["ate_mm"] <= row["mte_mm"]
        runs = record["margins"][f"{row['controller']}/{row['candidate']}"]["delay"]["runs"]
        assert any(not r["failure"] for r in runs) and any(r["failure"] for r in runs)
    assert json.loads(table.loc[0, "overrides"]) == {}
    assert table["source"].tolist() == ["config", "sample"] * 2
    for verdicts in record["front_check"].values():
        assert set(verdicts) == {"0.8", "1.25"}
    # the replay: every front candidate at its delay and gain margin as credited
    assert set(record["replay"]) == set(record["front_check"])
    by_label = table.set_index(table["controller"] + "/" + table["candidate"].astype(str))
    for label, replay in record["replay"].items():
        if label not in by_label.index:
            continue  # a refined candidate, dropped from `table` above
        assert set(replay) == {"delay", "gain"}
        for margin, column in (("delay", "delay_margin_s"), ("gain", "gain_margin")):
            [(condition, run)] = replay[margin].items()
            assert condition == "landing" and run["value"] == by_label.loc[label, column]
            assert isinstance(run["failure"], str)
            assert run["max_error_mm"] is None or run["max_error_mm"] > 0
    # the PIDs' bisections started around their frequency-domain margins, the others not
    for label in robust["controller"] + "/" + robust["candidate"].astype(str):
        found = record["margins"][label]["delay"]["conditions"]["landing"]
        assert ("predicted" in found) == label.startswith("PID/"), (label, found)
    again, _ = compare(cfg, workers=1, checkpoint=tmp_path / "c.jsonl")
    pd.testing.assert_frame_equal(table, again[again["source"] != "refined"]
                                  .reset_index(drop=True))
    assert not math.isnan(table.loc[0, "ate_mm"])


class _RecordingSearch:
    """A search that answers from ``robust`` and ``failing`` (sets of kp values: the
    points that pass the robustness set, and the condition under which their delay margin
    run fails) and records each batch it is given (its jobs in ``jobs``)."""

    def __init__(self, robust, failing):
        self.robust, self.failing, self.batches, self.jobs = robust, failing, [], []

    def map(self, fn, jobs):
        jobs = list(jobs)
        self.jobs.append(jobs)
        self.batches.append((fn.__name__, [job[0]["controllers"]["PID"]["kp"] for job in jobs]))
        if fn.__name__ == "nominal_and_robust":
            return [{"robust": job[0]["controllers"]["PID"]["kp"] in self.robust}
                    for job in jobs]
        return ["too late" if self.failing.get(job[0]["controllers"]["PID"]["kp"]) == job[4]
                and job[2] == "plant.actuator_delay" else "" for job in jobs]


def test_a_move_runs_its_margins_only_if_it_passes_the_robustness_set(config):
    """Phase 4's check of a move: the robustness set first, then the level's delay and
    gain margin runs of the points that passed it, one condition after the other for the
    points still holding; a point holds if it passed all. Each margin run is the job a
    bisection makes at that value and condition (so that the bisection replays it)."""
    conditions = list(config["margins"]["conditions"])
    assert len(conditions) == 3
    search = _RecordingSearch(robust={1.0, 3.0, 4.0},
                              failing={3.0: conditions[0], 4.0: conditions[1]})
    refinement = _Refinement(config, search, "PID", 0.001, 2.0, lambda *a: None, (0, 1))
    points = [{"kp": kp, "ki": 1e5, "kd": 3e3} for kp in (1.0, 2.0, 3.0, 4.0)]
    assert refinement.holds(points) == [True, False, False, False]
    assert search.batches == [("nominal_and_robust", [1.0, 2.0, 3.0, 4.0]),
                              ("survives", [1.0, 1.0, 3.0, 3.0, 4.0, 4.0]),
                              ("survives", [1.0, 1.0, 4.0, 4.0]),
                              ("survives", [1.0, 1.0])]
    cfg = refinement._config(points[0])
    assert search.jobs[-1] == [(cfg, "PID", "plant.actuator_delay", 0.001, conditions[2]),
                               (cfg, "PID", "plant.actuator_gain", 2.0, conditions[2])]


def test_the_outputs_render_from_the_table_alone(tmp_path):
    """fronts.png/.pdf and the matched table from a comparison_front.csv, read back as
    the pipeline reads the committed one; the baselines say they are not in the paper."""
    from dascs_repro.outputs.comparison_figure import write_comparison_outputs
    table = _table([("SMRAC", 0, True, 0.10, 0.6, 1e-3), ("SMRAC", 1, True, 0.2, 0.7, 2e-3),
                    ("PID", 0, True, 1.1, 3.9, 3e-3), ("PID", 1, False, 0.05, 0.2, None)])
    table["on_front"] = front(table)
    table["ate_after_mm"] = table["ate_mm"]
    table["mte_after_mm"] = table["mte_mm"]
    table.to_csv(tmp_path / "front.csv", index=False)
    write_comparison_outputs(pd.read_csv(tmp_path / "front.csv"), [1e-3, 2.5e-3], tmp_path,
                             {"adaptation": {"first": ["SMRAC"], "other": ["PID"]}})
    assert (tmp_path / "fronts.png").stat().st_size > 0 and (tmp_path / "fronts.pdf").exists()
    text = (tmp_path / "matched.md").read_text()
    assert "| SMRAC | 0.1 (0.6), #0 | – |" in text
    assert "| PID (baseline, not in the paper) | 1.1 (3.9), #0 | 1.1 (3.9), #0 |" in text
    assert "| 1, 1 ms | better: 0.1 (SMRAC) against 1.1 (PID), ×11.00 |" in text
    assert "| 1, 2.5 ms | untested | untested | untested | untested |" in text


def test_verdicts_compare_each_side_s_best_at_each_margin():
    from dascs_repro.analysis.fronts import verdicts
    table = _table([("A", 0, True, 0.10, 0.5, 1e-3), ("A", 1, True, 0.30, 0.4, 3e-3),
                    ("B", 0, True, 0.20, 0.3, 2e-3), ("C", 0, False, 0.01, 0.01, None)])
    table["ate_after_mm"] = [0.2, 0.3, 0.21, 0.01]
    table["mte_after_mm"] = [0.5, 0.4, 0.3, 0.01]
    v = verdicts(table, [1e-3, 2.5e-3, 5e-3], ["A"], ["B", "C"]).set_index(
        ["delay_margin_s", "measure"])
    assert v.loc[(1e-3, "ATE"), "verdict"] == "better" and v.loc[(1e-3, "ATE"), "ratio"] == 2.0
    assert v.loc[(1e-3, "MTE"), "verdict"] == "worse"         # B's 0.3 below A's best 0.4
    # each measure names its own pick: A 0 has the least ATE, A 1 the least MTE
    assert v.loc[(1e-3, "ATE"), "first_candidate"] == 0
    assert v.loc[(1e-3, "MTE"), "first_candidate"] == 1
    assert v.loc[(1e-3, "MTE"), ["other_family", "other_candidate"]].tolist() == ["B", 0]
    assert v.loc[(1e-3, "ATE after the payload"), "verdict"] == "on a par"  # 0.21 / 0.2
    assert v.loc[(2.5e-3, "ATE"), "verdict"] == "untested"    # B has no margin of 2.5 ms
    assert pd.isna(v.loc[(5e-3, "ATE"), "first_best_mm"])


def test_the_equal_margin_pick_has_the_weaker_reference_s_delay_margin_and_the_gain_margin():
    from dascs_repro.analysis.fronts import equal_margin_pick
    table = _table([("SMRAC", 0, True, 0.07, 0.5, 2e-3), ("DASCS", 0, True, 0.05, 0.5, 1.5e-3),
                    ("PID", 0, True, 1.1, 3.9, 3e-3), ("PID", 1, True, 0.06, 0.3, 1.4e-3),
                    ("PID", 2, True, 0.09, 0.3, 1.6e-3), ("PID", 3, True, 0.08, 0.3, 1.6e-3),
                    ("PID", 4, False, 0.01, 0.3, None)])
    table["gain_margin"] = [3.0, 2.0, 5.0, 9.0, 2.5, 1.5, None]
    # weaker reference: 1.5 ms (DASCS); #1 lacks the delay margin, #3 the gain margin of 2
    assert equal_margin_pick(table, "PID", ["SMRAC", "DASCS"], 2.0)["candidate"] == 2
    assert equal_margin_pick(table, "PID", ["SMRAC", "DASCS"], 1.0)["candidate"] == 3
    assert equal_margin_pick(table, "PID", ["SMRAC", "DASCS"], 4.0)["candidate"] == 0
    assert equal_margin_pick(table, "PID", ["SMRAC", "DASCS"], 10.0) is None
    with pytest.raises(ValueError, match="need a delay margin"):
        equal_margin_pick(table, "PID", ["SMRAC", "SlidingMode"], 2.0)
