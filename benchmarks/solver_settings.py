"""The solver's own cost against its settings, each with its error (issue 40, item 2):
prints one table and writes JSON.

Usage (from the repository root, inside the project venv; `make benchmark` runs it)::

    python benchmarks/solver_settings.py [--repeat 3] [--variants configured,fast_build] [--out benchmarks/out/solver_settings.json]

For every variant of :data:`VARIANTS` (the configured settings, and each candidate
change on its own), in a fresh interpreter (Exudyn's faster build is chosen at import):

* the solver's cost: the `paper` scenario's SMRAC forces replayed in open loop (10 s,
  no controller), CPU time, min of ``--repeat``; and its speed-up over the configured
  settings;
* Newton iterations and Jacobian updates per step;
* the error: the paper scenario's Table 2 metrics under SMRAC and DASCS against those of
  a converged solve (Newton tolerances 1e-11 / 1e-13), as the largest share of a
  baseline tolerance (tests/baselines/tolerances.yaml) that any metric uses; the
  solver-accuracy test (tests/model/test_solver_accuracy.py) allows 0.25.

CPU time (``time.process_time``) rather than wall time, so that the speed-ups hold on a
machine doing other work; the error is deterministic.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: Candidate settings: name -> (what it changes, config ``solver`` overrides, Exudyn
#: settings set directly (dotted path -> value; not config keys), environment).
VARIANTS = {
    "configured": ("config/config.yaml's solver block", {}, {}, {}),
    "converged": ("Newton tolerances 1e-11 relative, 1e-13 absolute (the reference)",
                  {"newton_relative_tolerance": 1e-11, "newton_absolute_tolerance": 1e-13}, {}, {}),
    "newton_1e-7": ("Newton relative tolerance 1e-7, contractivity 0.02",
                    {"newton_relative_tolerance": 1e-7, "modified_newton_contractivity": 0.02}, {}, {}),
    "newton_1e-6": ("Newton relative tolerance 1e-6", {"newton_relative_tolerance": 1e-6}, {}, {}),
    "full_newton": ("full Newton (a new Jacobian every iteration)", {"modified_newton": False}, {}, {}),
    "jacobian_per_step": ("modified Newton, the Jacobian updated once per step",
                          {}, {"timeIntegration.newton.modifiedNewtonJacUpdatePerStep": True}, {}),
    "newmark_index2": ("Newmark (no numerical damping) with index-2 (velocity-level) "
                       "constraints (Exudyn allows index 2 only with Newmark)",
                       {}, {"timeIntegration.generalizedAlpha.useNewmark": True,
                            "timeIntegration.generalizedAlpha.useIndex2Constraints": True}, {}),
    "eigen_dense": ("dense LU (Eigen) instead of sparse LU",
                    {}, {"linearSolver.solverType": "EigenDense"}, {}),
    "fast_build": ("Exudyn's build without range checks (EXUDYN_MODULE=fast)",
                   {}, {}, {"EXUDYN_MODULE": "fast"}),
    "restart_each_step": ("the integrator restarted at every step, the held force a "
                          "zero-order hold (solver.restart_each_step; its error is the "
                          "blend of one run that it removes, not Newton's)",
                          {"restart_each_step": True}, {}, {}),
}


def measure(name: str, repeat: int) -> dict:
    """One variant, in this interpreter: solver CPU time, Newton counts, the metrics."""
    import exudyn as exu  # after the environment chose the build

    import dascs_repro.model.solver as solver
    from dascs_repro.analysis.metrics import compute_metrics
    from dascs_repro.config.loading import load_config
    from dascs_repro.config.resolve import run_config
    from dascs_repro.model.solver import newton_statistics
    from dascs_repro.run.closed_loop import run_closed_loop

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from run_benchmark import FORCE_COLUMNS, open_loop_replay

    _, overrides, direct, _ = VARIANTS[name]
    configured = solver.simulation_settings

    def settings(solver_cfg, duration):
        result = configured(solver_cfg, duration)
        for path, value in direct.items():
            *parents, leaf = path.split(".")
            target = result
            for part in parents:
                target = getattr(target, part)
            if leaf == "solverType":
                value = getattr(exu.LinearSolverType, value)
            setattr(target, leaf, value)
        return result

    solver.simulation_settings = settings
    import dascs_repro.run.closed_loop as closed_loop
    closed_loop.simulation_settings = settings
    import run_benchmark
    run_benchmark.simulation_settings = settings

    config = load_config(ROOT / "config" / "config.yaml")
    config["solver"] |= overrides
    metrics, forces = {}, None
    for controller in ("SMRAC", "DASCS"):
        rc = run_config(config, "paper", controller)
        series, _ = run_closed_loop(rc)
        metrics[controller] = compute_metrics(series, rc["payload"]["time"], **config["metrics"]).to_dict("split")
        if controller == "SMRAC":
            forces, smrac = series[FORCE_COLUMNS].to_numpy(), rc
    times = []
    for _ in range(repeat):
        start = time.process_time()
        plant = open_loop_replay(smrac, forces)
        times.append(time.process_time() - start)
    stats = newton_statistics(plant)
    return {"solver_cpu_s": min(times),
            "newton_per_step": stats["newton_iterations"] / stats["steps"],
            "jacobians_per_step": stats["jacobian_updates"] / stats["steps"],
            "metrics": metrics}


def error_share(metrics: dict, reference: dict) -> float:
    """The largest share of a baseline tolerance any metric of ``metrics`` is away from
    ``reference`` (both: controller -> Table 2 metrics as a dict of records)."""
    import pandas as pd

    from dascs_repro.pipeline.baselines import compare_tables, read_tolerances

    tolerances = read_tolerances(ROOT / "tests" / "baselines" / "tolerances.yaml")
    worst = 0.0
    for controller, table in metrics.items():
        key = f"paper/{controller}"
        cells = compare_tables({key: pd.DataFrame(**reference[controller])},
                               {key: pd.DataFrame(**table)}, tolerances)
        numeric = cells["difference"].notna()
        if not numeric.any():
            continue
        worst = max(worst, float((cells.loc[numeric, "difference"].abs()
                                  / cells.loc[numeric, "tolerance"]).max()))
    return worst


def run_variant(name: str, repeat: int) -> dict:
    """:func:`measure` of one variant in a fresh interpreter with its environment."""
    env = os.environ | VARIANTS[name][3]
    out = subprocess.run([sys.executable, __file__, "--measure", name, "--repeat", str(repeat)],
                         cwd=ROOT, env=env, capture_output=True, text=True)
    if out.returncode:
        return {"failed": out.stderr.strip().splitlines()[-1] if out.stderr.strip() else "failed"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def format_table(results: dict) -> str:
    """One row per variant: what it changes, solver CPU s, speed-up, Newton, error."""
    base = results["configured"]["solver_cpu_s"]
    lines = [f"{'variant':20s} {'solver CPU s':>12s} {'speed-up':>9s} {'Newton/step':>12s} "
             f"{'Jac/step':>9s} {'error (share of tol.)':>22s}  what it changes"]
    for name, r in results.items():
        what = VARIANTS[name][0]
        if "failed" in r:
            lines.append(f"{name:20s} {'failed':>12s} {'':9s} {'':12s} {'':9s} {'':22s}  {what}: {r['failed']}")
            continue
        lines.append(f"{name:20s} {r['solver_cpu_s']:12.2f} {base / r['solver_cpu_s']:8.2f}x "
                     f"{r['newton_per_step']:12.2f} {r['jacobians_per_step']:9.2f} "
                     f"{r['error_share']:22.3f}  {what}")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--variants", default=",".join(VARIANTS),
                        help=f"comma-separated, of {', '.join(VARIANTS)}")
    parser.add_argument("--measure", help=argparse.SUPPRESS)  # one variant, in this process
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "out" / "solver_settings.json"))
    args = parser.parse_args()
    if args.measure:
        print(json.dumps(measure(args.measure, args.repeat)))
        return
    names = ["configured", "converged"] + [n for n in args.variants.split(",")
                                           if n not in ("configured", "converged")]
    unknown = [n for n in names if n not in VARIANTS]
    if unknown:
        raise SystemExit(f"--variants: {unknown} not among {list(VARIANTS)}")
    results, start = {}, time.perf_counter()
    for done, name in enumerate(names, 1):
        results[name] = run_variant(name, args.repeat)
        elapsed = time.perf_counter() - start
        print(f"[{done}/{len(names)}] {name}: {results[name].get('solver_cpu_s', 'failed')} "
              f"(about {elapsed / done * (len(names) - done):.0f} s left)", file=sys.stderr, flush=True)
    reference = results["converged"]["metrics"]
    for r in results.values():
        if "metrics" in r:
            r["error_share"] = error_share(r.pop("metrics"), reference)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(results, indent=2) + "\n")
    print(format_table(results))


if __name__ == "__main__":
    main()
