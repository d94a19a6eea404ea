"""The rows of Table 2: the legs and the reported quantities, in the paper's order, and
their units. Apart from their computation (:mod:`dascs_repro.analysis.metrics`) so that
the workflow's parse, which plans the calibration by them, loads no pandas."""

__all__ = ["LEGS", "QUANTITIES", "UNITS"]

#: Leg numbers, in the ring order of eq. (7).
LEGS = tuple(range(1, 7))
#: Reported quantities, in the row order of Table 2.
QUANTITIES = ("X", "Y", "Z", *(f"qe{i}" for i in LEGS), *(f"eps{i}" for i in LEGS))
#: Unit string of each reported quantity: mm, and 1e-3 for eps (reported as 1000·eps).
UNITS = {q: ("1e-3" if q.startswith("eps") else "mm") for q in QUANTITIES}
