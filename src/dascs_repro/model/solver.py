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


def solve(plant, settings: exu.SimulationSettings, pre_step=None) -> bool:
    """Run the dynamic solver; ``pre_step(mbs, t) -> bool`` runs before every step.

    Exudyn calls the pre-step with ``t`` = the time at the *end* of the coming step while
    the state is still that of its start (EXUDYN_NOTES). Returns False when the solver or
    the pre-step stopped the run early.
    """
    if pre_step is not None:
        plant.mbs.SetPreStepUserFunction(pre_step)
    # On a failed step Exudyn prints a "DYNAMIC SOLVER FAILED" banner to the console; the
    # run's diagnosis (run/diagnosis.py) says what failed instead, so the banner would only
    # bury a search's progress lines.
    printing = exu.config.printToConsole
    exu.config.printToConsole = False
    try:
        return bool(plant.mbs.SolveDynamic(settings, solverType=exu.DynamicSolverType.GeneralizedAlpha))
    finally:
        exu.config.printToConsole = printing


def newton_statistics(plant) -> dict:
    """Newton iteration counts of the last run."""
    it = plant.mbs.sys["dynamicSolver"].it
    return {"newton_iterations": int(it.newtonStepsCount), "jacobian_updates": int(it.newtonJacobiCount),
            "steps": int(it.currentStepIndex)}
