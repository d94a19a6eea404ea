"""Local refinement of a family's best candidate at a matched robustness (issue 24).

Latin-hypercube samples leave a family's least ATE at a given margin unconverged: after
the comparison's first runs, three hand steps from the best PID (more integral action)
still lowered its ATE by 6 %, 15 % and 41 %. This is the search a careful engineer does
by hand, made systematic: a pattern search (compass search) on the logarithms of the
family's parameters, from its best robust candidate at the level:

* the moves are each parameter times and divided by the step factor, and all of them
  together (for a PID: the loop's stiffness at the same damping ratio and zero ratios);
  a move that leaves a parameter's range is not tried;
* every move's ATE is measured first (one nominal run each, all in one batch); the moves
  that lower the best ATE by more than ``min_gain`` are then checked for the level, best
  first, ``check_batch`` at a time: the first that holds is taken;
* when no move holds, the step factor goes to its square root; the search ends when it
  falls below ``last_step`` (converged) or after ``max_moves`` moves (not converged);
* with a ``budget`` (the multistart of :mod:`dascs_repro.search.multistart`), also when it
  has measured that many moves: a poll is cut to what is left of it (not converged).

The measure lowered is ATE by default; ``measure`` names another (MTE: issue 37 item 4).
:func:`on_bound` names the parameters of a point that a move of the last factor would
take out of their range, so that a search's end on a range bound is flagged.

:func:`pattern_search` knows nothing of the plant: the comparison
(:func:`dascs_repro.search.comparison.compare`) gives it the two measurements through
the search harness (parallel and checkpointed).
"""

from __future__ import annotations

import math
from typing import Callable

__all__ = ["moves", "on_bound", "pattern_search"]


def moves(point: dict, ranges: dict, factor: float) -> list[tuple[str, dict]]:
    """``(name, point)`` of every move of ``point`` by ``factor``: each parameter up and
    down, then all together; those leaving a range of ``ranges`` (name -> (low, high))
    left out."""
    steps = [(f"{name} x{factor:.3g}", {name: factor}) for name in point]
    steps += [(f"{name} /{factor:.3g}", {name: 1.0 / factor}) for name in point]
    steps += [(f"all x{factor:.3g}", dict.fromkeys(point, factor)),
              (f"all /{factor:.3g}", dict.fromkeys(point, 1.0 / factor))]
    found = []
    for name, scale in steps:
        moved = {k: v * scale.get(k, 1.0) for k, v in point.items()}
        if all(ranges[k][0] <= v <= ranges[k][1] for k, v in moved.items()):
            found.append((name, moved))
    return found


def on_bound(point: dict, ranges: dict, factor: float) -> list[str]:
    """The parameters of ``point`` that one move by ``factor`` up or down would take out of
    their range of ``ranges``: the search could not try past them."""
    return [name for name, v in point.items()
            if v * factor > ranges[name][1] or v / factor < ranges[name][0]]


def pattern_search(start: dict, start_ate: float, ranges: dict,
                   errors: Callable[[list], list], holds: Callable[[list], list],
                   spec: dict, report: Callable[[str], None] = lambda text: None,
                   measure: str = "ate_mm", budget: int | None = None) -> dict:
    """Refine ``start`` (parameter name -> value, its ``measure`` ``start_ate``) as the
    module says.

    ``errors(points)`` gives each point's measure (None: the nominal run failed);
    ``holds(points)`` whether each passes the level's checks. ``spec``: ``first_step``,
    ``last_step``, ``min_gain``, ``max_moves``, ``check_batch`` (config
    ``comparison.refine``). ``budget``: the most points ``errors`` may measure (None: no
    limit). Returns the final point, its measure (key ``measure``), whether the search
    converged, its path (every accepted move and every step reduction) and, with a
    budget, ``evaluations`` (points measured) and ``checks`` (points checked)."""
    point, ate, factor = dict(start), start_ate, spec["first_step"]
    path = [{"move": "start", "point": dict(point), measure: ate, "factor": factor}]
    accepted = evaluated = checked = 0
    while factor >= spec["last_step"] and accepted < spec["max_moves"]:
        tried = moves(point, ranges, factor)
        if budget is not None:
            if evaluated >= budget:
                break
            tried = tried[:budget - evaluated]
        evaluated += len(tried)
        measured = errors([p for _, p in tried])
        better = sorted((a, k) for k, a in enumerate(measured)
                        if a is not None and a < ate * (1.0 - spec["min_gain"]))
        taken = None
        for first in range(0, len(better), spec["check_batch"]):
            batch = better[first:first + spec["check_batch"]]
            verdicts = holds([tried[k][1] for _, k in batch])
            checked += len(batch)
            taken = next(((a, k) for (a, k), ok in zip(batch, verdicts) if ok), None)
            if taken is not None:
                break
        if taken is None:
            if budget is not None and evaluated >= budget:
                break                      # the poll was cut short: no step reduction
            path.append({"move": "step", "factor": math.sqrt(factor),
                         "better_but_failing": len(better)})
            report(f"no move x{factor:.3g} holds ({len(better)} better but failing); "
                   f"{_NAMES.get(measure, measure)} {ate:.4g} mm")
            factor = math.sqrt(factor)
            continue
        ate, (name, point) = taken[0], tried[taken[1]]
        accepted += 1
        path.append({"move": name, "point": dict(point), measure: ate, "factor": factor})
        report(f"move {accepted} ({name}): {_NAMES.get(measure, measure)} {ate:.4g} mm")
    result = {"point": point, measure: ate, "converged": factor < spec["last_step"],
              "moves": accepted, "path": path}
    if budget is not None:
        result.update(evaluations=evaluated, checks=checked)
    return result


#: The progress line's name of a measure.
_NAMES = {"ate_mm": "ATE", "mte_mm": "MTE"}
