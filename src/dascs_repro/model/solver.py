"""Exudyn time-integration settings and the stepping loop with a pre-step hook."""

from __future__ import annotations

import exudyn as exu

__all__ = ["simulation_settings", "solve", "restarted_step_by_step", "newton_statistics"]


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
    """The integrator restarted at every step: each generalized-alpha step starts from the
    state the last one ended in with accelerations consistent with the force the pre-step
    has just set, as ``exudyn.artificialIntelligence`` restarts its environments.

    Within a step the force is then constant and the step second-order accurate, so the
    plant sees the held force as a zero-order hold (issue 36: on the linearised plant the
    sampled loop's margins equal the exact hold's at one step a sample,
    ``analysis.solver_step.generalized_alpha_plant(restart=True)``). Without it, the
    algorithmic acceleration carried over from the last step blends the old force into
    the new one, a lag of about a third of a step that converges only at first order as
    the step shrinks.

    How it is stepped (issue 40): a restarted step, whose algorithmic acceleration starts
    equal to the consistent one, is algebraically a Newmark step with beta' = beta c and
    gamma' = gamma c, c = (1 - alpha_f) / (1 - alpha_m), of the generalized-alpha
    parameters of ``spectralRadius`` (its update, a_alg = c0 a_n + c a_{n+1} with
    c0 + c = 1, put into the generalized-alpha formulas). Exudyn's Newmark predictor reads
    the start-of-step accelerations, which Python can set, where generalized-alpha reads its
    algorithmic acceleration, which it cannot. So one Newmark(beta', gamma') run takes the
    steps, and before each, after the pre-step, a second solver object solves for the
    consistent accelerations (``InitializeSolverInitialConditions``, what a restart
    computes) and sets them as the current and the start-of-step ones (the modified
    Newton's restart of a step reads the latter), at the step's start time. Against
    Exudyn restarted step by step the leg errors agree to Newton's tolerance (5e-12 m on
    the runs of ``tests/model/test_solver.py``); it keeps the Jacobian across steps, and
    so costs about 0.8 of the step-by-step restart (``benchmarks/restart_cost.py``). A
    pre-step that stops the run stops it after the coming step, as in one run.
    ``settings`` is restored on return.
    """
    ti = settings.timeIntegration
    ga = ti.generalizedAlpha
    saved = (ga.useNewmark, ga.newmarkBeta, ga.newmarkGamma, ga.computeInitialAccelerations)
    start, step = ti.startTime, (ti.endTime - ti.startTime) / ti.numberOfSteps
    rho = ga.spectralRadius
    alpha_m, alpha_f = (2 * rho - 1) / (rho + 1), rho / (rho + 1)
    gamma = 0.5 - alpha_m + alpha_f
    beta = 0.25 * (gamma + 0.5) ** 2
    c = (1 - alpha_f) / (1 - alpha_m)
    ga.useNewmark, ga.newmarkBeta, ga.newmarkGamma = True, beta * c, gamma * c
    ga.computeInitialAccelerations = True
    data = mbs.systemData
    initial, start_of_step = exu.ConfigurationType.Initial, exu.ConfigurationType.StartOfStep
    consistent = exu.MainSolverImplicitSecondOrder()

    def restarted(mbs_, t) -> bool:
        if pre_step is not None and not pre_step(mbs_, t):
            return False
        # The solve sets the current and start-of-step states to the initial one, whose
        # time is the solve's start time: the step's start, as a restart at it has; the
        # states' times are put back after it.
        times = data.GetTime(), data.GetTime(start_of_step)
        data.SetSystemState(data.GetSystemState(), configuration=initial)
        ti.startTime = t - step
        consistent.InitializeSolverInitialConditions(mbs, settings)
        ti.startTime = start
        data.SetTime(times[0])
        data.SetTime(times[1], start_of_step)
        data.SetODE2Coordinates_tt(data.GetODE2Coordinates_tt(), configuration=start_of_step)
        return True

    try:
        consistent.InitializeSolver(mbs, settings)
        mbs.SetPreStepUserFunction(restarted)
        return bool(mbs.SolveDynamic(settings, solverType=exu.DynamicSolverType.GeneralizedAlpha))
    finally:
        ga.useNewmark, ga.newmarkBeta, ga.newmarkGamma, ga.computeInitialAccelerations = saved
        ti.startTime = start


def restarted_step_by_step(mbs, settings: exu.SimulationSettings, pre_step) -> bool:
    """What :func:`_solve_restarting` computes, by its definition: Exudyn's
    generalized-alpha solver started afresh at every step from the state the last step
    ended in, its accelerations consistent with the force the pre-step has just set
    (``computeInitialAccelerations``); a pre-step that stops the run stops it before the
    coming step. The reference that ``tests/model/test_solver.py`` checks it against and
    ``benchmarks/restart_cost.py`` times it against (it was the runs' until Dec 25);
    ``settings`` is restored on return."""
    ti = settings.timeIntegration
    start, end, n = ti.startTime, ti.endTime, int(ti.numberOfSteps)
    h = (end - start) / n
    ti.generalizedAlpha.computeInitialAccelerations = True
    solver = exu.MainSolverImplicitSecondOrder()
    mbs.sys["dynamicSolver"] = solver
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
    return done == n


def newton_statistics(plant) -> dict:
    """Newton iteration counts of the last run; ``steps`` is Exudyn's step index at its
    end, one more than the steps of a finished run."""
    it = plant.mbs.sys["dynamicSolver"].it
    steps = it.currentStepIndex
    return {"newton_iterations": int(it.newtonStepsCount), "jacobian_updates": int(it.newtonJacobiCount),
            "steps": int(steps)}
