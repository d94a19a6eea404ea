"""Do fits of the calibration agree? (issue 38 items 3 and 4), read from their records.

:func:`seed_spread`: fits of one search from several seeds (``calibrate --seed``), each
fit's R and count within the goal, and each continuous parameter's values across them,
the largest over the smallest, and how many fits have it on a bound of its range: a
point is identifiable when the seeds agree on it. :func:`null_share`: the null model
(``calibrate --null-model``: the catalog drive fixed) beside the fits without drives and
with them: the share of the drive fit's gain in R that the catalog drive alone gives,
the rest being what the drive's three free values add.
"""

from __future__ import annotations

from dascs_repro.search.calibration_profile import on_bound
from dascs_repro.search.calibration_space import RESULT, RESULT_DRIVES, RESULT_NULL, Parameter

__all__ = ["seed_spread", "null_share"]


def seed_spread(records: list[dict]) -> dict:
    """The fits of ``records`` (at least two, of one search: the same result,
    parameters and budget, different seeds) side by side: per fit its seed, R and count
    within the goal; R's least and largest; per continuous parameter its values (in the
    order of ``records``), their largest over their smallest and how many sit on a bound
    of its range (:func:`~dascs_repro.search.calibration_profile.on_bound`)."""
    if len(records) < 2:
        raise ValueError(f"--records: {len(records)} given, a spread needs at least 2")
    first = records[0]
    for r in records[1:]:
        if (_result(r), r["parameters"]) != (_result(first), first["parameters"]):
            raise ValueError(f"--records: fits of different searches ({_result(first)!r} "
                             f"and {_result(r)!r}, or other parameter ranges)")
        if r["budget"] != first["budget"]:
            raise ValueError(f"--records: fits of different budgets ({first['budget']} and "
                             f"{r['budget']}): the seeds compare at one budget")
    _same_rates(records, "--records")
    seeds = [r["seed"] for r in records]
    if len(set(seeds)) < len(seeds):
        raise ValueError(f"--records: seeds {seeds} repeat: the same fit twice")
    residuals = [r["best_residual"] for r in records]
    space = [Parameter(name, low, high, text)
             for name, (low, high, text) in first["parameters"].items()]
    bounds = [on_bound(r["best"], space) for r in records]
    parameters = {}
    for p in space:
        values = [r["best"][p.name] for r in records]
        parameters[p.name] = {"values": values, "ratio": max(values) / min(values),
                              "on_bound": sum(p.name in b for b in bounds)}
    return {"result": _result(first),
            "fits": [{"seed": r["seed"], "residual": r["best_residual"],
                      "within_goal": r["within_goal"]} for r in records],
            "residual_range": [min(residuals), max(residuals)],
            "parameters": parameters,
            "choices": {k: [r["best"][k] for r in records] for k in first["choices"]}}


def null_share(plain: dict, null: dict, drives: dict) -> dict:
    """R and the count within the goal of the fit without drives (``plain``, result
    :data:`~dascs_repro.search.calibration_space.RESULT`), the null model and the drive
    fit, and ``catalog_share``: (R_plain - R_null) / (R_plain - R_drives), the share of
    the drive fit's gain that the catalog drive gives with no drive value free (1: all
    of it; 0 or less: none; above 1: the catalog drive alone fits better than the free
    one; None if the drive fit gains nothing). The three must be of one seed, one budget
    and one controller config (:func:`_same_rates`): the null model's coarse samples are
    then those of the fit without drives, point by point, and R differs by the drive
    alone. One seed's share is one draw: the drive fits' R differs more between seeds than
    the gain shared here (docs/calibration.md)."""
    for record, expected in ((plain, RESULT), (null, RESULT_NULL), (drives, RESULT_DRIVES)):
        if _result(record) != expected:
            raise ValueError(f"a record of {_result(record)!r} where one of {expected!r} "
                             "is expected")
    named = {"--plain": plain, "--null": null, "--drives": drives}
    for key in ("seed", "budget"):
        values = {name: record[key] for name, record in named.items()}
        if len({str(v) for v in values.values()}) > 1:
            raise ValueError(f"--plain, --null and --drives of different {key}s ({values}): "
                             "the null model compares with fits of its seed and budget")
    _same_rates(list(named.values()), "--plain, --null and --drives")
    r = {name: rec["best_residual"] for name, rec in
         (("plain", plain), ("null", null), ("drives", drives))}
    gain = r["plain"] - r["drives"]
    return {"fits": {name: {"residual": r[name], "within_goal": rec["within_goal"],
                            "seed": rec["seed"]}
                     for name, rec in (("plain", plain), ("null", null), ("drives", drives))},
            "catalog_share": None if gain <= 0 else (r["plain"] - r["null"]) / gain}


#: The controller config a calibration builds on and does not search: the adaptive law's
#: integral rates, from which its proportional rates follow (``proportional_time``).
_FIXED_PREFIX = "controllers.common.integral_rates."


def _same_rates(records: list[dict], names: str) -> None:
    """ValueError unless ``records`` ran with the same integral rates (their best point's
    ``scenario_values``): fits made under different configs (the committed fit without
    drives predates the retune of issue 23, its rates b and c a third of today's) do not
    compare."""
    rates = [{k: v for k, v in r["scenario_values"].items() if k.startswith(_FIXED_PREFIX)}
             for r in records]
    if any(r != rates[0] for r in rates[1:]):
        raise ValueError(f"{names}: fits under different controller configs "
                         f"({_FIXED_PREFIX}*: {rates}); rerun the older one under this "
                         "config")


def _result(record: dict) -> str:
    """The scenario a record's fit becomes; the records written before they named it
    (docs/calibration_record.json) are of :data:`~dascs_repro.search.calibration_space.
    RESULT`."""
    return record.get("result", RESULT)
