"""The control-effort table: known signals in, their RMS above the cut-off, their growth
over the tail, and the gains' drift out."""
import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis.effort_metrics import (EFFORT_COLUMNS, EFFORT_QUANTITIES,
                                                 effort_metrics, failed_run_effort,
                                                 read_effort, write_effort)

SETTINGS = {"effort_cutoff_hz": 50.0, "envelope_window": 1.0, "trend_span": 4.0}
H = 1e-3
T = np.arange(0.0, 10.0, H)


def _series(forces: np.ndarray) -> pd.DataFrame:
    return pd.DataFrame({"t": T, **{f"force{i + 1}": forces[:, i] for i in range(6)}})


def _legs(signal: np.ndarray) -> np.ndarray:
    return np.column_stack([signal * (1 + i / 10) for i in range(6)])


def test_a_150_hz_part_is_measured_and_the_slow_motion_is_not():
    slow = 300.0 + 200.0 * np.sin(2 * np.pi * 1.0 * T)             # the circle's 1 Hz
    chatter = 5.0 * np.sin(2 * np.pi * 150.0 * T)                  # 5 N at 150 Hz
    table = effort_metrics(_series(_legs(slow + chatter)), None, **SETTINGS).set_index("quantity")
    rms = table.loc[[f"force_hf{i}" for i in range(1, 7)], "whole_run"].to_numpy()
    expected = 5.0 / np.sqrt(2) * (1 + np.arange(6) / 10)
    np.testing.assert_allclose(rms, expected, rtol=2e-3)
    # a steady chatter does not grow
    np.testing.assert_allclose(table.loc["force_hf1", "tail_ratio"], 1.0, atol=2e-3)


def test_a_growing_chatter_gives_its_growth_over_the_tail():
    rate = 0.2                                                     # 1/s
    chatter = np.exp(rate * T) * np.sin(2 * np.pi * 120.0 * T)
    table = effort_metrics(_series(_legs(chatter)), None, **SETTINGS).set_index("quantity")
    # first and last 1 s windows of the last 4 s: centres 3 s apart
    assert table.loc["force_hf3", "tail_ratio"] == pytest.approx(np.exp(3 * rate), rel=5e-3)
    assert table.loc["force_hf3", "tail_last"] > table.loc["force_hf3", "tail_first"]


def test_the_gains_mean_over_the_legs_and_their_drift():
    record_t = np.arange(0.0, 10.0, 0.1)
    k0 = 1e6 * (1 + 0.01 * record_t)                               # +1 % per second
    values = np.stack([np.stack([k0 * (1 + leg / 100) for leg in range(6)], axis=1),
                       np.full((record_t.size, 6), 500.0)], axis=1)  # (records, gains, legs)
    gains = {"names": ["k0", "k1"], "t": record_t.tolist(), "values": values.tolist()}
    table = effort_metrics(_series(np.zeros((T.size, 6))), gains, **SETTINGS).set_index("quantity")
    legs_mean = 1 + np.mean(np.arange(6) / 100)
    assert table.loc["gain_k0", "statistic"] == "mean"
    assert table.loc["gain_k0", "whole_run"] == pytest.approx(1e6 * legs_mean * 1.0495, rel=1e-9)
    # tail windows [6, 7) and [9, 10): means at 6.45 s and 9.45 s
    assert table.loc["gain_k0", "tail_ratio"] == pytest.approx(1.0945 / 1.0645, rel=1e-9)
    assert table.loc["gain_k1", "tail_ratio"] == 1.0
    assert table.loc["gain_k1", "unit"] == "N s/m"


def test_a_controller_without_k0_k1_gets_nan_gain_rows():
    gains = {"names": ["kp", "ki", "kd"], "t": [0.0, 0.1, 0.2], "values": np.ones((3, 3, 6)).tolist()}
    table = effort_metrics(_series(np.ones((T.size, 6))), gains, **SETTINGS).set_index("quantity")
    assert table.loc[["gain_k0", "gain_k1"], list(EFFORT_COLUMNS[3:])].isna().all().all()
    assert table.loc["force_hf1", "whole_run"] == pytest.approx(0.0, abs=1e-9)


def test_a_run_shorter_than_the_tail_has_no_tail_numbers():
    short = _series(_legs(np.sin(2 * np.pi * 100.0 * T)))[T < 3.0]
    table = effort_metrics(short, None, **SETTINGS).set_index("quantity")
    assert np.isfinite(table.loc["force_hf1", "whole_run"])
    assert table.loc["force_hf1", ["tail_first", "tail_last", "tail_ratio"]].isna().all()


def test_the_table_round_trips_exactly_and_a_failed_run_has_every_row(tmp_path):
    table = effort_metrics(_series(_legs(np.sin(2 * np.pi * 100.0 * T) / 3)), None, **SETTINGS)
    write_effort(table, tmp_path / "e.csv")
    pd.testing.assert_frame_equal(read_effort(tmp_path / "e.csv"), table)
    failed = failed_run_effort()
    assert tuple(failed["quantity"]) == EFFORT_QUANTITIES
    assert failed[list(EFFORT_COLUMNS[3:])].isna().all().all()
    pd.DataFrame({"quantity": ["x"]}).to_csv(tmp_path / "bad.csv", index=False)
    with pytest.raises(ValueError, match="not an effort table"):
        read_effort(tmp_path / "bad.csv")


def test_the_dominant_frequency_of_a_sine_and_too_few_samples_refused():
    from dascs_repro.run.effort import dominant_frequency
    t = np.arange(200) * 1e-3
    assert dominant_frequency(np.sin(2 * np.pi * 125.0 * t), 1e-3) == pytest.approx(125.0)
    with pytest.raises(ValueError, match="at least 3 samples, got 1"):
        dominant_frequency(np.ones(1), 1e-3)
