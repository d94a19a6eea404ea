"""The project's rule for a number computed at several solver steps (issue 36, item 4):
converged at a step when it and the number at every finer step lie within a tolerance of
the number at the finest step."""

from __future__ import annotations

__all__ = ["CONVERGENCE_TOLERANCE", "converged_step"]

#: A number is converged at a step when it and the number at every finer step are within
#: this fraction of the number at the finest step.
CONVERGENCE_TOLERANCE = 0.05


def converged_step(values, divisors, tolerance: float = CONVERGENCE_TOLERANCE):
    """The coarsest step (its divisor) at which ``values`` are converged.

    Parameters
    ----------
    values : sequence of float or None
        One number per step of ``divisors``, coarsest first (None: the run or the
        bisection gave none).
    divisors : sequence of int
        h = T_s / divisor, increasing (coarsest first).
    tolerance : float
        Relative: the value at the step and at every finer one within this fraction of
        the value at the finest step.

    Returns
    -------
    int or None
        The divisor; None when only the finest step is within (nothing finer to judge it
        by), or a value is missing or zero at the finest step.
    """
    reference = values[-1]
    if reference is None or reference == 0:
        return None
    coarsest = None
    for divisor, value in reversed(list(zip(divisors[:-1], values[:-1]))):
        if value is None or abs(value - reference) > tolerance * abs(reference):
            break
        coarsest = divisor
    return coarsest
