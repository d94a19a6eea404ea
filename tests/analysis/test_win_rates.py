"""Win rates over plant draws (dascs_repro.analysis.win_rates, issue 37 item 5), on
synthetic draws with known answers: a family always better wins 1 [1, 1]; a fair coin's
interval covers 1/2 and is as wide as the binomial's; a failure is a loss, two a tie; the
multinomial bootstrap is the resampling of the draws; the median ratio is exact."""
import numpy as np
import pytest

from dascs_repro.analysis.win_rates import LOSS, TIE, WIN, draw_outcomes, win_rate

#: Seed of the synthetic draws (the bootstrap's seeds are given per call).
RNG_SEED = 37
#: The normal quantile of the 95 % interval.
Z95 = 1.959964


@pytest.fixture
def rng():
    return np.random.default_rng(RNG_SEED)


def test_always_better_wins_every_draw_and_every_resample(rng):
    b = rng.uniform(1.0, 2.0, 100)
    result = win_rate(0.5 * b, b, seed=1)
    assert (result.win_rate, result.low, result.high) == (1.0, 1.0, 1.0)
    assert (result.failure_a, result.failure_b, result.draws) == (0.0, 0.0, 100)
    assert result.median_ratio == pytest.approx(0.5, rel=1e-15)
    worse = win_rate(b, 0.5 * b, seed=1)
    assert (worse.win_rate, worse.low, worse.high) == (0.0, 0.0, 0.0)


def test_a_fair_coin_is_covered_with_the_binomial_width(rng):
    n = 4000
    a, b = rng.uniform(size=n), rng.uniform(size=n)
    result = win_rate(a, b, seed=2)
    assert result.low < 0.5 < result.high
    # the percentile interval of a mean of n Bernoulli(p) draws: 2 z sqrt(p (1 - p) / n);
    # 10 %: the bootstrap's own error on the 2.5 and 97.5 % points at 10 000 resamples
    expected = 2 * Z95 * np.sqrt(result.win_rate * (1 - result.win_rate) / n)
    assert result.high - result.low == pytest.approx(expected, rel=0.10)


def test_the_interval_covers_the_true_rate_about_95_percent_of_the_time():
    # 200 experiments of 100 draws with a true win rate of 0.8: the count that covers it
    # is Binomial(200, 0.95) (if the interval is right): mean 190, sd 3.1; 180 is 3 sd
    rng = np.random.default_rng(RNG_SEED)
    covered = 0
    for k in range(200):
        wins = rng.uniform(size=100) < 0.8
        result = win_rate(np.where(wins, 0.0, 2.0), np.ones(100), seed=k, resamples=2000)
        covered += result.low <= 0.8 <= result.high
    assert covered >= 180, covered


def test_a_failure_is_a_loss_and_two_failures_a_tie():
    nan = np.nan
    a = np.array([1.0, nan, 1.0, nan, 2.0, 1.0])
    b = np.array([2.0, 1.0, nan, nan, 1.0, 1.0])
    np.testing.assert_array_equal(draw_outcomes(a, b), [WIN, LOSS, WIN, TIE, LOSS, TIE])
    result = win_rate(a, b, seed=3)
    assert result.win_rate == pytest.approx((2 * WIN + 2 * TIE) / 6, rel=1e-15)
    assert (result.failure_a, result.failure_b) == (pytest.approx(2 / 6), pytest.approx(2 / 6))
    # only the draws where both held: 1/2, 2/1, 1/1
    assert result.median_ratio == pytest.approx(1.0, rel=1e-15)


def test_the_two_win_rates_of_a_pair_add_up_to_one(rng):
    a, b = rng.uniform(size=50), rng.uniform(size=50)
    a[[3, 7]] = np.nan
    b[[7, 9, 11]] = np.nan
    assert win_rate(a, b, seed=4).win_rate + win_rate(b, a, seed=4).win_rate == \
        pytest.approx(1.0, rel=1e-15)


def test_the_multinomial_bootstrap_is_the_resampling_of_the_draws(rng):
    n, resamples = 100, 20_000
    a = rng.uniform(size=n)
    b = rng.uniform(size=n) + 0.2
    a[:5] = np.nan
    outcomes = draw_outcomes(a, b)
    direct = outcomes[rng.integers(0, n, size=(resamples, n))].mean(axis=1)
    low, high = np.percentile(direct, [2.5, 97.5])
    result = win_rate(a, b, seed=5, resamples=resamples)
    # the percentiles of two independent bootstraps of 20 000: each within ~0.003
    assert (result.low, result.high) == (pytest.approx(low, abs=0.012),
                                         pytest.approx(high, abs=0.012))


def test_the_same_seed_gives_the_same_interval(rng):
    a, b = rng.uniform(size=100), rng.uniform(size=100)
    assert win_rate(a, b, seed=6) == win_rate(a, b, seed=6)
    # few resamples, so that the percentiles move with the seed (at 10 000 they sit on
    # the same multiples of 1/200 for both seeds)
    few = [win_rate(a, b, seed=s, resamples=40) for s in (6, 7)]
    assert (few[0].low, few[0].high) != (few[1].low, few[1].high)


def test_no_draw_where_both_held_has_no_ratio():
    result = win_rate([np.nan, 1.0], [1.0, np.nan], seed=8)
    assert np.isnan(result.median_ratio) and result.win_rate == 0.5


@pytest.mark.parametrize("a, b, kwargs, message", [
    ([1.0, 2.0], [1.0], {}, r"shapes \(2,\), \(1,\): must be one shape"),
    ([], [], {}, "n >= 1"),
    ([1.0], [2.0], {"confidence": 1.0}, r"confidence = 1.0: must lie in \(0, 1\)"),
    ([1.0], [2.0], {"resamples": 0}, "resamples = 0: must be >= 1"),
])
def test_bad_inputs_are_named(a, b, kwargs, message):
    with pytest.raises(ValueError, match=message):
        win_rate(a, b, seed=0, **kwargs)

