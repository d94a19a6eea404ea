"""The files of the frequency-domain check (issue 36, item 5; ``dascs-repro frequency``):
the report, the modal table, the coupling figure, the margins of the committed
comparison's fixed-gain front rows beside their time-domain ones, and the adaptive
controllers' frozen-gain margins beside those of their config rows (docs/frequency.md).
"""

from __future__ import annotations

import csv
import json
from itertools import groupby
from pathlib import Path

from dascs_repro.analysis.frequency_families import adaptive_names, fixed_gain_names
from dascs_repro.analysis.frequency_report import frequency_report, operating_conditions
from dascs_repro.analysis.margin_comparison import compared_rows
from dascs_repro.atomic import atomic_output
from dascs_repro.config.resolve import run_config
from dascs_repro.outputs.coupling_figure import coupling_figure
from dascs_repro.outputs.plotstyle import save
from dascs_repro.text import markdown_table, significant, value_range

__all__ = ["COUPLING_STEM", "COMPARISON_PAGE", "MODAL_TABLE", "FROZEN_TABLE", "MODAL_COLUMNS",
           "FROZEN_COLUMNS", "front_rows", "config_rows", "comparison_markdown",
           "modal_rows", "frozen_rows", "summary_lines", "nominal_runs",
           "write_frequency_check"]

#: Beside the report: the coupling figure (``.png``, ``.pdf``), the comparison page, the
#: modal table and the adaptive controllers' frozen-gain margins (CSV).
COUPLING_STEM, COMPARISON_PAGE = "coupling", "margin_comparison.md"
MODAL_TABLE, FROZEN_TABLE = "modal_table.csv", "frozen_gain_margins.csv"
#: Decimals of the modal table's pose (the circle's cos and sin leave 1e-17 for 0).
POSE_DECIMALS = 9
#: The frozen-gain table's margins: column -> path of keys into a condition's margins.
FROZEN_MARGINS = {
    "gain_margin_exact_hold": ("simultaneous_gain_margin",),
    "gain_margin_solver_step": ("solver_step", "simultaneous_gain_margin"),
    "lag_margin_exact_hold_ms": ("simultaneous_lag_margin_s",),
    "lag_margin_solver_step_ms": ("solver_step", "simultaneous_lag_margin_s"),
    "loop_gain_margin": ("loop_at_a_time", "gain_margin"),
    "loop_phase_margin_deg": ("loop_at_a_time", "phase_margin_deg"),
    "loop_delay_margin_ms": ("loop_at_a_time", "delay_margin_s"),
    "loop_disk_gain_margin": ("loop_at_a_time_disk", "disk_gain_margin"),
    "multiloop_disk_gain_margin": ("multiloop_disk", "disk_gain_margin"),
    "multiloop_disk_phase_margin_deg": ("multiloop_disk", "disk_phase_margin_deg"),
}
#: The columns of the two CSV tables (:func:`modal_rows`, :func:`frozen_rows`).
MODAL_COLUMNS = ["x_m", "y_m", "payload_kg", "j", "modal_mass_kg",
                 "gravity_eigenvalue_per_s2", "gravity_mode_hz", "gravity_mode_kind"]
FROZEN_COLUMNS = ["controller", "gains_time_s", "payload_kg", "time_domain_gain_margin",
                  "time_domain_lag_margin_ms", *FROZEN_MARGINS]
#: The page's two tables: each margin's key in :func:`compared_rows`, its heading, and
#: the factor and unit it is printed in.
MARGINS = (("simultaneous_gain_margin", "gain_margin", "Gain margin (factor)", 1.0, ""),
           ("simultaneous_lag_margin_s", "delay_margin_s",
            "Lag margin (first-order actuator time constant, ms)", 1e3, " ms"))


def front_rows(config: dict, front: str | Path) -> list[dict]:
    """The rows of the comparison CSV ``front`` on the front whose family is of a
    fixed-gain type (:data:`~dascs_repro.analysis.frequency_families.FIXED_GAIN_TYPES`),
    as :func:`csv.DictReader` reads them."""
    fixed = set(fixed_gain_names(config))
    with open(front, newline="") as fh:
        return [r for r in csv.DictReader(fh)
                if r["controller"] in fixed and r["on_front"] == "True"]


def config_rows(front: str | Path, names) -> dict:
    """The row of each controller of ``names`` in the comparison CSV ``front`` whose
    point is the config's own (``overrides`` empty), as :func:`csv.DictReader` reads it;
    a controller without one is left out."""
    with open(front, newline="") as fh:
        return {r["controller"]: r for r in csv.DictReader(fh)
                if r["controller"] in names and json.loads(r["overrides"]) == {}}


def modal_rows(report: dict) -> list[dict]:
    """The modal table, one row per condition and rank j (1-6): the pose (x, y, m, to
    :data:`POSE_DECIMALS`), the payload, the j-th leg-space modal mass (eigenvalue of M,
    ascending) and, a separate list beside it, the plant's j-th mode under gravity
    (K u = lambda M u, ascending: lambda, its frequency, and whether it resonates or
    diverges)."""
    rows = []
    for condition in report["modal_table"]:
        x, y = (round(v, POSE_DECIMALS) + 0.0 for v in condition["pose"][:2])
        for j in range(len(condition["modal_mass_kg"])):
            lam = condition["eigenvalue_per_s2"][j]
            rows.append({"x_m": significant(x), "y_m": significant(y),
                         "payload_kg": f"{condition['payload_kg']:g}", "j": j + 1,
                         "modal_mass_kg": significant(condition["modal_mass_kg"][j]),
                         "gravity_eigenvalue_per_s2": significant(lam),
                         "gravity_mode_hz": significant(condition["mode_frequency_hz"][j]),
                         "gravity_mode_kind": "resonance" if lam > 0 else "divergence"})
    return rows


def frozen_rows(report: dict) -> list[dict]:
    """Per adaptive controller: its time-domain margins (its config row of the
    comparison, where there is one) beside each frozen-gain margin's least over the
    poses, without and with the payload (lag and delay in ms)."""
    rows = []
    for name, entry in report["adaptive_margins"].items():
        time_domain = entry.get("time_domain") or {}
        for loaded in (False, True):
            conditions = [c for c in entry["conditions"] if bool(c["payload_kg"]) == loaded]
            least = _least_over(conditions)
            row = {"controller": name, "gains_time_s": f"{entry['gains_time_s']:g}",
                   "payload_kg": f"{conditions[0]['payload_kg']:g}",
                   "time_domain_gain_margin": significant(
                       time_domain["gain_margin"]) if time_domain else "",
                   "time_domain_lag_margin_ms": significant(
                       time_domain["delay_margin_s"] * 1e3) if time_domain else ""}
            for column, keys in FROZEN_MARGINS.items():
                row[column] = least(*keys, scale=1e3 if column.endswith("_ms") else 1.0)
            rows.append(row)
    return rows


def comparison_markdown(compared: list[dict], front: str | Path) -> str:
    """The page of :func:`compared_rows`' result: per margin, each row's time-domain
    value beside the frequency-domain ones (least over the poses, without and with the
    payload; exact hold and solver step) and the ratio of the least to it."""
    lines = [f"# Frequency-domain margins beside the time-domain ones ({front})", "",
             "Generated by `dascs-repro frequency` (docs/frequency.md). All six actuators "
             "at once; each frequency-domain value the least over the circle's poses; "
             "ratio: the least of the two payload conditions over the time-domain "
             "margin."]
    for key, column, heading, scale, unit in MARGINS:
        header = ["row", "time domain"] + [f"{plant}, {condition}" for plant in
                                           ("exact hold", "solver step")
                                           for condition in ("no payload", "payload",
                                                             "ratio")]
        rows = []
        for row in compared:
            cells = [significant(row["time_domain"][column] * scale) + unit]
            for plant in ("exact_hold", "solver_step"):
                found = row[plant][key]
                cells += [significant(found["without_payload"] * scale) + unit,
                          significant(found["with_payload"] * scale) + unit,
                          significant(found["ratio"])]
            rows.append([f"{row['controller']} {row['candidate']}", *cells])
        lines += ["", f"## {heading}", "",
                  *markdown_table(header, rows, ["left"] + ["right"] * (len(header) - 1))]
    return "\n".join(lines) + "\n"


def summary_lines(report: dict) -> list[str]:
    """The report in a few lines: the modal masses per payload condition (range over the
    poses), and per controller (fixed-gain, then the adaptive ones frozen) each
    margin's least over the conditions, the adaptive ones' time-domain margins beside."""
    lines = []
    for payload in sorted({row["payload_kg"] for row in report["modal_table"]}):
        masses = [row["modal_mass_kg"] for row in report["modal_table"]
                  if row["payload_kg"] == payload]
        lines.append(f"modal masses, payload {payload:g} kg, {len(masses)} poses: "
                     f"{value_range([m for ms in masses for m in ms], unit=' kg')} "
                     f"(lightest {value_range([ms[0] for ms in masses], unit=' kg')})")
    lines += [_margin_line(name, rows) for name, rows in report["margins"].items()]
    for name, entry in report["adaptive_margins"].items():
        time_domain = entry.get("time_domain")
        beside = (f" (time domain, its config row: gain {significant(time_domain['gain_margin'])}"
                  f", lag {significant(time_domain['delay_margin_s'] * 1e3)} ms)"
                  if time_domain else "")
        lines.append(_margin_line(f"{name} frozen at t = {entry['gains_time_s']:g} s",
                                  entry["conditions"]) + beside)
    return lines


def _margin_line(name: str, rows: list[dict]) -> str:
    """One controller's margins, each the least over the conditions ``rows``."""
    least = _least_over(rows)
    return (f"{name}: all legs at once, gain {least('simultaneous_gain_margin')} exact "
            f"hold, {least('solver_step', 'simultaneous_gain_margin')} solver step; lag "
            f"{least('simultaneous_lag_margin_s', scale=1e3)} ms exact hold, "
            f"{least('solver_step', 'simultaneous_lag_margin_s', scale=1e3)} ms solver "
            f"step; loop at a time: gain {least('loop_at_a_time', 'gain_margin')}, phase "
            f"{least('loop_at_a_time', 'phase_margin_deg')} deg, delay "
            f"{least('loop_at_a_time', 'delay_margin_s', scale=1e3)} ms, disk gain "
            f"{least('loop_at_a_time_disk', 'disk_gain_margin')}; multiloop disk gain "
            f"{least('multiloop_disk', 'disk_gain_margin')}, phase "
            f"{least('multiloop_disk', 'disk_phase_margin_deg')} deg")


def nominal_runs(config: dict, sim: str | Path, scenario: str = "paper") -> dict:
    """The metadata of each adaptive controller's run of ``scenario`` in the folder
    ``sim`` (``<sim>/<scenario>/<controller>.json``, as the workflow's ``simulate``
    writes it); FileNotFoundError naming the file and the command that makes it."""
    runs = {}
    for name in adaptive_names(config):
        path = Path(sim) / scenario / f"{name}.json"
        if not path.is_file():
            raise FileNotFoundError(f"{path}: the nominal run of {name} is missing "
                                    f"(make it: snakemake --cores 2 {path})")
        runs[name] = json.loads(path.read_text())
    return runs


def write_frequency_check(config: dict, out: str | Path, front: str | Path,
                          n_poses: int = 4, progress=None, sim: str | Path | None = None
                          ) -> tuple[dict, list[Path]]:
    """Write the frequency-domain check of the ``paper`` scenario, each file atomically.

    Parameters
    ----------
    config : dict
        The validated config.
    out : str or Path
        The report's JSON (:func:`~dascs_repro.analysis.frequency_report.frequency_report`);
        beside it :data:`COUPLING_STEM` ``.pdf``/``.png`` (the first pose, without and
        with the payload, at the report's RGA frequency) and :data:`COMPARISON_PAGE` (the
        :func:`front_rows` of ``front`` by :func:`comparison_markdown`),
        :data:`MODAL_TABLE` (:func:`modal_rows`) and :data:`FROZEN_TABLE`
        (:func:`frozen_rows`; its header only without ``sim``).
    front : str or Path
        The comparison's CSV (``docs/comparison_front.csv``).
    n_poses : int
        Poses along the circle.
    progress : callable, optional
        Called as ``progress(part, done, total)`` as the report begins, when it is done
        and after each family's rows are compared
        (:class:`~dascs_repro.search.harness.Progress`); None: silent.
    sim : str or Path, optional
        The folder of the nominal runs (:func:`nominal_runs`): the adaptive controllers'
        frozen-gain margins, each beside its config row of ``front``
        (:func:`config_rows`); None: none.

    Returns
    -------
    report : dict
        The report written.
    written : list of Path
        The files written.
    """
    progress = progress or (lambda part, done, total: None)
    out = Path(out)
    part = f"frequency report, {2 * n_poses} operating conditions"
    progress(part, 0, 1)
    runs = nominal_runs(config, sim) if sim is not None else {}
    report = frequency_report(config, n_poses=n_poses, runs=runs)
    for name, row in config_rows(front, runs).items():
        report["adaptive_margins"][name]["time_domain"] = {
            "candidate": int(row["candidate"]), "gain_margin": float(row["gain_margin"]),
            "delay_margin_s": float(row["delay_margin_s"])}
    with atomic_output(out) as tmp:
        tmp.write_text(json.dumps(report, indent=2, allow_nan=False) + "\n")
    progress(part, 1, 1)
    tables = [(out.parent / MODAL_TABLE, modal_rows(report), MODAL_COLUMNS),
              (out.parent / FROZEN_TABLE, frozen_rows(report), FROZEN_COLUMNS)]
    for path, table, columns in tables:
        with atomic_output(path) as tmp, tmp.open("w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=columns)
            writer.writeheader()
            writer.writerows(table)

    first = report["rga"][:2]  # the first pose without and with the payload
    models = operating_conditions(run_config(config, "paper", first[0]["controller"]), 1)
    written = [out, *save(coupling_figure(models, [r["frequency_rad_s"] for r in first]),
                          out.parent / COUPLING_STEM)]

    rows, compared = sorted(front_rows(config, front), key=_family), []
    for _, family in groupby(rows, key=_family):  # a family at a time: a progress line each
        compared += compared_rows(config, list(family), n_poses=n_poses)
        progress("margin comparison, front rows", len(compared), len(rows))
    page = out.parent / COMPARISON_PAGE
    with atomic_output(page) as tmp:
        tmp.write_text(comparison_markdown(compared, front))
    return report, [*written, page, *(path for path, _, _ in tables)]


def _family(row: dict) -> str:
    return row["controller"]


def _least_over(rows: list[dict]):
    """A function printing the least over the conditions ``rows`` of the margin at a
    path of keys into each row (None, an infinite margin, counts as the largest)."""
    def least(*keys: str, scale: float = 1.0) -> str:
        values = []
        for row in rows:
            for key in keys:
                row = row[key]
            values.append(float("inf") if row is None else row)
        return significant(min(values) * scale)
    return least
