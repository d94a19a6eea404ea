"""The calibration's residual against the paper's Table 2, its samples and its variants."""
import math

import numpy as np
import pandas as pd
import pytest

from dascs_repro.search.calibration import _coarse_points, residual
from dascs_repro.search.calibration_space import CHOICES, PARAMETERS, variant_values
from dascs_repro.config.validation import variant_errors
from dascs_repro.config.overrides import variant_scenario
from dascs_repro.analysis.metrics import QUANTITIES
from dascs_repro.outputs.table2 import read_paper_table2
from conftest import PAPER_DIR


@pytest.fixture(scope="module")
def paper_table():
    return read_paper_table2(PAPER_DIR / "table2.csv")


def _metrics_times(paper_table, factor):
    """Metrics tables whose Table 2 values are the paper's times ``factor``."""
    table = paper_table.set_index("quantity")
    return {c: pd.DataFrame({"quantity": list(QUANTITIES),
                             "max_abs": table.loc[list(QUANTITIES), f"{c}_max"].astype(float) * factor,
                             "mean_abs": table.loc[list(QUANTITIES), f"{c}_mean"].astype(float) * factor})
            for c in ("SMRAC", "DASCS")}


def test_residual_is_the_rms_log_ratio_over_the_sixty_values(paper_table):
    r, ratio = residual(_metrics_times(paper_table, 1.0), paper_table)
    assert r == pytest.approx(0.0, abs=1e-12) and ratio.shape == (15, 4)
    r, _ = residual(_metrics_times(paper_table, math.e), paper_table)
    assert r == pytest.approx(1.0)
    metrics = _metrics_times(paper_table, 1.0)  # one value of 60 off by e^2: sqrt(4/60)
    metrics["DASCS"].loc[metrics["DASCS"]["quantity"] == "eps3", "mean_abs"] *= math.e**2
    assert residual(metrics, paper_table)[0] == pytest.approx(math.sqrt(4 / 60))


def test_a_missing_value_gives_the_failed_residual(paper_table):
    metrics = _metrics_times(paper_table, 1.0)
    metrics["SMRAC"].loc[metrics["SMRAC"]["quantity"] == "X", "max_abs"] = np.nan
    assert residual(metrics, paper_table)[0] == 10.0


def test_coarse_samples_are_seeded_inside_their_ranges():
    points = _coarse_points(50, 7)
    assert points == _coarse_points(50, 7) and points != _coarse_points(50, 8)
    for p in PARAMETERS:
        values = [pt[p.name] for pt in points]
        assert p.low <= min(values) and max(values) <= p.high
    for key, choices in CHOICES.items():
        assert {pt[key] for pt in points} <= set(choices)


def test_every_sample_is_a_valid_variant_of_the_paper_scenario(config):
    """What the search runs is a scenario the config validation accepts, with both
    controllers sharing the common values and DASCS keeping alpha, beta > 0."""
    for point in _coarse_points(8, 3):
        values = variant_values(config, point)
        assert variant_errors(config, "paper", values, "calibration") == []
        assert values["controllers.DASCS.type"] == "dascs"
        assert not any(k.startswith("controllers.SMRAC") for k in values)


def test_the_goal_counts_means_within_1p5_and_maxima_within_2(paper_table):
    from dascs_repro.outputs.table2 import within_goal
    ratios = pd.DataFrame({"SMRAC_max": [1.9, 2.1, 0.55], "SMRAC_mean": [1.4, 1.6, 0.7]})
    assert within_goal(ratios).to_numpy().tolist() == [[True, True], [False, False],
                                                       [True, True]]


def test_the_calibrated_scenario_is_the_paper_experiment_with_the_record_values(config):
    """What `dascs-repro calibrate` prints for config.yaml: valid, compared with the paper,
    the paper's two controllers, and every value of the record in its runs, exactly."""
    from dascs_repro.search.calibration_space import calibrated_scenario
    from dascs_repro.config.validation import validate_config
    from dascs_repro.config.resolve import run_config

    point = _coarse_points(1, 5)[0]
    scenario = calibrated_scenario(config, {"scenario_values": variant_values(config, point)})
    assert scenario["compare_with_paper"] and scenario["controllers"] == ["SMRAC", "DASCS"]
    full = {**config, "scenarios": {**config["scenarios"], "paper_calibrated": scenario}}
    validate_config(full)
    dascs = run_config(full, "paper_calibrated", "DASCS")
    assert dascs["controller_config"]["beta"] == point["beta"]
    assert dascs["plant"]["actuator_time_constant"] == point["lag"]
    assert dascs["initial_condition"] == point["initial_condition"]
    smrac = run_config(full, "paper_calibrated", "SMRAC")
    assert smrac["common_gains"] == dascs["common_gains"]
    assert smrac["common_gains"]["initial_gains"]["k1"] == point["k1_initial"]


#: Each calibrated scenario of config/config.yaml -> its committed record under docs/.
RECORDS = {"paper_calibrated": "calibration_record.json",
           "paper_drives_calibrated": "calibration_drives_record.json"}


def test_every_calibrated_scenario_of_the_config_has_its_committed_record(config):
    """The config's scenarios named as a calibration's result (any of its searches:
    ideal legs, drives, the null model, a held-out fit) are those of :data:`RECORDS`, and
    every record committed under docs/ is one of them: a calibrated scenario added
    without its record (or a record without its scenario) fails here."""
    from conftest import ROOT
    from dascs_repro.search.calibration_space import RESULT, RESULT_DRIVES, RESULT_NULL, SPLITS

    results = {RESULT, RESULT_DRIVES, RESULT_NULL}
    results |= {f"{r}_fit_on_{name}" for r in set(results) for name in SPLITS}
    assert {s for s in config["scenarios"] if s in results} == set(RECORDS)
    committed = {p.name for p in (ROOT / "docs").glob("calibration*record*.json")}
    assert committed == set(RECORDS.values())


@pytest.mark.parametrize("scenario, record", RECORDS.items())
def test_the_config_runs_the_point_of_the_committed_calibration_record(config, scenario,
                                                                       record):
    """config/config.yaml's paper_calibrated (paper_drives_calibrated) is
    docs/calibration_record.json's (calibration_drives_record.json's) point, exactly: a
    new record without the config copied (or the reverse) fails here."""
    import json

    from conftest import ROOT
    from dascs_repro.search.calibration_space import calibrated_scenario

    record = json.loads((ROOT / "docs" / record).read_text())
    assert record.get("result", scenario) == scenario    # older records: no key
    assert config["scenarios"][scenario] == calibrated_scenario(config, record)


def _keys(config, points):
    from dascs_repro.search.calibration import _jobs, _run
    from dascs_repro.search.harness import Checkpoint

    return [Checkpoint.key(_run, job) for job in _jobs(config, points)]


def _points():
    """Coarse points of the three searches: the ideal legs, the drives, the null model."""
    from dascs_repro.search.calibration_space import DRIVE_KEY, NULL_DRIVE, space

    drives = _coarse_points(2, 3, space(True))
    return _coarse_points(2, 3) + drives + [{**p, DRIVE_KEY: NULL_DRIVE}
                                            for p in _coarse_points(2, 3)]


def _edited(config, path, value):
    import copy

    cfg = copy.deepcopy(config)
    *parents, last = path.split(".")
    block = cfg
    for key in parents:
        block = block[key]
    block[last] = value(block[last]) if callable(value) else value
    return cfg


@pytest.mark.parametrize("path, value", [
    ("animation", {}), ("monte_carlo", {}), ("studies", {}), ("margins", {}),
    ("comparison", {}), ("tuning.rate_margin", lambda v: 2 * v),
    ("tuning.robustness", {}), ("scenarios.paper_calibrated.duration", 99.0)])
def test_an_edit_the_runs_do_not_read_keeps_every_checkpoint_key(config, path, value):
    """An evaluation's job holds only what its runs read: an edit elsewhere in the config
    (a new animation, another scenario) replays every checkpointed evaluation."""
    points = _points()
    assert _keys(_edited(config, path, value), points) == _keys(config, points)


@pytest.mark.parametrize("path, value", [
    ("plant.platform.mass", lambda v: 1.01 * v),
    ("controllers.common.initial_gains.k0", lambda v: 1.01 * v),
    ("controllers.DASCS.alpha", lambda v: 1.01 * v),
    ("solver", {}),
    ("metrics.effort_cutoff_hz", lambda v: 2 * v),
    ("tuning.growth_check", {}),
    ("scenarios.paper.duration", lambda v: v + 1.0)])
def test_an_edit_the_runs_read_changes_every_affected_key(config, path, value):
    """An edit to what an evaluation's runs read (a plant mass, a gain, the solver, the
    metrics, the growth check, the calibrated scenario) changes its key: the evaluation
    runs again rather than replaying a result of another model."""
    points = _points()
    before, after = _keys(config, points), _keys(_edited(config, path, value), points)
    assert all(a != b for a, b in zip(after, before))


def test_an_evaluation_job_holds_what_its_runs_read(config):
    from dascs_repro.search.calibration import _jobs

    part, _, _ = _jobs(config, _points()[:1])[0]
    assert set(part) == {"plant", "solver", "controllers", "metrics", "tuning", "scenarios"}
    assert list(part["scenarios"]) == ["paper"] and list(part["tuning"]) == ["growth_check"]


def test_the_margin_check_changes_one_value_at_a_time(config):
    """Two long runs, then each perturbed value alone, for the controllers it acts on;
    the config it was given is left as it was."""
    from dascs_repro.search.calibration_margin import LONG_FACTOR, PERTURBATIONS, PERTURBED, margin_cases

    before = repr(config["scenarios"]["paper_calibrated"])
    cases = margin_cases(config)
    assert len(cases) == 2 + len(PERTURBATIONS) * sum(map(len, PERTURBED.values()))
    base = config["scenarios"]["paper_calibrated"]
    for case in cases:
        changed = case["config"]["scenarios"]["paper_calibrated"]
        if case["change"].startswith("duration"):
            assert changed["duration"] == LONG_FACTOR * base["duration"]
            assert changed["overrides"] == base["overrides"]
            continue
        key, factor = case["change"].split(" x ")
        assert changed["duration"] == base["duration"]
        differing = {k for k in base["overrides"] if changed["overrides"][k] != base["overrides"][k]}
        assert differing == {key}
        assert changed["overrides"][key] == base["overrides"][key] * float(factor)
        assert case["controller"] in PERTURBED[key]
    assert repr(config["scenarios"]["paper_calibrated"]) == before


@pytest.mark.exudyn
def test_an_evaluation_measures_the_scenario_within_a_longer_run(config):
    """The metrics of an evaluation (and where its maxima fall) are those of the
    scenario's own run, bit for bit, although it runs STABILITY_FACTOR times longer to
    catch a later divergence, and its job holds only the part of the config it reads."""
    import copy

    from dascs_repro.outputs.table2 import STATISTICS
    from dascs_repro.search.calibration import _run, run_sections
    from dascs_repro.search.calibration_space import STABILITY_FACTOR
    from dascs_repro.analysis.measure import run_metrics
    from dascs_repro.config.resolve import run_config
    from dascs_repro.run.closed_loop import run_closed_loop

    short = copy.deepcopy(config)
    short["scenarios"]["paper"].update(duration=1.0, payload=dict(
        short["scenarios"]["paper"]["payload"], time=0.5), compare_with_paper=False)
    assert STABILITY_FACTOR > 1
    values = {"controllers.DASCS.beta": 2.0}
    ours = pd.DataFrame(_run((run_sections(short), values, "DASCS")))
    scenario = variant_scenario(short["scenarios"]["paper"], values, "test")
    direct = run_closed_loop(run_config({**short, "scenarios": {"x": scenario}}, "x", "DASCS"))
    expected = run_metrics(*direct, short["metrics"])[["quantity", *STATISTICS.values(),
                                                       "t_max_phase"]]
    assert ours.equals(expected)


def test_a_drive_point_sets_the_friction_and_the_reflected_mass_of_every_leg(config):
    """`calibrate --drives` (issue 25): a point with the drive's parameters is a valid
    variant whose plant has that friction and a rotor inertia reflecting that mass on the
    paper_drives lead; a point without them keeps today's keys (its checkpoint stays
    valid) and ideal legs."""
    import math

    from dascs_repro.config.resolve import run_config
    from dascs_repro.search.calibration_space import (DRIVE_FIXED, DRIVE_PARAMETERS,
                                                      calibrated_scenario, space)
    point = _coarse_points(1, 11, space(True))[0]
    assert {p.name for p in DRIVE_PARAMETERS} <= set(point)
    values = variant_values(config, point)
    assert variant_errors(config, "paper", values, "calibration") == []
    scenario = calibrated_scenario(config, {"scenario_values": values})
    full = {**config, "scenarios": {**config["scenarios"], "paper_drives_calibrated": scenario}}
    plant = run_config(full, "paper_drives_calibrated", "SMRAC")["plant"]
    assert plant["friction"] == {"coulomb": point["coulomb"], "viscous": point["viscous"],
                                 "velocity_scale": DRIVE_FIXED["velocity_scale"]}
    lead = plant["actuator"]["screw_lead"]
    assert lead == DRIVE_FIXED["screw_lead"]
    reflected = plant["actuator"]["rotor_inertia"] * (2 * math.pi / lead) ** 2
    assert reflected == pytest.approx(point["reflected_mass"], rel=1e-12)
    ideal = variant_values(config, _coarse_points(1, 11)[0])
    assert not any(k.startswith(("plant.friction", "plant.actuator.")) for k in ideal)
