"""The adaptive controllers frozen at their gains (analysis.frozen_gains): against the
control layer's own DASCS and SMRAC on small errors, and the frozen PD's margin on one
mass against its closed form."""
import control as ct
import numpy as np
import pytest

from dascs_repro.analysis.frequency_report import adaptive_margins, frequency_report
from dascs_repro.analysis.frozen_gains import adaptive_controller, final_gains
from dascs_repro.analysis.loop_margins import (
    BISECTION_TOLERANCE,
    classical_margins,
    loop_at_a_time,
    sampled_loop,
    simultaneous_gain_margin,
)
from dascs_repro.control.adaptive_law import GAIN_NAMES, AdaptiveLaw
from dascs_repro.config.resolve import run_config
from dascs_repro.control.controllers import DASCS
from dascs_repro.model.geometry import geometry_from_config, leg_lengths
from dascs_repro.model.linearization import LegSpaceModel, circle_poses

TS, MASS = 1e-3, 3.30
#: Leg lengths of a pose, m (unequal, so that the synchronization's 1/q_d differ).
LEG_LENGTHS = np.array([0.62, 0.60, 0.64, 0.61, 0.63, 0.59])
#: Gains of the order the nominal run reaches (results/sim/paper/*.json).
GAINS = {"f": 100.0, "k0": 2.8e5, "k1": 400.0, "a": 2.0, "b": 130.0, "c": 117.0}
#: P2, P3 of the config (P = lyap(D(10, 1), diag(100, 1))) and its proportional rates.
P2, P3 = 0.5, 0.05
PROPORTIONAL = {"f": 1e4, "k0": 9e9, "k1": 3e5, "a": 1e4, "b": 2.7e4, "c": 1e3}


def _law(proportional):
    """The law at GAINS that never integrates (integral rates 0): its gains stay put,
    but for the proportional terms of eq. (25)."""
    return AdaptiveLaw(P2, P3, GAINS, dict.fromkeys(GAIN_NAMES, 0.0), proportional, TS)


@pytest.mark.parametrize("reading", ["consistent", "literal"])
@pytest.mark.parametrize("alpha, beta", [(0.0, 0.0), (5.0, 1.0), (0.0, 2.0), (3.0, 0.0)])
def test_the_frozen_controller_is_the_control_layers_on_small_errors(alpha, beta, reading):
    """The control layer's DASCS (SMRAC at alpha = beta = 0) with constant gains, fed
    errors of 1e-9 m about a still reference, minus its force at zero error, is the LTI
    controller's output. Errors start at zero (the trapezoid's first sample is 0 in
    both). Tolerance: the proportional terms' quadratic part, ~rate_p Omega r^2 against
    k0 r, 1e-5 of the force at this size."""
    rng = np.random.default_rng(1)
    n = 200
    qe = np.vstack([np.zeros(6), 1e-9 * rng.standard_normal((n - 1, 6))])
    qe_dot = 1e-7 * rng.standard_normal((n, 6))
    law = _law(PROPORTIONAL)
    controller = DASCS(law, alpha, beta, reading)
    zero_error = GAINS["f"] + GAINS["a"] * LEG_LENGTHS
    still = np.zeros(6)
    forces = np.array([controller.update(LEG_LENGTHS - e, -e_dot, LEG_LENGTHS, still,
                                         still).force for e, e_dot in zip(qe, qe_dot)])
    lti = adaptive_controller(GAINS, _law(PROPORTIONAL), LEG_LENGTHS, TS, alpha, beta, reading)
    response = ct.forced_response(lti, U=np.hstack([qe, qe_dot]).T).outputs.T
    scale = np.abs(forces - zero_error).max()
    np.testing.assert_allclose(forces - zero_error, response, rtol=0, atol=1e-5 * scale)


def test_smrac_has_no_state_and_dascs_one_per_integral():
    """SMRAC is a static PD; DASCS integrates d on the range of Gamma (rank 5: the ring's
    differences sum to zero) and e* on all six legs."""
    law = _law(PROPORTIONAL)
    assert adaptive_controller(GAINS, law, LEG_LENGTHS, TS).nstates == 0
    assert adaptive_controller(GAINS, law, LEG_LENGTHS, TS, 5.0, 1.0).nstates == 11


def test_the_frozen_pd_on_one_mass_has_the_closed_form_gain_margin():
    """SMRAC frozen without proportional terms is F = k0 q_e + k1 q_e' per leg. On a mass
    m held over each sample the loop z^2 - (2 - g(k0 T^2/2m + k1 T/m)) z + 1 - g k1 T/m
    + g k0 T^2/2m (Jury) loses stability at z = -1 when g = 2 m / (k1 T) (k0 T < 2 k1
    here), so with k1 per leg all legs at once may rise by min_i 2 m / (k1_i T), and each
    leg's classical margin is its own. Tolerance: the bisection's."""
    k1 = np.array([400.0, 420.0, 380.0, 450.0, 410.0, 430.0])
    gains = {**GAINS, "k1": k1}
    controller = adaptive_controller(gains, _law(dict.fromkeys(GAIN_NAMES, 0.0)),
                                     LEG_LENGTHS, TS)
    single = LegSpaceModel(np.zeros(6), 0.0, MASS * np.eye(6), np.zeros((6, 6)),
                           np.zeros((6, 6)))
    loop = sampled_loop(single, controller)
    closed_form = 2 * MASS / (k1 * TS)
    assert simultaneous_gain_margin(loop) == pytest.approx(closed_form.min(),
                                                           rel=BISECTION_TOLERANCE)
    for leg in (0, 3):
        margins = classical_margins(loop_at_a_time(loop, leg))
        assert margins["gain_margin"] == pytest.approx(closed_form[leg], rel=1e-9)


def test_the_final_gains_are_the_last_record():
    meta = {"gains": {"names": ["f", "k0"], "t": [0.0, 0.1],
                      "values": [[[1.0] * 6, [2.0] * 6], [[3.0] * 6, [4.0] * 6]]}}
    t, gains = final_gains(meta)
    assert t == 0.1
    np.testing.assert_array_equal(gains["k0"], [4.0] * 6)
    with pytest.raises(ValueError, match="records no gains"):
        final_gains({"gains": None})


def test_the_reports_frozen_smrac_on_one_mass_has_the_closed_form_margin(config):
    """adaptive_margins wires the config's law into the frozen loop: SMRAC frozen at a
    run's last gains on uncoupled 3.30 kg legs at the circle's first pose is kd-limited,
    its rate gain k1 plus the proportional terms of f and a, P3 (rate_p_f + rate_p_a
    q_d^2), with P3 = 0.05 (config: diag(omega^2, 1)) and q_d the pose's leg lengths.
    Tolerance: the bisection's."""
    rc = run_config(config, "paper", "SMRAC")
    pose = circle_poses(rc["trajectory"], 1)[0]
    single = LegSpaceModel(pose, 0.0, MASS * np.eye(6), np.zeros((6, 6)), np.zeros((6, 6)))
    k1 = np.array([400.0, 420.0, 380.0, 450.0, 410.0, 430.0])
    record = [[GAINS[name] * np.ones(6) if name != "k1" else k1 for name in GAIN_NAMES]]
    meta = {"gains": {"names": list(GAIN_NAMES), "t": [9.9], "values": record}}
    (row,) = adaptive_margins(config, [single], {"SMRAC": meta})["SMRAC"]["conditions"]
    rates = config["controllers"]["common"]["proportional_rates"]
    q = leg_lengths(geometry_from_config(rc["plant"]["geometry"]), pose)
    rate_gain = k1 + 0.05 * (rates["f"] + rates["a"] * q**2)
    assert row["simultaneous_gain_margin"] == pytest.approx(
        (2 * MASS / (rate_gain * TS)).min(), rel=BISECTION_TOLERANCE)


def test_the_report_refuses_runs_of_a_fixed_gain_controller(config):
    with pytest.raises(ValueError, match=r"runs of \['PID'\]: frozen-gain margins need"):
        frequency_report(config, runs={"PID": {}})
