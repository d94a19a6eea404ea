"""Where the restarted solver's time goes (``solver.restart_each_step``, the margin runs'
solver; issue 40, item 2): prints one table and writes JSON.

Usage (from the repository root, inside the project venv; `make benchmark` runs it)::

    python benchmarks/restart_cost.py [--duration 2] [--out benchmarks/out/restart_cost.json]

The `paper` scenario under SMRAC, cut to ``--duration`` s, in closed loop:

* CPU time of the run restarted at every step and of the configured run;
* of the restarted run, the time inside Exudyn's two calls of each step (cProfile's own
  time of each C++ call): ``InitializeSolverInitialConditions``, the accelerations
  consistent with the force just set, and ``SolveSteps``, the step itself, whose Newton
  starts with a new Jacobian at every call (Exudyn requests one at the start of
  ``SolveSteps``);
* the consistent-acceleration solve alone, repeated at the run's last state, with its
  velocities and with them set to zero: Exudyn skips the derivative of the constraint
  Jacobian times the velocities, (C_q v)_q, which it differentiates numerically joint by
  joint, when the velocities are zero, so the difference is that derivative's cost.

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

from dascs_repro.config.loading import load_config
from dascs_repro.config.resolve import run_config
from dascs_repro.run.closed_loop import SampleLoop, run_closed_loop
from dascs_repro.model.solver import simulation_settings, solve

ROOT = Path(__file__).resolve().parents[1]
EXUDYN_CALLS = ("InitializeSolverInitialConditions", "SolveSteps")


def _run_config(duration: float, restart: bool) -> dict:
    rc = run_config(load_config(ROOT / "config/config.yaml"), "paper", "SMRAC")
    rc["duration"] = duration
    rc["solver"] = dict(rc["solver"], restart_each_step=restart)
    return rc


def _cpu(function) -> float:
    start = time.process_time()
    function()
    return time.process_time() - start


def _exudyn_call_times(rc: dict) -> dict:
    """Own CPU time of each of :data:`EXUDYN_CALLS` in one restarted run, s."""
    profile = cProfile.Profile(time.process_time)
    profile.runcall(run_closed_loop, copy.deepcopy(rc))
    stats = pstats.Stats(profile).stats
    return {name: sum(row[2] for (_, _, function), row in stats.items() if name in function)
            for name in EXUDYN_CALLS}


def _consistent_acceleration_solve(rc: dict, repeat: int) -> dict:
    """CPU time of one consistent-acceleration solve at the state a restarted run ends
    in, with its velocities and with them zero, s."""
    loop = SampleLoop(copy.deepcopy(rc))
    settings = simulation_settings(rc["solver"], rc["duration"])
    solve(loop.plant, settings, loop.pre_step, restart_each_step=True)
    mbs, solver = loop.plant.mbs, loop.plant.mbs.sys["dynamicSolver"]
    data, initial = mbs.systemData, exu.ConfigurationType.Initial
    settings.timeIntegration.generalizedAlpha.computeInitialAccelerations = True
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
    calls = _exudyn_call_times(restarted)
    solve_alone = _consistent_acceleration_solve(restarted, repeat=300)
    ms = {"restarted run": cpu["restarted"] / steps, "configured run": cpu["configured"] / steps,
          **{f"  {name}": s / steps for name, s in calls.items()},
          "consistent accelerations alone": solve_alone["with_velocities_s"],
          "  with the velocities zero": solve_alone["velocities_zero_s"]}
    print(f"The restarted solver's cost, SMRAC on paper cut to {args.duration:g} s "
          f"({steps} steps), CPU ms a step:")
    for name, s in ms.items():
        print(f"  {name:<36} {1e3 * s:7.3f}")
    print(f"  restarted over configured: {cpu['restarted'] / cpu['configured']:.2f}x")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"duration_s": args.duration, "steps": steps, "cpu_s": cpu,
                               "exudyn_calls_s": calls, "consistent_acceleration_solve_s":
                               solve_alone}, indent=2) + "\n")


if __name__ == "__main__":
    main()
