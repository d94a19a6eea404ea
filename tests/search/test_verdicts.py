"""The verdict runner (dascs_repro.search.verdicts): its checks before any run, its picks,
its jobs' checkpoint keys, and a tiny run end to end through the harness and the CLI."""

from __future__ import annotations

import copy
import io
import json
import re

import pandas as pd
import yaml
import pytest

from dascs_repro.cli import main
from dascs_repro.errors import ConfigError
from dascs_repro.search.harness import Checkpoint
from dascs_repro.search import verdicts
from dascs_repro.search.verdicts import (DRAW_COLUMNS, SCENARIO_COLUMNS, check_verdicts,
                                         picks, run_job, run_verdicts, verdict_run)
from workflow_helpers import ROOT


def _table() -> pd.DataFrame:
    """A record's table: SMRAC's config point and DASCS's config point and a softer one
    (rate scale 0.5) that has the larger margin, so that the two levels pick differently."""
    rows = [("SMRAC", 0, {}, 0.080, 0.70, 0.0021, 5.0),
            ("DASCS", 0, {}, 0.050, 0.55, 0.0012, 3.0),
            ("DASCS", 1, {"controllers.common.adaptation_rate_scale": 0.5},
             0.060, 0.60, 0.0030, 3.0),
            ("PID", 0, {}, 0.3, 1.0, None, None)]
    return pd.DataFrame([{"controller": c, "candidate": i, "overrides": json.dumps(o),
                          "robust": d is not None, "ate_mm": a, "mte_mm": m,
                          "delay_margin_s": d, "gain_margin": g}
                         for c, i, o, a, m, d, g in rows])


def _record() -> dict:
    return {"settings": {"comparison": {"matched_delay_margins": [0.001, 0.002],
                                        "matched_gain_margins": [1.0]}}}


def _short(config: dict, draws: int = 3, duration: float = 0.5) -> dict:
    """The config with every run ``duration`` s long, ``draws`` draws landing inside it
    (valid: the payload inside the run, settling measured absolute)."""
    cfg = copy.deepcopy(config)
    cfg["metrics"]["settling_reference"] = "absolute"
    for name in ("paper", "paper_drives"):
        cfg["scenarios"][name].update(duration=duration, compare_with_paper=False)
        cfg["scenarios"][name]["payload"]["time"] = 0.2
    cfg["monte_carlo"].update(draws=draws, payload_time=[0.1, 0.3],
                              pairs=[["DASCS", "SMRAC"]], levels=None,
                              scenarios={"paper": {"base": "paper"},
                                         "rest": {"base": "paper",
                                                  "set": {"initial_condition": "rest"}}})
    return cfg


@pytest.mark.parametrize("key, value, message", [
    ("pairs", [["DASCS", "SMRA"]], "config key `monte_carlo.pairs[0]` = ['DASCS', 'SMRA']: "
     "'SMRA' is not a family of the record (families: SMRAC, DASCS, PID)"),
    ("pairs", [["DASCS", "DASCS"]], "config key `monte_carlo.pairs[0]` = ['DASCS', 'DASCS']: "
     "must be two different families"),
    ("levels", [[0.0015, 1.0]], "config key `monte_carlo.levels`: [0.0015, 1.0] is not a "
     "matched level [delay margin s, gain margin] of the record (levels: [0.001, 1.0], "
     "[0.002, 1.0])"),
    ("scenarios", {"odd": {"base": "nope"}}, "config key `monte_carlo.scenarios.odd.base` = "
     "'nope': must be one of the scenarios"),
])
def test_bad_input_is_refused_naming_the_key(config, key, value, message):
    cfg = _short(config)
    cfg["monte_carlo"][key] = value
    with pytest.raises(ConfigError, match=None) as err:
        check_verdicts(cfg, _table(), _record())
    assert message in str(err.value)


def test_the_levels_default_to_every_matched_level_of_the_record(config):
    assert check_verdicts(_short(config), _table(), _record()) == [(0.001, 1.0), (0.002, 1.0)]


def test_each_family_picks_its_least_ate_with_both_margins():
    found = picks(_table(), [(0.001, 1.0), (0.002, 1.0), (0.001, 4.0)], ["DASCS", "SMRAC", "PID"])
    chosen = {(p["delay_margin_s"], p["gain_margin"], p["family"]): p["candidate"] for p in found}
    assert chosen == {(0.001, 1.0, "DASCS"): 0, (0.001, 1.0, "SMRAC"): 0,
                      (0.001, 1.0, "PID"): None, (0.002, 1.0, "DASCS"): 1,
                      (0.002, 1.0, "SMRAC"): 0, (0.002, 1.0, "PID"): None,
                      (0.001, 4.0, "DASCS"): None, (0.001, 4.0, "SMRAC"): 0,
                      (0.001, 4.0, "PID"): None}
    assert {p["objective"] for p in found} == {"ate_mm"}   # no MTE front in this table


def test_an_mte_front_adds_the_picks_by_mte():
    table = _table().assign(on_front_mte=False)
    assert {p["objective"] for p in picks(table, [(0.001, 1.0)], ["DASCS"])} == \
        {"ate_mm", "mte_mm"}


def _key(config: dict) -> str:
    scenario = config["scenarios"]["paper"]
    return Checkpoint.key(verdict_run, run_job(config, scenario, "paper-x", "DASCS"))


def test_the_checkpoint_key_follows_what_the_run_reads(config):
    key = _key(config)
    unrelated = copy.deepcopy(config)
    unrelated["studies"] = {}
    unrelated["comparison"]["seed"] = 99
    unrelated["monte_carlo"]["draws"] = 7
    unrelated["scenarios"]["paper_drives"]["duration"] = 3.0
    assert _key(unrelated) == key
    plant = copy.deepcopy(config)
    plant["plant"]["actuator_delay"] = 1e-4
    assert _key(plant) != key
    judge = copy.deepcopy(config)
    judge["margins"]["judge"]["max_error_mm"] = 4.0
    assert _key(judge) != key


@pytest.mark.acceptance
def test_a_tiny_verdict_runs_end_to_end_and_resumes(config, tmp_path):
    """2 levels, 2 families, 3 draws and 2 scenarios of 0.5 s: every pick on each,
    the draws shared by both families (common random numbers), and a rerun from the
    checkpoint runs nothing."""
    cfg = _short(config)
    checkpoint = tmp_path / "runs.jsonl"
    draws, scenarios, settings = run_verdicts(cfg, _table(), _record(), workers=2,
                                              checkpoint=checkpoint, stream=io.StringIO())
    assert list(draws) == DRAW_COLUMNS and list(scenarios) == SCENARIO_COLUMNS
    assert len(draws) == 2 * 2 * 3 and len(scenarios) == 2 * 2 * 2
    plant = DRAW_COLUMNS[DRAW_COLUMNS.index("payload_mass_kg"):
                         DRAW_COLUMNS.index("actuator_delay_s") + 1]
    for _, level in draws.groupby("delay_margin_s"):
        dascs, smrac = (level[level["family"] == f].set_index("draw")[plant]
                        for f in ("DASCS", "SMRAC"))
        pd.testing.assert_frame_equal(dascs, smrac)
    assert (draws.groupby("delay_margin_s")["actuator_delay_s"].max()
            <= draws.groupby("delay_margin_s")["delay_margin_s"].first()).all()
    assert draws["ate_mm"].notna().all() and (draws["mte_mm"] >= draws["ate_mm"]).all()
    # DASCS's picks differ between the levels; SMRAC's is one, run once per plant
    assert set(draws[draws["family"] == "DASCS"]["candidate"]) == {0, 1}
    # draws: 2 families x 3 per level; scenarios: 3 distinct picks x 2
    assert settings["runs"] == 2 * 2 * 3 + 3 * 2
    stream = io.StringIO()
    again = run_verdicts(cfg, _table(), _record(), workers=1, checkpoint=checkpoint,
                         stream=stream)
    pd.testing.assert_frame_equal(again[0], draws)
    assert "verdict runs: 18/18" in stream.getvalue()


@pytest.mark.acceptance
def test_the_cli_writes_the_verdicts(config, tmp_path):
    """`dascs-repro verdicts` on a tiny record: its five outputs, and a bad pair refused
    (exit 2) before any run."""
    cfg = _short(config, draws=2)
    cfg["monte_carlo"]["levels"] = [[0.001, 1.0]]
    del cfg["studies"]                      # their payload times lie past the short runs
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(cfg))
    _table().to_csv(tmp_path / "front.csv", index=False)
    (tmp_path / "front.json").write_text(json.dumps(_record()))
    args = ["verdicts", "--config", str(tmp_path / "config.yaml"), "--comparison-record",
            str(tmp_path / "front.csv"), "--workers", "2", "--out", str(tmp_path / "out")]
    assert main(args + ["--pairs", "DASCS:SMRAC,DASCS:PID_FF"]) == 2
    assert not (tmp_path / "out").exists()
    assert main(args) == 0
    for name in ("draws.csv", "scenarios.csv", "verdicts.json", "verdicts.md", "win_rates.png"):
        assert (tmp_path / "out" / name).is_file()
    record = json.loads((tmp_path / "out" / "verdicts.json").read_text())
    assert {r["measure"] for r in record["win_rates"]} == {"ATE", "MTE"}
    assert all(r["draws"] == 2 for r in record["win_rates"])


def test_the_draws_columns_are_the_documented_ones_in_order():
    """docs/data-contracts.md's table of draws.csv names DRAW_COLUMNS, in order."""
    section = (ROOT / "docs" / "data-contracts.md").read_text().split(
        "## Verdicts over plants")[1].split("\n## ")[0]
    cells = [line.split("|")[1] for line in section.splitlines() if line.startswith("| `")]
    assert [name for cell in cells for name in re.findall(r"`([^`]+)`", cell)] == DRAW_COLUMNS


@pytest.mark.acceptance
def test_a_pick_on_paper_gives_the_record_s_own_errors(config):
    """The committed record's DASCS 12 run by the verdicts on `paper` (tuning.scenario)
    has the ATE and MTE the comparison measured on it, to the last bit: the two define
    them alike."""
    table = pd.read_csv(ROOT / "docs" / "comparison_front.csv")
    row = table[(table["controller"] == "DASCS") & (table["candidate"] == 12)].iloc[0]
    values = json.loads(row["overrides"])
    scenario = {**config["scenarios"]["paper"], "overrides": values}
    outcome = verdict_run(run_job(config, scenario, "paper-DASCS-12", "DASCS"))
    assert (outcome["ate_mm"], outcome["mte_mm"]) == (row["ate_mm"], row["mte_mm"])
    assert not outcome["failed"]


def _jobs_without_runs(monkeypatch) -> list:
    """The verdicts' jobs, collected as the harness would get them, none run (each held,
    ATE 1 mm, MTE 2 mm)."""
    seen = []

    def no_runs(keys, *args):
        seen.extend(json.loads(k) for k in keys)
        return [{"ate_mm": 1.0, "mte_mm": 2.0, "effort_hf_n": 0.0, "failed": False,
                 "failure": ""}] * len(keys)

    monkeypatch.setattr(verdicts, "_run_all", no_runs)
    return seen


def test_a_feedforward_s_model_keeps_the_undrawn_drive_in_every_draw(config, monkeypatch):
    """A draw changes the plant's friction and reflected mass, not what PID_FF's nominal
    model believes: each PID_FF draw job sets controllers.PID_FF.model_drive to the base
    scenario's drives (`paper`: none), the PID's jobs nothing of the kind; the named
    scenarios run as configured. No run is made."""
    cfg = _short(config)
    cfg["monte_carlo"]["pairs"] = [["SMRAC", "PID_FF"]]
    table = pd.concat([_table(), pd.DataFrame([{
        "controller": "PID_FF", "candidate": 0, "overrides": "{}", "robust": True,
        "ate_mm": 0.04, "mte_mm": 0.3, "delay_margin_s": 0.0025, "gain_margin": 2.5}])],
        ignore_index=True)
    seen = _jobs_without_runs(monkeypatch)
    run_verdicts(cfg, table, _record(), stream=io.StringIO())
    overrides = [(job["scenario"], next(iter(job["config"]["scenarios"].values()))
                  .get("overrides", {})) for job in seen]
    drawn = [o for label, o in overrides if "-draw" in label and label.endswith("PID_FF-0")]
    assert len(drawn) == 2 * 3  # two levels, three draws
    for o in drawn:
        assert o["controllers.PID_FF.model_drive"] == {"friction": None, "actuator": None}
        assert o["plant.friction"]["coulomb"] > 0  # the draw's drive, the plant's alone
    assert not any("model_drive" in k for label, o in overrides
                   if "PID_FF" not in label or "-draw" not in label for k in o)
    assert verdicts._undrawn_model(cfg, "paper_drives", "PID_FF")[
        "controllers.PID_FF.model_drive"] == {
        "friction": config["scenarios"]["paper_drives"]["overrides"]["plant.friction"],
        "actuator": config["scenarios"]["paper_drives"]["overrides"]["plant.actuator"]}


def test_picks_run_with_the_controllers_the_record_measured_them_with(config, monkeypatch):
    """A record carrying its controllers block (settings.controllers): a config point (no
    overrides) runs with the record's gains, not those the config has at verdict time; a
    record without the block runs with the config's."""
    cfg = _short(config)
    cfg["monte_carlo"]["pairs"] = [["SMRAC", "PID"]]
    table = _table()
    table.loc[table["controller"] == "PID", ["robust", "delay_margin_s", "gain_margin"]] = \
        [True, 0.0025, 2.5]
    seen = _jobs_without_runs(monkeypatch)
    measured = copy.deepcopy(cfg["controllers"])
    measured["PID"]["kp"] = 12345.0
    record = _record()
    record["settings"]["controllers"] = measured
    run_verdicts(cfg, table, record, stream=io.StringIO())
    kps = {job["config"]["controllers"]["PID"]["kp"] for job in seen if job["controller"] == "PID"}
    assert kps == {12345.0}
    seen.clear()
    run_verdicts(cfg, table, _record(), stream=io.StringIO())
    assert {job["config"]["controllers"]["PID"]["kp"] for job in seen
            if job["controller"] == "PID"} == {cfg["controllers"]["PID"]["kp"]}
