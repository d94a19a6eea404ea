"""The command line: one run from one command, clear errors, exit codes."""
import gzip
from pathlib import Path

import pandas as pd
import pytest
import yaml

from dascs_repro.cli import main
from dascs_repro.run.series import TIME_SERIES_COLUMNS

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def short_config(tmp_path, config):
    cfg = dict(config, scenarios={"short": dict(config["scenarios"]["paper"], duration=0.5,
                                                payload=None, compare_with_paper=False)})
    for section in ("tuning", "margins", "studies"):  # they vary `paper`, which this config replaces
        cfg.pop(section)
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def test_simulate_writes_series_and_metadata(tmp_path, short_config, capsys):
    out = tmp_path / "sim"
    assert main(["simulate", "--config", str(short_config), "--scenario", "short",
                 "--controller", "DASCS", "--out-dir", str(out)]) == 0
    with gzip.open(out / "short" / "DASCS.csv.gz", "rt") as fh:
        series = pd.read_csv(fh)
    assert list(series.columns) == list(TIME_SERIES_COLUMNS) and len(series) == 500
    assert (out / "short" / "DASCS.json").is_file()
    assert "short/DASCS: 500 samples" in capsys.readouterr().out


@pytest.mark.parametrize("args, message", [
    (["--scenario", "short", "--controller", "LQR"], "controller 'LQR' is not in `controllers`"),
    (["--scenario", "nope", "--controller", "DASCS"], "scenario 'nope' is not in `scenarios`"),
])
def test_unknown_names_are_configuration_errors(tmp_path, short_config, capsys, args, message):
    assert main(["simulate", "--config", str(short_config), *args,
                 "--out-dir", str(tmp_path)]) == 2
    assert message in capsys.readouterr().err
    assert not list(tmp_path.glob("*/*.csv.gz"))


def test_failed_simulation_exits_1_and_names_the_cause(tmp_path, short_config, capsys):
    cfg = yaml.safe_load(short_config.read_text())
    cfg["plant"]["actuator_force_limit"] = 1.0
    short_config.write_text(yaml.safe_dump(cfg))
    assert main(["simulate", "--config", str(short_config), "--scenario", "short",
                 "--controller", "SMRAC", "--out-dir", str(tmp_path / "sim")]) == 1
    err = capsys.readouterr().err
    assert "scenario 'short', controller 'SMRAC'" in err and "actuator_force_limit" in err
    assert not (tmp_path / "sim" / "short" / "SMRAC.csv.gz").exists()


def test_search_options_reach_the_search(monkeypatch, tmp_path):
    # --executor, --workers, --max-passes (tune), --budget and --seed (calibrate) as the
    # search functions receive them; the searches themselves are replaced by recorders.
    import dascs_repro.search.calibration as calibration
    import dascs_repro.search.tuning as tuning

    seen = {}
    monkeypatch.setattr(tuning, "tune", lambda config, **kw: seen.setdefault("tune", kw) and {})
    monkeypatch.setattr(tuning, "write_tuning", lambda result, path: None)
    monkeypatch.setattr(calibration, "calibrate",
                        lambda config, paper, **kw: seen.setdefault("calibrate", kw) and 1 / 0)
    config, paper = ROOT / "config" / "config.yaml", ROOT / "config" / "paper" / "table2.csv"
    assert main(["tune", "--config", str(config), "--executor", "dask", "--workers", "3",
                 "--max-passes", "1", "--out", str(tmp_path / "t.json")]) == 0
    assert {k: seen["tune"][k] for k in ("executor", "workers", "max_passes")} == {
        "executor": "dask", "workers": 3, "max_passes": 1}
    with pytest.raises(ZeroDivisionError):
        main(["calibrate", "--config", str(config), "--paper", str(paper), "--budget",
              "coarse=4,local=0",
              "--out", str(tmp_path / "c.json")])
    assert seen["calibrate"]["budget"] == {"coarse": 4, "local": 0, "scan_per_direction": 4}
    assert seen["calibrate"]["executor"] == "local" and seen["calibrate"]["workers"] == 2
    assert seen.pop("calibrate")["seed"] is None   # the procedure's, the committed records'
    with pytest.raises(ZeroDivisionError):
        main(["calibrate", "--config", str(config), "--paper", str(paper), "--seed", "3",
              "--out", str(tmp_path / "c.json")])
    assert seen["calibrate"]["seed"] == 3


def test_a_bad_comparison_is_refused_before_any_run(tmp_path, config, capsys):
    """`dascs-repro compare` with a family that is no controller: exit 2, the key named,
    nothing written."""
    cfg = dict(config, comparison=dict(config["comparison"], families={
        "LQR": {"q": {"keys": ["controllers.LQR.q"], "range": [1.0, 10.0]}}}))
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(cfg))
    out = tmp_path / "comparison" / "front.csv"
    assert main(["compare", "--config", str(path), "--out", str(out)]) == 2
    assert "`comparison.families.LQR`: 'LQR' is not a controller" in capsys.readouterr().err
    assert not out.parent.exists()


def test_frequency_passes_its_options_to_the_writer(monkeypatch, tmp_path, capsys):
    """`dascs-repro frequency`: its defaults and options reach the writer as given, with
    a progress line printer; the files it names are printed."""
    import dascs_repro.outputs.frequency_check as frequency_check
    from dascs_repro.search.harness import Progress

    seen = []
    monkeypatch.setattr(frequency_check, "write_frequency_check",
                        lambda config, out, front, **kw: seen.append((out, front, kw))
                        or ({"modal_table": [], "margins": {}, "adaptive_margins": {}}, [out]))
    monkeypatch.chdir(ROOT)  # the default config is relative to the repository
    assert main(["frequency"]) == 0
    out, front, kw = seen[0]
    assert (out, front, kw["n_poses"]) == ("results/frequency/frequency.json",
                                           "docs/comparison_front.csv", 4)
    assert isinstance(kw["progress"], Progress)
    assert main(["frequency", "--config", str(ROOT / "config" / "config.yaml"), "--out",
                 str(tmp_path / "f.json"), "--front", "front.csv", "--poses", "2"]) == 0
    assert seen[1][:2] == (str(tmp_path / "f.json"), "front.csv")
    assert seen[1][2]["n_poses"] == 2
    assert capsys.readouterr().out.splitlines()[-1] == f"wrote {tmp_path / 'f.json'}"
