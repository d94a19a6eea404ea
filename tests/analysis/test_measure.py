"""A run measured from its files (dascs_repro.analysis.measure): the metrics rule's result
equals the metrics of the series in memory, and a recorded failure gets its table."""
import json

import pandas as pd

from dascs_repro.analysis.effort_metrics import failed_run_effort, read_effort
from dascs_repro.analysis.measure import measure_to_file, run_effort, run_metrics
from dascs_repro.analysis.metrics import failed_run_metrics, read_metrics
from dascs_repro.run.files import failed_run, write_run
from synthetic_series import make_series, uniform_time

SETTINGS = dict(settling_band=1.2, settling_hold=0.5, settling_reference="pre_payload",
                absolute_settling_band=0.023, transient_window=0.5, envelope_window=1.0,
                trend_span=2.0, effort_cutoff_hz=50.0)


def test_the_metrics_rule_measures_the_written_series(tmp_path):
    series = make_series(uniform_time(4.0, 1e-3))
    meta = {"status": "ok", "run_config": {"payload": {"mass": 40.0, "time": 2.0}}}
    write_run(series, meta, tmp_path / "s.csv.gz", tmp_path / "s.json")
    measure_to_file(tmp_path / "s.csv.gz", tmp_path / "s.json", SETTINGS, tmp_path / "m.csv",
                    tmp_path / "e.csv")
    written = pd.read_csv(tmp_path / "s.csv.gz")
    pd.testing.assert_frame_equal(read_metrics(tmp_path / "m.csv"),
                                  run_metrics(written, meta, SETTINGS))
    pd.testing.assert_frame_equal(read_effort(tmp_path / "e.csv"),
                                  run_effort(written, meta, SETTINGS))


def test_a_recorded_failure_gets_the_failed_table_without_reading_a_series(tmp_path):
    series, meta = failed_run({"scenario": "s", "payload": None}, RuntimeError("diverged"))
    write_run(series, meta, tmp_path / "f.csv.gz", tmp_path / "f.json")
    (tmp_path / "f.csv.gz").unlink()  # not read
    measure_to_file(tmp_path / "f.csv.gz", tmp_path / "f.json", SETTINGS, tmp_path / "m.csv",
                    tmp_path / "e.csv")
    pd.testing.assert_frame_equal(read_metrics(tmp_path / "m.csv"), failed_run_metrics())
    pd.testing.assert_frame_equal(read_effort(tmp_path / "e.csv"), failed_run_effort())
    assert json.loads((tmp_path / "f.json").read_text())["status"] == "failed"
