"""Baseline comparison and update (dascs_repro.pipeline.baselines) on synthetic metrics.

Every test but the last builds its metrics from synthetic time series
(tests/synthetic_series.py), so none depends on the numbers of the default config; the
config only supplies the set of runs and their resolved run configs.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from dascs_repro.pipeline import baselines as b
from dascs_repro.cli import main
from dascs_repro.analysis.metrics import METRIC_COLUMNS, QUANTITIES, compute_metrics, write_metrics
from dascs_repro.config.resolve import run_config
from dascs_repro.run.closed_loop import run_closed_loop
from dascs_repro.run.files import write_run
from synthetic_series import make_series, uniform_time

STORED = Path(__file__).resolve().parents[1] / "baselines"
#: Dyadic sample time and payload instant: the windows split exactly (as in test_metrics).
DT, PAYLOAD, DURATION = 2.0 ** -8, 2.0, 4.0
VERSIONS = {"python": "3.11.7", "exudyn": "1.13.6", "numpy": "2.4.6"}
#: A relative change far above every tolerance of tolerances.yaml (largest rel 2e-6).
BIG = 1e-3
#: The other metrics settings of the synthetic runs (values of the default config).
TREND_SETTINGS = dict(absolute_settling_band=0.023, transient_window=0.5,
                      envelope_window=1.0, trend_span=2.0)


def synthetic_metrics(n: int) -> pd.DataFrame:
    """Metrics of a synthetic run whose errors scale with ``n`` (runs differ)."""
    t = uniform_time(DURATION, DT)
    amp = 1e-3 * (1 + n)
    decay = np.where(t >= PAYLOAD, 4e-3 * np.exp(-(t - PAYLOAD) / 0.2), 0.0)
    series = make_series(t, {"X": amp * np.sin(2 * np.pi * t), "qe1": amp * np.cos(2 * np.pi * t),
                             "qe2": decay, "Z": 0.5 * amp})
    return compute_metrics(series, PAYLOAD, 0.1, 0.5, **TREND_SETTINGS)


def write_results(root: Path, config: dict, metrics: dict, versions=VERSIONS,
                  simulated_with: dict | None = None) -> None:
    """``root/metrics`` and ``root/sim`` JSONs as the pipeline writes them."""
    for run, table in metrics.items():
        scenario, controller = run.split("/")
        (root / "metrics" / scenario).mkdir(parents=True, exist_ok=True)
        (root / "sim" / scenario).mkdir(parents=True, exist_ok=True)
        write_metrics(table, root / "metrics" / f"{run}.csv")
        meta = {"run_config": run_config(simulated_with or config, scenario, controller),
                "versions": versions}
        (root / "sim" / f"{run}.json").write_text(json.dumps(meta))


@pytest.fixture
def setup(tmp_path, config):
    """Fresh synthetic results for every run of the config, and baselines written from them."""
    metrics = {run: synthetic_metrics(n) for n, run in enumerate(b.run_keys(config))}
    write_results(tmp_path, config, metrics)
    baselines = tmp_path / "baselines"
    baselines.mkdir()
    (baselines / b.TOLERANCES).write_text((STORED / b.TOLERANCES).read_text())
    previous, _ = b.update_baselines(config, tmp_path / "metrics", tmp_path / "sim", baselines)
    assert previous is None
    return tmp_path, metrics


def compare(root: Path, config: dict) -> b.Comparison:
    return b.compare_baselines(config, root / "metrics", root / "sim", root / "baselines")


def perturb(metrics: pd.DataFrame, quantity: str, statistic: str, factor: float):
    out = metrics.copy()
    out.loc[out["quantity"] == quantity, statistic] *= factor
    return out


def violations(comparison: b.Comparison) -> list[tuple[str, str, str]]:
    v = comparison.violations
    return list(zip(v["run"], v["quantity"], v["statistic"]))


def test_update_writes_baselines_that_compare_identical(setup, config):
    root, metrics = setup
    manifest = json.loads((root / "baselines" / b.MANIFEST).read_text())
    for run in b.run_keys(config):
        stored = pd.read_csv(root / "baselines" / f"{run}.csv")
        assert list(stored.columns) == list(METRIC_COLUMNS)
        entry = manifest["runs"][run]
        assert entry["run_config_hash"] == b.config_hash(run_config(config, *run.split("/")))
        assert entry["versions"] == VERSIONS
    assert manifest["metrics_settings_hash"] == b.config_hash(config["metrics"])
    result = compare(root, config)
    assert result.passed and result.violations.empty
    assert (result.values["difference"].fillna(0) == 0).all()
    assert len(result.values) == len(metrics) * len(QUANTITIES) * (len(METRIC_COLUMNS) - 1)
    report = b.format_comparison(result)
    assert "PASS" in report and "None: every value equals its baseline." in report


@pytest.mark.parametrize("quantity, statistic", [("qe1", "max_abs"), ("eps1", "rms_after"),
                                                 ("Z", "mean_abs_before")])
def test_one_perturbed_metric_is_exactly_the_one_violation(setup, config, quantity, statistic):
    root, metrics = setup
    run = b.run_keys(config)[-1]
    write_results(root, config, {run: perturb(metrics[run], quantity, statistic, 1 + BIG)})
    result = compare(root, config)
    assert not result.passed
    assert violations(result) == [(run, quantity, statistic)]
    row = result.violations.iloc[0]
    base = metrics[run].set_index("quantity").loc[quantity, statistic]
    assert row["baseline"] == base and row["difference"] == pytest.approx(BIG * base, rel=1e-9)
    report = b.format_comparison(result)
    assert "FAIL" in report and f"| {run} | {quantity} | {statistic} |" in report


def test_change_within_tolerance_is_listed_but_passes(setup, config):
    root, metrics = setup
    run = b.run_keys(config)[0]
    tol = b.read_tolerances(STORED / b.TOLERANCES).set_index(["quantity", "statistic"])
    rel = tol.loc[("qe1", "max_abs"), "rel"]
    write_results(root, config, {run: perturb(metrics[run], "qe1", "max_abs", 1 + rel / 10)})
    result = compare(root, config)
    assert result.passed
    moved = result.values[result.values["difference"].fillna(0) != 0]
    assert list(zip(moved["quantity"], moved["statistic"], moved["status"])) == [
        ("qe1", "max_abs", "OK")]


def test_settling_time_tolerance_is_one_sample(setup, config):
    """qe2 settles after the payload; one 1 ms sample more is OK, two are a violation."""
    root, metrics = setup
    run = b.run_keys(config)[0]
    for shift, passed in ((1e-3, True), (2e-3, False)):
        moved = metrics[run].copy()
        moved.loc[moved["quantity"] == "qe2", "settling_time"] += shift
        write_results(root, config, {run: moved})
        assert compare(root, config).passed is passed


def test_exact_columns_nan_and_structure(setup, config):
    """settled and unit are exact; NaN matches only NaN; missing/extra cells are violations."""
    _, metrics = setup
    tolerances = b.read_tolerances(STORED / b.TOLERANCES)
    base = metrics[b.run_keys(config)[0]]
    assert base["settling_time"].isna().any()       # NaN == NaN must pass everywhere else
    now = base.copy()
    now.loc[now["quantity"] == "qe2", "settled"] = ~now.loc[now["quantity"] == "qe2", "settled"]
    now.loc[now["quantity"] == "X", "unit"] = "m"
    now.loc[now["quantity"] == "qe3", "settling_time"] = 0.5      # was NaN: never settled
    now = now[now["quantity"] != "eps6"].assign(jerk=1.0)         # one row less, a column more
    values = b.compare_tables({"s/A": base, "s/B": base}, {"s/A": now, "s/C": base}, tolerances)
    v = values[values["status"] == b.VIOLATION]
    by_note = v.groupby("note").apply(lambda g: list(zip(g["run"], g["quantity"], g["statistic"])),
                                      include_groups=False).to_dict()
    assert by_note["exact"] == [("s/A", "X", "unit"), ("s/A", "qe2", "settled")]
    assert by_note[""] == [("s/A", "qe3", "settling_time")]
    assert by_note["missing now"] == [("s/A", "eps6", s) for s in METRIC_COLUMNS[1:]]
    assert by_note["not in baseline"] == [("s/A", q, "jerk") for q in QUANTITIES if q != "eps6"]
    assert by_note["run: no fresh metrics"] == [("s/B", "*", "*")]
    assert by_note["run: no baseline"] == [("s/C", "*", "*")]


def test_missing_fresh_run_extra_baseline_run_and_unrun_config_run(setup, config):
    root, _ = setup
    first = b.run_keys(config)[0]
    (root / "metrics" / f"{first}.csv").unlink()
    extra = root / "baselines" / "retired" / "PID.csv"
    extra.parent.mkdir()
    extra.write_text((root / "baselines" / f"{first}.csv").read_text())
    grown = copy.deepcopy(config)
    grown["scenarios"]["added"] = copy.deepcopy(next(iter(config["scenarios"].values())))
    result = compare(root, grown)
    notes = dict(zip(violations(result), result.violations["note"]))
    added = [(run, "*", "*") for run in b.run_keys(grown) if run.startswith("added/")]
    assert notes == {(first, "*", "*"): "run: no fresh metrics",
                     ("retired/PID", "*", "*"): "run: no fresh metrics",
                     **{a: "run: no baseline, no fresh metrics" for a in added}}


@pytest.mark.parametrize("text, message", [
    ("quantity_groups: {a: [X]}\nstatistic_groups: {s: [rms]}\ntolerances:\n"
     "  - {quantities: a, statistics: s, rel: 0, abs: 0}\n"
     "  - {quantities: a, statistics: s, rel: 1, abs: 1}\n", "more than one tolerance for X/rms"),
    ("quantity_groups: {a: [X]}\nstatistic_groups: {s: [rms]}\ntolerances:\n"
     "  - {quantities: b, statistics: s, rel: 0, abs: 0}\n", r"unknown or no group\(s\) \['b'\]"),
    ("quantity_groups: {a: [X]}\nstatistic_groups: {s: [rms]}\ntolerances:\n"
     "  - {quantities: a, statistics: s, rel: -1, abs: 0}\n", "finite and >= 0"),
    ("quantity_groups: {a: [X]}\nstatistic_groups: {s: [rms]}\ntolerances:\n"
     "  - {quantities: a, statistics: s, rel: 0, abs: 0, relative: 1}\n", "unknown key"),
])
def test_bad_tolerance_files(tmp_path, text, message):
    path = tmp_path / b.TOLERANCES
    path.write_text(text)
    with pytest.raises(b.BaselineError, match=message):
        b.read_tolerances(path)


def test_uncovered_statistic_is_an_error(setup, config):
    _, metrics = setup
    partial = b.read_tolerances(STORED / b.TOLERANCES).query("statistic != 'rms'")
    base = metrics[b.run_keys(config)[0]]
    with pytest.raises(b.BaselineError, match="no tolerance for X/rms"):
        b.compare_tables({"s/A": base}, {"s/A": base}, partial)


def test_stored_tolerances_cover_every_metric_once():
    table = b.read_tolerances(STORED / b.TOLERANCES)
    numeric = [c for c in METRIC_COLUMNS[1:] if c not in b.EXACT_STATISTICS]
    assert sorted(zip(table["quantity"], table["statistic"])) == sorted(
        (q, s) for q in QUANTITIES for s in numeric)


def test_config_and_version_changes_are_reported(setup, config):
    """Same numbers under a new gain and numpy: passes, and the report says what changed."""
    root, metrics = setup
    changed = copy.deepcopy(config)
    # an initial gain no scenario overrides (paper_calibrated sets k0(0), k1(0) and the
    # rates)
    initial = changed["controllers"]["common"]["initial_gains"]
    initial["f"] = 1.1 * initial["f"] + 1.0
    changed["metrics"]["settling_hold"] += 0.5
    write_results(root, changed, metrics, versions={**VERSIONS, "numpy": "9.9.9"})
    result = compare(root, changed)
    assert result.passed
    for p in result.provenance:
        assert p.version_changes == ("numpy: 2.4.6 -> 9.9.9",)
        if config["controllers"][p.run.split("/")[1]]["type"] == "pid":
            # a fixed-gain PID uses none of the common (adaptive) gains
            assert p.baseline_hash == p.now_hash and p.config_changes == ()
            continue
        assert p.baseline_hash != p.now_hash and not p.stale
        assert p.config_changes == (f"common_gains.initial_gains.f: "
                                    f"{config['controllers']['common']['initial_gains']['f']!r}"
                                    f" -> {initial['f']!r}",)
        assert p.version_changes == ("numpy: 2.4.6 -> 9.9.9",)
    assert result.metrics_settings_changes == (
        f"settling_hold: {config['metrics']['settling_hold']!r} -> "
        f"{changed['metrics']['settling_hold']!r}",)
    report = b.format_comparison(result)
    assert "CONFIG CHANGED" in report and "common_gains.initial_gains.f" in report


def test_stale_results_fail_and_block_update(setup, config):
    """Results simulated with another config than the one compared to are a violation."""
    root, metrics = setup
    changed = copy.deepcopy(config)
    changed["solver"]["newton_relative_tolerance"] /= 10
    result = compare(root, changed)                  # results still from `config`
    assert not result.passed and result.violations.empty
    assert "stale results" in b.format_comparison(result)
    with pytest.raises(b.BaselineError, match="another config"):
        b.update_baselines(changed, root / "metrics", root / "sim", root / "baselines")


def test_update_reports_old_vs_new_and_drops_retired_runs(setup, config):
    root, metrics = setup
    runs = b.run_keys(config)
    scenario, controller = runs[0].split("/")
    smaller = copy.deepcopy(config)
    kept = [c for c in config["scenarios"][scenario]["controllers"] if c != controller]
    smaller["scenarios"][scenario]["controllers"] = kept  # a new list: YAML merge keys share
    write_results(root, smaller, {runs[-1]: perturb(metrics[runs[-1]], "X", "rms", 1 + BIG)})
    previous, written = b.update_baselines(smaller, root / "metrics", root / "sim",
                                           root / "baselines")
    assert set(violations(previous)) == {(runs[0], "*", "*"), (runs[-1], "X", "rms")}
    assert root / "baselines" / f"{runs[0]}.csv" in written
    assert not (root / "baselines" / f"{runs[0]}.csv").exists()
    assert compare(root, smaller).passed


def test_cli_exit_codes(setup, config, capsys):
    root, metrics = setup
    config_path = root / "config.yaml"
    config_path.write_text(yaml.safe_dump(config))
    args = ["baselines", "compare", "--config", str(config_path), "--metrics",
            str(root / "metrics"), "--sim", str(root / "sim"), "--baselines",
            str(root / "baselines"), "--report", str(root / "report.md")]
    assert main(args) == 0
    assert "PASS" in (root / "report.md").read_text()
    run = b.run_keys(config)[0]
    write_results(root, config, {run: perturb(metrics[run], "eps1", "max_abs", 1 + BIG)})
    with pytest.raises(SystemExit) as exit_info:
        main(args)
    assert exit_info.value.code == 1
    assert f"| {run} | eps1 | max_abs |" in capsys.readouterr().out
    assert main([*args[:-2], "--baselines", str(root / "nowhere")]) == 2


@pytest.mark.exudyn
def test_gain_change_in_a_short_run_fails_the_comparison(tmp_path, config):
    """The real plant: DASCS beta +10 % moves only DASCS and names the changed key."""
    short = copy.deepcopy(config)
    scenario = next(iter(short["scenarios"].values()))
    scenario.update(duration=1.0, payload={**scenario["payload"], "time": 0.5})
    short["scenarios"] = {"short": scenario}
    for section in ("tuning", "studies"):  # they vary `paper`, which this config replaces
        short.pop(section, None)
    dascs = next(c for c in scenario["controllers"]
                 if short["controllers"][c]["type"].startswith("dascs"))
    assert short["controllers"][dascs]["beta"] > 0, "the test perturbs a non-zero beta"

    def simulate(cfg, controllers):
        for controller in controllers:
            series, meta = run_closed_loop(run_config(cfg, "short", controller))
            write_run(series, meta, tmp_path / "sim" / "short" / f"{controller}.csv.gz",
                      tmp_path / "sim" / "short" / f"{controller}.json")
            (tmp_path / "metrics" / "short").mkdir(parents=True, exist_ok=True)
            write_metrics(compute_metrics(series, 0.5, **cfg["metrics"]),
                          tmp_path / "metrics" / "short" / f"{controller}.csv")

    simulate(short, scenario["controllers"])
    baselines = tmp_path / "baselines"
    baselines.mkdir()
    (baselines / b.TOLERANCES).write_text((STORED / b.TOLERANCES).read_text())
    b.update_baselines(short, tmp_path / "metrics", tmp_path / "sim", baselines)

    tuned = copy.deepcopy(short)
    tuned["controllers"][dascs]["beta"] *= 1.1
    simulate(tuned, [dascs])
    result = b.compare_baselines(tuned, tmp_path / "metrics", tmp_path / "sim", baselines)
    assert not result.passed
    assert set(result.violations["run"]) == {f"short/{dascs}"}
    assert len(result.violations) > len(QUANTITIES)  # a gain moves many numbers at once
    changes = {p.run: p.config_changes for p in result.provenance}
    assert changes.pop(f"short/{dascs}") == (
        f"controller_config.beta: {short['controllers'][dascs]['beta']!r} -> "
        f"{tuned['controllers'][dascs]['beta']!r}",)
    assert all(c == () for c in changes.values())
