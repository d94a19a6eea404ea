"""Where the legs' maxima come from (issue 38 item 5), on synthetic series whose spikes
are placed by hand."""
import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis.maxima_timing import (LEG_ROWS, TIMING_COLUMNS, maxima_timing,
                                                phase_counts)
from dascs_repro.analysis.metrics import LEGS, compute_metrics, failed_run_metrics

PAYLOAD = 3.0      # s, the paper's
WINDOW = 0.5       # s, config metrics.transient_window
SETTINGS = dict(settling_band=1.2, settling_hold=1.0, settling_reference="pre_payload",
                absolute_settling_band=0.023, transient_window=WINDOW, envelope_window=1.0,
                trend_span=4.0)


def _series(spikes: dict[str, tuple[float, float]], dt=1e-3, duration=10.0) -> pd.DataFrame:
    """A 10 s series at 1 ms of small errors, with each named column set to ``value``
    (m, or eps) at the sample nearest ``time``."""
    t = np.arange(0.0, duration, dt)
    frame = {"t": t, **{c: np.zeros_like(t) for c in ("x_d", "x", "y_d", "y", "z_d", "z")}}
    for i in LEGS:
        frame[f"qd{i}"] = np.full_like(t, 0.6)
        frame[f"qe{i}"] = 1e-6 * np.sin(2 * np.pi * t + i)
        frame[f"eps{i}"] = 1e-6 * np.cos(2 * np.pi * t + i)
    for column, (time, value) in spikes.items():
        frame[column][int(round(time / dt))] = value
    return pd.DataFrame(frame)


SPIKES = {"qe1": (0.1, 5e-3), "qe2": (3.2, -4e-3), "qe3": (6.0, 3e-3),
          "qe4": (3.49, 2e-3), "qe5": (2.9, 2e-3), "qe6": (0.499, 1e-3),
          "eps1": (3.0, 1e-3), "eps2": (0.0, 1e-3), "eps3": (3.5, 1e-3),
          "eps4": (9.0, 1e-3), "eps5": (0.6, 1e-3), "eps6": (3.1, 1e-3)}
#: start: t < 0.5 s; payload: 3.0 <= t < 3.5 s; else steady motion (2.9 s, before the
#: payload but after the start, is neither).
EXPECTED = {"qe1": "start", "qe2": "payload", "qe3": "steady motion", "qe4": "payload",
            "qe5": "steady motion", "qe6": "start", "eps1": "payload", "eps2": "start",
            "eps3": "steady motion", "eps4": "steady motion", "eps5": "steady motion",
            "eps6": "payload"}


@pytest.fixture(scope="module")
def timing():
    metrics = {c: compute_metrics(_series(SPIKES), PAYLOAD, **SETTINGS)
               for c in ("SMRAC", "DASCS")}
    return maxima_timing(metrics)


def test_each_leg_maximum_is_timed_and_classified_by_the_window(timing):
    assert list(timing.columns) == list(TIMING_COLUMNS)
    assert list(timing["quantity"]) == [*LEG_ROWS, *LEG_ROWS]
    smrac = timing[timing["controller"] == "SMRAC"].set_index("quantity")
    for row, (time, value) in SPIKES.items():
        # 1 ms samples: the spike's own sample time, to rounding of k dt
        assert smrac.loc[row, "t_max"] == pytest.approx(time, abs=1e-9)
        scale = 1000.0   # mm per m, and 1000 eps
        assert smrac.loc[row, "max_abs"] == pytest.approx(abs(value) * scale)
        assert smrac.loc[row, "phase"] == EXPECTED[row], row


def test_the_maximum_before_and_after_the_payload_split_at_its_time(timing):
    smrac = timing[timing["controller"] == "SMRAC"].set_index("quantity")
    # qe1's spike is before the payload: its max after is the 1 um sine (1e-3 mm)
    assert smrac.loc["qe1", "max_abs_before"] == pytest.approx(5.0)
    assert smrac.loc["qe1", "max_abs_after"] == pytest.approx(1e-3, rel=1e-3)
    # eps1's spike is on the payload's own sample, which counts as after
    assert smrac.loc["eps1", "max_abs_after"] == pytest.approx(1.0)
    assert smrac.loc["eps1", "max_abs_before"] < 1.1e-3


def test_phase_counts_per_controller_and_row_kind(timing):
    counts = phase_counts(timing).set_index(["controller", "kind"])
    assert counts.loc[("SMRAC", "qe"), ["start", "payload", "steady motion"]].tolist() == [2, 2, 2]
    assert counts.loc[("DASCS", "eps"), ["start", "payload", "steady motion"]].tolist() == [1, 2, 3]
    assert counts.loc[("SMRAC", "qe"), "t_max_min"] == pytest.approx(0.1)
    assert counts.loc[("SMRAC", "qe"), "t_max_max"] == pytest.approx(6.0)
    assert list(counts.index.get_level_values("controller")) == ["SMRAC"] * 2 + ["DASCS"] * 2


def test_a_failed_run_has_no_phase():
    timing = maxima_timing({"DASCS": failed_run_metrics()})
    assert set(timing["phase"]) == {"undefined"} and timing["t_max"].isna().all()
    counts = phase_counts(timing)
    assert counts.loc[0, "undefined"] == 6 and counts.loc[0, "start"] == 0


def test_the_command_reads_the_pipeline_metrics_and_names_an_unknown_scenario(tmp_path,
                                                                              capsys):
    """`dascs-repro calibration-maxima` on metrics files (no run): per scenario the legs'
    times and phases, and the window and payload time it classified them by."""
    import json

    from conftest import ROOT
    from dascs_repro.analysis.metrics import write_metrics
    from dascs_repro.cli import main

    for controller in ("SMRAC", "DASCS"):
        write_metrics(compute_metrics(_series(SPIKES), PAYLOAD, **SETTINGS),
                      tmp_path / "metrics" / "paper" / f"{controller}.csv")
    out = tmp_path / "timing.json"
    config = str(ROOT / "config" / "config.yaml")
    assert main(["calibration-maxima", "--config", config, "--scenarios", "paper",
                 "--metrics-dir", str(tmp_path / "metrics"), "--out", str(out)]) == 0
    report = json.loads(out.read_text())
    assert report["transient_window_s"] == WINDOW
    paper = report["scenarios"]["paper"]
    assert paper["payload_time_s"] == PAYLOAD
    assert {leg["quantity"]: leg["phase"] for leg in paper["legs"]
            if leg["controller"] == "DASCS"} == EXPECTED
    assert "paper (payload at 3.0 s" in capsys.readouterr().out
    assert main(["calibration-maxima", "--config", config, "--scenarios", "nope",
                 "--out", str(out)]) == 2
    assert "--scenarios nope: not in `scenarios`" in capsys.readouterr().err


def test_the_tally_of_one_run_counts_the_phases_that_occur():
    from dascs_repro.analysis.maxima_timing import phase_tally

    table = compute_metrics(_series(SPIKES), PAYLOAD, **SETTINGS)
    assert phase_tally(table) == {"qe": {"start": 2, "payload": 2, "steady motion": 2},
                                  "eps": {"payload": 2, "start": 1, "steady motion": 3}}
