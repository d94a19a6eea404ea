"""Claims of Sections 4.2 and 5 on synthetic metrics (dascs_repro.audit.claims.evaluation).

Each claim meets runs where it holds and runs where it does not; the thresholds that
issue #18 revised (Table 2's own ratios, the path deviation, convergence toward zero)
each meet the case that the old test got wrong.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from audit_helpers import metrics_table, run_configs
from dascs_repro.audit.claims.evaluation import evaluate_claims
from dascs_repro.audit.claims.conditions import run_conditions, settling_rules
from dascs_repro.audit.records import VERDICTS
from dascs_repro.analysis.metrics import compute_metrics
from synthetic_series import make_series, uniform_time

HOLDS, FAILS, UNTESTED = VERDICTS


@pytest.fixture(scope="module")
def rules(config):
    return settling_rules(config["metrics"])


@pytest.fixture(scope="module")
def conditions(paper, config):
    return run_conditions(paper, run_configs(config))


def evaluate(paper, conditions, rules, dascs, smrac, scenario="paper"):
    runs = {scenario: {"DASCS": dascs, "SMRAC": smrac}}
    return evaluate_claims(paper, runs, {scenario: conditions}, rules)


def verdicts(claims, rule=None) -> dict[str, str]:
    """Claim id -> verdict (under ``rule`` for settling claims, else the only one)."""
    out = {}
    for claim in claims:
        found = [v.verdict for v in claim.verdicts if v.settling_rule in (None, rule)]
        out[claim.id] = found[0] if len(found) == 1 else tuple(v.verdict for v in claim.verdicts)
    return out


def better_dascs():
    """DASCS 3.7x better on q_e (Table 2's range 3.50-3.98), 41x on eps (>= 33.9),
    settled under both rules 0.4 s after the payload, eps inside the absolute band at
    the end and still shrinking (tail ratio 0.3); SMRAC settles under neither rule and
    its eps stay flat, outside the band."""
    return (metrics_table(1.0, True, 0.4, eps_level=0.09, tail_envelope=0.01, tail_ratio=0.3),
            metrics_table(3.7, False, tail_ratio=1.0))


def test_dascs_better_every_claim_holds(paper, conditions, rules):
    claims, findings = evaluate(paper, conditions, rules, *better_dascs())
    assert {v.verdict for c in claims for v in c.verdicts} == {HOLDS}
    assert not findings
    settling = [c for c in claims if c.id == "dascs-legs-settle"][0]
    assert [v.settling_rule for v in settling.verdicts] == list(rules) == ["relative", "absolute"]


def test_dascs_worse_claims_do_not_reproduce(paper, conditions, rules):
    claims, findings = evaluate(paper, conditions, rules, metrics_table(3.5, False),
                                metrics_table(1.0, True, 0.2, tail_envelope=0.001))
    v = verdicts(claims, "relative")
    for claim_id in ("max-errors-lower", "mean-errors-lower", "ate-ratio", "ase-much-smaller",
                     "dascs-legs-settle", "smrac-legs-fail-to-settle", "smrac-sync-fails",
                     "dascs-sync-small", "dascs-sync-converges",
                     "dascs-settles-in-5s", "xyz-after-payload-lower",
                     "better-with-and-without-payload"):
        assert v[claim_id] == FAILS, claim_id
    # Our verdicts are never findings about the paper.
    assert not findings
    failing = [c for c in claims if c.id == "max-errors-lower"][0].verdicts[0]
    assert "failing (15 of 15 rows)" in failing.detail


def test_settling_claims_use_the_stated_bounds(paper, conditions, rules):
    # Settled 2 s after the payload: within "takes 5 s", not by "t >= 3.5 s" (0.5 s).
    claims, _ = evaluate(paper, conditions, rules, metrics_table(1.0, True, 2.0),
                         metrics_table(3.5, False))
    v = verdicts(claims, "relative")
    assert v["dascs-settles-in-5s"] == HOLDS
    assert v["dascs-settles-by-3p5s"] == FAILS


def test_the_two_settling_rules_are_reported_where_they_differ(paper, conditions, rules):
    """Back to its pre-payload level (relative rule) but not inside the absolute band."""
    dascs = metrics_table(1.0, True, 0.4, settled_abs=False)
    claims, _ = evaluate(paper, conditions, rules, dascs, metrics_table(3.5, False))
    settle = [c for c in claims if c.id == "dascs-legs-settle"][0]
    assert [(v.settling_rule, v.verdict) for v in settle.verdicts] == [
        ("relative", HOLDS), ("absolute", FAILS)]
    assert settle.rules_disagree == ["paper"]
    assert [c for c in claims if c.id == "max-errors-lower"][0].rules_disagree == []


def test_verdicts_carry_their_conditions(paper, conditions, rules, config):
    claims, _ = evaluate(paper, conditions, rules, *better_dascs())
    settle = [c for c in claims if c.id == "dascs-legs-settle"][0].verdicts[1]
    assert settle.conditions["scenario"] == "paper"
    assert settle.conditions["settling_rule"]["name"] == "absolute"
    assert f"{config['metrics']['absolute_settling_band']} mm" in \
        settle.conditions["settling_rule"]["description"]
    assert list(settle.conditions["controllers"]) == ["DASCS"]
    dascs = settle.conditions["controllers"]["DASCS"]
    assert dascs["controller_config"]["beta"] == config["controllers"]["DASCS"]["beta"]
    assert dascs["common_gains"]["integral_rates"] == \
        config["controllers"]["common"]["integral_rates"]
    compare = [c for c in claims if c.id == "max-errors-lower"][0].verdicts[0]
    assert compare.settling_rule is None and compare.conditions["settling_rule"] is None
    assert list(compare.conditions["controllers"]) == ["DASCS", "SMRAC"]
    # The scenario's settings travel with every verdict: ideal actuators and no noise here.
    assert compare.conditions["settings"]["actuator_time_constant"] is None
    assert compare.conditions["settings"]["sensor_noise"] is None
    assert compare.conditions["settings"]["sample_period"] == \
        config["scenarios"]["paper"]["sample_period"]


def test_calibrated_verdicts_carry_its_actuator_lag_and_noise(paper, rules, config):
    """paper_calibrated runs a 1.17 ms actuator lag and sensor noise: each of its
    verdicts says so (issue #27: they were missing from the conditions)."""
    conditions = run_conditions(paper, run_configs(config, "paper_calibrated"))
    lag = config["scenarios"]["paper_calibrated"]["overrides"]["plant.actuator_time_constant"]
    assert conditions["actuator_time_constant"] == pytest.approx(lag)
    claims, _ = evaluate(paper, conditions, rules, *better_dascs(), scenario="paper_calibrated")
    for claim in claims:
        for verdict in claim.verdicts:
            settings = verdict.conditions["settings"]
            assert settings["actuator_time_constant"] == pytest.approx(lag), claim.id
            assert settings["sensor_noise"]["position_std"] == pytest.approx(
                config["scenarios"]["paper_calibrated"]["sensor_noise"]["position_std"])


def test_every_scenario_gets_its_own_verdicts(paper, conditions, rules):
    runs = {"paper": dict(zip(("DASCS", "SMRAC"), better_dascs())),
            "other": {"DASCS": metrics_table(3.5, False), "SMRAC": metrics_table(1.0, False)}}
    claims, _ = evaluate_claims(paper, runs, {"paper": conditions, "other": conditions}, rules)
    first = [c for c in claims if c.id == "max-errors-lower"][0]
    assert [(v.scenario, v.verdict) for v in first.verdicts] == [("paper", HOLDS),
                                                                 ("other", FAILS)]


# --- thresholds revised by issue #18 ----------------------------------------------------

@pytest.mark.parametrize("smrac_level, verdict", [(3.7, HOLDS), (3.3, FAILS), (4.2, FAILS)])
def test_ate_ratio_bounds_come_from_table2(paper, conditions, rules, smrac_level, verdict):
    """Table 2's ratios span 0.318/0.0909 = 3.498 to 0.331/0.0832 = 3.978. A ratio of
    3.3 passed the old bounds (321 % widened by 10 %: 2.89) but is outside them."""
    claims, _ = evaluate(paper, conditions, rules, metrics_table(1.0, True, 0.4),
                         metrics_table(smrac_level, False))
    ate = [c for c in claims if c.id == "ate-ratio"][0]
    assert ate.verdicts[0].verdict == verdict
    assert "needs ratio 3.498–3.978" in ate.verdicts[0].detail
    assert ate.verdicts[0].criterion == "ratio 3.498–3.978"
    assert ate.paper_verdict == "consistent with Table 2"
    assert ate.paper_rows[2]["paper"]["ratio"] == pytest.approx(0.318 / 0.0909, rel=1e-12)


@pytest.mark.parametrize("eps_ratio, verdict", [(20.0, FAILS), (34.0, HOLDS)])
def test_much_smaller_is_measured_by_table2s_own_ratios(paper, conditions, rules, eps_ratio,
                                                        verdict):
    """The least-separated leg of Table 2 is leg 5, 0.3961/0.0117 = 33.85: a ratio of 20,
    'much smaller' under the old >= 10, is below what the paper calls much smaller."""
    claims, _ = evaluate(paper, conditions, rules, metrics_table(1.0, True, 0.4, eps_level=0.1),
                         metrics_table(3.7, False, eps_level=0.1 * eps_ratio))
    ase = [c for c in claims if c.id == "ase-much-smaller"][0]
    assert ase.verdicts[0].verdict == verdict
    assert ase.verdicts[0].criterion == f"ratio ≥ {0.3961 / 0.0117:.4g}"   # no upper bound
    assert f"needs {ase.verdicts[0].criterion}" in ase.verdicts[0].detail


def test_path_deviation_not_a_single_axis(paper, conditions, rules):
    """After the payload DASCS's Z is 4 % worse, but its 3-D deviation is far smaller:
    the claim speaks of the path, so it holds (the old per-axis test failed on Z)."""
    dascs, smrac = metrics_table(1.0, True, 0.4), metrics_table(3.7, False)
    smrac.loc[smrac["quantity"] == "Z", "rms_after"] = 0.96
    claims, _ = evaluate(paper, conditions, rules, dascs, smrac)
    path = [c for c in claims if c.id == "xyz-after-payload-lower"][0].verdicts[0]
    assert path.verdict == HOLDS
    row = path.rows[0]
    assert row["quantity"] == "|X, Y, Z|" and row["metric"] == "rms_after"
    assert row["ours"]["DASCS"] == pytest.approx(math.sqrt(3.0))
    assert row["ours"]["SMRAC"] == pytest.approx(math.sqrt(2 * 3.7**2 + 0.96**2))


# --- convergence toward zero (smrac-sync-fails, dascs-sync-converges) --------------------

DT, PAYLOAD, DURATION = 2.0 ** -9, 3.0, 10.0


def run_metrics(config, eps: np.ndarray, t: np.ndarray):
    """Metrics of a synthetic run whose every eps is ``eps`` (dimensionless)."""
    series = make_series(t, {f"eps{i}": eps for i in range(1, 7)})
    return compute_metrics(series, PAYLOAD, **config["metrics"])


def test_smrac_sync_fails_can_fail_planted_counterexample(paper, conditions, rules, config):
    """The old test asked whether SMRAC's eps returned within 1.2x its own pre-payload
    level. A steady periodic eps far from zero does (relative rule: settled), so the
    old test called it converged and the claim failed. The new test sees that it stays
    away from zero (flat envelope, outside the band): the claim holds. An eps that
    decays toward zero makes the same claim fail: the test can go either way."""
    t = uniform_time(DURATION, DT)
    bump = np.where(t >= PAYLOAD, 4e-4 * np.exp(-(t - PAYLOAD) / 0.1), 0.0)
    steady = 2e-4 * np.sin(2 * np.pi * t) + bump               # 0.2 in 1e-3, band ~0.08
    decaying = 2e-4 * np.exp(-t / 1.5) * np.sin(2 * np.pi * t) + bump
    dascs = run_metrics(config, 1e-6 * np.sin(2 * np.pi * t), t)
    for eps, verdict in ((steady, HOLDS), (decaying, FAILS)):
        smrac = run_metrics(config, eps, t)
        assert smrac.set_index("quantity").loc["eps1", "settled"]   # the old test: "settled"
        claims, _ = evaluate(paper, conditions, rules, dascs, smrac)
        assert verdicts(claims)["smrac-sync-fails"] == verdict
        assert verdicts(claims)["dascs-sync-small"] == HOLDS


def test_smallness_and_convergence_are_separate_claims(paper, conditions, rules, config):
    """dascs-sync-small asks whether eps ends near zero, dascs-sync-converges whether it
    is still shrinking. A flat eps inside the band (paper_calibrated's tail ratios
    0.75-0.98) is small but not seen to converge; a decaying eps outside the band
    converges but is not yet small. The old single test passed the first on smallness
    alone (issue #27)."""
    t = uniform_time(DURATION, DT)
    smrac = run_metrics(config, 2e-4 * np.sin(2 * np.pi * t), t)
    flat_inside = run_metrics(config, 1e-5 * np.sin(2 * np.pi * t), t)
    decaying_outside = run_metrics(config, 1e-1 * np.exp(-t / 2.0) * np.sin(2 * np.pi * t), t)
    both = run_metrics(config, 1e-5 * np.exp(-t / 1.0) * np.sin(2 * np.pi * t), t)
    for dascs, small, converges in ((flat_inside, HOLDS, FAILS),
                                    (decaying_outside, FAILS, HOLDS), (both, HOLDS, HOLDS)):
        v = verdicts(evaluate(paper, conditions, rules, dascs, smrac)[0])
        assert (v["dascs-sync-small"], v["dascs-sync-converges"]) == (small, converges)
    flat = [c for c in evaluate(paper, conditions, rules, flat_inside, smrac)[0]
            if c.id == "dascs-sync-converges"][0].verdicts[0]
    assert "needs tail ratio ≤ 0.5" in flat.detail
    assert {r["ours"]["converging"] for r in flat.rows} == {False}


@pytest.mark.parametrize("envelope, ratio, converging", [
    (0.01, 1.0, True),      # flat, but inside the absolute band: zero for the legs
    (0.5, 0.4, True),       # outside the band, more than halving across the tail
    (0.5, 0.6, False),      # outside, shrinking by less than half
    (0.5, math.nan, None),  # no trend: cannot be tested
])
def test_convergence_rule(paper, conditions, rules, envelope, ratio, converging):
    smrac = metrics_table(3.7, False, tail_envelope=envelope, tail_ratio=ratio)
    claims, _ = evaluate(paper, conditions, rules, *better_dascs()[:1], smrac)
    claim = [c for c in claims if c.id == "smrac-sync-fails"][0].verdicts[0]
    assert {r["ours"]["converging"] for r in claim.rows} == {converging}
    expected = {True: FAILS, False: HOLDS, None: UNTESTED}[converging]
    assert claim.verdict == expected
    # the claim is that SMRAC does not converge: what it needs is the test's negation
    assert claim.criterion == ("last envelope outside the absolute band and tail ratio > 0.5")


# --- missing numbers ---------------------------------------------------------------------

def test_missing_controller_cannot_be_tested(paper, conditions, rules):
    runs = {"paper": {"DASCS": metrics_table(1.0, True, 0.4)}}
    claims, _ = evaluate_claims(paper, runs, {"paper": conditions}, rules)
    v = verdicts(claims, "relative")
    assert v["max-errors-lower"] == UNTESTED and v["dascs-legs-settle"] == HOLDS
    first = [c for c in claims if c.id == "max-errors-lower"][0].verdicts[0]
    assert "no metrics for SMRAC" in first.detail
    assert first.conditions["controllers"]["SMRAC"]["common_gains"]   # config still known


def test_nan_rows_cannot_be_tested_but_a_failing_row_decides(paper, conditions, rules):
    dascs, smrac = better_dascs()
    dascs.loc[dascs["quantity"] == "X", "max_abs"] = math.nan
    assert verdicts(evaluate(paper, conditions, rules, dascs, smrac)[0])["max-errors-lower"] \
        == UNTESTED
    dascs.loc[dascs["quantity"] == "Y", "max_abs"] = 9.0
    assert verdicts(evaluate(paper, conditions, rules, dascs, smrac)[0])["max-errors-lower"] \
        == FAILS


def test_settled_flags_read_from_csv_strings(paper, conditions, rules):
    dascs, smrac = better_dascs()
    claims, _ = evaluate(paper, conditions, rules, dascs.astype({"settled": str}), smrac)
    assert verdicts(claims, "relative")["dascs-legs-settle"] == HOLDS


def test_paper_verdicts_on_table2(paper, conditions, rules):
    claims, findings = evaluate(paper, conditions, rules, *better_dascs())
    by_id = {c.id: c for c in claims}
    assert by_id["max-errors-lower"].paper_verdict == "consistent with Table 2"
    assert by_id["max-errors-lower"].paper_rows[0]["paper"] == {"DASCS": "0.9602", "SMRAC": "4.6"}
    assert by_id["dascs-legs-settle"].paper_verdict == "not in Table 2"
    assert not findings


def test_table2_contradicting_a_claim_is_a_finding_of_the_paper(paper, conditions, rules):
    table2 = paper.table2.copy()
    table2.loc["X", "DASCS_max"] = "9.9"
    altered = replace(paper, table2=table2)
    claims, findings = evaluate(altered, conditions, rules, *better_dascs())
    assert [f.id for f in findings] == ["CLAIM-max-errors-lower"]
    assert findings[0].kind == "derived_claim"
    assert [c for c in claims if c.id == "max-errors-lower"][0].paper_verdict == \
        "contradicted by Table 2"
