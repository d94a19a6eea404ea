"""Exudyn time-integration settings and the stepping loop with a pre-step hook."""

from __future__ import annotations

import exudyn as exu

__all__ = ["simulation_settings", "solve", "newton_statistics"]


def simulation_settings(solver_cfg: dict, duration: float) -> exu.SimulationSettings:
    """Implicit generalized-alpha settings with a fixed step from the ``solver`` config.

    ``spectral_radius`` is rho_inf of the generalized-alpha method (1: no numerical
    damping; smaller values damp high frequencies, e.g. constraint drift).
    """
    step = float(solver_cfg["step"])
    settings = exu.SimulationSettings()
    ti = settings.timeIntegration
    ti.numberOfSteps = int(round(duration / step))
    ti.endTime = duration
    ti.verboseMode = 0
    ti.adaptiveStep = False
    ti.reuseConstantMassMatrix = False  # the payload changes the platform's mass at run time
    ti.generalizedAlpha.spectralRadius = float(solver_cfg["spectral_radius"])
    ti.newton.relativeTolerance = float(solver_cfg["newton_relative_tolerance"])
    ti.newton.absoluteTolerance = float(solver_cfg["newton_absolute_tolerance"])
    ti.newton.useModifiedNewton = bool(solver_cfg["modified_newton"])
    ti.newton.modifiedNewtonContractivity = float(solver_cfg["modified_newton_contractivity"])
    settings.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    # The Jacobian's sparsity pattern is that of the fixed mechanism: analyse it once and
    # reuse the column ordering at every factorization (bit-identical results, ~4 % faster;
    # Exudyn re-analyses by itself if the number of non-zeros changes).
    settings.linearSolver.reuseAnalyzedPattern = True
    settings.solution.file.write = False
    settings.solution.sensors.writePeriod = duration
    settings.show.statistics = False
    settings.show.computationTime = False
    return settings


def solve(plant, settings: exu.SimulationSettings, pre_step=None,
          restart_each_step: bool = False) -> bool:
    """Run the dynamic solver; ``pre_step(mbs, t) -> bool`` runs before every step.

    Exudyn calls the pre-step with ``t`` = the time at the *end* of the coming step while
    the state is still that of its start (EXUDYN_NOTES). Returns False when the solver or
    the pre-step stopped the run early.

    With ``restart_each_step`` (``solver.restart_each_step``) the integrator restarts at
    every step (:func:`_solve_restarting`), so that a force held over the step acts as a
    zero-order hold; otherwise one generalized-alpha run carries its algorithmic
    acceleration across the force's steps, which blends each new force with the last.
    """
    # On a failed step Exudyn prints a "DYNAMIC SOLVER FAILED" banner to the console; the
    # run's diagnosis (run/diagnosis.py) says what failed instead, so the banner would only
    # bury a search's progress lines.
    printing = exu.config.printToConsole
    exu.config.printToConsole = False
    try:
        if restart_each_step:
            return _solve_restarting(plant.mbs, settings, pre_step)
        if pre_step is not None:
            plant.mbs.SetPreStepUserFunction(pre_step)
        return bool(plant.mbs.SolveDynamic(settings, solverType=exu.DynamicSolverType.GeneralizedAlpha))
    finally:
        exu.config.printToConsole = printing


def _solve_restarting(mbs, settings: exu.SimulationSettings, pre_step) -> bool:
    """One generalized-alpha step at a time, each started from the state the last one
    ended in with accelerations consistent with the force the pre-step has just set
    (``computeInitialAccelerations``), as ``exudyn.artificialIntelligence`` steps its
    environments.

    Within a step the force is then constant and the step second-order accurate, so the
    plant sees the held force as a zero-order hold (issue 36: on the linearised plant the
    sampled loop's margins equal the exact hold's at one step a sample,
    ``analysis.solver_step.generalized_alpha_plant(restart=True)``). Without it, the
    algorithmic acceleration carried over from the last step blends the old force into
    the new one, a lag of about a third of a step that converges only at first order as
    the step shrinks. It costs about 3.5x the solver's time (a consistent-acceleration
    solve and a fresh Jacobian every step; ``benchmarks/solver_settings.py``).
    ``settings`` is restored on return.
    """
    ti = settings.timeIntegration
    start, end, n = ti.startTime, ti.endTime, int(ti.numberOfSteps)
    h = (end - start) / n
    ti.generalizedAlpha.computeInitialAccelerations = True
    solver = exu.MainSolverImplicitSecondOrder()
    mbs.sys["dynamicSolver"] = solver  # where newton_statistics reads the counts
    initial = exu.ConfigurationType.Initial
    done = 0
    try:
        for k in range(n):
            ti.startTime, ti.endTime, ti.numberOfSteps = start + k * h, start + (k + 1) * h, 1
            if pre_step is not None and not pre_step(mbs, ti.endTime):
                break
            if k == 0:
                solver.InitializeSolver(mbs, settings)
            else:
                mbs.systemData.SetSystemState(mbs.systemData.GetSystemState(), configuration=initial)
                solver.InitializeSolverInitialConditions(mbs, settings)
            if not solver.SolveSteps(mbs, settings):
                break
            done += 1
        solver.FinalizeSolver(mbs, settings)
    finally:
        ti.startTime, ti.endTime, ti.numberOfSteps = start, end, n
    mbs.sys["restarted_step_index"] = done + 1  # as Exudyn's it.currentStepIndex counts
    return done == n


def newton_statistics(plant) -> dict:
    """Newton iteration counts of the last run; ``steps`` is Exudyn's step index at its
    end, one more than the steps of a finished run (:func:`_solve_restarting` counts
    alike)."""
    it = plant.mbs.sys["dynamicSolver"].it
    steps = plant.mbs.sys.get("restarted_step_index", it.currentStepIndex)
    return {"newton_iterations": int(it.newtonStepsCount), "jacobian_updates": int(it.newtonJacobiCount),
            "steps": int(steps)}
