"""Metrics of synthetic runs with closed-form values (dascs_repro.analysis.metrics)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis import metrics as m
from synthetic_series import make_series, uniform_time

#: Dyadic sample time: every k·DT and the payload time 3 s are exact binary floats, so
#: "t >= payload_time" splits exactly where the test says it does.
DT = 2.0 ** -10
PAYLOAD = 3.0
DURATION = 6.0
M_PER_PERIOD = 1024  # samples per period of a 1 Hz sine at DT


#: The metrics settings a test does not vary (the default config's, with a 2 s tail for
#: the 6 s synthetic runs).
SETTINGS = dict(absolute_settling_band=0.023, transient_window=0.5, envelope_window=1.0,
                trend_span=2.0)


def compute(series, payload_time, band, hold, settling_reference="absolute", **settings):
    """:func:`dascs_repro.analysis.metrics.compute_metrics` with :data:`SETTINGS` unless overridden."""
    return m.compute_metrics(series, payload_time, band, hold, settling_reference,
                             **{**SETTINGS, **settings})


def row(metrics: pd.DataFrame, quantity: str) -> pd.Series:
    return metrics.set_index("quantity").loc[quantity]


@pytest.fixture(scope="module")
def t():
    return uniform_time(DURATION, DT)


def test_rows_units_and_columns(t):
    out = compute(make_series(t), PAYLOAD, 0.1, 0.5)
    assert list(out["quantity"]) == ["X", "Y", "Z", *(f"qe{i}" for i in range(1, 7)),
                                     *(f"eps{i}" for i in range(1, 7))]
    assert list(out["unit"]) == ["mm"] * 9 + ["1e-3"] * 6
    assert list(out.columns) == list(m.METRIC_COLUMNS)
    assert out["settled"].dtype == bool


def test_sine_closed_form(t):
    """A·sin(ωt) over whole periods: max A, mean 2A/π, rms A/√2."""
    amp_m = 2e-3                                   # 2 mm
    s = np.sin(2 * np.pi * t)
    out = compute(make_series(t, {"qe1": amp_m * s, "X": amp_m * s,
                                            "eps1": 5e-4 * s}),
                            PAYLOAD, 0.1, 0.5)
    for quantity, amp in (("qe1", 2.0), ("X", 2.0), ("eps1", 0.5)):
        r = row(out, quantity)
        # The peak t = 1/4 s is a sample (256·DT), so max is exact to rounding.
        assert r["max_abs"] == pytest.approx(amp, rel=1e-12)
        # Uniform sampling over whole periods: sum sin² = M/2 exactly (discrete
        # orthogonality), so the RMS is A/√2 to rounding.
        assert r["rms"] == pytest.approx(amp / math.sqrt(2), rel=1e-12)
        # Discrete mean of |sin| over M samples per period is 2·cot(π/M)/M (exact); it
        # differs from the continuous 2/π by a relative 1 - x·cot(x) = x²/3 + x⁴/45 + ...
        # with x = π/M (3.1e-6 here); 1 % slack covers the higher-order terms.
        discrete = 2 / M_PER_PERIOD / math.tan(math.pi / M_PER_PERIOD)
        assert r["mean_abs"] == pytest.approx(amp * discrete, rel=1e-12)
        bound = 1.01 * (math.pi / M_PER_PERIOD) ** 2 / 3
        assert abs(r["mean_abs"] / (amp * 2 / math.pi) - 1) <= bound
        # Each window (3 whole periods) has the same closed form.
        assert r["rms_before"] == pytest.approx(amp / math.sqrt(2), rel=1e-12)
        assert r["rms_after"] == pytest.approx(amp / math.sqrt(2), rel=1e-12)
        assert r["mean_abs_after"] == pytest.approx(amp * discrete, rel=1e-12)
        # Never inside a 0.1 band at the end: not settled.
        assert not r["settled"] and np.isnan(r["settling_time"])


def test_units_scale(t):
    out = compute(make_series(t, {"Y": 2e-3, "qe6": -3e-3, "eps4": 5e-4}),
                            None, 0.1, 0.5)
    assert row(out, "Y")["max_abs"] == pytest.approx(2.0, rel=1e-12)      # m -> mm
    assert row(out, "qe6")["mean_abs"] == pytest.approx(3.0, rel=1e-12)   # |.|, mm
    assert row(out, "eps4")["rms"] == pytest.approx(0.5, rel=1e-12)      # 1000·eps


def decay(t, step_m=4e-3, tau=0.2):
    return np.where(t >= PAYLOAD, step_m * np.exp(-(t - PAYLOAD) / tau), 0.0)


def test_exponential_settling_within_one_sample(t):
    """Step S at the payload, decaying as exp(-(t-tp)/τ): enters band b at τ·ln(S/b)."""
    step_mm, tau, band = 4.0, 0.2, 0.1
    out = compute(make_series(t, {"qe2": decay(t, step_mm / 1000, tau)}),
                            PAYLOAD, band, 1.0)
    r = row(out, "qe2")
    t_star = tau * math.log(step_mm / band)        # 0.7378 s
    assert r["settled"]
    assert t_star <= r["settling_time"] < t_star + DT
    assert r["max_abs_before"] == 0.0 and r["max_abs_after"] == pytest.approx(step_mm)
    # A leg with no error is inside the band at the payload sample itself.
    assert row(out, "qe1")["settled"] and row(out, "qe1")["settling_time"] == 0.0


def test_settling_hold_not_met(t):
    """Entry at ~3.74 s leaves ~2.26 s to the end (5.999 s): a 2.3 s hold fails."""
    out = compute(make_series(t, {"qe2": decay(t)}), PAYLOAD, 0.1, 2.3)
    r = row(out, "qe2")
    assert not r["settled"] and np.isnan(r["settling_time"])
    assert row(compute(make_series(t, {"qe2": decay(t)}), PAYLOAD, 0.1, 2.2),
               "qe2")["settled"]


def test_never_settling_and_nan_is_outside(t):
    never = 1e-3 * np.sin(2 * np.pi * t)
    spoilt = np.where(t == t[-1], np.nan, 0.0)     # NaN at the last sample
    out = compute(make_series(t, {"qe3": never, "qe4": spoilt}), PAYLOAD, 0.1, 0.5)
    for q in ("qe3", "qe4"):
        assert not row(out, q)["settled"] and np.isnan(row(out, q)["settling_time"])


@pytest.mark.parametrize("payload, n_before", [(PAYLOAD, 3072), (PAYLOAD + DT / 2, 3073)])
def test_windows_split_at_payload(t, payload, n_before):
    """The sample at t == payload_time belongs to the after window."""
    step = np.where(t < payload, 1e-3, 5e-3)       # 1 mm before, 5 mm after
    assert np.count_nonzero(t < payload) == n_before
    r = row(compute(make_series(t, {"qe4": step}), payload, 0.1, 0.5), "qe4")
    assert r["max_abs_before"] == pytest.approx(1.0) and r["mean_abs_before"] == pytest.approx(1.0)
    assert r["rms_after"] == pytest.approx(5.0) and r["mean_abs_after"] == pytest.approx(5.0)
    n_after = t.size - n_before
    assert r["mean_abs"] == pytest.approx((n_before * 1.0 + n_after * 5.0) / t.size, rel=1e-12)


def test_no_payload_gives_nan_windows(t):
    out = compute(make_series(t, {"qe1": 1e-3}), None, 0.1, 0.5)
    window_cols = [c for c in out.columns if c.endswith(("_before", "_after"))]
    assert len(window_cols) == 6
    assert out[window_cols + ["settling_time"]].isna().all().all()
    assert not out["settled"].any()
    assert row(out, "qe1")["max_abs"] == pytest.approx(1.0)


def test_payload_after_run_end(t):
    out = compute(make_series(t, {"qe1": 1e-3}), DURATION + 1, 0.1, 0.5)
    assert out["max_abs_after"].isna().all() and not out["settled"].any()
    assert row(out, "qe1")["max_abs_before"] == pytest.approx(1.0)


def test_missing_columns_are_named(t):
    series = make_series(t).drop(columns=["qe3", "x_d"])
    with pytest.raises(ValueError, match="x_d, qe3"):
        compute(series, PAYLOAD, 0.1, 0.5)


@pytest.mark.parametrize("bad", [
    dict(series_t=lambda t: t[::-1]),
    dict(series_t=lambda t: np.where(t == t[5], np.nan, t)),
])
def test_bad_time_axis(t, bad):
    series = make_series(t)
    series["t"] = bad["series_t"](t)
    with pytest.raises(ValueError, match="strictly increasing"):
        compute(series, PAYLOAD, 0.1, 0.5)


@pytest.mark.parametrize("band, hold", [(-0.1, 0.5), (0.1, np.nan)])
def test_bad_settling_arguments(t, band, hold):
    with pytest.raises(ValueError, match="settling_"):
        compute(make_series(t), PAYLOAD, band, hold)


def test_write_read_round_trip_exact(t, tmp_path):
    out = compute(make_series(t, {"qe2": decay(t), "eps3": 1e-4 / 3}),
                            PAYLOAD, 0.1, 1.0)
    path = m.write_metrics(out, tmp_path / "DASCS.csv")
    back = m.read_metrics(path)
    pd.testing.assert_frame_equal(back, out, check_exact=True, check_dtype=False)
    assert back["unit"].tolist() == out["unit"].tolist()   # "1e-3" stays a string
    assert back["settled"].dtype == bool
    assert [p.name for p in tmp_path.iterdir()] == ["DASCS.csv"]


def test_failed_write_leaves_old_file(t, tmp_path, monkeypatch):
    path = tmp_path / "DASCS.csv"
    path.write_text("old\n")

    def crash(self, target, **kwargs):
        with open(target, "w") as fh:
            fh.write("partial")
        raise RuntimeError("disk full")

    monkeypatch.setattr(pd.DataFrame, "to_csv", crash)
    with pytest.raises(RuntimeError, match="disk full"):
        m.write_metrics(compute(make_series(t), PAYLOAD, 0.1, 0.5), path)
    assert path.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["DASCS.csv"]


def test_read_metrics_rejects_other_csv(tmp_path):
    path = tmp_path / "x.csv"
    path.write_text("quantity,max_abs\nX,1\n")
    with pytest.raises(ValueError, match="mean_abs"):
        m.read_metrics(path)


def test_settling_relative_to_pre_payload_level(t):
    """Periodic error A sin(2 pi t) plus a decaying step after the payload: with the band
    1.2 x (pre-payload max = A), the step S exp(-(t-tp)/tau) must fall below 0.2 A before
    the periodic error stays inside; a controller with 10x larger errors gets a 10x wider
    band, so the same rule judges both by their own steady state."""
    amp, step, tau = 0.05e-3, 0.4e-3, 0.1
    periodic = amp * np.sin(2 * np.pi * t)
    for scale in (1.0, 10.0):
        qe = scale * (periodic + decay(t, step, tau))
        out = compute(make_series(t, {"qe3": qe}), PAYLOAD, 1.2, 1.0,
                                settling_reference="pre_payload")
        r = row(out, "qe3")
        # |qe| <= 1.2 A is guaranteed once S exp(-x/tau) <= 0.2 A: x >= tau ln(S / 0.2 A)
        bound = tau * math.log(step / (0.2 * amp))
        assert r["settled"] and 0.0 < r["settling_time"] <= bound + DT
    with pytest.raises(ValueError, match="settling_reference"):
        compute(make_series(t), PAYLOAD, 1.2, 1.0, settling_reference="relative")


def test_absolute_band_per_row_follows_eq7(t):
    """mm rows get the band B itself; eps_i the B (1/q_di + 1/q_d(i+1)) that two legs
    within ±B allow by eq. (7), here with constant desired lengths (closed form)."""
    series = make_series(t)
    lengths = {i: 0.5 + 0.02 * i for i in range(1, 7)}
    for i, length in lengths.items():
        series[f"qd{i}"] = length
    band = 0.023
    out = compute(series, PAYLOAD, 0.1, 0.5, absolute_settling_band=band)
    for q in ("X", "Y", "Z", "qe1", "qe6"):
        assert row(out, q)["absolute_band"] == band
    for i in range(1, 7):
        j = i % 6 + 1                                  # eq. (7): eps_6 pairs legs 6 and 1
        expected = band * (1 / lengths[i] + 1 / lengths[j])
        assert row(out, f"eps{i}")["absolute_band"] == pytest.approx(expected, rel=1e-12)


def test_the_two_settling_rules_can_disagree(t):
    """A periodic error of amplitude A = 0.05 mm plus a decaying step: back within 1.2 A
    (relative rule), but never inside an absolute 0.023 mm band, since A exceeds it; a
    pure step S exp(-(t - tp)/tau) enters that band at tau ln(S / B) (closed form)."""
    amp, step, tau, band = 0.05e-3, 0.4e-3, 0.1, 0.023
    periodic = amp * np.sin(2 * np.pi * t)
    out = compute(make_series(t, {"qe3": periodic + decay(t, step, tau),
                                  "qe4": decay(t, step, tau)}),
                  PAYLOAD, 1.2, 1.0, "pre_payload", absolute_settling_band=band)
    periodic_row, step_row = row(out, "qe3"), row(out, "qe4")
    assert periodic_row["settled"] and not periodic_row["settled_abs"]
    assert np.isnan(periodic_row["settling_time_abs"])
    t_star = tau * math.log(step * 1e3 / band)
    assert step_row["settled_abs"] and t_star <= step_row["settling_time_abs"] < t_star + DT


def test_no_payload_leaves_absolute_settling_undefined(t):
    out = compute(make_series(t, {"qe1": 1e-6}), None, 0.1, 0.5)
    assert not out["settled_abs"].any() and out["settling_time_abs"].isna().all()


@pytest.mark.parametrize("spike_at, phase", [(0.25, "start"), (PAYLOAD + 0.125, "payload"),
                                             (PAYLOAD + 0.5, "steady motion"),
                                             (5.0, "steady motion")])
def test_time_and_phase_of_the_maximum(t, spike_at, phase):
    """A 1 mm spike on a 0.1 mm sine: t_max is the spike's sample; the transient windows
    are [t_0, t_0 + 0.5 s) and [payload, payload + 0.5 s)."""
    qe = 1e-4 * np.sin(2 * np.pi * t) + np.where(t == spike_at, 1e-3, 0.0)
    r = row(compute(make_series(t, {"qe5": qe}), PAYLOAD, 0.1, 0.5), "qe5")
    assert r["t_max"] == spike_at and r["t_max_phase"] == phase


def test_maximum_of_a_nan_row_is_undefined(t):
    spoilt = np.where(t == t[10], np.nan, 1e-3)
    r = row(compute(make_series(t, {"qe2": spoilt}), PAYLOAD, 0.1, 0.5), "qe2")
    assert np.isnan(r["t_max"]) and r["t_max_phase"] == "undefined"


def test_tail_of_a_steady_sine_is_flat(t):
    """Amplitude A in every 1 s window (the peak t = k + 1/4 is a sample): envelope A,
    fitted ratio exactly 1. The relative settling rule calls it settled, yet the error
    stays far from zero: the tail statistics tell the two apart."""
    out = compute(make_series(t, {"eps2": 3e-4 * np.sin(2 * np.pi * t)}), PAYLOAD, 1.2, 1.0,
                  "pre_payload")
    r = row(out, "eps2")
    assert r["settled"]
    assert r["tail_envelope"] == pytest.approx(0.3, rel=1e-12)
    assert r["tail_ratio"] == pytest.approx(1.0, rel=1e-12)


def test_tail_of_an_exponential_decay(t):
    """A e^(-t/tau) is largest at each window's first sample, so the envelope is
    log-linear with slope -1/tau: ratio exp(-(K - 1) W / tau) over K windows of W s."""
    amp, tau = 2e-3, 0.8
    out = compute(make_series(t, {"qe1": amp * np.exp(-t / tau)}), PAYLOAD, 0.1, 0.5,
                  envelope_window=0.5, trend_span=2.0)
    r = row(out, "qe1")
    assert r["tail_ratio"] == pytest.approx(math.exp(-3 * 0.5 / tau), rel=1e-9)
    last_window_start = DURATION - 0.5
    assert r["tail_envelope"] == pytest.approx(1e3 * amp * math.exp(-last_window_start / tau),
                                               rel=1e-12)
    # A row that is zero throughout has no log envelope: ratio undefined, envelope 0.
    assert row(out, "qe2")["tail_envelope"] == 0.0 and np.isnan(row(out, "qe2")["tail_ratio"])


@pytest.mark.parametrize("payload, span", [(PAYLOAD, DURATION + 1.0),   # run shorter than tail
                                           (4.0, 2.0)])                # payload transient in it
def test_tail_undefined_when_it_does_not_fit(t, payload, span):
    out = compute(make_series(t, {"qe1": 1e-3}), payload, 0.1, 0.5, trend_span=span)
    assert out["tail_envelope"].isna().all() and out["tail_ratio"].isna().all()


@pytest.mark.parametrize("settings, key", [
    (dict(trend_span=2.5), "trend_span"),                  # not a whole number of windows
    (dict(trend_span=1.0), "trend_span"),                  # a single window: no trend
    (dict(envelope_window=0.0), "envelope_window"),
    (dict(absolute_settling_band=-0.02), "absolute_settling_band"),
    (dict(transient_window=math.inf), "transient_window"),
])
def test_bad_trend_and_band_settings(t, settings, key):
    with pytest.raises(ValueError, match=f"^{key} must be"):  # the message opens with the key
        compute(make_series(t), PAYLOAD, 0.1, 0.5, **settings)
