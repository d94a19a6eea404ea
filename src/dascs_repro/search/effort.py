"""Equal search effort per family (issue 37 item 1; config ``comparison.effort``).

Every family of ``comparison.families`` gets the same budget by one rule, stated in the
config and kept in the record:

* ``per_parameter``: a family with d searched parameters gets ``samples`` x d seeded
  Latin-hypercube samples and, at each level and objective of the multistart
  (:mod:`dascs_repro.search.multistart`), ``evaluations`` x d measured points. Why in
  proportion: a poll of the pattern search has 2d + 2 moves, so this buys every family
  nearly the same number of polls (d / (2d + 2) is 0.38-0.43 for d = 3-6), and the same number of samples per searched knob; equal
  numbers would search DASCS's six knobs more thinly than the PID's three, and a family
  would lose for having its own knobs searched (issue 37 item 2);
* ``equal``: the same ``samples`` and ``evaluations`` for every family.

No point by hand: ``comparison.by_hand`` must be empty (``check_effort``). A measured
point is one nominal run (its ATE and MTE); the checks of a level (the robustness set
and the level's margins) are counted beside it, not budgeted: they are the level's
constraint, the same for every family, not the search's proposals.
"""

from __future__ import annotations

from dataclasses import dataclass

from dascs_repro.errors import ConfigError

__all__ = ["RULES", "Budget", "family_budget", "budgets", "check_effort"]

#: The budget rules of ``comparison.effort.rule``.
RULES = ("per_parameter", "equal")


@dataclass(frozen=True)
class Budget:
    """A family's effort: ``samples`` coarse samples, and ``evaluations`` measured points
    at each level and objective of the multistart."""

    parameters: int
    samples: int
    evaluations: int


def family_budget(effort: dict, parameters: int) -> Budget:
    """The :class:`Budget` of a family of ``parameters`` searched parameters under the
    rule of ``effort`` (config ``comparison.effort``)."""
    scale = parameters if effort["rule"] == "per_parameter" else 1
    return Budget(parameters, effort["samples"] * scale, effort["evaluations"] * scale)


def budgets(spec: dict) -> dict[str, Budget]:
    """Each family's :class:`Budget` (config ``comparison``, which has ``effort``)."""
    return {family: family_budget(spec["effort"], len(params))
            for family, params in spec["families"].items()}


def check_effort(spec: dict) -> None:
    """Refuse an ``effort`` beside the keys it replaces (``samples``, ``samples_by_family``,
    ``refine``, points by hand), or a budget too small for ``starts`` searches to poll
    every move once (2d + 2 points each)."""
    effort = spec["effort"]
    for key in ("samples", "samples_by_family", "refine"):
        if key in spec:
            raise ConfigError(f"config key `comparison.{key}`: not allowed beside "
                              "`comparison.effort`, whose budget rule replaces it")
    if spec.get("by_hand"):
        raise ConfigError("config key `comparison.by_hand`: must be empty beside "
                          "`comparison.effort` (equal effort: no point by hand)")
    if not 0 <= effort["best_starts"] <= effort["starts"]:
        raise ConfigError(f"config key `comparison.effort.best_starts` = "
                          f"{effort['best_starts']}: must be 0 to starts "
                          f"({effort['starts']})")
    for family, budget in budgets(spec).items():
        least = effort["starts"] * (2 * budget.parameters + 2)
        if budget.evaluations < least:
            raise ConfigError(
                f"config key `comparison.effort.evaluations`: family {family!r} gets "
                f"{budget.evaluations} points per level, fewer than {least} ("
                f"{effort['starts']} starts x {2 * budget.parameters + 2} moves of one poll)")
