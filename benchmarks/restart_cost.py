"""Where the restarted solver's time goes (``solver.restart_each_step``, the margin runs'
solver; issue 40, item 2): prints one table and writes JSON.

Usage (from the repository root, inside the project venv; `make benchmark` runs it)::

    python benchmarks/restart_cost.py [--duration 2] [--out benchmarks/out/restart_cost.json]

The `paper` scenario under SMRAC, cut to ``--duration`` s, in closed loop:

* CPU time of the run restarted at every step as the runs make it (one Newmark run
  whose start-of-step accelerations are set to the consistent ones,
  ``dascs_repro.model.solver``), of the same run restarted step by step as the runs made
  it until Dec 25 (``restarted_step_by_step``: the same numbers to Newton's tolerance,
  ``tests/model/test_solver.py``), and of the configured run (one generalized-alpha run,
  not restarted);
* of the restarted run, the time inside the consistent-acceleration solve of each step
  (cProfile's own time of ``InitializeSolverInitialConditions``);
* that solve alone, repeated at the run's last state, with its velocities and with them
  set to zero: Exudyn skips the derivative of the constraint Jacobian times the
  velocities, (C_q v)_q, which it differentiates numerically joint by joint, when the
  velocities are zero, so the difference is that derivative's cost.

CPU time (``time.process_time``), so that the shares hold on a machine doing other work.
"""

from __future__ import annotations

import argparse
import copy
import cProfile
import json
import pstats
import time
from pathlib import Path

import exudyn as exu

import dascs_repro.model.solver as solver_module
from dascs_repro.config.loading import load_config
from dascs_repro.config.resolve import run_config
from dascs_repro.run.closed_loop import SampleLoop, run_closed_loop
from dascs_repro.model.solver import restarted_step_by_step, simulation_settings, solve

ROOT = Path(__file__).resolve().parents[1]
#: The consistent-acceleration solve, the restart's own cost.
CONSISTENT_SOLVE = "InitializeSolverInitialConditions"


def _run_config(duration: float, restart: bool) -> dict:
    rc = run_config(load_config(ROOT / "config/config.yaml"), "paper", "SMRAC")
    rc["duration"] = duration
    rc["solver"] = dict(rc["solver"], restart_each_step=restart)
    return rc


def _cpu(function) -> float:
    start = time.process_time()
    function()
    return time.process_time() - start


def _step_by_step_cpu(rc: dict) -> float:
    """CPU time of the run restarted step by step (:func:`restarted_step_by_step`), s."""
    fast = solver_module._solve_restarting
    solver_module._solve_restarting = restarted_step_by_step
    try:
        return _cpu(lambda: run_closed_loop(copy.deepcopy(rc)))
    finally:
        solver_module._solve_restarting = fast


def _consistent_solve_time(rc: dict) -> float:
    """Own CPU time of :data:`CONSISTENT_SOLVE` in one restarted run, s."""
    profile = cProfile.Profile(time.process_time)
    profile.runcall(run_closed_loop, copy.deepcopy(rc))
    stats = pstats.Stats(profile).stats
    return sum(row[2] for (_, _, function), row in stats.items() if CONSISTENT_SOLVE in function)


def _consistent_acceleration_solve(rc: dict, repeat: int) -> dict:
    """CPU time of one consistent-acceleration solve at the state a restarted run ends
    in, with its velocities and with them zero, s."""
    loop = SampleLoop(copy.deepcopy(rc))
    settings = simulation_settings(rc["solver"], rc["duration"])
    solve(loop.plant, settings, loop.pre_step, restart_each_step=True)
    mbs, solver = loop.plant.mbs, exu.MainSolverImplicitSecondOrder()
    data, initial = mbs.systemData, exu.ConfigurationType.Initial
    settings.timeIntegration.generalizedAlpha.computeInitialAccelerations = True
    data.SetSystemState(data.GetSystemState(), configuration=initial)
    solver.InitializeSolver(mbs, settings)

    def per_solve() -> float:
        def solves():
            for _ in range(repeat):
                data.SetSystemState(data.GetSystemState(), configuration=initial)
                solver.InitializeSolverInitialConditions(mbs, settings)
        return _cpu(solves) / repeat

    with_velocities = per_solve()
    data.SetODE2Coordinates_t(0 * data.GetODE2Coordinates_t())
    return {"with_velocities_s": with_velocities, "velocities_zero_s": per_solve()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--duration", type=float, default=2.0, help="s of the run")
    parser.add_argument("--out", default="benchmarks/out/restart_cost.json")
    args = parser.parse_args()
    restarted, configured = (_run_config(args.duration, r) for r in (True, False))
    steps = int(round(args.duration / float(restarted["solver"]["step"])))
    cpu = {name: min(_cpu(lambda: run_closed_loop(copy.deepcopy(rc))) for _ in range(2))
           for name, rc in (("restarted", restarted), ("configured", configured))}
    cpu["restarted_step_by_step"] = min(_step_by_step_cpu(restarted) for _ in range(2))
    consistent = _consistent_solve_time(restarted)
    solve_alone = _consistent_acceleration_solve(restarted, repeat=300)
    ms = {"restarted run": cpu["restarted"] / steps,
          f"  of it: {CONSISTENT_SOLVE}": consistent / steps,
          "restarted step by step (until Dec 25)": cpu["restarted_step_by_step"] / steps,
          "configured run": cpu["configured"] / steps,
          "consistent accelerations alone": solve_alone["with_velocities_s"],
          "  with the velocities zero": solve_alone["velocities_zero_s"]}
    print(f"The restarted solver's cost, SMRAC on paper cut to {args.duration:g} s "
          f"({steps} steps), CPU ms a step:")
    for name, s in ms.items():
        print(f"  {name:<44} {1e3 * s:7.3f}")
    print(f"  restarted over configured: {cpu['restarted'] / cpu['configured']:.2f}x; "
          f"step by step over restarted: {cpu['restarted_step_by_step'] / cpu['restarted']:.2f}x")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"duration_s": args.duration, "steps": steps, "cpu_s": cpu,
                               "consistent_solve_in_run_s": consistent,
                               "consistent_acceleration_solve_s": solve_alone},
                              indent=2) + "\n")


if __name__ == "__main__":
    main()
