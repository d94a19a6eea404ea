"""Edges of the metrics contract that mutation testing found unguarded (docs/mutation.md).

Closed-form synthetic series (tests/synthetic_series.py) on a dyadic time axis, so that
every comparison with a band or a window edge below is exact in binary floating point.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis import metrics as m
from synthetic_series import make_series, uniform_time
from test_metrics import SETTINGS

DT = 2.0 ** -10  # s; k DT, the payload time and the hold are exact binary floats
PAYLOAD = 1.0
HOLD = 0.25
#: 2^-11: 1000 x EPS_LEVEL is exactly 0.48828125 (1e-3), a band a value can sit on.
EPS_LEVEL = 2.0 ** -11


@pytest.fixture(scope="module")
def t():
    return uniform_time(2.0, DT)


def _compute(series, payload_time, band, hold, **options):
    """:func:`dascs_repro.analysis.metrics.compute_metrics` with test_metrics' other settings."""
    return m.compute_metrics(series, payload_time, band, hold, **options, **SETTINGS)


def _row(metrics: pd.DataFrame, quantity: str) -> pd.Series:
    return metrics.set_index("quantity").loc[quantity]


def test_without_payload_the_windows_are_float_nan_and_nothing_settles(t):
    out = _compute(make_series(t, {"qe1": 1e-3}), None, 0.1, HOLD)
    windowed = [c for c in m.METRIC_COLUMNS if c.endswith(("_before", "_after"))]
    windowed.append("settling_time")
    assert all(out[c].dtype == float and out[c].isna().all() for c in windowed)
    assert out["settled"].dtype == bool and not out["settled"].any()


def test_a_value_on_the_band_is_inside(t):
    """|v| <= band (the docstring's rule): a constant 1000 eps exactly on the band settles
    at the payload."""
    eps = np.where(t >= PAYLOAD, EPS_LEVEL, 0.0)
    out = _compute(make_series(t, {"eps2": eps}), PAYLOAD, 1000 * EPS_LEVEL, HOLD)
    assert _row(out, "eps2")["settled"] and _row(out, "eps2")["settling_time"] == 0.0


def test_pre_payload_window_includes_its_first_sample(t):
    """The reference window is [payload - hold, payload): a spike of 1 mm exactly at its
    first sample sets the band (1.2 mm), under which 1.1 mm after the payload settles;
    without that sample the band would be 1.2 x 0.1 mm."""
    qe = np.where(t >= PAYLOAD, 1.1e-3, 0.1e-3)
    qe[t == PAYLOAD - HOLD] = 1e-3
    out = _compute(make_series(t, {"qe4": qe}), PAYLOAD, 1.2, HOLD,
                            settling_reference="pre_payload")
    assert _row(out, "qe4")["settled"]


@pytest.mark.parametrize("last_inside, settled", [(False, False), (True, True)])
def test_zero_hold_is_allowed_and_needs_the_last_sample_inside(t, last_inside, settled):
    """settling_hold = 0 is a valid argument; then only the final sample decides: it
    settles at the last sample if that one is inside, and not at all otherwise."""
    qe = np.full(t.shape, 1e-3)
    qe[-1] = 0.0 if last_inside else 1e-3
    r = _row(_compute(make_series(t, {"qe5": qe}), PAYLOAD, 0.5, 0.0), "qe5")
    assert r["settled"] == settled
    if settled:
        assert r["settling_time"] == t[-1] - PAYLOAD


def test_one_sample_is_a_series_and_none_is_not(t):
    one = _compute(make_series(t[:1], {"qe6": 2e-3}), None, 0.1, HOLD)
    assert _row(one, "qe6")["max_abs"] == pytest.approx(2.0)
    with pytest.raises(m.SeriesError, match="^time series has no samples$"):
        _compute(make_series(t[:0]), None, 0.1, HOLD)


def test_a_repeated_sample_time_is_rejected(t):
    series = make_series(t)
    series.loc[3, "t"] = series.loc[2, "t"]
    with pytest.raises(m.SeriesError,
                       match="^time series column t must be finite and strictly increasing$"):
        _compute(series, PAYLOAD, 0.1, HOLD)


@pytest.mark.parametrize("band, hold, key", [(-1.0, HOLD, "settling_band"),
                                             (0.1, -1.0, "settling_hold")])
def test_bad_band_or_hold_names_its_argument(t, band, hold, key):
    with pytest.raises(ValueError, match=f"{key} must be finite and >= 0"):
        _compute(make_series(t), PAYLOAD, band, hold)


def test_non_finite_payload_time_is_named(t):
    with pytest.raises(ValueError, match="payload_time must be finite"):
        _compute(make_series(t), np.inf, 0.1, HOLD)


def test_missing_columns_name_the_table(t, tmp_path):
    with pytest.raises(m.SeriesError, match="time series lacks column"):
        m.quantity_values(make_series(t).drop(columns=["eps6"]))
    table = _compute(make_series(t), PAYLOAD, 0.1, HOLD)
    with pytest.raises(m.SeriesError, match="metrics table lacks column"):
        m.write_metrics(table.drop(columns=["rms"]), tmp_path / "a.csv")
    path = tmp_path / "b.csv"
    table.drop(columns=["rms"]).to_csv(path, index=False)
    with pytest.raises(m.SeriesError, match="metrics file .*b.csv lacks column"):
        m.read_metrics(path)


def test_empty_windows_are_float_nan_and_flags_stay_bool(t):
    """No payload, or a payload after the run's end: every undefined number is a float NaN
    and every flag a bool (a None would turn the column into objects)."""
    for payload_time in (None, t[-1] + 1.0):
        out = _compute(make_series(t, {"qe1": 1e-3}), payload_time, 0.1, HOLD)
        for column in ("max_abs_after", "rms_after", "settling_time", "settling_time_abs"):
            assert out[column].dtype == float and out[column].isna().all(), column
        for column in ("settled", "settled_abs"):
            assert out[column].dtype == bool and not out[column].any(), column


def test_infinite_trend_span_is_named(t):
    with pytest.raises(ValueError, match="trend_span must be a whole multiple"):
        m.compute_metrics(make_series(t), PAYLOAD, 0.1, HOLD,
                          **{**SETTINGS, "trend_span": np.inf})


def test_absolute_eps_band_pairs_each_leg_with_its_next_at_the_same_sample(t):
    """eps_i's band is B min_t (1/q_di + 1/q_d(i+1)) (Notes of compute_metrics), with leg 6
    paired with leg 1 of the same sample."""
    series = make_series(t)
    out = _compute(series, PAYLOAD, 0.1, HOLD)
    inverse = 1.0 / series[[f"qd{i}" for i in range(1, 7)]].to_numpy()
    expected = SETTINGS["absolute_settling_band"] * np.min(
        inverse + inverse[:, [1, 2, 3, 4, 5, 0]], axis=0)
    np.testing.assert_allclose(out["absolute_band"].to_numpy()[9:], expected, rtol=1e-15)


@pytest.mark.parametrize("spike, phase", [(PAYLOAD, "payload"),
                                          (SETTINGS["transient_window"], "steady motion")])
def test_phase_of_a_maximum_on_a_window_edge(t, spike, phase):
    """The payload phase starts at the payload sample itself; the start phase ends before
    t_0 + transient_window."""
    qe = np.where(t == spike, 1e-3, 0.0)
    assert _row(_compute(make_series(t, {"qe2": qe}), PAYLOAD, 0.1, HOLD), "qe2")[
        "t_max_phase"] == phase


def test_tail_envelope_and_ratio_closed_form(t):
    """Without a payload the 2 s tail is the whole run: two 1 s windows with envelopes
    e_1, e_2 give tail_envelope = e_2 and tail_ratio = e_2 / e_1 (two points fit exactly);
    an e_1 of 0 makes the ratio undefined; a run shorter than the tail has neither."""
    first = t < 1.0
    out = _compute(make_series(t, {"qe3": np.where(first, 0.5e-3, 1e-3)}), None, 0.1, HOLD)
    assert _row(out, "qe3")["tail_envelope"] == 1.0
    assert _row(out, "qe3")["tail_ratio"] == pytest.approx(2.0, rel=1e-12)
    out = _compute(make_series(t, {"qe3": np.where(first, 0.0, 1e-3)}), None, 0.1, HOLD)
    assert np.isnan(_row(out, "qe3")["tail_ratio"])
    short = _compute(make_series(t[first], {"qe3": 1e-3}), None, 0.1, HOLD)
    for column in ("tail_envelope", "tail_ratio"):
        assert short[column].dtype == float and short[column].isna().all()
