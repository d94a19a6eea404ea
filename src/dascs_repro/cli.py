"""Command line: ``dascs-repro <command>`` (or ``python -m dascs_repro <command>``)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from dascs_repro.config.loading import load_config
from dascs_repro.errors import ConfigError, SimulationError

__all__ = ["main"]


def _simulate(args) -> None:
    from dascs_repro.config.resolve import controller_names, run_config
    from dascs_repro.run.closed_loop import run_closed_loop
    from dascs_repro.run.files import write_run

    config = load_config(args.config)
    for key, name, known in (("scenarios", args.scenario, list(config["scenarios"])),
                             ("controllers", args.controller, controller_names(config))):
        if name not in known:
            raise ConfigError(f"{key[:-1]} {name!r} is not in `{key}` of {args.config} "
                              f"(known: {', '.join(known)})")
    series, meta = run_closed_loop(run_config(config, args.scenario, args.controller))
    out = Path(args.out_dir) / args.scenario
    write_run(series, meta, out / f"{args.controller}.csv.gz", out / f"{args.controller}.json")
    print(f"{args.scenario}/{args.controller}: {len(series)} samples, "
          f"wall {meta['wall_time_s']:.2f} s -> {out}")


def _tune(args) -> None:
    from dascs_repro.search.tuning import MAX_PASSES, tune, write_tuning

    config = load_config(args.config)
    if "tuning" not in config:
        raise ConfigError(f"{args.config} has no `tuning` section: the robust objective's set "
                          "(config/config.yaml shows one)")
    result = tune(config, workers=args.workers, executor=args.executor,
                  max_passes=args.max_passes or MAX_PASSES,
                  checkpoint=Path(args.out).with_suffix(".evaluations.jsonl"))
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    write_tuning(result, args.out)
    summary = {k: result.get(k) for k in ("objective", "common", "common_J_smrac",
                                          "stage1_passes", "stage1_stopped_by_rule", "alpha",
                                          "beta", "dascs_J", "pid", "pid_J")}
    print(json.dumps(summary, indent=2))


def _calibrate(args) -> None:
    import yaml

    from dascs_repro.outputs.table2 import read_paper_table2
    from dascs_repro.search.calibration import calibrate, write_calibration
    from dascs_repro.search.calibration_space import calibrated_scenario

    if args.drives and args.null_model:
        raise ConfigError("--drives searches the drive and --null-model fixes it: give one")
    config = load_config(args.config)
    result = calibrate(config, read_paper_table2(args.paper), workers=args.workers,
                       executor=args.executor, budget=args.budget, drives=args.drives,
                       seed=args.seed, fit_on=args.fit_on, null_model=args.null_model,
                       robust=args.robust,
                       checkpoint=Path(args.out).with_suffix(".evaluations.jsonl"))
    write_calibration(result, args.out)
    name = result["result"]
    if args.fit_on:
        for part in ("fitted", "held_out"):
            score = result[part]
            print(f"{part.replace('_', '-')}: R = {score['residual']:.4f}, "
                  f"{score['within_goal']} of {score['cells']} values within the goal")
    print(f"best residual R = {result['best_residual']:.4f}, {result['within_goal']} of 60 "
          f"values within the goal; the scenario `{name}` (docs/calibration.md), to copy "
          "into config/config.yaml under `scenarios:`:")
    print(yaml.safe_dump({name: calibrated_scenario(config, result)}, sort_keys=False))


def _calibration_margin(args) -> None:
    import json
    from pathlib import Path

    from dascs_repro.search.calibration_space import RESULT, calibrated_scenario
    from dascs_repro.search.calibration_margin import margin_check, stable_fit, write_margin

    config = load_config(args.config)
    record_path = args.record or ("docs/calibration_drives_record.json" if args.drives
                                  else "docs/calibration_record.json")
    if args.stable_fit:
        record = json.loads(Path(record_path).read_text())
        result = stable_fit(config, record, candidates=args.stable_fit, workers=args.workers,
                            executor=args.executor)
        write_margin(result, args.out)
        passed = result["passed"]
        print(f"{len(result['candidates'])} candidates checked; " + (
            "none passed" if passed is None else
            f"the best that passes: R = {passed['residual']:.4f}, {passed['within_goal']} "
            f"of 60 within the goal"))
        return
    if args.drives:   # the drive record's point in place of the config's paper_calibrated
        record = json.loads(Path(record_path).read_text())
        config = {**config, "scenarios": {**config["scenarios"],
                                          RESULT: calibrated_scenario(config, record)}}
    results = margin_check(config, workers=args.workers, executor=args.executor)
    write_margin(results, args.out)
    for r in results:
        outcome = (f"ok, max |q_e| per 2 s {r['window_max_mm']} mm" if r["status"] == "ok"
                   else r["failure"])
        print(f"{r['controller']:6s} {r['change']}: {outcome}")


def _calibration_cells(args) -> None:
    from dascs_repro.audit.calibration_record import cell_reach
    from dascs_repro.outputs.table2 import read_paper_table2
    from dascs_repro.search.calibration import write_calibration

    try:
        reach = cell_reach([json.loads(Path(p).read_text()) for p in args.records],
                           read_paper_table2(args.paper))
    except ValueError as err:
        raise ConfigError(str(err)) from None
    write_calibration({"records": list(args.records), **reach}, args.out)
    print(f"{reach['evaluations']} evaluations ran; values none has within the goal: "
          + ("; ".join(_never_reached(c) for c in reach["never"]) or "none"))


def _never_reached(cell: dict) -> str:
    """A value no evaluation reaches, its closest ratio and its share of the other legs'."""
    share = cell.get("leg_share")
    legs = "" if share is None else (
        f", over the other legs' mean {share['paper']:.3g} in the paper, ours "
        f"{share['ours_least']:.3g}-{share['ours_largest']:.3g}")
    return f"{cell['column']} {cell['row']} (closest x{cell['closest']:.3g}{legs})"


def _calibration_maxima(args) -> None:
    from dascs_repro.atomic import atomic_output

    if args.run_best and not args.records:
        raise ConfigError("--run-best runs the best points of --records: give them")
    if args.records:
        report = _record_maxima(args.records, load_config(args.config) if args.run_best else None)
    else:
        report = _scenario_maxima(load_config(args.config), args)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    with atomic_output(args.out) as tmp:
        tmp.write_text(json.dumps(report, indent=2) + "\n")


def _scenario_maxima(config: dict, args) -> dict:
    """``calibration-maxima`` on the scenarios' runs: each leg maximum's time and phase,
    printed per scenario and returned."""
    from dascs_repro.analysis.maxima_timing import maxima_timing, phase_counts, scenario_metrics
    from dascs_repro.search.calibration_space import CONTROLLERS

    unknown = [s for s in args.scenarios if s not in config["scenarios"]]
    if unknown:
        raise ConfigError(f"--scenarios {' '.join(unknown)}: not in `scenarios` of "
                          f"{args.config} (known: {', '.join(config['scenarios'])})")
    window = config["metrics"]["transient_window"]
    report = {"transient_window_s": window, "scenarios": {}}
    for scenario in args.scenarios:
        payload = config["scenarios"][scenario].get("payload")
        timing = maxima_timing(scenario_metrics(config, scenario, CONTROLLERS,
                                                args.metrics_dir))
        counts = phase_counts(timing)
        report["scenarios"][scenario] = {"payload_time_s": payload and payload["time"],
                                         "legs": timing.to_dict("records"),
                                         "counts": counts.to_dict("records")}
        print(f"{scenario} (payload at {payload and payload['time']} s; start: t < "
              f"{window:g} s, payload: within {window:g} s after it):")
        print(counts.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    return report


def _record_maxima(paths: list[str], config: dict | None) -> dict:
    """``calibration-maxima --records``: per record, where its best point's leg maxima
    fall and its evaluations whose q_e maxima come at the payload (issue 38 item 5),
    printed and returned; with a ``config`` (``--run-best``), the best point run again
    in it, each leg maximum's time and phase (``best_point_legs``)."""
    from dascs_repro.analysis.maxima_timing import maxima_timing, phase_counts, scenario_metrics
    from dascs_repro.audit.calibration_record import best_point_maxima, payload_maxima_fit
    from dascs_repro.search.calibration_space import CONTROLLERS, calibrated_scenario

    report = {}
    for path in paths:
        record = json.loads(Path(path).read_text())
        found = payload_maxima_fit(record)
        report[path] = {"best_point": best_point_maxima(record), **found}
        phases = report[path]["best_point"]
        where = ("not recorded" if phases is None else "; ".join(
            f"{controller} q_e " + ", ".join(f"{n} {phase}" for phase, n in
                                            sorted(kinds.get("qe", {}).items()))
            for controller, kinds in phases.items()))
        print(f"{path}: best point R = {record['best_residual']:.4f}, its leg maxima: "
              f"{where}")
        print(f"  {found['evaluations']} of {found['with_phases']} evaluations with phases "
              "have every q_e maximum at the payload"
              + (f"; the best, R = {found['best']['residual']:.4f}"
                 f" ({found['best']['within_goal']} of 60 within the goal)"
                 if found["best"] else ""))
        closest = found["closest"]
        if closest:
            print(f"  the closest: {closest['at_payload']} of {closest['maxima']} at the "
                  f"payload, R = {closest['residual']:.4f} ({closest['within_goal']} of 60 "
                  f"within the goal; {closest['stage']})")
        if config is not None:
            name = "best_point"
            scenarios = {**config["scenarios"], name: calibrated_scenario(config, record)}
            timing = maxima_timing(scenario_metrics({**config, "scenarios": scenarios}, name,
                                                    CONTROLLERS))
            report[path]["best_point_legs"] = timing.to_dict("records")
            print("  its best point run again (leg maxima per phase, their times in s):")
            print(phase_counts(timing).to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    return report


def _calibration_profile(args) -> None:
    from dascs_repro.outputs.calibration_profile_figure import profile_figure
    from dascs_repro.outputs.plotstyle import save
    from dascs_repro.outputs.table2 import read_paper_table2
    from dascs_repro.search.calibration import write_calibration
    from dascs_repro.search.calibration_profile import check_profile, profile, profile_grid

    try:
        low, high = check_profile(args.profile, args.points, args.range, args.evaluations)
    except ValueError as err:
        raise ConfigError(str(err)) from None
    config, record = load_config(args.config), json.loads(Path(args.record).read_text())
    try:
        result = profile(config, read_paper_table2(args.paper), record, args.profile,
                         profile_grid(low, high, args.points), args.evaluations,
                         workers=args.workers, executor=args.executor, robust=args.robust,
                         checkpoint=Path(args.out).with_suffix(".evaluations.jsonl"))
    except ValueError as err:
        raise ConfigError(str(err)) from None
    write_calibration({**result, "record": args.record}, args.out)
    save(profile_figure(result), Path(args.out).with_suffix(""))
    for point in result["points"]:
        print(f"{args.profile} = {point['value']:.4g}: R = {point['residual']:.4f}"
              + (" (failed)" if point["failed"] else "")
              + "".join(f", {k} on its {v} bound" for k, v in point["on_bound"].items()))


def _calibration_spread(args) -> None:
    from dascs_repro.search.calibration import write_calibration
    from dascs_repro.search.calibration_spread import null_share, seed_spread

    if not (args.records or args.null):
        raise ConfigError("give --records (fits from several seeds) or --null (the null "
                          "model's record), or both")
    beside_null = [args.null, args.plain, args.drives] if args.null else []
    missing = [p for p in [*args.records, *beside_null] if not Path(p).is_file()]
    if missing:
        raise ConfigError(f"no such record: {', '.join(missing)}")
    records = {p: json.loads(Path(p).read_text()) for p in [*args.records, *beside_null]}
    try:
        report = {"seeds": seed_spread([records[p] for p in args.records])} if args.records \
            else {}
        if args.null:
            report["null_model"] = null_share(records[args.plain], records[args.null],
                                              records[args.drives])
    except ValueError as err:
        raise ConfigError(str(err)) from None
    write_calibration(report, args.out)
    if "seeds" in report:
        for name, p in report["seeds"]["parameters"].items():
            print(f"{name}: x{p['ratio']:.3g} across the seeds, {p['on_bound']} on a bound")
        print("R from {:.4f} to {:.4f}".format(*report["seeds"]["residual_range"]))
    if "null_model" in report:
        share = report["null_model"]["catalog_share"]
        print("the catalog drive's share of the drive fit's gain in R: "
              + ("none to share" if share is None else f"{share:.2f}"))


def _margins(args) -> None:
    from dascs_repro.atomic import atomic_output
    from dascs_repro.config.resolve import controller_names
    from dascs_repro.search.stability_margins import MARGINS, stability_margins

    unknown = [m for m in args.margin or () if m not in MARGINS]
    if unknown:
        raise ConfigError(f"--margin {' '.join(unknown)}: not a margin (known: "
                          f"{', '.join(MARGINS)})")
    config = load_config(args.config)
    for section in ("margins", "tuning"):
        if section not in config:
            raise ConfigError(f"{args.config} has no `{section}` section (config/config.yaml "
                              "shows one)")
    known = controller_names(config)
    for name in args.controllers:
        if name not in known:
            raise ConfigError(f"controller {name!r} is not in `controllers` of {args.config} "
                              f"(known: {', '.join(known)})")
    result = stability_margins(config, args.controllers, args.margin or tuple(MARGINS),
                               workers=args.workers,
                               executor=args.executor,
                               checkpoint=Path(args.out).with_suffix(".evaluations.jsonl"))
    with atomic_output(args.out) as tmp:
        tmp.write_text(json.dumps(result, indent=2) + "\n")
    for controller, found in result["margins"].items():
        for margin, r in found.items():
            low, high = r["bracket"]
            shown = ("fails at the smallest value tried" if low is None else
                     f">= {low:.4g} (nothing tried up to it failed)" if high is None else
                     f"{low:.4g} (fails at {high:.4g})")
            print(f"{controller:8s} {margin} margin: {shown}")


def _frequency(args) -> None:
    from dascs_repro.outputs.frequency_check import summary_lines, write_frequency_check
    from dascs_repro.search.harness import Progress

    report, written = write_frequency_check(load_config(args.config), args.out, args.front,
                                            n_poses=args.poses, progress=Progress(),
                                            sim=args.sim)
    print("\n".join(summary_lines(report)))
    print("wrote " + ", ".join(map(str, written)))


def _solver_step(args) -> None:
    import pandas as pd

    from dascs_repro.atomic import atomic_output
    from dascs_repro.outputs.solver_step_doc import solver_step_markdown
    from dascs_repro.search.step_convergence import front_rows, margin_rows, step_convergence

    try:
        margins = margin_rows(args.margin, args.rows)
        config = load_config(args.config)
        # every run of the record, the margin runs too, with the solver asked for
        restart = {"restart_each_step": args.restart_each_step}
        config = {**config, "solver": {**config["solver"], **restart},
                  "margins": {**config["margins"], "solver": restart}}
        rows = front_rows(pd.read_csv(args.front), {r for rs in margins.values() for r in rs})
    except KeyError as err:
        raise ConfigError(err.args[0]) from None
    try:
        record = step_convergence(config, args.scenario, args.controllers, rows, margins,
                                  args.margin_duration, workers=args.workers,
                                  executor=args.executor, checkpoint=args.checkpoint,
                                  divisors=args.divisors)
    except ValueError as err:
        raise ConfigError(f"--divisors: {err}") from None
    with atomic_output(args.out) as tmp:
        tmp.write_text(json.dumps(record, indent=2) + "\n")
    with atomic_output(args.doc) as tmp:
        tmp.write_text(solver_step_markdown(record, " ".join(
            ["dascs-repro solver-step --rows", *args.rows, "--margin", *args.margin,
             "--margin-duration", f"{args.margin_duration:g}",
             *(["--divisors", *map(str, args.divisors)] if args.divisors != [1, 2, 4] else []),
             *(["--restart-each-step", "--out", args.out, "--doc", args.doc]
               if args.restart_each_step else [])])))
    print(f"wrote {args.out} and {args.doc}")


def _solver_step_frequency(args) -> None:
    from dascs_repro.analysis.step_margins import (
        beside_time_domain,
        check_substeps,
        comparison_rows,
        step_margin_record,
    )
    from dascs_repro.atomic import atomic_output
    from dascs_repro.outputs.solver_step_doc import solver_step_frequency_markdown
    from dascs_repro.search.harness import Progress

    config = load_config(args.config)
    if args.from_record:
        record = json.loads(Path(args.out).read_text())
    else:
        try:
            rows = comparison_rows(config, args.front, args.rows)
            substeps = check_substeps(args.substeps)
        except (KeyError, ValueError) as err:
            raise ConfigError(f"--rows/--substeps: {err.args[0]}") from None
        progress = Progress()
        record = step_margin_record(config, rows, n_poses=args.poses, substeps=substeps,
                                    progress=lambda d, t, r:
                                    progress("rows' margins at every step", d, t, r),
                                    restart=args.restart_each_step)
        with atomic_output(args.out) as tmp:
            tmp.write_text(json.dumps(record, indent=2, allow_nan=False) + "\n")
    beside = beside_time_domain(record, json.loads(Path(args.time_domain).read_text()))
    with atomic_output(args.doc) as tmp:
        tmp.write_text(solver_step_frequency_markdown(record, beside, " ".join(
            ["dascs-repro solver-step-frequency --rows", *record["rows"], "--poses",
             str(record["settings"]["n_poses"]), "--substeps",
             *map(str, record["settings"]["substeps"]),
             *(["--restart-each-step", "--time-domain", args.time_domain, "--out", args.out,
                "--doc", args.doc] if record["settings"].get("restart_each_step") else [])]),
            Path(args.time_domain).with_suffix(".md").name))
    print(f"adopted: {record['adopted']}; wrote {args.doc}"
          + ("" if args.from_record else f" and {args.out}"))


def _compare(args) -> None:
    from dascs_repro.atomic import atomic_output
    from dascs_repro.outputs.comparison_figure import matched_markdown, verdicts_markdown
    from dascs_repro.search.comparison import check_comparison, compare, with_comparison

    config = load_config(args.config)
    config = with_comparison(config, args.comparison) if args.comparison else config
    check_comparison(config)
    out = Path(args.out)
    table, record = compare(config, workers=args.workers, executor=args.executor,
                            checkpoint=out.with_suffix(".evaluations.jsonl"))
    with atomic_output(out.with_suffix(".json")) as tmp:
        tmp.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    with atomic_output(out) as tmp:
        table.to_csv(tmp, index=False)
    spec = config["comparison"]
    margins, gains = spec["matched_delay_margins"], spec["matched_gain_margins"]
    print(matched_markdown(table, margins, gains))
    print(verdicts_markdown(table, margins, spec.get("verdicts", {}), gains))
    print(f"wrote {out} and {out.with_suffix('.json')}; copy {out.name} to docs/ and run "
          "`make reproduce` to render its fronts (results/comparison/) and put them in the "
          "report")


def _comparison_diff(args) -> None:
    import pandas as pd

    from dascs_repro.analysis.comparison_diff import diff_page
    from dascs_repro.atomic import atomic_output

    spec = load_config(args.config)["comparison"]
    tables = [pd.read_csv(path) for path in (args.before, args.after)]
    page = diff_page(*tables, spec.get("verdicts", {}), spec["matched_delay_margins"],
                     spec["matched_gain_margins"], (args.before, args.after))
    with atomic_output(args.out) as tmp:
        tmp.write_text(page)
    print(page, end="")


def _verdicts(args) -> None:
    from dascs_repro.analysis.verdict_tables import scenario_ratio_table, win_rate_table
    from dascs_repro.outputs.verdicts_report import verdicts_markdown, write_verdicts
    from dascs_repro.search.verdicts import read_record, run_verdicts

    config = load_config(args.config)
    for key, value in (("pairs", args.pairs), ("levels", args.levels), ("draws", args.draws)):
        if value is not None:
            config["monte_carlo"] = {**config.get("monte_carlo", {}), key: value}
    table, record = read_record(args.comparison_record)
    out = Path(args.out)
    draws, scenarios, settings = run_verdicts(config, table, record, args.workers,
                                              args.executor, out / "runs.evaluations.jsonl")
    seed = config["monte_carlo"]["seed"]
    wins = win_rate_table(draws, settings["pairs"], seed)
    ratios = scenario_ratio_table(scenarios, settings["pairs"])
    write_verdicts(draws, scenarios, wins, ratios,
                   {"settings": {**settings, "comparison_record": str(args.comparison_record)}},
                   out)
    print(verdicts_markdown(wins, ratios))
    print(f"wrote {out}/draws.csv, scenarios.csv, verdicts.json, verdicts.md, win_rates.png")


def _validate(args) -> None:
    load_config(args.config)
    print(f"{args.config}: valid")


def _baselines(args) -> None:
    from dascs_repro.pipeline.baselines import (
        compare_baselines,
        format_comparison,
        update_baselines,
    )

    config = load_config(args.config)
    if args.action == "update":
        previous, written = update_baselines(config, args.metrics, args.sim, args.baselines)
        print(format_comparison(previous, "Old baselines vs the metrics now written")
              if previous else f"{args.baselines}: no previous baselines")
        print("\n".join(["Wrote or removed:", *map(str, written)]))
        print(f"Review with `git diff {args.baselines}` before committing.")
        return
    comparison = compare_baselines(config, args.metrics, args.sim, args.baselines,
                                   args.tolerances)
    report = format_comparison(comparison)
    print(report)
    if args.report:
        Path(args.report).parent.mkdir(parents=True, exist_ok=True)
        Path(args.report).write_text(report + "\n")
    if not comparison.passed:
        raise SystemExit(1)


def _docs(args) -> None:
    from dascs_repro.pipeline.quotes import baseline_contents, check_docs, sync_docs

    contents = baseline_contents(args.root) if args.from_baselines else None
    if args.action == "sync":
        for line in sync_docs(args.root, contents):
            print(line)
        return
    missing, stale = check_docs(args.root, contents)
    for p in missing:
        print(f"{p}: not generated here, its quotes not checked")
    print("\n".join(stale) if stale else "every quote of a generated file is current")
    if stale:
        print("run `make docs` to copy the generated files in, and review the prose "
              "around them", file=sys.stderr)
        raise SystemExit(1)


def _studies(args) -> None:
    from dascs_repro.studies.plan import plan_studies

    config = load_config(args.config)
    plans = plan_studies(config)
    if not plans:
        print(f"{args.config} has no `studies`")
        return
    width = max(map(len, plans))
    print(f"{'study':{width}}  points  runs  description; varied keys")
    for name, plan in plans.items():
        print(f"{name:{width}}  {len(plan.values):6d}  {len(plan.run_configs):4d}  "
              f"{config['studies'][name]['description']}")
        print(f"{'':{width}}  {'':6}  {'':4}  varied: {', '.join(plan.keys)}")
    print("\nRun one: make study STUDY=<study> (snakemake --cores 2 "
          "results/studies/<study>/summary.md); all: make studies.")


def _executor_arguments(parser: argparse.ArgumentParser) -> None:
    """--executor and --workers of a search (dascs_repro.search.executors)."""
    parser.add_argument("--executor", default="local", type=_executor,
                        help="where the evaluations run: local (this machine's processes), "
                             "dask (a Dask cluster on this machine), slurm (Dask workers as "
                             "SLURM jobs, settings from your Dask configuration; "
                             "docs/cluster.md) or a running Dask scheduler tcp://host:port")
    parser.add_argument("--workers", type=_positive_int, default=2,
                        help="worker processes (slurm: SLURM jobs)")


def _executor(name: str) -> str:
    from dascs_repro.search.executors import check_executor

    try:
        check_executor(name, 1)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err).removeprefix("--executor = ")) from None
    return name


def _positive_int(text: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= 1")
    return int(text)


def _range(text: str) -> tuple[float, float]:
    """--range LOW,HIGH: two numbers."""
    try:
        low, high = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected LOW,HIGH, two numbers") from None
    return low, high


def _budget(text: str) -> dict:
    """--budget coarse=N,local=N,scan_per_direction=N: the calibration's stages."""
    from dascs_repro.search.calibration_space import BUDGET

    budget = dict(BUDGET)
    for item in filter(None, text.split(",")):
        key, _, value = item.partition("=")
        if key not in BUDGET or not value.isdigit():
            raise argparse.ArgumentTypeError(
                f"{item!r}: expected KEY=N with KEY one of {', '.join(BUDGET)} and N >= 0")
        budget[key] = int(value)
    return budget


def _parser() -> argparse.ArgumentParser:
    from dascs_repro.search.calibration_space import SPLITS

    parser = argparse.ArgumentParser(prog="dascs-repro", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("simulate", help="run one scenario under one controller")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--scenario", default="paper")
    p.add_argument("--controller", required=True)
    p.add_argument("--out-dir", default="results/sim")
    p.set_defaults(func=_simulate)

    p = sub.add_parser("tune", help="rerun the gain-selection procedure "
                       "(dascs_repro.search.tuning)")
    p.add_argument("--config", default="config/config.yaml")
    _executor_arguments(p)
    p.add_argument("--out", default="results/tuning/tuning.json")
    p.add_argument("--max-passes", type=_positive_int, default=None, metavar="N",
                   help="budget of the coordinate searches (stages 1 and 3); default: the "
                        "procedure's (dascs_repro.search.tuning.MAX_PASSES)")
    p.set_defaults(func=_tune)

    p = sub.add_parser("calibrate", help="search the unstated choices that reproduce the "
                       "paper's Table 2 (dascs_repro.search.calibration)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--paper", default="config/paper/table2.csv")
    p.add_argument("--budget", type=_budget, default=_budget(""), metavar="KEY=N,...",
                   help="evaluations per stage, e.g. coarse=8,local=4,scan_per_direction=0 "
                        "for a quick look (default: the procedure's, docs/calibration.md)")
    p.add_argument("--drives", action="store_true",
                   help="search the leg drive's friction and reflected mass too (issue 25; "
                        "the result is paper_drives_calibrated)")
    p.add_argument("--seed", type=int, default=None,
                   help="seed of the coarse pass's samples (default: the procedure's, "
                        "that of the committed records; issue 38: fits from several seeds)")
    p.add_argument("--fit-on", choices=sorted(SPLITS), default=None,
                   help="a held-out fit (issue 38): fit on part of Table 2 and report R "
                        "on the rest (dascs_repro.search.calibration_space.SPLITS: "
                        + "; ".join(f"{k}: {v.description}" for k, v in SPLITS.items())
                        + ")")
    p.add_argument("--null-model", action="store_true",
                   help="the null model (issue 38): the gains and run settings searched "
                        "over the catalog drive of scenario paper_drives, fixed (the "
                        "result is paper_drives_null_calibrated; not with --drives)")
    p.add_argument("--robust", action="store_true",
                   help="a robust fit (issue 38): a point failing a member of the tuning's "
                        "robustness set (tuning.robustness) counts as failed; each point "
                        "that runs also runs every member under both controllers")
    _executor_arguments(p)
    p.add_argument("--out", default="results/calibration/calibration.json")
    p.set_defaults(func=_calibrate)

    p = sub.add_parser("calibration-profile", help="R against beta or the reflected mass, "
                       "the other parameters refitted at each value (issue 38; "
                       "dascs_repro.search.calibration_profile)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--paper", default="config/paper/table2.csv")
    p.add_argument("--record", default="docs/calibration_drives_record.json",
                   help="the calibration record whose best point each refit starts from")
    p.add_argument("--profile", required=True, metavar="NAME",
                   help="the profiled parameter: beta or reflected_mass")
    p.add_argument("--points", type=int, default=9, help="grid values, log-spaced (>= 2)")
    p.add_argument("--range", type=_range, default=None, metavar="LOW,HIGH",
                   help="the grid's range (default: "
                        "dascs_repro.search.calibration_profile.PROFILED's)")
    p.add_argument("--evaluations", type=int, default=30,
                   help="Nelder-Mead evaluations per grid value (the refit's budget)")
    p.add_argument("--robust", action="store_true",
                   help="refit under the robustness set as a constraint (as calibrate's)")
    _executor_arguments(p)
    p.add_argument("--out", default="results/calibration/profile.json",
                   help="the record (JSON); its figure beside it (.pdf, .png)")
    p.set_defaults(func=_calibration_profile)

    p = sub.add_parser("calibration-spread", help="do the calibration's fits agree: the "
                       "spread of fits from several seeds, the null model's share (issue "
                       "38; dascs_repro.search.calibration_spread)")
    p.add_argument("--records", nargs="*", default=[], metavar="RECORD",
                   help="calibration records of one search from different seeds")
    p.add_argument("--null", default=None, help="the null model's record")
    p.add_argument("--plain", default="docs/calibration_seeds/plain_seed2026.json",
                   help="with --null: the fit without drives (of the null model's seed, "
                        "budget and config)")
    p.add_argument("--drives", default="docs/calibration_seeds/drives_seed2026.json",
                   help="with --null: the drive fit")
    p.add_argument("--out", default="results/calibration/spread.json")
    p.set_defaults(func=_calibration_spread)

    p = sub.add_parser("calibration-margin", help="how far paper_calibrated lies from "
                       "divergence: longer runs, values changed by 0.1 %% "
                       "(dascs_repro.search.calibration_margin)")
    p.add_argument("--config", default="config/config.yaml")
    _executor_arguments(p)
    p.add_argument("--out", default="results/calibration/margin.json")
    p.add_argument("--stable-fit", type=int, metavar="N", default=0,
                   help="instead: the best of the record's first N points (by R) that "
                        "passes the check")
    p.add_argument("--drives", action="store_true",
                   help="check the drive calibration's point (its record, default "
                        "docs/calibration_drives_record.json) instead of paper_calibrated")
    p.add_argument("--record", default=None, help="the calibration record of --stable-fit "
                   "and --drives (default: docs/calibration_record.json, or the drive "
                   "record with --drives)")
    p.set_defaults(func=_calibration_margin)

    p = sub.add_parser("calibration-cells", help="which of Table 2's values the "
                       "evaluations of calibration records reach: per value, how many have "
                       "it within the goal, the closest ratio, the best R of those that do "
                       "(issue 38; dascs_repro.audit.calibration_record.cell_reach)")
    p.add_argument("--records", nargs="+", required=True, metavar="RECORD")
    p.add_argument("--paper", default="config/paper/table2.csv")
    p.add_argument("--out", default="results/calibration/cells.json")
    p.set_defaults(func=_calibration_cells)

    p = sub.add_parser("calibration-maxima", help="when each leg's max |q_e| and |eps| "
                       "occurs, per controller: the start, the payload or elsewhere "
                       "(issue 38; dascs_repro.analysis.maxima_timing)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--scenarios", nargs="+",
                   default=["paper", "paper_calibrated", "paper_drives_calibrated"])
    p.add_argument("--metrics-dir", default="results/metrics", help="the pipeline's "
                   "metrics, read where present (else the runs are simulated here)")
    p.add_argument("--records", nargs="+", default=[], metavar="RECORD",
                   help="instead of the scenarios' runs: calibration records, read only; "
                   "where each best point's maxima fall and the best evaluation whose "
                   "q_e maxima all come at the payload, with the closest one")
    p.add_argument("--run-best", action="store_true", help="with --records: run each "
                   "record's best point again in --config, each leg maximum's time and "
                   "phase (seconds to a minute per record)")
    p.add_argument("--out", default="results/calibration/maxima_timing.json")
    p.set_defaults(func=_calibration_maxima)

    p = sub.add_parser("margins", help="the delay, lag and gain margins of controllers, "
                       "measured alike (dascs_repro.search.stability_margins)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--controllers", nargs="+", default=["SMRAC", "DASCS", "PID"])
    # checked in _margins against stability_margins.MARGINS (imported there: it loads Exudyn)
    p.add_argument("--margin", nargs="+", default=None,
                   help="names of dascs_repro.search.stability_margins.MARGINS (default: all)")
    _executor_arguments(p)
    p.add_argument("--out", default="results/margins/margins.json")
    p.set_defaults(func=_margins)

    p = sub.add_parser("solver-step", help="the nominal metrics and margins at solver "
                       "steps T_s, T_s/2, T_s/4 (docs/solver_step.md; "
                       "dascs_repro.search.step_convergence)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--scenario", default="paper", help="of the nominal runs")
    p.add_argument("--controllers", nargs="+", default=["SMRAC", "DASCS", "PID", "PID_FF"])
    p.add_argument("--front", default="docs/comparison_front.csv")
    p.add_argument("--rows", nargs="+", default=["PID/37", "PID_FF/4", "DASCS/12"],
                   help="FAMILY/candidate rows of --front whose margins are measured")
    p.add_argument("--margin", nargs="*", default=["gain", "lag=PID/37", "delay=PID/37"],
                   help="names of dascs_repro.search.stability_margins.MARGINS, each for "
                   "every row of --rows, or NAME=ROW,ROW for those rows only")
    p.add_argument("--margin-duration", type=float, default=10.0,
                   help="s, the margin runs' length (default 10: margins.duration, 60 s, "
                   "costs 6 times as much)")
    _executor_arguments(p)
    p.add_argument("--divisors", nargs="+", type=int, default=[1, 2, 4],
                   help="the solver steps T_s / n compared (default 1 2 4)")
    p.add_argument("--restart-each-step", action="store_true",
                   help="every run, the margin runs too, with solver.restart_each_step (the "
                        "integrator restarted at each step: the held force a zero-order "
                        "hold); without it, none (margins.solver overridden)")
    p.add_argument("--out", default="docs/solver_step.json")
    p.add_argument("--doc", default="docs/solver_step.md")
    p.add_argument("--checkpoint", default="results/solver_step/evaluations.jsonl",
                   help="finished runs, replayed by a rerun")
    p.set_defaults(func=_solver_step)

    p = sub.add_parser("solver-step-frequency", help="the fixed-gain rows' margins at "
                       "1-16 solver steps a sample and with the exact hold, in the frequency "
                       "domain (docs/solver_step_frequency.md; dascs_repro.analysis."
                       "step_margins)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--front", default="docs/comparison_front.csv")
    p.add_argument("--rows", nargs="+", default=["PID/37", "PID_FF/4", "PID/4", "PID_FF/35",
                                                 "PID/13"], help="FAMILY/candidate rows of "
                   "--front, fixed-gain families")
    p.add_argument("--poses", type=int, default=4, help="poses along the circle, each "
                   "without and with the payload (as `frequency`)")
    p.add_argument("--substeps", nargs="+", type=int, default=[1, 2, 4, 8, 16],
                   help="solver steps a sample compared, increasing")
    p.add_argument("--time-domain", default="docs/solver_step.json",
                   help="the time-domain margins set beside (`solver-step`'s record)")
    p.add_argument("--restart-each-step", action="store_true",
                   help="the solver restarted at every step (solver.restart_each_step)")
    p.add_argument("--out", default="docs/solver_step_frequency.json")
    p.add_argument("--doc", default="docs/solver_step_frequency.md")
    p.add_argument("--from-record", action="store_true", help="write the page from --out "
                   "as it is (no computation)")
    p.set_defaults(func=_solver_step_frequency)

    p = sub.add_parser("frequency", help="the frequency-domain check of the margins: the "
                       "linearised plant's modes and coupling, the fixed-gain loops' "
                       "margins, and the front's beside their time-domain ones "
                       "(docs/frequency.md; dascs_repro.outputs.frequency_check)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--out", default="results/frequency/frequency.json",
                   help="the report; the figure and margin_comparison.md go beside it")
    p.add_argument("--front", default="docs/comparison_front.csv",
                   help="the comparison whose fixed-gain front rows are compared")
    p.add_argument("--poses", type=int, default=4, help="poses along the circle, each "
                   "without and with the payload")
    p.add_argument("--sim", default="results/sim", help="the nominal runs (the adaptive "
                   "controllers' frozen-gain margins)")
    p.set_defaults(func=_frequency)

    p = sub.add_parser("compare", help="the fair comparison: every family of config "
                       "`comparison` at its best for the same robustness "
                       "(dascs_repro.search.comparison)")
    p.add_argument("--config", default="config/config.yaml")
    _executor_arguments(p)
    p.add_argument("--out", default="results/comparison/comparison_front.csv")
    p.add_argument("--comparison", help="a YAML file whose `comparison` section replaces "
                   "the config's (config/comparison_equal_effort.yaml: issue 37's rerun)")
    p.set_defaults(func=_compare)

    p = sub.add_parser("comparison-diff", help="what a rerun of the comparison changed: the "
                       "verdicts of config `comparison` in both tables, each that changed "
                       "and why, and every candidate's margins in both "
                       "(dascs_repro.analysis.comparison_diff; issue 36)")
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--before", default="docs/comparison_front.csv")
    p.add_argument("--after", required=True, help="the rerun's comparison_front.csv")
    p.add_argument("--out", default="results/comparison/rerun_diff.md")
    p.set_defaults(func=_comparison_diff)

    p = sub.add_parser("verdicts", help="each family's pick of a comparison record run on "
                       "the scenarios and the Monte Carlo draws of config `monte_carlo`: win "
                       "rates with intervals (dascs_repro.search.verdicts; docs/verdicts.md)")
    p.add_argument("--config", default="config/config.yaml")
    _executor_arguments(p)
    p.add_argument("--comparison-record", default="docs/comparison_front.csv",
                   help="the comparison's table (its .json beside it)")
    p.add_argument("--out", default="results/verdicts")
    p.add_argument("--pairs", type=lambda text: [p.split(":") for p in text.split(",")],
                   help="FIRST:OTHER,...: replaces monte_carlo.pairs")
    p.add_argument("--levels", type=lambda text: [list(map(float, x.split(":")))
                                                  for x in text.split(",")],
                   help="DELAY_S:GAIN,...: replaces monte_carlo.levels")
    p.add_argument("--draws", type=_positive_int, help="replaces monte_carlo.draws")
    p.set_defaults(func=_verdicts)

    p = sub.add_parser("validate", help="check a config file and exit")
    p.add_argument("--config", default="config/config.yaml")
    p.set_defaults(func=_validate)

    p = sub.add_parser("baselines", help="compare metrics with tests/baselines (exit 1 on a "
                       "violation), or overwrite the baselines (docs/baselines.md)")
    p.add_argument("action", choices=["compare", "update"])
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--metrics", default="results/metrics")
    p.add_argument("--sim", default="results/sim", help="run metadata (config, versions)")
    p.add_argument("--baselines", default="tests/baselines")
    p.add_argument("--tolerances", help="default: {baselines}/tolerances.yaml (compare)")
    p.add_argument("--report", help="also write the Markdown report here (compare)")
    p.set_defaults(func=_baselines)

    p = sub.add_parser("studies", help="list the config's studies: points, runs, what "
                       "each varies")
    p.add_argument("--config", default="config/config.yaml")
    p.set_defaults(func=_studies)

    p = sub.add_parser("docs", help="copy the generated summaries (results/summary.md, "
                       "results/studies/summary.md) into the README and docs/ where they "
                       "are quoted (sync), or exit 1 if a quote differs (check)")
    p.add_argument("action", choices=["sync", "check"])
    p.add_argument("--root", default=".", help="the repository")
    p.add_argument("--from-baselines", action="store_true",
                   help="results/summary.md as the pipeline writes it from the metrics of "
                        "tests/baselines (no run needed; after `make baselines-update`)")
    p.set_defaults(func=_docs)
    return parser


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    try:
        args.func(args)
    except ConfigError as err:
        print(f"configuration error: {err}", file=sys.stderr)
        return 2
    except SimulationError as err:
        print(f"simulation failed: {err}", file=sys.stderr)
        return 1
    return 0
