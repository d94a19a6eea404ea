"""The fair comparison (issue 24): every controller family at its best for the same
robustness, searched alike (config ``comparison``; `make compare`).

For each family (a controller of the config and the parameters of its own that the
config lists, each on a log range) the candidates are the config's own point and
``comparison.samples`` seeded Latin-hypercube points of those ranges. Every candidate is
measured the same way, in phases through the search harness (parallel,
checkpointed, with a progress line):

1. the nominal scenario (``tuning.scenario``): ATE = mean over the legs of mean |q_e|,
   MTE = max over the legs of max |q_e| (mm; also after the payload), and whether it
   passes the robustness set of the tuning (``tuning.robustness`` judged by
   ``tuning.growth_check``) but ``comparison.skip_members`` (the actuator-lag member,
   whose place the delay margin takes);
2. the delay margin of each robust candidate, 3. its gain margin, and its lag margin
   (:func:`~dascs_repro.search.stability_margins.bisect_margins`, config ``margins``; the
   fixed-gain loops' bisections start around their frequency-domain margins,
   :mod:`dascs_repro.search.margin_starts`; the lag is kept in the record);
4. if the config has ``comparison.refine``: each of its families' best at each of its
   levels (a delay and a gain margin) refined by a pattern search
   (:mod:`dascs_repro.search.refinement`); each refined point is a candidate (source
   "refined") measured as the others, 5. the front check, and the replay: every front
   candidate rerun at its delay and at its gain margin as credited, under every
   condition (issue 36).

With ``comparison.effort`` (issue 37) instead of ``samples``, ``samples_by_family``,
``by_hand`` and ``refine``: every family's samples come from the budget rule of
:mod:`dascs_repro.search.effort`, no point is by hand, phase 4 is the multistart of
:mod:`dascs_repro.search.equal_effort` at every level and objective, and the table has
the MTE front (``on_front_mte``) and the nominal run's effort (``effort_hf_n``) beside.
A family may be a variant of a controller (``comparison.variants``: its controller and
fixed config values, e.g. DASCS with beta = 0 as an ablation).

The fronts and the matched-margin table are :mod:`dascs_repro.analysis.fronts`.
"""

from __future__ import annotations

import json
import math
import sys
from typing import NamedTuple

import pandas as pd
from scipy.stats import qmc

from dascs_repro.analysis.fronts import best_candidate, front
from dascs_repro.config.overrides import apply_overrides
from dascs_repro.config.resolve import run_config
from dascs_repro.search.comparison_config import check_comparison, with_comparison
from dascs_repro.search.effort import budgets
from dascs_repro.search.equal_effort import refine_with_effort
from dascs_repro.search.executors import open_executor
from dascs_repro.search.harness import Checkpoint, Progress, Search, config_sections
from dascs_repro.search.margin_starts import predicted_margins
from dascs_repro.search.objective import (effort_n, judged_run, member_scenarios, run_member,
                                         tracking_errors_mm)
from dascs_repro.search.refinement import pattern_search
from dascs_repro.search.stability_margins import (MARGINS, bisect_margins, margin_settings,
                                                  replayed, survives, with_verified)

__all__ = ["COLUMNS", "EFFORT_COLUMNS", "Candidate", "check_comparison", "candidates",
           "runs_as", "with_comparison", "candidate_config", "nominal_and_robust", "compare"]

#: The columns of comparison_front.csv (docs/data-contracts.md).
COLUMNS = ["controller", "candidate", "overrides", "robust", "ate_mm", "mte_mm",
           "delay_margin_s", "gain_margin", "on_front", "ate_after_mm", "mte_after_mm",
           "source", "failure"]
#: ... and under ``comparison.effort``: the MTE front and the nominal run's effort (the
#: largest leg's RMS force above ``metrics.effort_cutoff_hz``, N; issue 23's effort).
EFFORT_COLUMNS = COLUMNS + ["on_front_mte", "effort_hf_n"]
#: The margins measured of every robust candidate, in this order: the delay and the gain
#: margin, the fronts' and the verdicts' axes, then the lag margin, a second column
#: (issue 36) that the record keeps.
MEASURED_MARGINS = ("delay", "gain", "lag")
#: The replay (issue 36): each front candidate rerun at each of these margins as credited
#: (its table column), under every condition of ``margins.conditions``.
REPLAYED = {"delay": "delay_margin_s", "gain": "gain_margin"}
#: The front check: each front candidate rerun at these factors on its delay margin
#: should survive (below 1) and fail (above 1), if the margin is an edge and not a gap.
FRONT_CHECK_FACTORS = (0.8, 1.25)


class Candidate(NamedTuple):
    """One candidate of the comparison: a point of a family (a controller of the config),
    ``index`` its number in the family, ``overrides`` the config values it sets (dotted
    key -> value), ``source`` where it comes from ("config", "sample", "by hand",
    "refined")."""

    controller: str
    index: int
    overrides: dict
    source: str

    @property
    def label(self) -> str:
        """``controller/index``: the candidate's name in the record and the front check."""
        return f"{self.controller}/{self.index}"


def candidates(config: dict) -> list[Candidate]:
    """Every :class:`Candidate` of the comparison: per family, index 0
    is the config's own point (no override, source "config"; under ``comparison.effort``,
    which has no point by hand, only for the families of ``baseline_pick.references``,
    the paper's controllers as configured, against whose margins the pick is made: they
    are not starts of the search, and the record counts them), then
    ``comparison.samples`` (or the family's ``samples_by_family``, or its budget's under
    ``comparison.effort``) Latin-hypercube points on the log ranges (seeded by
    ``comparison.seed`` and the family's order; "sample"), then the family's points of
    ``comparison.by_hand`` ("by hand": e.g. a PID tuned by hand, measured the same way)."""
    spec = config["comparison"]
    allotted = budgets(spec) if "effort" in spec else {}
    found = []
    references = spec.get("baseline_pick", {}).get("references", ())
    for k, (controller, params) in enumerate(spec["families"].items()):
        if not allotted or controller in references:
            found.append(Candidate(controller, 0, {}, "config"))
        names = list(params)
        n = (allotted[controller].samples if allotted else
             spec.get("samples_by_family", {}).get(controller, spec["samples"]))
        unit = qmc.LatinHypercube(d=len(names), seed=spec["seed"] + k).random(n)
        for i, row in enumerate(unit, start=1):
            overrides = {}
            for name, u in zip(names, row):
                low, high = params[name]["range"]
                value = float(math.exp(math.log(low) + u * (math.log(high) - math.log(low))))
                overrides.update({key: value for key in params[name]["keys"]})
            found.append(Candidate(controller, i, overrides, "sample"))
        own = [p for p in spec.get("by_hand", []) if p["controller"] == controller]
        for i, point in enumerate(own, start=n + 1):
            found.append(Candidate(controller, i, dict(point["overrides"]), "by hand"))
    return found


#: The config sections a candidate's runs read (phase 1's nominal run and robustness set,
#: the margins' runs): its jobs hold these and no more, so that editing any other (a
#: study, the Monte Carlo, the comparison's own sample count) keeps the checkpoint valid.
RUN_READS = ("plant", "solver", "controllers", "metrics", "tuning", "margins")


def candidate_config(config: dict, overrides: dict) -> dict:
    """The config a candidate runs with: of ``config`` the sections :data:`RUN_READS`
    and the scenarios its runs vary (``tuning.scenario``, ``margins.scenario``)
    (:func:`~dascs_repro.search.harness.config_sections`), with its overrides."""
    used = {config["tuning"]["scenario"], config["margins"]["scenario"]}
    lean = config_sections(config, *RUN_READS, scenarios=sorted(used))
    return apply_overrides(lean, overrides, "comparison.candidate")


def runs_as(spec: dict, family: str) -> tuple[str, dict]:
    """The controller a family's candidates run and the config values its variant fixes
    (``comparison.variants``; a family that is a controller: itself, none)."""
    variant = spec.get("variants", {}).get(family)
    return (family, {}) if variant is None else (variant["controller"], variant["fixed"])


def _candidate_run(config: dict, family: str, overrides: dict) -> tuple[dict, str]:
    """The config and controller of a candidate of ``family`` with ``overrides``. Under
    ``comparison.effort`` its ``controllers`` hold only the controller it runs and
    ``common``, the paper's controllers' shared gains: an edit to another controller keeps
    its jobs' keys (the committed protocol's jobs keep the whole section, as its
    checkpoint was keyed)."""
    controller, fixed = runs_as(config["comparison"], family)
    if "effort" in config["comparison"]:
        config = {**config, "controllers": {
            name: entry for name, entry in config["controllers"].items()
            if name in (controller, "common")}}
    return candidate_config(config, {**fixed, **overrides}), controller


def nominal_and_robust(args) -> dict:
    """Phase 1 of one candidate: its errors on the nominal scenario and its verdict on
    the rest of the robustness set but the members ``skipped`` (stopping at the first
    member that fails)."""
    config, controller, skipped = args
    tuning, growth = config["tuning"], config["tuning"]["growth_check"]
    rc = run_config(config, tuning["scenario"], controller)
    run = judged_run(rc, growth["window"], growth, config["metrics"]["effort_cutoff_hz"])
    if run.series is None:
        return {"robust": False, "failure": f"nominal: {run.failure}"}
    whole = tracking_errors_mm(run.series)
    after = tracking_errors_mm(run.series, (rc["payload"] or {}).get("time", math.inf))
    errors = {"ate_mm": whole[0], "mte_mm": whole[1],
              "ate_after_mm": None if after is None else after[0],
              "mte_after_mm": None if after is None else after[1],
              "effort_hf_n": effort_n(run.series, config["metrics"]["effort_cutoff_hz"])}
    failure = f"nominal: {run.failure}" if run.failure else ""
    for name, scenario in member_scenarios(config).items():
        if failure:
            break
        if name != "nominal" and name not in skipped:
            result = run_member(config, name, scenario, controller)
            failure = f"{name}: {result.failure}" if result.failure else ""
    return {**errors, "robust": not failure, "failure": failure}


def compare(config: dict, workers: int = 2, executor: str = "local", checkpoint=None,
            stream=sys.stderr) -> tuple[pd.DataFrame, dict]:
    """Every candidate measured; the table of :data:`COLUMNS` (:data:`EFFORT_COLUMNS`
    under ``comparison.effort``) and the record (settings, every margin bisection's runs,
    the front check, phase 4's searches and, under ``effort``, each family's budget and
    what it used)."""
    spec = config["comparison"]
    found = candidates(config)
    runs = {c.label: _candidate_run(config, c.controller, c.overrides) for c in found}
    progress = Progress(stream)
    rows = []
    with open_executor(executor, workers) as pool:
        search = Search(pool, Checkpoint(checkpoint))

        def show(i, result):
            rows.append(result)
            robust = [r["ate_mm"] for r in rows if r["robust"]]
            progress("candidates on the robustness set", len(rows), len(found),
                     f"{len(robust)} robust" + (f", least ATE {min(robust):.4g} mm"
                                                if robust else ""))

        skipped = tuple(spec["skip_members"])
        search.map(nominal_and_robust, [(*runs[c.label], skipped) for c in found],
                   on_result=show)
        robust = {c.label: runs[c.label] for c, r in zip(found, rows) if r["robust"]}
        margins = {label: {} for label in robust}

        def measure(subjects):
            predicted = predicted_margins(subjects, MEASURED_MARGINS)
            for margin in MEASURED_MARGINS:
                done = bisect_margins(subjects, (margin,), config["margins"], search,
                                      progress, f"{margin} margins of the robust candidates",
                                      predicted)
                for label, result in done.items():
                    margins.setdefault(label, {})[margin] = result[margin]

        measure(robust)
        coarse = _table(found, rows, margins)
        if "effort" in spec:
            refined, refinement = _refine_with_effort(config, coarse, search, progress)
        else:
            refined, refinement = _refine(config, coarse, search, progress)
        new = [c.label for c in refined]
        runs.update({c.label: _candidate_run(config, c.controller, c.overrides)
                     for c in refined})
        found = found + refined
        rows += search.map(nominal_and_robust, [(*runs[c.label], skipped) for c in refined])
        measure({c.label: runs[c.label] for c, r in zip(found, rows)
                 if c.label in new and r["robust"]})
        _credit_levels(margins, refinement, new)
        labels = [c.label for c in found]
        checked = _front_check(_table(found, rows, margins), labels, runs, search, progress)
        replay = _replay(_table(found, rows, margins), labels, runs,
                         config["margins"]["conditions"], search, progress)
    table = _table(found, rows, margins)
    record = {"settings": {"comparison": spec,
                           "margins": margin_settings(config["margins"], MEASURED_MARGINS,
                                                      predicted=True),
                           "robustness": config["tuning"]["robustness"],
                           # each candidate's base: its overrides set only what it searches
                           "controllers": config["controllers"]},
              "margins": margins, "front_check": checked, "replay": replay,
              "refinement": refinement}
    if "effort" not in spec:
        return table[COLUMNS], record
    table["on_front_mte"] = front(table, "mte_mm")
    record["effort"] = _effort_used(spec, found, refinement)
    return table[EFFORT_COLUMNS], record


def _credit_levels(margins: dict, refinement: list, new: list[str]) -> None:
    """Each new refined end's margins with the level its search checked it at (it
    survived that delay and that gain under every condition:
    :func:`~dascs_repro.search.stability_margins.with_verified`), so that a point found at
    a level is credited with it; an end two levels found takes each margin's larger."""
    for entry in refinement:
        label = entry.get("result")
        if label not in new or label not in margins:
            continue
        for margin, value in (("delay", entry["delay_margin_s"]), ("gain", entry["gain_margin"])):
            margins[label][margin] = with_verified(margins[label][margin], value)


def _refine_with_effort(config: dict, table: pd.DataFrame, search: Search,
                        progress: Progress) -> tuple[list[Candidate], list]:
    """Phase 4 under ``comparison.effort``
    (:func:`~dascs_repro.search.equal_effort.refine_with_effort`): each multistart's best
    end a candidate (source "refined") unless the table or an earlier end has its point;
    each record entry names its end (``result``)."""
    def probe(family, delay, gain, measure, step):
        return _Refinement(config, search, family, delay, gain, progress, step, measure)

    ends, record = refine_with_effort(config["comparison"], table, probe, progress)
    next_index = table.groupby("controller")["candidate"].max().to_dict()
    known = {(c, o): f"{c}/{i}" for c, i, o in zip(table["controller"], table["candidate"],
                                                   table["overrides"])}
    found = []
    for family, overrides in ends:
        key = (family, json.dumps(overrides, sort_keys=True))
        if key not in known:
            next_index[family] += 1
            found.append(Candidate(family, next_index[family], overrides, "refined"))
            known[key] = found[-1].label
    for entry in record:
        if "best_overrides" in entry:
            entry["result"] = known[(entry["family"], entry.pop("best_overrides"))]
    return found, record


def _effort_used(spec: dict, found: list[Candidate], refinement: list) -> dict:
    """Per family: its budget by the rule of ``comparison.effort``, the samples it got,
    the points each multistart measured and left unspent (less than a poll), the fresh
    points measured to find starts, the points checked, the fewest starts of its
    multistarts, and the levels whose best end is on a range bound (its parameters
    there: widen their ranges)."""
    used = {}
    for family, budget in budgets(spec).items():
        searches = [e for e in refinement if e["family"] == family]
        used[family] = {
            "parameters": budget.parameters, "samples_budget": budget.samples,
            "samples": sum(c.source == "sample" for c in found if c.controller == family),
            "config": sum(c.source == "config" for c in found if c.controller == family),
            "by_hand": sum(c.source == "by hand" for c in found if c.controller == family),
            "evaluations_budget": budget.evaluations,
            "evaluations": {_level(e): e["used"] for e in searches},
            "unspent": {_level(e): e["unspent"] for e in searches},
            "screened": sum(e["screened"] for e in searches),
            "best_on_bound": {_level(e): e["searches"][e["best"]]["on_bound"]
                              for e in searches
                              if e["best"] is not None and e["searches"][e["best"]]["on_bound"]},
            "checks": sum(e["checks"] for e in searches),
            "starts": min((len(e["searches"]) for e in searches), default=0)}
    return {"rule": spec["effort"]["rule"], "families": used}


def _level(entry: dict) -> str:
    """A multistart's level and objective, as the record names them."""
    return (f"{entry['delay_margin_s'] * 1e3:g} ms, {entry['gain_margin']:g}, "
            f"{entry['objective']}")


def _refine(config: dict, table: pd.DataFrame, search: Search,
            progress: Progress) -> tuple[list[Candidate], list]:
    """Phase 4: for each level ``[delay margin, gain margin]`` of ``comparison.refine``
    and each of its families, the family's best robust candidate there refined by
    :func:`~dascs_repro.search.refinement.pattern_search` (:class:`_Refinement`). The
    refined points that are new, as candidates, and the record of every search."""
    spec = config["comparison"].get("refine")
    if not spec:
        return [], []
    next_index = table.groupby("controller")["candidate"].max().to_dict()
    known = {(c, o): f"{c}/{i}" for c, i, o in zip(table["controller"], table["candidate"],
                                                   table["overrides"])}
    found, record = [], []
    levels = [(d, g, f) for d, g in spec["levels"] for f in spec["families"]]
    for done, (delay, gain, family) in enumerate(levels):
        entry = {"family": family, "delay_margin_s": delay, "gain_margin": gain}
        start = best_candidate(table, [family], "ate_mm", delay, gain)
        if start is None:
            record.append({**entry, "start": None})
            continue
        refinement = _Refinement(config, search, family, delay, gain, progress,
                                 (done, len(levels)))
        result = refinement.run(start, spec)
        begun = f"{family}/{int(start['candidate'])}"
        chosen = json.dumps(refinement.overrides(result["point"]), sort_keys=True)
        if result["moves"] and (family, chosen) not in known:
            next_index[family] += 1
            found.append(Candidate(family, next_index[family], json.loads(chosen), "refined"))
            known[(family, chosen)] = found[-1].label
        label = known[(family, chosen)] if result["moves"] else begun
        record.append({**entry, "start": begun, "result": label,
                       **{k: result[k] for k in ("ate_mm", "converged", "moves", "path")}})
        progress("refinements", done + 1, len(levels),
                 f"{refinement.level}: ATE {start['ate_mm']:.4g} -> {result['ate_mm']:.4g} mm")
    return found, record


class _Refinement:
    """One search of phase 4: ``family``'s best candidate at the level (``delay`` s,
    ``gain``) refined, its two measurements through ``search`` (parallel, checkpointed).

    A move's ``measure`` (ATE, or MTE) is from its nominal run (the rest of the robustness
    set skipped); a move holds if it passes the robustness set (but
    ``comparison.skip_members``) and survives both margins of the level. ``step`` is
    (this search's number, the number of searches), for the progress line.
    """

    def __init__(self, config: dict, search: Search, family: str, delay: float, gain: float,
                 progress: Progress, step: tuple[int, int], measure: str = "ate_mm"):
        self.config, self.search, self.family = config, search, family
        self.controller, self.fixed = runs_as(config["comparison"], family)
        self.delay, self.gain, self.measure = delay, gain, measure
        self.params = config["comparison"]["families"][family]
        self.ranges = {name: tuple(p["range"]) for name, p in self.params.items()}
        self.progress, self.step = progress, step
        self.level = f"{family} at delay margin >= {delay * 1e3:g} ms, gain margin >= {gain:g}"

    def run(self, start: pd.Series, spec: dict) -> dict:
        """:func:`~dascs_repro.search.refinement.pattern_search` from the table row
        ``start``."""
        return pattern_search(self.point_of(start), float(start["ate_mm"]), self.ranges,
                              self.errors, self.holds, spec, self.report)

    def point_of(self, row: pd.Series) -> dict:
        """The parameters of table row ``row``: its overrides, the config's values (with
        the variant's fixed ones) for the parameters it leaves."""
        given = json.loads(row["overrides"])
        base = apply_overrides(self.config, self.fixed, "comparison.variants")
        return {name: given.get(p["keys"][0], _value(base, p["keys"][0]))
                for name, p in self.params.items()}

    def overrides(self, point: dict) -> dict:
        """The config values of ``point`` (parameter name -> value): each of its keys."""
        return {key: v for name, v in point.items() for key in self.params[name]["keys"]}

    def errors(self, points: list[dict]) -> list:
        """Each point's nominal measure, mm (None: the nominal run failed)."""
        nominal_only = tuple(m for m in self.config["tuning"]["robustness"] if m != "nominal")
        jobs = [(self._config(p), self.controller, nominal_only) for p in points]
        return [r.get(self.measure) if r["robust"] else None
                for r in self.search.map(nominal_and_robust, jobs)]

    def holds(self, points: list[dict]) -> list[bool]:
        """Whether each point passes the robustness set and survives both margins under
        every condition of ``margins.conditions``; the margin runs, the costly ones (60 s
        each), only for the points that pass the set, one condition after the other
        for the points still holding (in config order, as a margin's verdict stops at its
        first failing condition). Each is the job a bisection makes at that value
        (:func:`~dascs_repro.search.stability_margins.survives` with its condition), so
        that a bisection of the end passing through the level's value replays it."""
        cfgs = [self._config(p) for p in points]
        skipped = tuple(self.config["comparison"]["skip_members"])
        alive = {k for k, r in enumerate(self.search.map(
            nominal_and_robust, [(c, self.controller, skipped) for c in cfgs])) if r["robust"]}
        for condition in self.config["margins"]["conditions"]:
            jobs = [(k, (cfgs[k], self.controller, MARGINS[m], v, condition))
                    for k in sorted(alive) for m, v in (("delay", self.delay), ("gain", self.gain))]
            failures = self.search.map(survives, [job for _, job in jobs])
            alive -= {k for (k, _), failure in zip(jobs, failures) if failure}
        return [k in alive for k in range(len(points))]

    def report(self, text: str) -> None:
        """The progress line of a step of this search."""
        done, total = self.step
        self.progress("refinements", done, total, f"{self.level}: {text}")

    def _config(self, point: dict) -> dict:
        """The config of ``point``'s runs: that of the candidate it would be."""
        return _candidate_run(self.config, self.family, self.overrides(point))[0]


def _value(config: dict, key: str):
    """The config's value at dotted ``key``."""
    node = config
    for part in key.split("."):
        node = node[part]
    return node


def _table(found, rows, margins) -> pd.DataFrame:
    """The rows of comparison_front.csv, with the fronts (by the delay margin)."""
    table = pd.DataFrame([{
        "controller": c.controller, "candidate": c.index,
        "overrides": json.dumps(c.overrides, sort_keys=True),
        "robust": r["robust"], "ate_mm": r.get("ate_mm"), "mte_mm": r.get("mte_mm"),
        "delay_margin_s": margins.get(c.label, {}).get("delay", {}).get("margin"),
        "gain_margin": margins.get(c.label, {}).get("gain", {}).get("margin"),
        "ate_after_mm": r.get("ate_after_mm"), "mte_after_mm": r.get("mte_after_mm"),
        "source": c.source, "failure": r["failure"], "effort_hf_n": r.get("effort_hf_n")}
        for c, r in zip(found, rows)])
    table["on_front"] = front(table)
    return table


def _front_check(table, labels, runs, search, progress) -> dict:
    """Every front candidate (``runs``: label -> its config and controller) rerun at
    :data:`FRONT_CHECK_FACTORS` times its delay margin: ``{label: {factor: failure or
    ""}}``."""
    on = [(label, row) for label, (_, row) in zip(labels, table.iterrows()) if row["on_front"]]
    jobs = [(*runs[label], MARGINS["delay"], f * row["delay_margin_s"])
            for label, row in on for f in FRONT_CHECK_FACTORS]
    verdicts = search.map(survives, jobs)
    progress("front check", len(on), len(on))
    n = len(FRONT_CHECK_FACTORS)
    return {label: {f"{f:g}": verdicts[k * n + j] for j, f in enumerate(FRONT_CHECK_FACTORS)}
            for k, (label, _) in enumerate(on)}


def _replay(table, labels, runs, conditions, search, progress) -> dict:
    """Every front candidate (``runs``: label -> its config and controller) rerun at each
    margin of :data:`REPLAYED` as credited, under each of ``conditions``: ``{label:
    {margin: {condition: {value, failure, max_error_mm}}}}``
    (:func:`~dascs_repro.search.stability_margins.replayed`)."""
    jobs = [(label, margin, condition, float(row[column]))
            for label, (_, row) in zip(labels, table.iterrows()) if row["on_front"]
            for margin, column in REPLAYED.items() if pd.notna(row[column])
            for condition in conditions]
    found = search.map(replayed, [(*runs[label], MARGINS[margin], value, condition)
                                  for label, margin, condition, value in jobs])
    out = {}
    for (label, margin, condition, value), result in zip(jobs, found):
        out.setdefault(label, {}).setdefault(margin, {})[condition] = {"value": value,
                                                                       **result}
    progress("replay of the front at its margins", len(out), len(out))
    return out
