"""The time series file: the CSV text pandas would write, written faster (simulate.write_run)."""
import gzip
import json

import numpy as np
import pandas as pd

from dascs_repro.simulate import CSV_FLOAT_FORMAT, TIME_SERIES_COLUMNS, failed_run, write_run


def _frame(rng, n=200):
    values = rng.standard_normal((n, len(TIME_SERIES_COLUMNS)))
    values *= 10.0 ** rng.integers(-15, 15, values.shape)  # every exponent the format meets
    values[3, 2], values[5, 1], values[6, 0], values[7, 3] = np.nan, 0.0, -0.0, 1e300
    return pd.DataFrame(values, columns=TIME_SERIES_COLUMNS)


def test_written_series_is_byte_for_byte_the_pandas_text(tmp_path):
    series = _frame(np.random.default_rng(0))
    write_run(series, {"status": "ok"}, tmp_path / "s.csv.gz", tmp_path / "s.json")
    with gzip.open(tmp_path / "s.csv.gz", "rt") as fh:
        text = fh.read()
    assert text == series.to_csv(index=False, float_format=CSV_FLOAT_FORMAT)
    pd.testing.assert_frame_equal(pd.read_csv(tmp_path / "s.csv.gz"),
                                  pd.read_csv(pd.io.common.StringIO(text)))


def test_a_recorded_failure_has_columns_no_sample_and_its_cause(tmp_path):
    series, meta = failed_run({"scenario": "s"}, RuntimeError("diverged at t = 1 s"))
    write_run(series, meta, tmp_path / "f.csv.gz", tmp_path / "f.json")
    back = pd.read_csv(tmp_path / "f.csv.gz")
    assert list(back.columns) == list(TIME_SERIES_COLUMNS) and len(back) == 0
    meta = json.loads((tmp_path / "f.json").read_text())
    assert meta["status"] == "failed" and meta["failure"] == "diverged at t = 1 s"
