"""The files of `dascs-repro frequency`: the fixed-gain front rows it compares, the page
of the comparison, and (slow) every file written end to end on one pose."""
import csv
import json
from pathlib import Path

import pytest

from dascs_repro.outputs.frequency_check import (
    COMPARISON_PAGE,
    COUPLING_STEM,
    FROZEN_COLUMNS,
    FROZEN_TABLE,
    MODAL_COLUMNS,
    MODAL_TABLE,
    comparison_markdown,
    config_rows,
    frozen_rows,
    front_rows,
    modal_rows,
    nominal_runs,
    summary_lines,
    write_frequency_check,
)

FRONT = Path(__file__).resolve().parents[2] / "docs" / "comparison_front.csv"


def test_the_front_rows_are_the_fixed_gain_families_on_the_front(config):
    rows = front_rows(config, FRONT)
    table = list(csv.DictReader(FRONT.open()))
    assert {r["controller"] for r in rows} == {"PID", "PID_FF"}
    assert len(rows) == sum(r["controller"] in ("PID", "PID_FF") and r["on_front"] == "True"
                            for r in table)
    assert all(r["gain_margin"] and r["delay_margin_s"] for r in rows)


def test_the_config_rows_are_the_adaptive_controllers_own_points():
    rows = config_rows(FRONT, ["SMRAC", "DASCS"])
    assert {name: row["candidate"] for name, row in rows.items()} == {"SMRAC": "0",
                                                                       "DASCS": "0"}
    assert all(row["source"] == "config" for row in rows.values())


def test_the_modal_table_has_a_row_per_condition_and_mode():
    report = {"modal_table": [
        {"pose": [0.1, 6.1e-18, 0.5, 0, 0, 0], "payload_kg": 40.0,
         "modal_mass_kg": [4.2, 88.0], "eigenvalue_per_s2": [-39.6, 23.5],
         "mode_frequency_hz": [1.0013, 0.7716]}]}
    assert list(modal_rows(report)[0]) == MODAL_COLUMNS
    assert modal_rows(report) == [
        {"x_m": "0.100", "y_m": "0", "payload_kg": "40", "j": 1, "modal_mass_kg": "4.20",
         "gravity_eigenvalue_per_s2": "-39.6", "gravity_mode_hz": "1.00",
         "gravity_mode_kind": "divergence"},
        {"x_m": "0.100", "y_m": "0", "payload_kg": "40", "j": 2, "modal_mass_kg": "88.0",
         "gravity_eigenvalue_per_s2": "23.5", "gravity_mode_hz": "0.772",
         "gravity_mode_kind": "resonance"}]


def _condition(payload, gain, lag):
    """A condition's margins, every one but the simultaneous ones fixed."""
    return {"payload_kg": payload, "simultaneous_gain_margin": gain,
            "simultaneous_lag_margin_s": lag,
            "solver_step": {"simultaneous_gain_margin": gain - 1,
                            "simultaneous_lag_margin_s": lag / 2},
            "loop_at_a_time": {"gain_margin": None, "phase_margin_deg": 60.0,
                               "delay_margin_s": 0.004},
            "loop_at_a_time_disk": {"disk_gain_margin": 1.6},
            "multiloop_disk": {"disk_gain_margin": 1.2, "disk_phase_margin_deg": 10.0}}


ADAPTIVE = {"SMRAC": {"gains_time_s": 9.9, "conditions": [
    _condition(0.0, 6.5, 0.004), _condition(40.0, 8.0, 0.0036), _condition(0.0, 6.1, 0.005)],
    "time_domain": {"candidate": 0, "gain_margin": 5.187, "delay_margin_s": 0.0020885}}}


def test_the_frozen_table_gives_the_least_over_the_poses_beside_the_time_domain():
    rows = frozen_rows({"adaptive_margins": ADAPTIVE})
    assert [r["payload_kg"] for r in rows] == ["0", "40"]
    assert list(rows[0]) == FROZEN_COLUMNS
    assert rows[0] == {
        "controller": "SMRAC", "gains_time_s": "9.9", "payload_kg": "0",
        "time_domain_gain_margin": "5.19", "time_domain_lag_margin_ms": "2.09",
        "gain_margin_exact_hold": "6.10", "gain_margin_solver_step": "5.10",
        "lag_margin_exact_hold_ms": "4.00", "lag_margin_solver_step_ms": "2.00",
        "loop_gain_margin": "inf", "loop_phase_margin_deg": "60.0",
        "loop_delay_margin_ms": "4.00", "loop_disk_gain_margin": "1.60",
        "multiloop_disk_gain_margin": "1.20", "multiloop_disk_phase_margin_deg": "10.0"}
    without = frozen_rows({"adaptive_margins": {"SMRAC": {**ADAPTIVE["SMRAC"],
                                                          "time_domain": None}}})
    assert without[0]["time_domain_gain_margin"] == without[0]["time_domain_lag_margin_ms"] == ""


def test_the_nominal_runs_are_read_and_a_missing_one_is_named(config, tmp_path):
    (tmp_path / "paper").mkdir()
    (tmp_path / "paper" / "SMRAC.json").write_text('{"gains": null}')
    with pytest.raises(FileNotFoundError, match=r"paper/DASCS.json: the nominal run of DASCS "
                                                r"is missing \(make it: snakemake"):
        nominal_runs(config, tmp_path)
    (tmp_path / "paper" / "DASCS.json").write_text('{"gains": {}}')
    assert nominal_runs(config, tmp_path) == {"SMRAC": {"gains": None}, "DASCS": {"gains": {}}}


def _margins(without, with_, ratio):
    return {"without_payload": without, "with_payload": with_, "ratio": ratio}


def test_the_page_prints_each_margin_beside_the_time_domain_one():
    compared = [{"controller": "PID", "candidate": 4,
                 "time_domain": {"gain_margin": 1.4768, "delay_margin_s": 0.008},
                 "exact_hold": {"simultaneous_gain_margin": _margins(1.5, 2.0, 1.0157),
                                "simultaneous_lag_margin_s": _margins(0.012, 0.02, 1.5)},
                 "solver_step": {"simultaneous_gain_margin": _margins(1.45, 1.9, 0.98185),
                                 "simultaneous_lag_margin_s": _margins(0.0061, 0.0095,
                                                                       0.7625)}}]
    lines = comparison_markdown(compared, "front.csv").splitlines()
    assert lines[0] == "# Frequency-domain margins beside the time-domain ones (front.csv)"
    gain = lines.index("## Gain margin (factor)")
    assert lines[gain + 2].startswith("| row | time domain | exact hold, no payload |")
    assert lines[gain + 4] == "| PID 4 | 1.48 | 1.50 | 2.00 | 1.02 | 1.45 | 1.90 | 0.982 |"
    lag = lines.index("## Lag margin (first-order actuator time constant, ms)")
    assert lines[lag + 4] == ("| PID 4 | 8.00 ms | 12.0 ms | 20.0 ms | 1.50 | 6.10 ms "
                              "| 9.50 ms | 0.762 |")


def test_the_summary_gives_each_margins_least_over_the_conditions():
    """Modal masses as ranges over the poses; each margin the least over the conditions,
    an infinite one (None in the JSON) counting as the largest."""
    def row(gain, lag, solver_gain, disk):
        return {"simultaneous_gain_margin": gain, "simultaneous_lag_margin_s": lag,
                "solver_step": {"simultaneous_gain_margin": solver_gain,
                                "simultaneous_lag_margin_s": lag / 2},
                "loop_at_a_time": {"gain_margin": None, "phase_margin_deg": 80.0,
                                   "delay_margin_s": 0.0045},
                "loop_at_a_time_disk": {"disk_gain_margin": disk},
                "multiloop_disk": {"disk_gain_margin": disk / 2, "disk_phase_margin_deg": 20.0}}
    report = {"modal_table": [{"payload_kg": 0.0, "modal_mass_kg": [3.3, 29.3]},
                              {"payload_kg": 40.0, "modal_mass_kg": [4.1, 87.9]},
                              {"payload_kg": 0.0, "modal_mass_kg": [3.4, 28.0]}],
              "margins": {"PID": [row(3.7, 0.006, 3.5, 2.3), row(4.6, 0.004, None, 3.0)]},
              "adaptive_margins": ADAPTIVE}
    assert summary_lines(report) == [
        "modal masses, payload 0 kg, 2 poses: 3.30–29.3 kg (lightest 3.30–3.40 kg)",
        "modal masses, payload 40 kg, 1 poses: 4.10–87.9 kg (lightest 4.10 kg)",
        "PID: all legs at once, gain 3.70 exact hold, 3.50 solver step; lag 4.00 ms exact "
        "hold, 2.00 ms solver step; loop at a time: gain inf, phase 80.0 deg, delay "
        "4.50 ms, disk gain 2.30; multiloop disk gain 1.15, phase 20.0 deg",
        "SMRAC frozen at t = 9.9 s: all legs at once, gain 6.10 exact hold, 5.10 solver "
        "step; lag 3.60 ms exact hold, 1.80 ms solver step; loop at a time: gain inf, "
        "phase 60.0 deg, delay 4.00 ms, disk gain 1.60; multiloop disk gain 1.20, phase "
        "10.0 deg (time domain, its config row: gain 5.19, lag 2.09 ms)"]


@pytest.mark.exudyn
@pytest.mark.slow
@pytest.mark.acceptance  # ~30 s: the report on one pose, the figure, two rows compared
def test_every_file_is_written_on_one_pose(config, tmp_path):
    """One pose, one row of each fixed-gain family: the report's JSON, the figure and
    the page, each file complete, and the progress of each part."""
    table = list(csv.DictReader(FRONT.open()))
    keys = {("PID", "35"), ("PID_FF", "17")}
    front = tmp_path / "front.csv"
    with front.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(table[0]))
        writer.writeheader()
        writer.writerows(r for r in table if (r["controller"], r["candidate"]) in keys)
    calls = []
    out = tmp_path / "frequency" / "frequency.json"
    report, written = write_frequency_check(config, out, front, n_poses=1,
                                    progress=lambda *a: calls.append(a))
    folder = out.parent
    assert written == [out, folder / f"{COUPLING_STEM}.pdf", folder / f"{COUPLING_STEM}.png",
                       folder / COMPARISON_PAGE, folder / MODAL_TABLE, folder / FROZEN_TABLE]
    assert json.loads(out.read_text()) == report
    assert [row["payload_kg"] for row in report["modal_table"]] == [0.0, 40.0]
    assert all(p.stat().st_size > 0 for p in written)
    # No runs given: no frozen-gain margins, the table its header only.
    assert report["adaptive_margins"] == {}
    assert (folder / FROZEN_TABLE).read_text().splitlines() == [",".join(FROZEN_COLUMNS)]
    assert len(summary_lines(report)) == 4  # two payload conditions, PID and PID_FF
    page = (folder / COMPARISON_PAGE).read_text()
    assert "| PID 35 |" in page and "| PID_FF 17 |" in page
    assert calls == [("frequency report, 2 operating conditions", 0, 1),
                     ("frequency report, 2 operating conditions", 1, 1),
                     ("margin comparison, front rows", 1, 2),
                     ("margin comparison, front rows", 2, 2)]
    assert not list(folder.glob(".*.tmp"))
