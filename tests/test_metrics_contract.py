"""Edges of the metrics contract that mutation testing found unguarded (docs/mutation.md).

Closed-form synthetic series (tests/synthetic_series.py) on a dyadic time axis, so that
every comparison with a band or a window edge below is exact in binary floating point.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from dascs_repro import metrics as m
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
    """:func:`dascs_repro.metrics.compute_metrics` with test_metrics' other settings."""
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
    with pytest.raises(m.SeriesError, match="time series has no samples"):
        _compute(make_series(t[:0]), None, 0.1, HOLD)


def test_a_repeated_sample_time_is_rejected(t):
    series = make_series(t)
    series.loc[3, "t"] = series.loc[2, "t"]
    with pytest.raises(m.SeriesError, match="strictly increasing"):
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
