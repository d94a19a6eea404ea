"""Benchmark of the reproduction (issue #7): prints one table and writes JSON.

Usage (from the repository root, inside the project venv; `make benchmark` does this)::

    python benchmarks/run_benchmark.py [--repeat 3] [--skip-pipeline] [--out benchmarks/out/benchmark.json] [--record CONDITIONS]

Measured, each repeated ``--repeat`` times (min and median reported):

* closed loop: the paper scenario (10 s at the configured step) per controller;
* open loop, same motion: the forces the closed loop applied, replayed into a fresh plant
  with no controller (the solver's own cost plus a minimal force-setting callback);
* closed over open loop, and the controller share = 1 - open/closed, per controller;
* one controller step alone (six legs), in microseconds, on the recorded inputs; and the
  two halves of the exchange alone: reading the state, applying six forces;
* Newton iterations per step; peak resident memory of one run (separate process);
* writing one run's time series and metadata (:func:`~dascs_repro.run.files.write_run`);
* the whole default ``snakemake --cores 2`` from clean in a temporary copy;
* an 8-run sweep (4 scenarios x 2 controllers) at ``--cores 1`` and ``--cores 2``:
  parallel efficiency = T1 / (2 T2);
* a study of :data:`STUDY_RUNS` runs (``snakemake --cores 2 studies`` from clean, in
  batches of ``study_batch_size``): its wall time over the floor N x (open-loop time of
  one run) / 2 cores, and where the rest goes (:func:`study_breakdown`: the controller,
  metrics and writing per run, a fresh interpreter per batch job, Snakemake's parse and
  DAG, the rest); and its wall over the closed-loop floor (N x closed loop / 2), and over
  N x (a closed-loop run while another runs beside it) / 2, which holds what two runs at
  once cost each other on this machine.

Targets (:data:`TARGETS`, never asserted in tests; the table prints each with met / not
met): closed loop <= 1.1 x open loop for every controller (issue 40); controller step
<= 20 us; default pipeline <= 30 s; parallel efficiency >= 85 %; a study within 1.2 x its
closed-loop floor, N x (closed-loop time of one run) / 2 cores (issue 40). The stable keys
of ``benchmark.json`` (:func:`headline`): ``closed_over_open``, ``solver_s``,
``study_over_floor``. The solver's cost against its settings: ``solver_settings.py``.
"""

from __future__ import annotations

import argparse
import copy
import json
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from dascs_repro.analysis.measure import run_metrics
from dascs_repro.config.loading import load_config
from dascs_repro.config.resolve import run_config
from dascs_repro.control.registry import make_controller
from dascs_repro.model.geometry import geometry_from_config
from dascs_repro.model.solver import simulation_settings, solve
from dascs_repro.model.trajectories import desired_leg_motion, desired_pose
from dascs_repro.pipeline.workflow_copy import copy_workflow
from dascs_repro.run.closed_loop import apply_payload_if_due, initial_plant, run_closed_loop
from dascs_repro.run.files import write_run

ROOT = Path(__file__).resolve().parents[1]
FORCE_COLUMNS = [f"force{i}" for i in range(1, 7)]


def _timed(fn, repeat):
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return {"min": min(times), "median": statistics.median(times)}, result


def open_loop_replay(rc: dict, forces: np.ndarray):
    """Replay recorded forces into a fresh plant (same motion, no controller).

    Returns the plant at the end of the run (its state and Newton statistics).
    """
    h = rc["solver"]["step"]
    steps_per_sample = int(round(rc["sample_period"] / h))
    plant = initial_plant(rc, geometry_from_config(rc["plant"]["geometry"]))

    def pre_step(mbs, t_end):
        step = int(round(t_end / h)) - 1
        if step % steps_per_sample == 0 and step // steps_per_sample < len(forces):
            k = step // steps_per_sample
            apply_payload_if_due(plant, rc.get("payload"), k * rc["sample_period"], h)
            plant.set_leg_forces(forces[k])
        return True

    solve(plant, simulation_settings(rc["solver"], rc["duration"]), pre_step,
          rc["solver"].get("restart_each_step", False))
    return plant


def controller_step_us(rc: dict, series, repeat: int) -> float:
    """Microseconds per controller step (six legs) on the recorded measurements."""
    geometry = geometry_from_config(rc["plant"]["geometry"])
    t = series["t"].to_numpy()
    pose, rate, acc = desired_pose(rc["trajectory"], t)
    qd, qd_dot, qd_ddot = desired_leg_motion(geometry, pose, rate, acc)
    q = series[[f"q{i}" for i in range(1, 7)]].to_numpy()
    q_dot = series[[f"qdot{i}" for i in range(1, 7)]].to_numpy()
    best = float("inf")
    for _ in range(repeat):
        ctrl = make_controller(rc["controller_config"], rc["common_gains"], rc["sample_period"])
        start = time.perf_counter()
        for k in range(len(t)):
            ctrl.step(t[k], q[k], q_dot[k], qd[k], qd_dot[k], qd_ddot[k])
        best = min(best, (time.perf_counter() - start) / len(t) * 1e6)
    return best


def exchange_us(rc: dict, repeat: int, calls: int = 10000) -> dict:
    """Microseconds per state read and per six-force write, on an assembled plant."""
    plant = initial_plant(rc, geometry_from_config(rc["plant"]["geometry"]))
    forces = np.full(6, 40.0)

    def per_call_us(call):
        def many():
            for _ in range(calls):
                call()
        return _timed(many, repeat)[0]["min"] / calls * 1e6

    return {"read_state_us": per_call_us(plant.read_state),
            "set_forces_us": per_call_us(lambda: plant.set_leg_forces(forces))}


def write_seconds(series, meta, repeat: int) -> dict:
    """Wall time of writing one run (gzip CSV + JSON) into a temporary directory."""
    with tempfile.TemporaryDirectory(prefix="dascs-bench-io-") as tmp:
        timing, _ = _timed(lambda: write_run(series, meta, Path(tmp) / "run.csv.gz",
                                             Path(tmp) / "run.json"), repeat)
    return timing


def peak_memory_mb(controller: str) -> float:
    """Peak RSS of one closed-loop run in a fresh process, MB."""
    code = ("import resource; from dascs_repro.run.closed_loop import run_closed_loop;"
            "from dascs_repro.config.resolve import run_config;"
            "from dascs_repro.config.loading import load_config;"
            f"c = load_config({str(ROOT / 'config/config.yaml')!r});"
            f"run_closed_loop(run_config(c, 'paper', {controller!r}));"
            "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return int(out.stdout.strip().splitlines()[-1]) / 1024.0


def closed_loop_two_at_once_s(controller: str) -> float:
    """The closed-loop wall time of one 10 s run while a second one runs beside it on the
    other core (two processes, each timing its own run, the mean of the two): what a run
    costs when a study keeps both cores busy."""
    code = ("import time; from dascs_repro.run.closed_loop import run_closed_loop;"
            "from dascs_repro.config.resolve import run_config;"
            "from dascs_repro.config.loading import load_config;"
            f"rc = run_config(load_config({str(ROOT / 'config/config.yaml')!r}), 'paper', {controller!r});"
            "start = time.perf_counter(); run_closed_loop(rc); print(time.perf_counter() - start)")
    runs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
            for _ in range(2)]
    return statistics.mean(float(run.communicate()[0].strip().splitlines()[-1]) for run in runs)


def _repo_copy(config: dict | None = None) -> Path:
    return copy_workflow(ROOT, Path(tempfile.mkdtemp(prefix="dascs-bench-")), config)


def _snakemake_wall(workdir: Path, cores: int, targets=("all",)) -> float:
    start = time.perf_counter()
    run = subprocess.run([sys.executable, "-m", "snakemake", *targets, "--cores", str(cores),
                          "--quiet", "all"], cwd=workdir, capture_output=True, text=True)
    if run.returncode:
        raise RuntimeError(f"snakemake failed in {workdir}:\n{run.stdout[-2000:]}{run.stderr[-2000:]}")
    return time.perf_counter() - start


def metrics_seconds(series, meta, settings: dict, repeat: int) -> dict:
    """Table 2's metrics of one run (what a study job computes after each run)."""
    return _timed(lambda: run_metrics(series, meta, settings), repeat)[0]


def import_seconds(repeat: int) -> dict:
    """A study job's fresh interpreter: Snakemake's script preamble, the package and Exudyn."""
    code = "import snakemake.script, dascs_repro.analysis.measure, exudyn"
    return _timed(lambda: subprocess.run([sys.executable, "-c", code], check=True), repeat)[0]


def dry_run_seconds(workdir: Path) -> float:
    """Snakemake parsing the workflow and building the study's DAG, no job run."""
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "snakemake", "studies", "--cores", "2", "-n",
                    "--quiet", "all"], cwd=workdir, check=True, capture_output=True)
    return time.perf_counter() - start


def study_breakdown(r: dict, batches: int) -> dict:
    """The study's wall time split into what its parts cost on 2 cores: the solver
    (the floor), the controller (closed minus open loop), metrics and writing per run,
    what two runs at once lose to each other (from the sweep's parallel efficiency), one
    fresh interpreter per batch job, Snakemake's parse and DAG; the rest is the summary
    jobs and Snakemake's scheduling between jobs."""
    adaptive = [c for name, c in r["controllers"].items() if name in ("SMRAC", "DASCS")]
    per_run = {key: statistics.mean(fn(c) for c in adaptive) for key, fn in {
        "controller": lambda c: c["closed_loop_s"]["min"] - c["open_loop_s"]["min"],
        "metrics": lambda c: c["metrics_s"]["min"],
        "writing": lambda c: c["write_run_s"]["min"]}.items()}
    parts = {"solver (the floor)": r["study"]["floor_s"],
             **{f"{k}, {STUDY_RUNS} runs": STUDY_RUNS * v / 2 for k, v in per_run.items()}}
    # two runs at once on 2 cores are each slower than one alone: an estimate from the
    # sweep's parallel efficiency (which also holds its own Snakemake overhead)
    parts["two runs sharing the cores"] = sum(parts.values()) * (
        1 / r["sweep8"]["parallel_efficiency"] - 1)
    parts[f"interpreter start-up, {batches} batch jobs"] = batches * r["imports_s"]["min"] / 2
    parts["Snakemake: parse and DAG"] = r["study"]["dry_run_s"]
    parts["the rest: summary jobs, scheduling"] = r["study"]["wall_s"] - sum(parts.values())
    return parts


def sweep_config(config: dict) -> dict:
    """Four variants of the paper scenario (payload time) x two controllers = 8 runs."""
    cfg = copy.deepcopy(config)
    base = cfg["scenarios"]["paper"]
    # Payloads at other times than the paper's 3 s: not compared with the paper.
    cfg["scenarios"] = {f"sweep{k}": copy.deepcopy(base) | {"payload": dict(base["payload"], time=2.0 + k),
                                                           "compare_with_paper": False,
                                                           "controllers": ["SMRAC", "DASCS"]}
                        for k in range(4)}
    for section in ("tuning", "margins", "studies"):  # they vary `paper`, which the sweep replaces
        cfg.pop(section, None)
    return cfg


#: Runs of the throughput study: 20 payload masses x SMRAC, DASCS (the paper scenario).
STUDY_RUNS = 40


def study_config(config: dict) -> dict:
    """The paper scenario varied over 20 payload masses, for SMRAC and DASCS: 40 runs of
    the same cost, and nothing else to run."""
    cfg = copy.deepcopy(config)
    cfg["studies"] = {"throughput": {
        "description": "benchmark: 20 payload masses", "base": "paper",
        "controllers": ["SMRAC", "DASCS"],
        "values": {"payload.mass": [30.0 + k for k in range(STUDY_RUNS // 2)]}}}
    return cfg


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--skip-pipeline", action="store_true",
                        help="skip the Snakemake timings (pipeline from clean, sweep)")
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "out" / "benchmark.json"))
    parser.add_argument("--record", metavar="CONDITIONS",
                        help="also write the headline keys to docs/benchmark.json, which the "
                             "README quotes, with these measuring conditions (e.g. 'quiet "
                             "2-core machine'); needs the pipeline timings")
    args = parser.parse_args()
    if args.record and args.skip_pipeline:
        parser.error("--record needs the study's timing: drop --skip-pipeline")
    config = load_config(ROOT / "config" / "config.yaml")
    results = {"repeat": args.repeat, "controllers": {}}
    for controller in config["scenarios"]["paper"]["controllers"]:
        rc = run_config(config, "paper", controller)
        closed, (series, meta) = _timed(lambda: run_closed_loop(rc), args.repeat)
        forces = series[FORCE_COLUMNS].to_numpy()
        opened, _ = _timed(lambda: open_loop_replay(rc, forces), args.repeat)
        stats = meta["solver_statistics"]
        results["controllers"][controller] = {
            "closed_loop_s": closed, "open_loop_s": opened,
            "closed_over_open": closed["min"] / opened["min"],
            "controller_share": 1.0 - opened["min"] / closed["min"],
            "controller_step_us": controller_step_us(rc, series, args.repeat),
            **exchange_us(rc, args.repeat),
            "newton_iterations_per_step": stats["newton_iterations"] / stats["steps"],
            "peak_memory_mb": peak_memory_mb(controller),
            "write_run_s": write_seconds(series, meta, args.repeat),
            "metrics_s": metrics_seconds(series, meta, config["metrics"], args.repeat),
            "simulated_s": rc["duration"],
        }
    if not args.skip_pipeline:
        results["pipeline_from_clean_s"] = _snakemake_wall(_repo_copy(), 2)
        sweep = sweep_config(config)
        t1 = _snakemake_wall(_repo_copy(sweep), 1, ["metrics_all"])
        t2 = _snakemake_wall(_repo_copy(sweep), 2, ["metrics_all"])
        results["sweep8"] = {"cores1_s": t1, "cores2_s": t2, "parallel_efficiency": t1 / (2 * t2)}
        study_copy = _repo_copy(study_config(config))
        dry_run = dry_run_seconds(study_copy)
        wall = _snakemake_wall(study_copy, 2, ["studies"])
        adaptive = [c for name, c in results["controllers"].items() if name in ("SMRAC", "DASCS")]
        floor = STUDY_RUNS * statistics.mean(c["open_loop_s"]["min"] for c in adaptive) / 2
        closed_floor = STUDY_RUNS * statistics.mean(c["closed_loop_s"]["min"] for c in adaptive) / 2
        pair = statistics.mean(closed_loop_two_at_once_s(name) for name in ("SMRAC", "DASCS"))
        results["imports_s"] = import_seconds(args.repeat)
        results["study"] = {"runs": STUDY_RUNS, "wall_s": wall, "floor_s": floor,
                            "ratio": wall / floor, "closed_loop_floor_s": closed_floor,
                            "ratio_closed_loop": wall / closed_floor,
                            "closed_loop_two_at_once_s": pair,
                            "ratio_two_at_once": wall / (STUDY_RUNS * pair / 2), "dry_run_s": dry_run}
        results["study"]["breakdown_s"] = study_breakdown(
            results, -(-STUDY_RUNS // config["study_batch_size"]))
    results |= headline(results)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(format_table(results))
    if args.record:
        record = {"date": time.strftime("%Y-%m-%d"), "conditions": args.record,
                  "command": "python benchmarks/run_benchmark.py", **headline(results)}
        RECORD.write_text(json.dumps(record, indent=2) + "\n")


#: The measured run the README quotes (``--record``), and the README's sentence.
RECORD = ROOT / "docs" / "benchmark.json"
README_QUOTE = re.compile(r"a 10 s run costs \*\*([\d.]+)–([\d.]+)×\*\* the solver alone, a "
                          r"study \*\*([\d.]+)×\*\* its closed-loop floor")


def quoted(record: dict) -> tuple[str, str, str]:
    """The numbers the README's sentence (:data:`README_QUOTE`) gives for ``record``: the
    least and largest closed over open loop, and the study over its closed-loop floor."""
    ratios = record["closed_over_open"].values()
    return f"{min(ratios):.2f}", f"{max(ratios):.2f}", f"{record['study_over_floor']:.2f}"


def headline(r: dict) -> dict:
    """The stable keys of ``benchmark.json`` that the targets and the README quote:
    ``closed_over_open`` and ``solver_s`` (the open loop, s per 10 s run) per controller,
    and ``study_over_floor`` (the study's wall over its closed-loop floor, N x closed
    loop / 2 cores; absent with ``--skip-pipeline``)."""
    keys = {"closed_over_open": {n: c["closed_over_open"] for n, c in r["controllers"].items()},
            "solver_s": {n: c["open_loop_s"]["min"] for n, c in r["controllers"].items()}}
    if "study" in r:
        keys["study_over_floor"] = r["study"]["ratio_closed_loop"]
    return keys


#: The targets (issue #7), as in README's performance table: row key -> (comparison,
#: bound, how the bound is printed). Never asserted in tests; the table says met / not met.
TARGETS = {
    "closed_over_open": ("<=", 1.1, "<= 1.1 x open loop"),
    "controller_step": ("<=", 20.0, "<= 20 us"),
    "pipeline": ("<=", 30.0, "<= 30 s"),
    "efficiency": (">=", 0.85, ">= 85 %"),
    "study_over_floor": ("<=", 1.2, "<= 1.2 x closed-loop floor"),
}
#: Per-controller rows: label, the value in a controller's results, how it is printed,
#: and the target it is held to (None: no target).
_CONTROLLER_ROWS = (
    ("closed loop, 10 s run: min / median (s)", None,
     lambda c: f"{c['closed_loop_s']['min']:.2f} / {c['closed_loop_s']['median']:.2f}", None),
    ("open loop (the solver): min / median (s)", None,
     lambda c: f"{c['open_loop_s']['min']:.2f} / {c['open_loop_s']['median']:.2f}", None),
    ("closed over open loop", lambda c: c["closed_over_open"],
     lambda c: f"{c['closed_over_open']:.3f}", "closed_over_open"),
    ("controller + state exchange share", None,
     lambda c: f"{100 * c['controller_share']:.1f} %", None),
    ("controller step alone (us, six legs)", lambda c: c["controller_step_us"],
     lambda c: f"{c['controller_step_us']:.1f}", "controller_step"),
    ("state read alone (us)", None, lambda c: f"{c['read_state_us']:.1f}", None),
    ("six forces applied alone (us)", None, lambda c: f"{c['set_forces_us']:.1f}", None),
    ("Newton iterations per step", None, lambda c: f"{c['newton_iterations_per_step']:.2f}", None),
    ("peak memory of one run (MB)", None, lambda c: f"{c['peak_memory_mb']:.0f}", None),
    ("writing the run's files: min (s)", None, lambda c: f"{c['write_run_s']['min']:.2f}", None),
)


def verdict(target: str, values: dict) -> str:
    """``"<= 1.5 s: met"``, or ``"<= 1.5 s: not met (DASCS)"`` naming who misses it.

    ``values``: name (a controller, or ``""`` for a whole-pipeline figure) -> value.
    """
    op, bound, shown = TARGETS[target]
    missed = [name for name, v in values.items() if not (v <= bound if op == "<=" else v >= bound)]
    if not missed:
        return f"{shown}: met"
    named = [n for n in missed if n]
    return f"{shown}: not met" + (f" ({', '.join(named)})" if named else "")


def format_table(r: dict) -> str:
    """The benchmark's table: one column per controller, then the target and whether the
    run met it."""
    names = list(r["controllers"])
    lines = [f"{'quantity':44s} " + " ".join(f"{c:>14s}" for c in names) + "   target"]
    for label, value, shown, target in _CONTROLLER_ROWS:
        row = f"{label:44s} " + " ".join(f"{shown(c):>14s}" for c in r["controllers"].values())
        if target:
            row += "   " + verdict(target, {n: value(c) for n, c in r["controllers"].items()})
        lines.append(row.rstrip())
    if "pipeline_from_clean_s" in r:
        sweep, pad = r["sweep8"], " " * 15 * (len(names) - 1)
        times = f"{sweep['cores1_s']:.1f} / {sweep['cores2_s']:.1f}"
        efficiency = f"{100 * sweep['parallel_efficiency']:.1f} %"
        lines += [f"{'default snakemake --cores 2 from clean (s)':44s} "
                  f"{r['pipeline_from_clean_s']:14.1f}{pad}   "
                  + verdict("pipeline", {"": r["pipeline_from_clean_s"]}),
                  f"{'8-run sweep: cores 1 / cores 2 (s)':44s} {times:>14s}",
                  f"{'parallel efficiency on 2 cores':44s} {efficiency:>14s}{pad}   "
                  + verdict("efficiency", {"": sweep["parallel_efficiency"]})]
    if "study" in r:
        study = r["study"]
        label = f"study of {study['runs']} runs: wall / floor (s)"
        floors = f"{study['wall_s']:.1f} / {study['closed_loop_floor_s']:.1f}"
        lines += [f"{label:44s} {floors:>14s}   (floor: N x closed loop / 2 cores)",
                  f"{'study: wall over closed-loop floor':44s} {study['ratio_closed_loop']:14.2f}"
                  f"{pad}   " + verdict("study_over_floor", {"": study["ratio_closed_loop"]}),
                  f"{'study: wall over open-loop floor':44s} {study['ratio']:14.2f}",
                  f"{'study: over two runs at once (N x pair / 2)':44s} "
                  f"{study['ratio_two_at_once']:14.2f}   (a run beside another: "
                  f"{study['closed_loop_two_at_once_s']:.2f} s)"]
        lines += [f"  {part:42s} {seconds:14.1f}" for part, seconds in study["breakdown_s"].items()]
    return "\n".join(lines)


if __name__ == "__main__":
    main()
