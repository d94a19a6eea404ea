"""Stored baselines of the metrics, and the comparison CI runs against them (issue #6).

A baseline is the metrics table (:mod:`dascs_repro.analysis.metrics`) of one default run,
``tests/baselines/{scenario}/{controller}.csv``, written by :func:`update_baselines` in
the same exact round-trip CSV format as ``results/metrics``. ``tests/baselines/
manifest.json`` records for every run the resolved run config
(:func:`dascs_repro.config.resolve.run_config`), its hash, and the package versions of the
simulation, plus the metrics settings (``config["metrics"]``) and their hash.

:func:`compare_baselines` compares fresh metrics with the baselines value by value,
with the per-group tolerances of ``tests/baselines/tolerances.yaml``; a missing or extra
run, quantity or statistic is a violation. A changed run config or package version is
reported beside the values, because it explains why numbers moved.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from dascs_repro.analysis.metrics import EXACT_COLUMNS, read_metrics, write_metrics
from dascs_repro.atomic import atomic_output
from dascs_repro.config.resolve import run_config
from dascs_repro.errors import ConfigError
from dascs_repro.text import markdown_table, sha256_digest

__all__ = [
    "BaselineError", "EXACT_STATISTICS", "MANIFEST", "TOLERANCES", "RunProvenance",
    "Comparison", "run_keys", "config_hash", "read_tolerances", "compare_tables",
    "compare_baselines", "update_baselines", "format_comparison",
]

#: Manifest file name inside the baselines folder.
MANIFEST = "manifest.json"
#: Tolerance file name inside the baselines folder.
TOLERANCES = "tolerances.yaml"
#: Metrics columns compared for equality, never with a tolerance.
EXACT_STATISTICS = EXACT_COLUMNS
OK, VIOLATION = "OK", "VIOLATION"
#: Kind of group -> key of a tolerance entry that names groups of that kind.
_GROUP_KEYS = {"quantity": "quantities", "statistic": "statistics"}
_KEYS = ["quantity", "statistic"]
_SPREAD_COLUMNS = ("max_abs_change", "max_rel_change", "max_change_per_tol")
_CELL_COLUMNS = ("run", "quantity", "statistic", "baseline", "now", "difference",
                 "tolerance", "status", "note", "quantity_group", "statistic_group")


class BaselineError(ConfigError):
    """Baseline, manifest or tolerance files that cannot be used; the message says why."""


@dataclass(frozen=True)
class RunProvenance:
    """Where the numbers of one run came from, baseline against now.

    ``config_changes`` lists ``key: old -> new`` for every key of the resolved run config
    that differs from the baseline's; ``stale`` is True when the fresh results were
    simulated with a run config other than the current one.
    """

    run: str
    baseline_hash: str | None
    now_hash: str
    stale: bool
    config_changes: tuple[str, ...]
    version_changes: tuple[str, ...]


@dataclass(frozen=True)
class Comparison:
    """Outcome of a baseline comparison.

    ``values`` has one row per compared cell (run × quantity × statistic) and one per
    run missing on either side, columns ``run quantity statistic baseline now
    difference tolerance status note quantity_group statistic_group``.
    ``metrics_settings_changes`` lists ``key: old -> new`` of ``config["metrics"]``
    against the baselines'; ``ignored`` names metrics files of runs not in the config.
    """

    values: pd.DataFrame
    provenance: tuple[RunProvenance, ...]
    metrics_settings_changes: tuple[str, ...] = field(default=())
    ignored: tuple[str, ...] = field(default=())

    @property
    def violations(self) -> pd.DataFrame:
        """Rows of ``values`` whose status is VIOLATION."""
        return self.values[self.values["status"] == VIOLATION]

    @property
    def passed(self) -> bool:
        """No violating value and no run with stale results."""
        return self.violations.empty and not any(p.stale for p in self.provenance)


def run_keys(config: dict) -> list[str]:
    """``"{scenario}/{controller}"`` of every run of ``config``, in config order."""
    return [f"{s}/{c}" for s, sc in config["scenarios"].items() for c in sc["controllers"]]


def config_hash(value) -> str:
    """``"sha256:<hex>"`` of the canonical JSON of ``value`` (sorted keys, no spaces)."""
    return sha256_digest(value, json_options={"sort_keys": True, "separators": (",", ":"),
                                              "allow_nan": False})


def read_tolerances(path: str | os.PathLike) -> pd.DataFrame:
    """Read ``tolerances.yaml`` into one row per (quantity, statistic).

    Parameters
    ----------
    path : path-like
        YAML with ``quantity_groups`` and ``statistic_groups`` (name -> list of names)
        and ``tolerances``, a list of ``{quantities, statistics, rel, abs}`` whose
        ``quantities``/``statistics`` are group names (or lists of them).

    Returns
    -------
    tolerances : DataFrame
        Columns ``quantity statistic quantity_group statistic_group rel abs``.

    Raises
    ------
    BaselineError
        Unknown group or key, a negative or non-finite tolerance, or a (quantity,
        statistic) pair that two entries cover.
    """
    try:
        with open(path) as fh:
            spec = yaml.safe_load(fh)
    except FileNotFoundError:
        raise BaselineError(f"tolerance file {path} not found") from None
    where = f"tolerance file {path}"
    groups = {kind: spec.get(f"{kind}_groups") or {} for kind in _GROUP_KEYS}
    rows = []
    for n, entry in enumerate(spec.get("tolerances") or []):
        unknown = set(entry) - {*_GROUP_KEYS.values(), "rel", "abs"}
        if unknown:
            raise BaselineError(f"{where}: tolerances[{n}] has unknown key(s) {sorted(unknown)}")
        bounds = {k: float(entry.get(k, math.nan)) for k in ("rel", "abs")}
        if not all(math.isfinite(v) and v >= 0 for v in bounds.values()):
            raise BaselineError(f"{where}: tolerances[{n}] needs rel and abs, finite and >= 0")
        members = {kind: _group_members(groups[kind], entry.get(key), f"{where}: tolerances[{n}]")
                   for kind, key in _GROUP_KEYS.items()}
        rows += [{"quantity": q, "statistic": s, "quantity_group": qg, "statistic_group": sg,
                  **bounds}
                 for q, qg in members["quantity"] for s, sg in members["statistic"]]
    table = pd.DataFrame(rows, columns=["quantity", "statistic", "quantity_group",
                                        "statistic_group", "rel", "abs"])
    twice = table[table.duplicated(_KEYS, keep=False)]
    if not twice.empty:
        pairs = sorted({f"{q}/{s}" for q, s in zip(twice["quantity"], twice["statistic"])})
        raise BaselineError(f"{where}: more than one tolerance for {', '.join(pairs)}")
    return table


def compare_tables(baseline: dict[str, pd.DataFrame], now: dict[str, pd.DataFrame],
                   tolerances: pd.DataFrame, expected: Iterable[str] = ()) -> pd.DataFrame:
    """Compare metrics tables run by run, cell by cell.

    Parameters
    ----------
    baseline, now : dict of str to DataFrame
        Metrics tables (:func:`dascs_repro.analysis.metrics.read_metrics`) by run key.
    tolerances : DataFrame
        From :func:`read_tolerances`.
    expected : iterable of str, optional
        Runs that must be on both sides even if on neither (the config's runs).

    Returns
    -------
    values : DataFrame
        The ``values`` of :class:`Comparison`: runs in baseline order, then the others.

    Raises
    ------
    BaselineError
        A numeric cell present on both sides has no tolerance.

    Notes
    -----
    A numeric cell passes if ``|now - baseline| <= abs + rel·|baseline|``; NaN equals
    NaN only. :data:`EXACT_STATISTICS` must be equal. A cell, quantity, statistic or
    run present on one side only is a violation.
    """
    frames = []
    for run in dict.fromkeys([*baseline, *now, *expected]):
        if run in baseline and run in now:
            frames.append(_compare_run(run, baseline[run], now[run], tolerances))
        else:
            missing = [f"no {name}" for name, side in (("baseline", baseline),
                                                      ("fresh metrics", now)) if run not in side]
            frames.append(pd.DataFrame([{"run": run, "quantity": "*", "statistic": "*",
                                         "status": VIOLATION,
                                         "note": "run: " + ", ".join(missing)}]))
    return pd.concat(frames, ignore_index=True).reindex(columns=list(_CELL_COLUMNS))


def compare_baselines(config: dict, metrics_dir: str | os.PathLike, sim_dir: str | os.PathLike,
                      baselines_dir: str | os.PathLike,
                      tolerances_path: str | os.PathLike | None = None) -> Comparison:
    """Compare the fresh metrics of every run of ``config`` with the stored baselines.

    Parameters
    ----------
    config : dict
        The validated pipeline config; its runs are the expected set.
    metrics_dir, sim_dir : path-like
        ``results/metrics`` and ``results/sim`` (metrics, and the run metadata that
        holds the simulated run config and package versions).
    baselines_dir : path-like
        ``tests/baselines``.
    tolerances_path : path-like, optional
        Default ``{baselines_dir}/tolerances.yaml``.

    Raises
    ------
    BaselineError
        No manifest, or an unusable tolerance file.
    """
    baselines_dir = Path(baselines_dir)
    manifest = _read_manifest(baselines_dir)
    if manifest is None:
        raise BaselineError(f"{baselines_dir / MANIFEST} not found: write the baselines with "
                            "`make baselines-update` (docs/baselines.md)")
    tolerances = read_tolerances(tolerances_path or baselines_dir / TOLERANCES)
    stored = {run: _read_table(path) for run, path in _baseline_files(baselines_dir).items()}
    keys = run_keys(config)
    fresh, meta = {}, {}
    for run in keys:
        path = Path(metrics_dir) / f"{run}.csv"
        if path.is_file():
            fresh[run] = _read_table(path)
            meta[run] = _read_meta(Path(sim_dir) / f"{run}.json")
    ignored = tuple(sorted(str(p) for p in Path(metrics_dir).glob("*/*.csv")
                           if _run_of(p) not in keys))
    return Comparison(
        values=compare_tables(stored, fresh, tolerances, expected=keys),
        provenance=tuple(_provenance(config, run, manifest["runs"].get(run), meta[run])
                         for run in keys if run in fresh),
        metrics_settings_changes=tuple(
            f"{k}: {a!r} -> {b!r}"
            for k, a, b in _differences(manifest.get("metrics_settings"), config["metrics"])),
        ignored=ignored,
    )


def update_baselines(config: dict, metrics_dir: str | os.PathLike, sim_dir: str | os.PathLike,
                     baselines_dir: str | os.PathLike) -> tuple[Comparison | None, list[Path]]:
    """Overwrite the baselines with the fresh metrics of every run of ``config``.

    Returns the comparison of the old baselines with the new ones (None if there were
    none), computed before anything is written, and the files written or removed.
    Baseline files of runs no longer in ``config`` are removed.

    Raises
    ------
    BaselineError
        A run's metrics or metadata is missing, or its results were simulated with a
        run config other than ``config``'s (run ``snakemake metrics_all`` first).
    """
    baselines_dir = Path(baselines_dir)
    runs, fresh = {}, {}
    for run in run_keys(config):
        metrics_path, meta_path = Path(metrics_dir) / f"{run}.csv", Path(sim_dir) / f"{run}.json"
        if not metrics_path.is_file():
            raise BaselineError(f"{metrics_path} not found: run `snakemake metrics_all` first")
        meta = _read_meta(meta_path)
        rc = run_config(config, *run.split("/"))
        if config_hash(meta["run_config"]) != config_hash(rc):
            raise BaselineError(f"{meta_path} was simulated with another config than the one "
                                "given: run `snakemake metrics_all` first")
        fresh[run] = read_metrics(metrics_path)
        runs[run] = {"run_config": rc, "run_config_hash": config_hash(rc),
                     "versions": meta["versions"]}
    previous = None
    if _read_manifest(baselines_dir) is not None:
        previous = compare_baselines(config, metrics_dir, sim_dir, baselines_dir)
    changed = []
    for run, path in _baseline_files(baselines_dir).items():
        if run not in fresh:
            path.unlink()
            changed.append(path)
            if not any(path.parent.iterdir()):
                path.parent.rmdir()
    for run, metrics in fresh.items():
        path = baselines_dir / f"{run}.csv"
        path.parent.mkdir(parents=True, exist_ok=True)
        changed.append(write_metrics(metrics, path))
    manifest = {
        "note": "Written by `dascs-repro baselines update` (docs/baselines.md); do not edit.",
        "metrics_settings": config["metrics"],
        "metrics_settings_hash": config_hash(config["metrics"]),
        "runs": runs,
    }
    with atomic_output(baselines_dir / MANIFEST) as tmp:
        tmp.write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    changed.append(baselines_dir / MANIFEST)
    return previous, changed


def format_comparison(comparison: Comparison, title: str = "Baseline comparison") -> str:
    """Markdown report: verdict, config and version changes, spread per group, moved values.

    Every value that differs from its baseline is listed (VIOLATION rows first) with
    baseline, now, difference, tolerance and status; identical values are counted.
    """
    values = comparison.values
    violations = comparison.violations
    stale = [p.run for p in comparison.provenance if p.stale]
    verdict = "PASS" if comparison.passed else "FAIL"
    lines = [f"# {title}: {verdict}", "",
             f"{len(values)} values compared, {int(_moved(values).sum())} moved, "
             f"{len(violations)} violation(s).", ""]
    if stale:
        lines += ["**VIOLATION: stale results** (simulated with a run config other than the "
                  f"current one): {', '.join(stale)}. Rerun `snakemake metrics_all`.", ""]
    lines += _provenance_lines(comparison)
    spread = _spread(values)
    if not spread.empty:
        lines += ["## Largest change per tolerance group", "",
                  "change = abs(now − baseline), relative: over abs(baseline), per tol: over "
                  "the tolerance abs + rel·abs(baseline) of tests/baselines/tolerances.yaml.", ""]
        lines += _markdown(spread, list(spread.columns), digits=3) + [""]
    moved = values[_moved(values)].sort_values("status", key=lambda s: s != VIOLATION,
                                               kind="stable")
    lines += ["## Values that moved", ""]
    if moved.empty:
        lines += ["None: every value equals its baseline.", ""]
    else:
        lines += _markdown(moved, ["run", "quantity", "statistic", "baseline", "now",
                                   "difference", "tolerance", "status", "note"]) + [""]
    if comparison.ignored:
        lines += ["Not runs of the config, not compared: " + ", ".join(comparison.ignored), ""]
    return "\n".join(lines)


def _group_members(groups: dict, names, where: str) -> list[tuple[str, str]]:
    """(member, group) pairs of the group name(s) ``names``."""
    names = [names] if isinstance(names, str) else list(names or [])
    unknown = [n for n in names if n not in groups]
    if unknown or not names:
        raise BaselineError(f"{where}: unknown or no group(s) {unknown} "
                            f"(known: {', '.join(groups)})")
    return [(member, name) for name in names for member in groups[name]]


def _compare_run(run: str, baseline: pd.DataFrame, now: pd.DataFrame,
                 tolerances: pd.DataFrame) -> pd.DataFrame:
    """Cells of one run present on either side, assessed against ``tolerances``."""
    left, right = _cells(baseline, "baseline"), _cells(now, "now")
    order = pd.concat([left[_KEYS], right[_KEYS]]).drop_duplicates()  # outer merges sort
    cells = (order.merge(left.merge(right, on=_KEYS, how="outer", indicator=True), on=_KEYS)
             .merge(tolerances, on=_KEYS, how="left"))
    cells.insert(0, "run", run)
    both = cells["_merge"] == "both"
    exact = cells["statistic"].isin(EXACT_STATISTICS)
    numeric = both & ~exact
    lacking = cells[numeric & cells["rel"].isna()]
    if not lacking.empty:
        pairs = ", ".join(f"{q}/{s}" for q, s in zip(lacking["quantity"], lacking["statistic"]))
        raise BaselineError(f"no tolerance for {pairs} in {TOLERANCES}")

    b = pd.to_numeric(cells["baseline"].where(numeric), errors="coerce").to_numpy(float)
    n = pd.to_numeric(cells["now"].where(numeric), errors="coerce").to_numpy(float)
    tol = cells["abs"].to_numpy(float) + cells["rel"].to_numpy(float) * np.nan_to_num(np.abs(b))
    same_nan = np.isnan(b) & np.isnan(n)
    numeric_ok = same_nan | (np.abs(n - b) <= tol)
    exact_ok = both & exact & (cells["baseline"] == cells["now"])
    ok = np.where(numeric, numeric_ok, exact_ok)
    cells["difference"] = np.where(numeric & ~same_nan, n - b, np.nan)
    cells["tolerance"] = np.where(numeric, tol, np.nan)
    cells["status"] = np.where(ok, OK, VIOLATION)
    cells["note"] = np.select([both & exact, both, cells["_merge"] == "left_only"],
                              ["exact", "", "missing now"], "not in baseline")
    return cells.drop(columns=["_merge", "rel", "abs"])


def _cells(metrics: pd.DataFrame, name: str) -> pd.DataFrame:
    """Long form of a metrics table: quantity, statistic, value (column ``name``)."""
    return metrics.astype(object).melt(id_vars="quantity", var_name="statistic", value_name=name)


def _moved(values: pd.DataFrame) -> pd.Series:
    """Cells that differ from their baseline in any way (or exist on one side only)."""
    differs = values["difference"].fillna(0) != 0
    return differs | (values["status"] == VIOLATION)


def _spread(values: pd.DataFrame) -> pd.DataFrame:
    """Per tolerance group: values, moved values, largest absolute, relative, /tol change."""
    v = values[values["tolerance"].notna()].copy()
    if v.empty:
        return v
    delta = v["difference"].abs().fillna(0)
    v["max_abs_change"] = delta
    v["max_rel_change"] = (delta / pd.to_numeric(v["baseline"]).abs()).where(delta > 0, 0.0)
    v["max_change_per_tol"] = (delta / v["tolerance"]).where(delta > 0, 0.0)
    v["moved"] = delta > 0
    return (v.groupby(["statistic_group", "quantity_group"], sort=False)
            .agg(values=("moved", "size"), moved=("moved", "sum"),
                 **{c: (c, "max") for c in _SPREAD_COLUMNS})
            .reset_index())


def _provenance(config: dict, run: str, stored: dict | None, meta: dict) -> RunProvenance:
    """Config and version changes of one run since its baseline."""
    rc = run_config(config, *run.split("/"))
    stored = stored or {"run_config": rc, "versions": meta["versions"]}  # new: nothing to list
    old_versions, new_versions = stored["versions"], meta["versions"]
    return RunProvenance(
        run=run,
        baseline_hash=stored.get("run_config_hash"),
        now_hash=config_hash(rc),
        stale=config_hash(meta["run_config"]) != config_hash(rc),
        config_changes=tuple(f"{k}: {a!r} -> {b!r}"
                             for k, a, b in _differences(stored["run_config"], rc)),
        version_changes=tuple(f"{k}: {old_versions.get(k)} -> {new_versions.get(k)}"
                              for k in sorted(set(old_versions) | set(new_versions))
                              if old_versions.get(k) != new_versions.get(k)),
    )


def _differences(old, new, prefix: str = ""):
    """(dotted key, old, new) of every leaf that differs between two JSON-like values."""
    if isinstance(old, dict) and isinstance(new, dict):
        for key in [*old, *(k for k in new if k not in old)]:
            yield from _differences(old.get(key), new.get(key), f"{prefix}{key}.")
    elif old != new:
        yield prefix.rstrip("."), old, new


def _provenance_lines(comparison: Comparison) -> list[str]:
    """Report section on config, metrics-settings and package-version changes."""
    changed = [p for p in comparison.provenance if p.baseline_hash != p.now_hash]
    lines = []
    if changed or comparison.metrics_settings_changes:
        lines += ["## CONFIG CHANGED since the baselines (explains moved numbers)", ""]
        for p in changed:
            lines.append(f"- **{p.run}**: run config {_short(p.baseline_hash)} -> "
                         f"{_short(p.now_hash)}")
            lines += [f"  - `{c}`" for c in p.config_changes]
        if comparison.metrics_settings_changes:
            lines.append("- **metrics settings** (`metrics` of the config)")
            lines += [f"  - `{c}`" for c in comparison.metrics_settings_changes]
        lines.append("")
    else:
        lines += ["Run configs and metrics settings: same hashes as the baselines.", ""]
    versions = [p for p in comparison.provenance if p.version_changes]
    if versions:
        lines += ["## Package versions changed since the baselines", ""]
        lines += [f"- {p.run}: " + "; ".join(p.version_changes) for p in versions] + [""]
    return lines


def _short(digest: str | None) -> str:
    """A config hash as shown in reports: algorithm and 12 hex digits."""
    return digest[:19] if digest else "no baseline"


def _markdown(frame: pd.DataFrame, columns: list[str], digits: int = 12) -> list[str]:
    """Rows of a Markdown table of ``frame[columns]``, floats in ``digits`` significant digits."""
    def cell(value) -> str:
        if isinstance(value, (float, np.floating)):
            return "" if np.isnan(value) else f"{value:.{digits}g}"
        return str(value)

    return markdown_table(columns, ([cell(v) for v in row]
                                    for row in frame[columns].itertuples(index=False)))


def _read_table(path: Path) -> pd.DataFrame:
    """A metrics table as stored, columns unchecked: a missing column is a violation."""
    return pd.read_csv(path, dtype={"quantity": str, "unit": str})


def _read_manifest(baselines_dir: Path) -> dict | None:
    """The manifest, or None if the folder has none."""
    path = baselines_dir / MANIFEST
    return json.loads(path.read_text()) if path.is_file() else None


def _read_meta(path: Path) -> dict:
    """Run metadata written by :func:`dascs_repro.run.files.write_run`."""
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise BaselineError(f"run metadata {path} not found: run `snakemake metrics_all` "
                            "first") from None


def _baseline_files(baselines_dir: Path) -> dict[str, Path]:
    """Stored baseline tables by run key."""
    return {_run_of(p): p for p in sorted(baselines_dir.glob("*/*.csv"))}


def _run_of(path: Path) -> str:
    """Run key ``scenario/controller`` of ``{dir}/{scenario}/{controller}.csv``."""
    return f"{path.parent.name}/{path.stem}"
