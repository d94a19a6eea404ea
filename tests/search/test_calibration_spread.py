"""Do the calibration's fits agree (issue 38 items 3 and 4): the seeds' spread and the
null model's share, on copies of the committed records."""
import json

import pytest

from dascs_repro.search.calibration_spread import null_share, seed_spread
from conftest import ROOT

PLAIN = json.loads((ROOT / "docs" / "calibration_record.json").read_text())
DRIVES = json.loads((ROOT / "docs" / "calibration_drives_record.json").read_text())


def _slim(record, **changes):
    """The record's summary (no history), with ``changes``; ``best`` updated, not replaced."""
    out = {k: v for k, v in record.items() if k != "history"}
    return {**out, **changes, "best": {**record["best"], **changes.get("best", {})}}


def test_the_seeds_spread_per_parameter():
    """A second seed with k0(0) doubled and beta off its bound: k0(0) spreads x2, the
    others x1; beta is on its bound in one fit of two, the viscous friction in both."""
    other = _slim(DRIVES, seed=7, best_residual=0.9, within_goal=30,
                  best={"k0_initial": 2 * DRIVES["best"]["k0_initial"], "beta": 50.0})
    spread = seed_spread([_slim(DRIVES), other])
    assert [f["seed"] for f in spread["fits"]] == [DRIVES["seed"], 7]
    assert spread["residual_range"] == [DRIVES["best_residual"], 0.9]
    assert spread["parameters"]["k0_initial"]["ratio"] == pytest.approx(2.0)
    assert spread["parameters"]["alpha"]["ratio"] == 1.0
    assert spread["parameters"]["beta"]["on_bound"] == 1
    assert spread["parameters"]["viscous"]["on_bound"] == 2
    assert spread["choices"]["sample_period"] == [0.002, 0.002]


@pytest.mark.parametrize("records, match", [
    ([_slim(DRIVES)], "at least 2"),
    ([_slim(DRIVES), _slim(PLAIN, seed=7)], "different searches"),
    ([_slim(DRIVES), _slim(DRIVES)], "repeat"),
    ([_slim(DRIVES), _slim(DRIVES, seed=7, budget={"coarse": 128, "local": 320,
                                                   "scan_per_direction": 4})],
     "different budgets")])
def test_a_spread_of_other_fits_is_refused(records, match):
    with pytest.raises(ValueError, match=match):
        seed_spread(records)


def _null_triple(null_residual=None, **plain_changes):
    """A fit without drives, a null model and a drive fit of one seed, budget and config
    (the committed drive record's), the null model's R ``null_residual``."""
    plain = _slim(DRIVES, result="paper_calibrated", best_residual=1.0, within_goal=20,
                  **plain_changes)
    null = _slim(DRIVES, result="paper_drives_null_calibrated", best_residual=null_residual)
    return plain, null, _slim(DRIVES)


def test_the_null_model_s_share_of_the_drive_fit_s_gain():
    gain = 1.0 - DRIVES["best_residual"]
    share = null_share(*_null_triple(null_residual=1.0 - 0.25 * gain))
    assert share["catalog_share"] == pytest.approx(0.25)
    assert share["fits"]["drives"]["within_goal"] == DRIVES["within_goal"]
    plain, _, drives = _null_triple()
    with pytest.raises(ValueError, match="'paper_drives_null_calibrated' is expected"):
        null_share(plain, plain, drives)


@pytest.mark.parametrize("changes, match", [
    ({"seed": 7}, "different seeds"),
    ({"budget": {"coarse": 128, "local": 320, "scan_per_direction": 4}}, "different budgets"),
    ({"scenario_values": PLAIN["scenario_values"]}, "different controller configs")])
def test_the_null_model_compares_only_with_fits_of_its_seed_budget_and_config(changes, match):
    """The committed fit without drives ran before the retune of issue 23 (its integral
    rates b and c a third of today's): beside today's null model and drive fit it is
    refused, as a fit of another seed or budget is."""
    with pytest.raises(ValueError, match=match):
        null_share(*_null_triple(null_residual=0.9, **changes))


def test_seeds_under_different_controller_configs_do_not_spread():
    other = _slim(DRIVES, seed=7, scenario_values={**DRIVES["scenario_values"],
                                                   "controllers.common.integral_rates.b": 8.1e6})
    with pytest.raises(ValueError, match="different controller configs"):
        seed_spread([_slim(DRIVES), other])


def test_the_command_line_writes_the_spread(tmp_path, capsys):
    from dascs_repro.cli import main

    paths = []
    for seed in (1, 2):
        paths.append(tmp_path / f"s{seed}.json")
        paths[-1].write_text(json.dumps(_slim(DRIVES, seed=seed)))
    out = tmp_path / "spread.json"
    assert main(["calibration-spread", "--records", *map(str, paths), "--out", str(out)]) == 0
    assert json.loads(out.read_text())["seeds"]["parameters"]["beta"]["on_bound"] == 2
    assert "beta: x1 across the seeds, 2 on a bound" in capsys.readouterr().out
    assert main(["calibration-spread", "--out", str(out)]) == 2
    assert "give --records" in capsys.readouterr().err
    assert main(["calibration-spread", "--null", str(paths[0]), "--plain",
                 str(tmp_path / "none.json"), "--out", str(out)]) == 2
    assert "no such record: " in capsys.readouterr().err
