"""The frequency-domain margins beside the committed time-domain ones of six fixed-gain
rows of the comparison (issue 36, item 5: within 10 %, or the difference explained)."""
import csv
from pathlib import Path

import pytest

from dascs_repro.analysis.margin_comparison import TOLERANCE, compared_rows, row_gains

# ~25 s each (the report linearises 8 operating points): CI runs them (make test-acceptance)
pytestmark = [pytest.mark.exudyn, pytest.mark.slow, pytest.mark.acceptance]

FRONT = Path(__file__).resolve().parents[2] / "docs" / "comparison_front.csv"
#: (family, candidate): the config's PID and PID_FF points, and rows across the gains.
ROWS = [("PID", "35"), ("PID", "4"), ("PID", "13"), ("PID_FF", "0"), ("PID_FF", "17"),
        ("PID_FF", "8")]


def _rows():
    table = list(csv.DictReader(FRONT.open()))
    return [next(r for r in table if (r["controller"], r["candidate"]) == key) for key in ROWS]


@pytest.fixture(scope="module")
def compared(config):
    return {(c["controller"], str(c["candidate"])): c for c in compared_rows(config, _rows())}


def test_a_rows_gains_are_the_config_with_its_overrides(config):
    pid_4 = row_gains(config, _rows()[1])
    assert (pid_4["kp"], pid_4["ki"], pid_4["kd"]) == (220718.2233229403, 227119.02632015166,
                                                       4496.976228900393)
    assert pid_4["type"] == "pid"
    with pytest.raises(ValueError, match="overrides outside controllers.PID"):
        row_gains(config, {**_rows()[1], "overrides": '{"plant.gravity": 9.0}'})


def test_the_solvers_gain_margins_agree_within_ten_percent(compared):
    """With the plant stepped as the solver steps it, every row's gain margin (the least
    over poses and payload) is within 10 % of the time-domain one."""
    for key, row in compared.items():
        assert abs(row["solver_step"]["simultaneous_gain_margin"]["ratio"] - 1) <= TOLERANCE, key


def test_the_solvers_lag_margins_agree_or_the_payload_rescued_the_run(compared):
    """Lag margins agree within 10 % but PID 4's: its time-domain 8 ms lies between the
    frequency-domain margin without the payload and with it, a run unstable before the
    landing and calmed by it (issue 36: at 8 ms it reaches 84 mm)."""
    for key, row in compared.items():
        lag = row["solver_step"]["simultaneous_lag_margin_s"]
        if key == ("PID", "4"):
            credited = row["time_domain"]["delay_margin_s"]
            assert lag["without_payload"] < credited < lag["with_payload"]
        else:
            assert abs(lag["ratio"] - 1) <= TOLERANCE, key


def test_the_exact_hold_overstates_the_lag_margins(compared):
    """The exact zero-order hold responds earlier than the solver's step: every lag
    margin is larger with it; the gain margins differ by -1 % (PID 4) to +26 % (PID 13,
    issue 36: 3.75 against 2.97 on one modal mass)."""
    for row in compared.values():
        exact, stepped = row["exact_hold"], row["solver_step"]
        lag = "simultaneous_lag_margin_s"
        assert exact[lag]["ratio"] > stepped[lag]["ratio"]
        gain = "simultaneous_gain_margin"
        assert 0.99 <= exact[gain]["ratio"] / stepped[gain]["ratio"] <= 1.3
