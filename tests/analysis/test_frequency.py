"""The frequency-domain check's pieces against closed forms: G on a single mass, the
sampled PID loop's margins, the RGA (analysis.frequency, analysis.loop_margins)."""
import control as ct
import numpy as np
import pytest

from dascs_repro.analysis.frequency import frequency_matrix, modes, plant_system, rga
from dascs_repro.analysis.loop_margins import (
    BISECTION_TOLERANCE,
    classical_margins,
    disk_margins,
    first_order_lag,
    frequencies,
    loop_at_a_time,
    pid_controller,
    sampled_loop,
    simultaneous_gain_margin,
    simultaneous_lag_margin,
)
from dascs_repro.model.linearization import LegSpaceModel

#: The config's PID (config/config.yaml, controllers.PID) at T_s = 1 ms on the lightest
#: leg-space modal mass of the plant (3.30 kg).
KP, KI, KD, TS, MASS = 278325.0, 13916.25, 1770.0, 1e-3, 3.30


def _single_mass(mass=MASS, stiffness=0.0):
    """Six uncoupled legs, each a mass (kg) on a spring (N/m)."""
    return LegSpaceModel(np.zeros(6), 0.0, mass * np.eye(6), np.zeros((6, 6)),
                         stiffness * np.eye(6))


def _delay(samples):
    """z^-samples on each of the six legs (an actuator between command and legs)."""
    one = ct.ss(np.zeros((6, 6)), np.eye(6), np.eye(6), np.zeros((6, 6)), TS)
    line = ct.ss([], [], [], np.eye(6), TS)
    for _ in range(samples):
        line = line * one
    return line


def _stable(loop):
    """The Jury check by the closed loop's poles: all inside the unit circle."""
    return np.abs(ct.feedback(loop, np.eye(6)).poles()).max() < 1.0


@pytest.fixture(scope="module")
def loop():
    return sampled_loop(_single_mass(), pid_controller(KP, KI, KD, TS))


def test_plant_system_is_the_frequency_matrix():
    """The state-space G and (K - M w^2 + j w D)^-1 agree at a few frequencies, to
    rounding: 1e-12 of the largest entry at each frequency (the small imaginary parts,
    1e-4 of the real ones at 700 rad/s, carry the rounding of the real ones)."""
    model = LegSpaceModel(np.zeros(6), 0.0, np.diag([3.0, 4, 5, 6, 7, 8]) + 0.5,
                          0.1 * np.eye(6), 50.0 * np.eye(6))
    omega = np.array([1.0, 30.0, 700.0])
    response = np.moveaxis(plant_system(model).frequency_response(omega).complex, -1, 0)
    expected = frequency_matrix(model, omega)
    error = np.abs(response - expected).max(axis=(1, 2))
    assert np.all(error <= 1e-12 * np.abs(expected).max(axis=(1, 2)))


def test_modes_of_a_diagonal_mass_are_its_entries():
    model = LegSpaceModel(np.zeros(6), 0.0, np.diag([5.0, 3, 4, 8, 7, 6]), np.zeros((6, 6)),
                          -20.0 * np.eye(6))
    table = modes(model)
    np.testing.assert_allclose(table["modal_mass_kg"], [3, 4, 5, 6, 7, 8], rtol=1e-14)
    np.testing.assert_allclose(table["modal_stiffness_n_per_m"], -20.0, rtol=1e-14)
    np.testing.assert_allclose(table["gravity_frequency_hz"],
                               np.sqrt(20 / table["modal_mass_kg"]) / (2 * np.pi), rtol=1e-14)


def test_the_modes_are_those_of_k_and_m_and_the_resonance_is_the_restoring_one():
    """Two uncoupled masses of 2 and 5 kg, gravity restoring the first (+8 N/m) and
    overturning the second (-45 N/m): lambda = 4 and -9 1/s^2, |G| peaks at
    sqrt(4) / 2 pi Hz and not at the divergence rate 3 / 2 pi; in a rotated basis (a
    coupled M and K) the modes are the same."""
    rotation = np.linalg.qr(np.random.default_rng(3).standard_normal((6, 6)))[0]
    mass, stiffness = np.diag([2.0, 5, 1, 1, 1, 1]), np.diag([8.0, -45, 1, 1, 1, 1])
    model = LegSpaceModel(np.zeros(6), 0.0, rotation @ mass @ rotation.T, np.zeros((6, 6)),
                          rotation @ stiffness @ rotation.T)
    table = modes(model)
    np.testing.assert_allclose(table["eigenvalue_per_s2"], [-9, 1, 1, 1, 1, 4], rtol=1e-12)
    np.testing.assert_allclose(table["mode_frequency_hz"][[0, 5]],
                               np.array([3.0, 2.0]) / (2 * np.pi), rtol=1e-12)
    np.testing.assert_allclose(table["modal_mass_kg"], [1, 1, 1, 1, 2, 5], rtol=1e-12)
    near = np.array([2.0, 3.0]) * (1 + 1e-6)  # rad/s, just off the resonance and the rate
    peak = np.abs(frequency_matrix(model, near)).max(axis=(1, 2))
    assert peak[0] > 1e4 * peak[1]


def test_the_gain_margin_of_the_sampled_pid_on_one_mass_is_the_closed_form(loop):
    """With zero-order hold, G_q(-1) = 0 and G_q'(-1) = -T_s / (2 m): the loop crosses
    -180 deg at the Nyquist frequency where L(-1) = -kd T_s / (2 m), so the gain margin
    is 2 m / (kd T_s) (3.73 here); python-control's margin of one leg, the simultaneous
    bisection and the Jury check on the closed loop's poles agree with it."""
    closed_form = 2 * MASS / (KD * TS)
    margins = classical_margins(loop_at_a_time(loop, 0))
    assert margins["gain_margin"] == pytest.approx(closed_form, rel=1e-9)
    assert simultaneous_gain_margin(loop) == pytest.approx(closed_form, rel=BISECTION_TOLERANCE)
    assert _stable(0.999 * closed_form * loop) and not _stable(1.001 * closed_form * loop)


def test_the_delay_margin_bounds_the_delay_in_whole_samples(loop):
    """The classical delay margin PM / w_c is exact for delays of whole samples: the loop
    with floor(d / T_s) samples' delay is stable, with one more it is not."""
    delay = classical_margins(loop_at_a_time(loop, 0))["delay_margin_s"]
    samples = int(delay // TS)
    assert samples >= 1
    controller = pid_controller(KP, KI, KD, TS)
    model = _single_mass()
    assert _stable(sampled_loop(model, controller, _delay(samples)))
    assert not _stable(sampled_loop(model, controller, _delay(samples + 1)))


def test_the_lag_margin_is_where_the_lagged_loop_loses_stability():
    """The bisected time constant: stable 1 % below, unstable 1 % above."""
    model, controller = _single_mass(), pid_controller(KP, KI, KD, TS)
    tau = simultaneous_lag_margin(model, controller)
    assert TS < tau < 0.1
    assert _stable(sampled_loop(model, controller, first_order_lag(0.99 * tau, TS)))
    assert not _stable(sampled_loop(model, controller, first_order_lag(1.01 * tau, TS)))


def test_the_first_order_lag_is_the_actuators_update():
    """(1 - a) z / (z - a) reproduces F <- F_cmd + (F - F_cmd) a on a step command,
    the lag starting at zero (a = exp(-T_s / tau))."""
    tau, n = 2.5e-3, 6
    a = np.exp(-TS / tau)
    lag = first_order_lag(tau, TS)[0, 0]
    _, response = ct.forced_response(lag, U=np.ones(n))
    expected, force = [], 0.0
    for _ in range(n):
        force = 1.0 + (force - 1.0) * a
        expected.append(force)
    np.testing.assert_allclose(response, expected, rtol=1e-12)


def test_disk_margins_of_one_leg_are_those_of_its_sensitivity(loop):
    """For a SISO loop the balanced disk margin is 1 / max |S - 1/2| (S = 1 / (1 + L)) and
    its gain margin (1 + alpha/2) / (1 - alpha/2), below the classical one; checked on
    the same frequencies to 1e-9 relative."""
    one_leg = loop_at_a_time(loop, 0)
    margins = disk_margins(one_leg)
    omega = frequencies(TS, 300)
    sensitivity = 1 / (1 + one_leg(np.exp(1j * omega * TS)))
    alpha = 1 / np.abs(sensitivity - 0.5).max()
    assert margins["disk_margin"] == pytest.approx(alpha, rel=1e-9)
    assert margins["disk_gain_margin"] == pytest.approx((1 + alpha / 2) / (1 - alpha / 2), rel=1e-9)
    assert margins["disk_gain_margin"] < classical_margins(one_leg)["gain_margin"]


def test_uncoupled_legs_have_the_multiloop_disk_margin_of_one(loop):
    """Six identical uncoupled loops: the multiloop (mu) margin is the loop-at-a-time one
    (mu of a diagonal matrix is its largest entry); AB13MD's upper bound, 1e-6."""
    multiloop, single = disk_margins(loop), disk_margins(loop_at_a_time(loop, 0))
    assert multiloop["disk_margin"] == pytest.approx(single["disk_margin"], rel=1e-6)


def test_rga_of_a_diagonal_matrix_is_the_identity():
    np.testing.assert_allclose(rga(np.diag([2.0, -3.0, 0.5j, 4.0, 1e-6, 7.0])), np.eye(6),
                               atol=1e-15)


def test_rga_of_a_two_by_two_matrix_is_the_closed_form():
    """lambda_11 = g11 g22 / (g11 g22 - g12 g21); rows and columns sum to 1."""
    g = np.array([[2.0, 1.5], [0.5 + 1j, 3.0]])
    lam = g[0, 0] * g[1, 1] / (g[0, 0] * g[1, 1] - g[0, 1] * g[1, 0])
    np.testing.assert_allclose(rga(g), [[lam, 1 - lam], [1 - lam, lam]], rtol=1e-14)
