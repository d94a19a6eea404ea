"""How the searches scale with their executor and workers (issue #26): prints one table and
writes JSON.

Usage (from the repository root, inside the project venv; `make benchmark` runs it)::

    python benchmarks/search_scaling.py [--executors local,dask] [--workers 1,2] [--out benchmarks/out/search_scaling.json]

Measured for every executor x worker count (:mod:`dascs_repro.search.executors`):

* start-up: opening the executor (its pool or Dask cluster, until a worker is ready);
* overhead per evaluation: :data:`TRIVIAL_JOBS` jobs that do nothing, wall time x workers
  / jobs (what each evaluation costs besides its own work);
* throughput: :data:`RUNS` tuning evaluations (one closed-loop run each: SMRAC on the
  paper scenario cut to :data:`RUN_DURATION` s), in evaluations per second, and the
  speed-up over the same executor with one worker;
* one tuning pass: `dascs-repro tune --max-passes 1` on the paper scenario cut to 1 s,
  robustness set cut to the nominal run, no PID: stage 1's one pass (19 coordinates,
  2-6 candidates each) and stage 2's grid (42 points), their wall times from the record.

``--executors slurm`` needs a SLURM cluster and your Dask settings for it (docs/cluster.md).
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import time
from pathlib import Path

from dascs_repro.config.loading import load_config
from dascs_repro.search.executors import open_executor
from dascs_repro.search.objective import evaluate
from dascs_repro.search.tuning import tune

ROOT = Path(__file__).resolve().parents[1]
TRIVIAL_JOBS = 200
RUNS = 12
RUN_DURATION = 2.0  # s


def _nothing(x):
    return x


def _one_run(config):
    """A tuning evaluation of one member: J of SMRAC (objective.evaluate)."""
    return evaluate(config, "SMRAC")[0]


def short(config: dict, duration: float) -> dict:
    """The paper scenario cut to ``duration`` (payload at half of it), tuning robustness
    set cut to the nominal run."""
    cfg = copy.deepcopy(config)
    paper = cfg["scenarios"]["paper"]
    paper["duration"] = duration
    if paper.get("payload"):
        paper["payload"]["time"] = duration / 2
    cfg["tuning"]["robustness"] = {"nominal": {}}
    return cfg


def measure(config: dict, executor: str, workers: int) -> dict:
    start = time.perf_counter()
    with open_executor(executor, workers) as pool:
        startup = time.perf_counter() - start
        start = time.perf_counter()
        list(pool.map(_nothing, list(range(TRIVIAL_JOBS))))
        overhead = (time.perf_counter() - start) * workers / TRIVIAL_JOBS
        run_config = short(config, RUN_DURATION)
        start = time.perf_counter()
        list(pool.map(_one_run, [run_config] * RUNS))
        runs_s = time.perf_counter() - start
    start = time.perf_counter()
    record = tune(short(config, 1.0), pid=None, workers=workers, executor=executor, max_passes=1)
    return {"startup_s": startup, "overhead_per_evaluation_ms": 1e3 * overhead,
            "evaluations_per_s": RUNS / runs_s,
            "tuning_pass_s": {"stage1_one_pass": record["stage1_wall_time_s"],
                              "stage2_grid": record["stage2_wall_time_s"],
                              "whole_call": time.perf_counter() - start}}


def format_table(results: dict) -> str:
    lines = [f"{'executor':10s} {'workers':>7s} {'start-up s':>10s} {'overhead ms':>11s} "
             f"{'eval/s':>7s} {'speed-up':>8s} {'stage-1 pass s':>14s} {'stage-2 grid s':>14s}"]
    for key, r in results.items():
        executor, workers = key.split(":")
        one = results.get(f"{executor}:1")
        speedup = r["evaluations_per_s"] / one["evaluations_per_s"] if one else float("nan")
        lines.append(f"{executor:10s} {workers:>7s} {r['startup_s']:10.2f} "
                     f"{r['overhead_per_evaluation_ms']:11.2f} {r['evaluations_per_s']:7.2f} "
                     f"{speedup:8.2f} {r['tuning_pass_s']['stage1_one_pass']:14.1f} "
                     f"{r['tuning_pass_s']['stage2_grid']:14.1f}")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--executors", default="local,dask")
    parser.add_argument("--workers", default=f"1,2,{os.cpu_count()}",
                        help="worker counts (default: 1, 2 and this machine's CPUs)")
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "out" / "search_scaling.json"))
    args = parser.parse_args()
    config = load_config(ROOT / "config" / "config.yaml")
    counts = sorted({int(w) for w in args.workers.split(",")})
    cases = [(e, w) for e in args.executors.split(",") for w in counts]
    results = {}
    for k, (executor, workers) in enumerate(cases):
        print(f"[{k + 1}/{len(cases)}] {executor}, {workers} worker(s) ...", flush=True)
        results[f"{executor}:{workers}"] = measure(config, executor, workers)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps({"cpus": os.cpu_count(), "results": results},
                                         indent=2) + "\n")
    print(format_table(results))


if __name__ == "__main__":
    main()
