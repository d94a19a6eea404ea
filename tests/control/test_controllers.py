"""Controllers on simple plants with known answers (paper eqs. 7-8, 13-15, 18-25).

make_controller passes every config value on, and PID reports what it computed.

Mutation testing found these unguarded: with the default config (no leakage, rate scale
1, consistent reading) dropping any of them changes nothing, so each test sets a value
whose loss shows."""

import copy

import numpy as np
import pytest

from dascs_repro.control.adaptive_law import GAIN_NAMES, AdaptiveLaw
from dascs_repro.control.controllers import DASCS, PID, SMRAC
from dascs_repro.control.registry import make_controller
from dascs_repro.control.reference_model import omega_weights
from dascs_repro.control.synchronization import (coupling_difference, synchronization_errors,
                                                 synchronization_errors_rate)


TS = 1e-3
#: Six independent 1-DOF plants m x'' + c x' + d(t) = T with different, unknown-to-the-
#: controller masses, dampings and a step disturbance d at t = 1 s.
MASS = np.array([2.0, 3.0, 4.0, 2.5, 3.5, 5.0])
DAMPING = np.array([5.0, 2.0, 8.0, 1.0, 4.0, 6.0])
STEP = np.array([30.0, -20.0, 40.0, 25.0, -35.0, 50.0])
GAINS = dict(initial_gains=dict(f=0.0, k0=2e4, k1=400.0, a=0.0, b=0.0, c=0.0),
             integral_rates=dict(f=2e5, k0=1e10, k1=1e8, a=0.0, b=0.0, c=0.0),
             proportional_rates=dict(f=0.0, k0=0.0, k1=0.0, a=0.0, b=0.0, c=0.0))


#: GAINS with proportional adaptation (eq. 25's eta_2 ... sigma_2) as well.
PROPORTIONAL_GAINS = GAINS | dict(proportional_rates=dict(f=1e3, k0=1e8, k1=1e6, a=10.0, b=1e5,
                                                          c=10.0))


def _law(gains=GAINS):
    P2, P3 = omega_weights(10.0, 1.0, [[100.0, 0.0], [0.0, 1.0]])
    return AdaptiveLaw(P2, P3, gains["initial_gains"], gains["integral_rates"],
                       gains["proportional_rates"], TS)


def _reference(t):
    w = 2 * np.pi * 0.5
    phase = np.arange(6) * 0.3
    return (0.55 + 0.02 * np.sin(w * t + phase), 0.02 * w * np.cos(w * t + phase),
            -0.02 * w**2 * np.sin(w * t + phase))


def _step_disturbance(t):
    return STEP * (t >= 1.0)


def _simulate(controller, duration=4.0, substeps=10, disturbance=_step_disturbance):
    """RK4 substeps of the plants under a zero-order-held force; returns t, qe, q_e', and
    the controller's output at every sample."""
    n = int(round(duration / TS))
    qd0, qd_dot0, _ = _reference(0.0)
    x, v = qd0.copy(), qd_dot0.copy()  # X(0) = X_m(0) = 0
    t_log, qe_log, qe_dot_log, outs = np.arange(n) * TS, np.empty((n, 6)), np.empty((n, 6)), []
    for k in range(n):
        t = k * TS
        qd, qd_dot, qd_ddot = _reference(t)
        out = controller.update(x, v, qd, qd_dot, qd_ddot)
        qe_log[k], qe_dot_log[k] = qd - x, qd_dot - v
        outs.append(out)
        h = TS / substeps
        for j in range(substeps):
            tj = t + j * h
            acc = lambda tt, vv: (out.force - DAMPING * vv - disturbance(tt)) / MASS  # noqa: E731
            k1x, k1v = v, acc(tj, v)
            k2x, k2v = v + h / 2 * k1v, acc(tj + h / 2, v + h / 2 * k1v)
            k3x, k3v = v + h / 2 * k2v, acc(tj + h / 2, v + h / 2 * k2v)
            k4x, k4v = v + h * k3v, acc(tj + h, v + h * k3v)
            x = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
            v = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return t_log, qe_log, qe_dot_log, outs


@pytest.mark.parametrize("make", [lambda: SMRAC(_law()), lambda: DASCS(_law(), 5.0, 1.0)],
                         ids=["SMRAC", "DASCS"])
def test_adaptation_rejects_unknown_plant_and_step(make):
    t, qe, _, outs = _simulate(make())
    r = np.array([out.r for out in outs])
    # X_m(0) = X(0) = 0, so the reference model's response is X_m = 0 and E = -X (eq. 21).
    after_step = (t >= 1.0) & (t < 1.5)
    final = t >= 3.5
    peak = np.max(np.abs(qe[after_step]))
    assert peak > 1e-4  # the step disturbance does move the plants (>0.1 mm) ...
    assert np.max(np.abs(qe[final])) < 0.05 * peak  # ... and adaptation removes 95 % of it
    assert np.max(np.abs(r[final])) < 0.05 * np.max(np.abs(r[after_step]))  # |E| -> 0


def test_dascs_at_zero_alpha_beta_is_smrac_exactly():
    _assert_same_steps(SMRAC(_law()), DASCS(_law(), 0.0, 0.0), 200, seed=3)


def _random_inputs(rng, n):
    """n samples of (q, q', q_d, q_d', q_d'') near a 0.55 m leg."""
    return [(0.55 + 1e-3 * rng.standard_normal(6), 1e-2 * rng.standard_normal(6),
             0.55 + 1e-3 * rng.standard_normal(6), 1e-2 * rng.standard_normal(6),
             rng.standard_normal(6)) for _ in range(n)]


def _assert_same_steps(first, second, n, seed):
    """Both controllers give bit-identical forces and gains on n random samples."""
    for args in _random_inputs(np.random.default_rng(seed), n):
        a, b = first.update(*args), second.update(*args)
        np.testing.assert_array_equal(a.force, b.force)
        np.testing.assert_array_equal(a.gains, b.gains)


def _plain_steps(inputs, gains, alpha=None, beta=None, reading="consistent"):
    """Eqs. (7), (8), (13)-(15), (25) transcribed as written, one integral per term; SMRAC
    when alpha is None. Yields force, r, gains."""
    P2, P3 = omega_weights(10.0, 1.0, [[100.0, 0.0], [0.0, 1.0]])
    g0, rate_i, rate_p = (np.array([gains[key][k] for k in GAIN_NAMES])[:, None]
                          for key in ("initial_gains", "integral_rates", "proportional_rates"))
    memory = {}

    def integral(name, sample):  # trapezoid rule from zero
        value, last = memory.get(name, (np.zeros_like(sample), None))
        if last is not None:
            value = value + 0.5 * TS * (sample + last)
        memory[name] = value, sample
        return value

    for q, q_dot, qd, qd_dot, qd_ddot in inputs:
        qe, qe_dot = qd - q, qd_dot - q_dot
        r, r_dot, u, u_dot, u_ddot = qe, qe_dot, qd, qd_dot, qd_ddot
        if alpha is not None:
            eps = synchronization_errors(qe, qd)
            eps_dot = synchronization_errors_rate(qe, qe_dot, qd, qd_dot)
            diff = coupling_difference(eps)
            e_star = qe + beta * integral("d", diff)
            e_star_dot = qe_dot + beta * diff
            command = coupling_difference(eps, reading)
            offset = beta * integral("command", command) + alpha * integral("e*", e_star)
            rate = beta * command + alpha * e_star
            u, u_dot = qd + offset, qd_dot + rate
            u_ddot = qd_ddot + beta * coupling_difference(eps_dot, reading) + alpha * e_star_dot
            r, r_dot = qe + offset, qe_dot + rate
        s = np.array([np.ones(6), r, r_dot, u, u_dot, u_ddot])
        weighted = (P2 * r + P3 * r_dot) * s
        gain = g0 + rate_i * integral("law", weighted) + rate_p * weighted
        yield (gain * s).sum(axis=0), r, gain


@pytest.mark.parametrize("gains", [GAINS, PROPORTIONAL_GAINS], ids=["integral", "proportional"])
@pytest.mark.parametrize("alpha, beta, reading", [
    (None, None, None), (0.0, 3.0, "consistent"), (0.0, 3.0, "literal"), (3.0, 2.0, "consistent"),
    (3.0, 2.0, "literal"), (0.0, 0.0, "consistent")],
    ids=["SMRAC", "alpha0", "alpha0-literal", "alpha3", "alpha3-literal", "alpha0-beta0"])
def test_controllers_equal_the_plain_equations_bit_for_bit(gains, alpha, beta, reading):
    """The controllers (one trapezoid shared by the consistent reading's e* and u) are the
    equations as written, to the last bit."""
    inputs = _random_inputs(np.random.default_rng(11), 300)
    controller = SMRAC(_law(gains)) if alpha is None else DASCS(_law(gains), alpha, beta, reading)
    for args, (force, r, gain) in zip(inputs, _plain_steps(inputs, gains, alpha, beta, reading)):
        out = controller.update(*args)
        np.testing.assert_array_equal(out.force, force)
        np.testing.assert_array_equal(out.r, r)
        np.testing.assert_array_equal(out.gains, gain)


def test_controller_step_returns_new_arrays():
    """Its arrays are not the controller's buffers: the next step leaves them alone."""
    ctrl = DASCS(_law(), 3.0, 2.0)
    args = [np.full(6, 0.55), np.zeros(6), np.full(6, 0.56), np.zeros(6), np.zeros(6)]
    first = ctrl.update(*args)
    kept = [first.force.copy(), first.r.copy(), first.gains.copy()]
    ctrl.update(np.full(6, 0.5), *args[1:])
    for value, before in zip((first.force, first.r, first.gains), kept):
        np.testing.assert_array_equal(value, before)


def test_unknown_coupling_reading_is_rejected_at_construction():
    with pytest.raises(ValueError, match="'printed' is not one of"):
        DASCS(_law(), 1.0, 1.0, "printed")


def test_cross_coupling_error_and_eq14_identity():
    """e* (eq. 8) and r = u - q = e* + alpha int e* (eq. 14) on a known trajectory."""
    alpha, beta = 3.0, 2.0
    ctrl = DASCS(_law(), alpha, beta)
    t = np.arange(2000) * TS
    qd = 0.5 + 0.01 * np.sin(np.outer(t, np.arange(1, 7)))
    q = qd - 1e-3 * np.sin(5 * np.outer(t, np.ones(6)) + np.arange(6))
    int_sync = np.zeros(6)
    int_estar = np.zeros(6)
    prev = None
    for k in range(t.size):
        out = ctrl.update(q[k], np.zeros(6), qd[k], np.zeros(6), np.zeros(6))
        qe = qd[k] - q[k]
        diff = coupling_difference(synchronization_errors(qe, qd[k]))
        if prev is not None:
            int_sync += 0.5 * TS * (diff + prev[0])
        e_star = qe + beta * int_sync
        if prev is not None:
            int_estar += 0.5 * TS * (e_star + prev[1])
        prev = (diff, e_star)
        np.testing.assert_allclose(out.r, e_star + alpha * int_estar, rtol=0, atol=1e-15)


def test_make_controller_types(config):
    common = config["controllers"]["common"]
    assert isinstance(make_controller({"type": "smrac"}, common, TS), SMRAC)
    assert isinstance(make_controller({"type": "dascs", "alpha": 1, "beta": 1}, common, TS), DASCS)
    assert isinstance(make_controller({"type": "dascs_ablation", "alpha": 0, "beta": 1}, common,
                                      TS), DASCS)
    assert isinstance(make_controller({"type": "pid", "kp": 1, "ki": 1, "kd": 1}, common, TS), PID)
    with pytest.raises(ValueError, match="'lqr' is not one of"):
        make_controller({"type": "lqr"}, common, TS)


def test_rate_scale_multiplies_both_adaptation_rates(config):
    """adaptation_rate_scale = s is the law with every rate of eq. (25) times s."""
    common = dict(config["controllers"]["common"], proportional_rates=PROPORTIONAL_GAINS[
        "proportional_rates"])
    scaled = make_controller({"type": "smrac"}, dict(common, adaptation_rate_scale=0.3), TS)
    by_hand = make_controller({"type": "smrac"}, dict(common, **{
        key: {g: 0.3 * v for g, v in common[key].items()}
        for key in ("integral_rates", "proportional_rates")}), TS)
    rng = np.random.default_rng(2)
    for _ in range(50):
        args = [0.55 + 1e-3 * rng.standard_normal(6), 1e-2 * rng.standard_normal(6),
                np.full(6, 0.55), np.zeros(6), np.zeros(6)]
        np.testing.assert_array_equal(scaled.update(*args).force, by_hand.update(*args).force)


def test_pid_is_its_three_terms_and_removes_a_step_disturbance():
    pid = PID(2e4, 2e5, 400.0, TS)
    qe = 1e-3 * np.arange(1, 7)
    first, second = pid.update(np.zeros(6), np.zeros(6), qe, 2 * qe, np.zeros(6)), \
        pid.update(np.zeros(6), np.zeros(6), qe, 2 * qe, np.zeros(6))
    np.testing.assert_allclose(first.force, 2e4 * qe + 400.0 * 2 * qe, rtol=1e-14)
    np.testing.assert_allclose(second.force, first.force + 2e5 * TS * qe, rtol=1e-14)
    t, qe_log, _, _ = _simulate(PID(2e4, 2e5, 400.0, TS))
    after_step, final = (t >= 1.0) & (t < 1.5), t >= 3.5
    # integral action: the step's steady error is removed (to 5 % of its peak) by 3.5 s
    assert np.max(np.abs(qe_log[final])) < 0.05 * np.max(np.abs(qe_log[after_step]))


def test_literal_eq13_breaks_eq14_except_for_the_last_leg():
    """With eq. (13) as printed, r_i = u_i - q_i differs from e*_i + alpha int e*_i by
    beta int (d_6 - d_i), d_i = eps_i - eps_(i-1): zero for leg 6 only."""
    alpha, beta = 3.0, 2.0
    literal, consistent = DASCS(_law(), alpha, beta, "literal"), DASCS(_law(), alpha, beta)
    t = np.arange(1000) * TS
    qd = 0.5 + 0.01 * np.sin(np.outer(t, np.arange(1, 7)))
    q = qd - 1e-3 * np.sin(5 * np.outer(t, np.ones(6)) + np.arange(6))
    int_gap = np.zeros(6)
    prev = None
    for k in range(t.size):
        zero = np.zeros(6)
        r_lit = literal.update(q[k], zero, qd[k], zero, zero).r
        r_con = consistent.update(q[k], zero, qd[k], zero, zero).r
        d = coupling_difference(synchronization_errors(qd[k] - q[k], qd[k]))
        gap = d[-1] - d
        if prev is not None:
            int_gap += 0.5 * TS * (gap + prev)
        prev = gap
        np.testing.assert_allclose(r_lit - r_con, beta * int_gap, rtol=0, atol=1e-15)
    assert np.all(np.abs(int_gap[:5]) > 1e-8) and int_gap[5] == 0.0


ZERO_LEAKAGE = dict.fromkeys(GAIN_NAMES, 0.0)


def test_zero_leakage_is_the_papers_law_bit_for_bit():
    """sigma = 0 for every gain reproduces eq. (25) as printed (no leakage at all)."""
    P2, P3 = omega_weights(10.0, 1.0, [[100.0, 0.0], [0.0, 1.0]])
    leaky = SMRAC(AdaptiveLaw(P2, P3, *PROPORTIONAL_GAINS.values(), TS, ZERO_LEAKAGE))
    _assert_same_steps(SMRAC(_law(PROPORTIONAL_GAINS)), leaky, 300, seed=7)


def _persistently_disturbed(leakage, duration=20.0):
    """SMRAC on the 1-DOF plants under a disturbance that never stops (a 2 Hz sine), so
    the tracking error never vanishes. Returns times, gains and the regressors Omega s."""
    P2, P3 = omega_weights(10.0, 1.0, [[100.0, 0.0], [0.0, 1.0]])
    controller = SMRAC(AdaptiveLaw(P2, P3, *GAINS.values(), TS, leakage))
    t, qe, qe_dot, outs = _simulate(
        controller, duration, disturbance=lambda t: 40.0 * np.sin(4 * np.pi * t + np.arange(6)))
    qd, qd_dot, qd_ddot = _reference(t[:, None])
    signals = np.stack([np.ones_like(qe), qe, qe_dot, qd, qd_dot, qd_ddot], axis=1)
    regressors = (P2 * qe + P3 * qe_dot)[:, None, :] * signals
    return t, np.array([out.gains for out in outs]), regressors


@pytest.mark.slow
@pytest.mark.acceptance  # a 20 s closed loop on a simple plant, twice: CI runs it (make test-acceptance)
def test_leakage_bounds_the_gains_under_a_persistent_disturbance():
    """Without leakage k0 and k1 grow for as long as the error persists (their regressors
    Omega r, Omega r' have a positive mean) until the sampled loop of the lightest plant
    goes unstable; with sigma > 0 each gain's adaptive part x obeys
    x' = rate (Omega s) - sigma x, so |g - g(0)| <= rate sup|Omega s| / sigma."""
    sigma = 2.0
    with np.errstate(all="ignore"):  # the run without leakage diverges: that is the point
        t, free, _ = _persistently_disturbed(None)
    t, leaky, w = _persistently_disturbed(dict(ZERO_LEAKAGE, k0=sigma, k1=sigma))
    k0, k1, lightest = GAIN_NAMES.index("k0"), GAIN_NAMES.index("k1"), int(np.argmin(MASS))
    g0 = np.array([GAINS["initial_gains"][g] for g in GAIN_NAMES])
    rates = np.array([GAINS["integral_rates"][g] for g in GAIN_NAMES])
    five, ten = t.searchsorted(5.0), t.searchsorted(10.0)
    for g in (k0, k1):
        growth_first, growth_second = free[five, g] - free[0, g], free[ten, g] - free[five, g]
        assert np.all(growth_second > 0.25 * growth_first)  # still growing after 10 s
        bound = rates[g] * np.abs(w[:, g]).max(axis=0) / sigma
        assert np.all(np.abs(leaky[:, g] - g0[g]) <= bound * (1 + 1e-12))
        # ... and the leaky gain has settled: its means over 10-15 s and 15-20 s (whole
        # periods of the disturbance) agree to 2 % of its adaptive part
        fifteen = t.searchsorted(15.0)
        means = leaky[ten:fifteen, g].mean(axis=0), leaky[fifteen:, g].mean(axis=0)
        assert np.all(np.abs(means[1] - means[0]) < 0.02 * (means[0] - g0[g]))
    assert not np.isfinite(free[-1, k1, lightest])  # unbounded k1: the 2 kg plant diverges
    assert np.all(np.isfinite(leaky))


Q, Q_DOT = np.full(6, 0.55), np.zeros(6)
QD, QD_DOT, QD_DDOT = np.full(6, 0.551), np.full(6, 0.01), np.zeros(6)


def _forces(controller, steps=5):
    return np.array([controller.update(Q, Q_DOT, QD, QD_DOT, QD_DDOT).force for _ in range(steps)])


@pytest.fixture
def common(config):
    return copy.deepcopy(config["controllers"]["common"])


def test_rate_scale_defaults_to_one_and_scales(config, common):
    smrac = config["controllers"]["SMRAC"]
    reference = _forces(make_controller(smrac, common, TS))
    del common["adaptation_rate_scale"]
    np.testing.assert_array_equal(_forces(make_controller(smrac, common, TS)), reference)
    common["adaptation_rate_scale"] = 2.0
    assert not np.allclose(_forces(make_controller(smrac, common, TS)), reference)


def test_leakage_reaches_the_law(config, common):
    smrac = config["controllers"]["SMRAC"]
    reference = _forces(make_controller(smrac, common, TS))
    common["leakage"] = {g: 50.0 for g in common["leakage"]}
    assert not np.allclose(_forces(make_controller(smrac, common, TS)), reference)


def test_coupling_reading_reaches_dascs(config, common):
    literal = dict(config["controllers"]["DASCS"], coupling_reading="literal", beta=3.0)
    assert make_controller(literal, common, TS).reading == "literal"


def test_pid_step_reports_its_error_and_gains():
    pid = make_controller({"type": "pid", "kp": 2.0, "ki": 3.0, "kd": 5.0}, {}, TS)
    out = pid.update(Q, Q_DOT, QD, QD_DOT, QD_DDOT)
    np.testing.assert_array_equal(out.r, QD - Q)
    # kp, ki, kd and the integrator's state int q_e (zero at the first sample)
    assert pid.gain_names == ("kp", "ki", "kd", "int_qe")
    np.testing.assert_array_equal(out.gains, np.repeat([[2.0], [3.0], [5.0], [0.0]], 6, axis=1))
    np.testing.assert_allclose(out.force, 2.0 * (QD - Q) + 5.0 * (QD_DOT - Q_DOT), rtol=1e-15)
    # one sample later, the trapezoid of two equal errors: T_s q_e
    second = pid.update(Q, Q_DOT, QD, QD_DOT, QD_DDOT)
    np.testing.assert_allclose(second.gains[3], TS * (QD - Q), rtol=1e-15)
    np.testing.assert_allclose(second.force, out.force + 3.0 * TS * (QD - Q), rtol=1e-15)
