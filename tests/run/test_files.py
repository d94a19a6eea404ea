"""A run's files (dascs_repro.run.files, dascs_repro.run.series): the CSV text pandas would
write, written faster, a recorded failure, and reproducible bytes.

gzip without a file name or time stamp at level 1 (header XFL = 4), the CSV in the
``%.12g`` float format without an index, and the metadata as indented JSON with sorted
keys and a final newline: two writes of one run, at different times and paths, give the
same bytes."""

import gzip
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from dascs_repro.run.files import failed_run, write_run
from dascs_repro.run.series import CSV_FLOAT_FORMAT, TIME_SERIES_COLUMNS

ROOT = Path(__file__).resolve().parents[2]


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


#: Bit of the gzip header's FLG byte that says a file name follows (RFC 1952).
FNAME = 0x08


@pytest.fixture
def run():
    values = np.linspace(0.0, 1.0, 3 * len(TIME_SERIES_COLUMNS)).reshape(3, -1) / 3.0
    series = pd.DataFrame(values, columns=list(TIME_SERIES_COLUMNS))
    meta = {"zeta": np.float64(0.125), "alpha": [1, 2], "nested": {"b": 1, "a": np.int64(2)}}
    return series, meta


def test_two_writes_give_the_same_bytes(run, tmp_path, monkeypatch):
    """At two clock readings 1000 s apart (a gzip time stamp would differ)."""
    series, meta = run
    paths = []
    for name, clock in (("first", 1.0e9), ("second", 1.0e9 + 1000.0)):
        monkeypatch.setattr(time, "time", lambda: clock)
        folder = tmp_path / name
        write_run(series, meta, folder / "run.csv.gz", folder / "run.json")
        paths.append(folder)
    for file in ("run.csv.gz", "run.json"):
        assert (paths[0] / file).read_bytes() == (paths[1] / file).read_bytes()


def test_file_formats(run, tmp_path):
    series, meta = run
    write_run(series, meta, tmp_path / "run.csv.gz", tmp_path / "run.json")
    raw = (tmp_path / "run.csv.gz").read_bytes()
    assert raw[3] & FNAME == 0 and raw[4:8] == b"\0\0\0\0" and raw[8] == 4
    text = gzip.decompress(raw).decode("utf-8")
    assert text == series.to_csv(index=False, float_format=CSV_FLOAT_FORMAT)
    assert text.splitlines()[0] == ",".join(TIME_SERIES_COLUMNS)
    assert (tmp_path / "run.json").read_text() == json.dumps(
        {"alpha": [1, 2], "nested": {"a": 2, "b": 1}, "zeta": 0.125}, indent=2, sort_keys=True) + "\n"


def test_unserializable_metadata_is_named(run, tmp_path):
    series, _ = run
    with pytest.raises(TypeError, match="not JSON serializable: object"):
        write_run(series, {"x": object()}, tmp_path / "run.csv.gz", tmp_path / "run.json")


@pytest.mark.exudyn
def test_a_run_that_does_not_fail_never_loads_the_filters(tmp_path):
    """A simulation job writes its run without importing scipy.signal (0.9 s of each
    job's start): the high-pass of :mod:`dascs_repro.run.effort` is loaded only by the
    diagnosis of a failed run and by the jobs that measure the effort."""
    code = ("import sys\n"
            "from dascs_repro.config.loading import load_config\n"
            "from dascs_repro.config.resolve import run_config\n"
            "from dascs_repro.run.files import simulate_to_files\n"
            f"rc = run_config(load_config({str(ROOT / 'config' / 'config.yaml')!r}), "
            "'paper', 'SMRAC')\n"
            "rc['duration'] = 0.05\n"
            f"simulate_to_files(rc, {str(tmp_path / 'run.csv.gz')!r}, "
            f"{str(tmp_path / 'run.json')!r})\n"
            "assert 'scipy.signal' not in sys.modules, 'scipy.signal was loaded'\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "run.json").exists()
