"""Verdicts over plants with their uncertainty (issue 37 item 5): two families' metric on
the same draws of the plant (:mod:`dascs_repro.config.plant_draws`), lower better, as the
win rate of one over the other with a bootstrap interval, each family's failure rate and
the median ratio.

Notes
-----
The rule of a draw, A against B (a run that failed is NaN):

* both held: A wins (1) if its value is lower, loses (0) if higher, ties (1/2) if equal;
* one failed: the one that held wins (a failure is a loss);
* both failed: a tie (1/2).

So the win rate of A over B and that of B over A add up to 1. The interval is the
percentile bootstrap over draws (the draws resampled with replacement, the pairs kept).
The outcome of a draw takes three values, so a resample's win rate is fixed by how many
wins and ties it holds: those counts are drawn from the multinomial of the observed
shares, which is the same distribution as resampling the draws themselves, in
O(resamples) rather than O(resamples x draws). The median ratio is that of A / B over the
draws where both held (< 1: A lower), NaN when there is none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["CONFIDENCE", "RESAMPLES", "WinRate", "draw_outcomes", "win_rate"]

#: The interval's coverage: the issue's 95 %.
CONFIDENCE = 0.95
#: Bootstrap resamples: the percentiles' own Monte Carlo error is then ~0.003 at 100 draws.
RESAMPLES = 10_000
#: A draw's outcome for A: lost, tied, won.
LOSS, TIE, WIN = 0.0, 0.5, 1.0


@dataclass(frozen=True)
class WinRate:
    """A against B over ``draws`` draws: the win rate and its interval (``low``,
    ``high``), the failure rate of each and the median of A / B where both held."""

    win_rate: float
    low: float
    high: float
    failure_a: float
    failure_b: float
    median_ratio: float
    draws: int


def draw_outcomes(a, b) -> np.ndarray:
    """Each draw's outcome for A against B (:data:`WIN`, :data:`TIE`, :data:`LOSS`, by
    the rule of the module's notes), ``a``, ``b`` shape (n,), NaN for a failed run."""
    a, b = _pair(a, b)
    fa, fb = np.isnan(a), np.isnan(b)
    with np.errstate(invalid="ignore"):
        held = np.where(a < b, WIN, np.where(a > b, LOSS, TIE))
    return np.where(fa & fb, TIE, np.where(fa, LOSS, np.where(fb, WIN, held)))


def win_rate(a, b, seed: int, confidence: float = CONFIDENCE,
             resamples: int = RESAMPLES) -> WinRate:
    """The win rate of A over B on paired draws and its percentile bootstrap interval.

    Parameters
    ----------
    a, b : array_like, shape (n,)
        Each family's metric on the same n >= 1 draws, lower better (e.g. ATE, mm); NaN
        for a run that failed.
    seed : int
        Seed of the bootstrap: the same seed, the same interval.
    confidence : float
        Coverage of the interval, in (0, 1).
    resamples : int
        Number of bootstrap resamples, >= 1.
    """
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence = {confidence}: must lie in (0, 1)")
    if resamples < 1:
        raise ValueError(f"resamples = {resamples}: must be >= 1")
    a, b = _pair(a, b)
    outcomes = draw_outcomes(a, b)
    n = outcomes.size
    shares = [np.mean(outcomes == o) for o in (LOSS, TIE, WIN)]
    counts = np.random.default_rng(seed).multinomial(n, shares, size=resamples)
    rates = (TIE * counts[:, 1] + WIN * counts[:, 2]) / n
    tail = 100.0 * (1.0 - confidence) / 2.0
    low, high = np.percentile(rates, [tail, 100.0 - tail])
    both = ~(np.isnan(a) | np.isnan(b))
    ratio = float(np.median(a[both] / b[both])) if both.any() else float("nan")
    return WinRate(float(outcomes.mean()), float(low), float(high),
                   float(np.isnan(a).mean()), float(np.isnan(b).mean()), ratio, n)


def _pair(a, b) -> tuple[np.ndarray, np.ndarray]:
    """``a`` and ``b`` as float arrays of one shape (n,), n >= 1 (raises ValueError)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.ndim != 1 or a.shape != b.shape or a.size == 0:
        raise ValueError(f"a, b of shapes {a.shape}, {b.shape}: must be one shape (n,), "
                         "n >= 1, the same draws")
    return a, b
