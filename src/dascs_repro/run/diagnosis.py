"""Why a run stopped, told from what it recorded up to then.

A run that stops is one of four kinds, judged from its last :data:`LOOK_BACK` seconds:

* a **stroke or force limit** (``plant.leg`` min/max length, ``plant.actuator_force_limit``):
  the runner detects and names these itself;
* the **control loop went unstable**: the leg forces oscillate above :data:`CUTOFF_HZ`
  (the sampled loop's instability) or, failing that, above :data:`SERVO_CUTOFF_HZ` (in
  the servo band), with an amplitude that grew at least :data:`GROWTH_FACTOR`-fold over
  the look-back; the evidence is the oscillation's frequency, its amplitude then and
  now, and how fast it grew;
* an **adaptive gain ran away**: the mean magnitude over the legs of a gain of eq. (25)
  grew at least :data:`GROWTH_FACTOR`-fold over the look-back, and no slower in its
  second half than in its first (:data:`RUNAWAY_PACE`): a runaway grows exponentially or
  faster, while a gain adapting from zero after the start, which may also double
  within a second, slows down as it nears its value;
* otherwise a **numerical failure with the loop calm**: the solver stopped while the
  forces and gains were steady; their growth over the look-back is given, so that
  "calm" can be checked.

Why these numbers: the cut-off (50 Hz) lies five times above the legs' 10 Hz servo design
(``controllers.common.initial_gains``) and far above the commanded motion (the 1 Hz circle
and its harmonics, the reference model's 10 rad/s), and below the 100-170 Hz oscillation
that precedes every divergence of these loops at 1-2 ms sampling (issue 23's runs). A loop
keeping its margins changes its high-frequency effort by tens of per cent within a
second under noise; a doubling within the last second (:data:`GROWTH_FACTOR`) is growth,
not noise. The look-back starts :data:`SKIP` before the stop, to leave out the last
samples, where a diverging Newton iteration can already have corrupted the state.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dascs_repro.run.effort import dominant_frequency, high_frequency

__all__ = ["LOOK_BACK", "CUTOFF_HZ", "SERVO_CUTOFF_HZ", "LEAK_SHARE", "RUNAWAY_PACE", "GROWTH_FACTOR", "SKIP", "MIN_RECORD", "diagnose"]

#: Seconds of the record before the stop that the diagnosis reads.
LOOK_BACK = 1.0
#: Cut-off of the forces' high-frequency part, Hz: the sampled loop's oscillation.
CUTOFF_HZ = 50.0
#: Cut-off of the servo band, Hz: half the legs' 10 Hz design, above the commanded
#: motion (the 1 Hz circle's first harmonics): a continuous-time loop's oscillation.
SERVO_CUTOFF_HZ = 5.0
#: The least share of the servo band's RMS the part above CUTOFF_HZ must have to be an
#: oscillation of its own: the filter (order 4) passes (f / 50 Hz)^4 of a slower one,
#: 1.6e-3 at 10 Hz, so 1 % is six times the leak of anything at or below 10 Hz.
LEAK_SHARE = 0.01
#: Growth over the look-back that counts as unstable (oscillation) or runaway (gain).
GROWTH_FACTOR = 2.0
#: A gain's growth (log of the factor) over the second half of the look-back must be at
#: least this share of its growth over the first half to be a runaway (1: exactly
#: exponential; below 1 leaves room for the record's sampling).
RUNAWAY_PACE = 0.8
#: Seconds at the end of the record left out of the judgement.
SKIP = 0.01
#: The fewest samples the oscillation's frequency is read from (a tenth of a short
#: look-back at a long sample period can be a single sample, which has no spectrum).
MIN_SPECTRUM_SAMPLES = 8
#: The least record (s) the judgement needs; a shorter look-back is used when the run
#: stopped within its first second. The RMS of its first and last tenths are compared.
MIN_RECORD = 0.05


@dataclass
class _Oscillation:
    last: float         # N, RMS of the last tenth of the look-back (largest leg)
    growth: float       # that over the RMS of the first tenth
    frequency: float    # Hz, of the last tenth
    text: str           # the evidence, in words


def _oscillation(segment: np.ndarray, sample_period: float, cutoff_hz: float, sub: int,
                 seconds: float) -> _Oscillation:
    """How the forces' part above ``cutoff_hz`` grew over the look-back ``segment``: the
    largest leg RMS of its first and last ``sub`` samples, and the frequency of the last
    ones (where it grew: over a longer stretch the filter's response to the steady motion
    can outweigh an oscillation that grows only in the last tens of milliseconds)."""
    part = high_frequency(segment, sample_period, cutoff_hz)
    first = float(np.sqrt(np.mean(part[:sub] ** 2, axis=0)).max())
    last = float(np.sqrt(np.mean(part[-sub:] ** 2, axis=0)).max())
    growth = last / first if first > 0 else np.inf
    frequency = dominant_frequency(part[-max(sub, MIN_SPECTRUM_SAMPLES):], sample_period)
    return _Oscillation(last, growth, frequency, (
        f"forces oscillate at {frequency:.0f} Hz, {first:.3g} N -> {last:.3g} N RMS above "
        f"{cutoff_hz:g} Hz over the last {seconds:.3g} s (x{growth:.2g})"))


def diagnose(force: np.ndarray, gains: np.ndarray | None, sample_period: float,
             gain_names) -> str:
    """The kind of stop and its evidence, as one sentence (see the module docstring).

    Parameters
    ----------
    force : ndarray, shape (k, 6)
        Commanded leg forces of every completed control sample, N.
    gains : ndarray, shape (k, n_gains, 6), or None
        The controller's gains at those samples (None for a controller without any).
    sample_period : float
        s.
    gain_names : sequence of str
        Names of the gains, in ``gains`` order.
    """
    end = len(force) - int(round(SKIP / sample_period))
    span = min(int(round(LOOK_BACK / sample_period)), end)
    if span < MIN_RECORD / sample_period:
        return (f"too little record before the stop ({len(force) * sample_period:.3f} s) "
                "to judge the loop")
    seconds = span * sample_period
    sub = max(1, span // 10)
    segment = np.asarray(force[end - span:end], dtype=float)
    if not np.all(np.isfinite(segment)):
        return "the forces were not finite before the stop"
    sampled = _oscillation(segment, sample_period, CUTOFF_HZ, sub, seconds)
    servo = _oscillation(segment, sample_period, SERVO_CUTOFF_HZ, sub, seconds)
    # a growing slower oscillation leaks through the high-pass; it is not the sampled
    # loop's oscillation unless that is above the cut-off and more than the leak
    if sampled.growth >= GROWTH_FACTOR and sampled.frequency >= CUTOFF_HZ \
            and sampled.last >= LEAK_SHARE * servo.last:
        return f"control loop unstable: {sampled.text}"
    if servo.growth >= GROWTH_FACTOR:
        return f"control loop unstable in the servo band: {servo.text}"
    oscillation = sampled.text
    if gains is not None and np.asarray(gains).size:
        magnitude = np.abs(np.asarray(gains[end - span:end], dtype=float)).mean(axis=2)
        middle = magnitude[span // 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            factor = np.where(magnitude[0] > 0, magnitude[-1] / magnitude[0], 1.0)
            halves = np.log(np.where(middle > 0, magnitude[-1] / middle, 1.0)), \
                np.log(np.where(magnitude[0] > 0, middle / magnitude[0], 1.0))
        not_slowing = halves[0] >= RUNAWAY_PACE * halves[1]
        factor = np.where(not_slowing, factor, 1.0)
        worst = int(np.argmax(factor))
        if factor[worst] >= GROWTH_FACTOR:
            return (f"adaptive gain {gain_names[worst]} ran away: mean |{gain_names[worst]}| "
                    f"over the legs {magnitude[0, worst]:.4g} -> {magnitude[-1, worst]:.4g} "
                    f"over the last {seconds:.3g} s (x{factor[worst]:.2g}); {oscillation}")
    return f"numerical failure with the loop calm: {oscillation}; gains steady"
