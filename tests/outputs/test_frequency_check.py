"""The files of `dascs-repro frequency`: the fixed-gain front rows it compares, the page
of the comparison, and (slow) every file written end to end on one pose."""
import csv
import json
from pathlib import Path

import pytest

from dascs_repro.outputs.frequency_check import (
    COMPARISON_PAGE,
    COUPLING_STEM,
    comparison_markdown,
    front_rows,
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
              "margins": {"PID": [row(3.7, 0.006, 3.5, 2.3), row(4.6, 0.004, None, 3.0)]}}
    assert summary_lines(report) == [
        "modal masses, payload 0 kg, 2 poses: 3.30–29.3 kg (lightest 3.30–3.40 kg)",
        "modal masses, payload 40 kg, 1 poses: 4.10–87.9 kg (lightest 4.10 kg)",
        "PID: all legs at once, gain 3.70 exact hold, 3.50 solver step; lag 4.00 ms exact "
        "hold, 2.00 ms solver step; loop at a time: gain inf, phase 80.0 deg, delay "
        "4.50 ms, disk gain 2.30; multiloop disk gain 1.15, phase 20.0 deg"]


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
                       folder / COMPARISON_PAGE]
    assert json.loads(out.read_text()) == report
    assert [row["payload_kg"] for row in report["modal_table"]] == [0.0, 40.0]
    assert all(p.stat().st_size > 0 for p in written)
    assert len(summary_lines(report)) == 4  # two payload conditions, PID and PID_FF
    page = (folder / COMPARISON_PAGE).read_text()
    assert "| PID 35 |" in page and "| PID_FF 17 |" in page
    assert calls == [("frequency report, 2 operating conditions", 0, 1),
                     ("frequency report, 2 operating conditions", 1, 1),
                     ("margin comparison, front rows", 1, 2),
                     ("margin comparison, front rows", 2, 2)]
    assert not list(folder.glob(".*.tmp"))
