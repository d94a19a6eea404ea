"""The frequency-domain report of the config (issue 36, item 5): JSON-ready, and its
margins are those of the lightest leg-space mode."""
import json

import numpy as np
import pytest

from dascs_repro.analysis.frequency_report import frequency_report

# ~25 s each (the report linearises 8 operating points): CI runs them (make test-acceptance)
pytestmark = [pytest.mark.exudyn, pytest.mark.slow, pytest.mark.acceptance]


@pytest.fixture(scope="module")
def report(config):
    """One pose (the circle's start), without and with the payload."""
    return frequency_report(config, "paper", n_poses=1)


def test_the_report_is_json_and_covers_every_fixed_gain_controller(report):
    json.dumps(report, allow_nan=False)
    assert set(report["margins"]) == {"PID", "PID_FF"}
    assert [row["payload_kg"] for row in report["modal_table"]] == [0.0, 40.0]
    assert report["sample_period_s"] == 0.001
    for rows in report["margins"].values():
        assert [set(row) for row in rows] == [set(rows[0])] * 2
        assert {"loop_at_a_time", "loop_at_a_time_disk", "multiloop_disk",
                "simultaneous_gain_margin", "simultaneous_lag_margin_s",
                "solver_step"} <= set(rows[0])


def test_the_simultaneous_gain_margin_is_that_of_the_lightest_mode(config, report):
    """Without the payload the fixed-gain loops are kd-limited: all six actuators' gain
    may rise by 2 m / (kd T_s), m the lightest modal mass (the single-mass closed form,
    tests/analysis/test_frequency.py); gravity's stiffness and the other modes move it
    by under 0.1 %."""
    lightest = report["modal_table"][0]["modal_mass_kg"][0]
    for name, rows in report["margins"].items():
        closed_form = 2 * lightest / (config["controllers"][name]["kd"] * 0.001)
        assert rows[0]["simultaneous_gain_margin"] == pytest.approx(closed_form, rel=1e-3)


def test_the_solvers_step_lowers_every_margin(report):
    """Generalized-alpha responds later than the exact hold (analysis.solver_step)."""
    for rows in report["margins"].values():
        for row in rows:
            for key in ("simultaneous_gain_margin", "simultaneous_lag_margin_s"):
                assert row["solver_step"][key] < row[key]


def test_a_solver_step_other_than_the_sample_period_is_refused(config):
    changed = {**config, "solver": {**config["solver"], "step": 0.0005}}
    with pytest.raises(ValueError, match="one solver step a sample: solver.step = 0.0005 s"):
        frequency_report(changed, "paper", n_poses=1)


def test_the_rga_at_crossover_is_far_from_diagonal(report):
    """The legs are strongly coupled at the crossover (RGA diagonal about 2 without the
    payload, 3.5 with it): the rows of |RGA| are those of a complex matrix whose rows
    sum to 1, so each row's entries sum to at least 1."""
    for row in report["rga"]:
        magnitude = np.array(row["abs_rga"])
        assert magnitude.shape == (6, 6)
        assert np.all(magnitude.sum(axis=1) >= 1 - 1e-9)
        assert np.diag(magnitude).min() > 1.5
