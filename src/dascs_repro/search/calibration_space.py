"""What the calibration searches (:mod:`dascs_repro.search.calibration`): the unstated
choices it varies, their ranges, its budget, and the scenario a point becomes.

Both controllers share every common value; only alpha and beta are DASCS's own, as in the
paper, so the comparison stays fair. This module needs no simulator: the workflow reads
its budget (for the calibration rule's wall time) when it builds the DAG.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from dascs_repro.analysis.quantities import QUANTITIES
from dascs_repro.config.overrides import variant_scenario
from dascs_repro.control.adaptive_law import GAIN_NAMES

__all__ = ["BASE", "RESULT", "RESULT_DRIVES", "RESULT_NULL", "NULL_DRIVE", "DRIVE_KEY",
           "CONTROLLERS", "Parameter", "PARAMETERS",
           "DRIVE_PARAMETERS", "DRIVE_FIXED", "ALL_PARAMETERS", "NOISE_RATE", "CHOICES",
           "BUDGET", "SCAN_FACTORS", "STABILITY_FACTOR", "Stage", "Split", "SPLITS",
           "catalog_drive", "table_cells", "space", "variant_values", "evaluation_count",
           "calibrated_scenario"]

#: The scenario calibrated, and the name of the result.
BASE, RESULT = "paper", "paper_calibrated"
#: The controllers of an evaluation (the paper's two).
CONTROLLERS = ("SMRAC", "DASCS")
#: Evaluations per stage: coarse samples, local optimizer, and per direction of a scan.
BUDGET = {"coarse": 128, "local": 320, "scan_per_direction": 4}
#: Factors of the identifiability scan, in the order tried, each direction.
SCAN_FACTORS = (1.25, 1.6, 2.5, 4.0)
#: Every evaluation runs this many times the scenario's duration, and a point whose
#: longer run fails or grows (the tuning's growth check, tuning.growth_check, over its
#: last two windows) counts as failed; its metrics are those of the scenario's own
#: duration. Without it the fit found points that diverge just after 10 s (the best of a
#: run without it diverged at 10.035 s, and its 30 best points all at 10.03-10.44 s).
STABILITY_FACTOR = 1.5


@dataclass(frozen=True)
class Parameter:
    """A continuous unstated choice, searched on a log scale in [low, high]."""

    name: str
    low: float
    high: float
    description: str

    def keys(self, value: float, config: dict) -> dict:
        """The dotted config / scenario keys this value sets."""
        common = config["controllers"]["common"]
        if self.name == "rate_scale":
            # the integral rates it scales are stated too, so that a point stays the
            # same point when the config's rates are retuned after the search
            return {"controllers.common.adaptation_rate_scale": value,
                    **{f"controllers.common.integral_rates.{g}": common["integral_rates"][g]
                       for g in GAIN_NAMES}}
        if self.name == "proportional_time":
            return {f"controllers.common.proportional_rates.{g}": value * common["integral_rates"][g]
                    for g in GAIN_NAMES}
        if self.name in ("k0_initial", "k1_initial"):
            return {f"controllers.common.initial_gains.{self.name[:2]}": value}
        if self.name == "leakage":
            return {f"controllers.common.leakage.{g}": value for g in GAIN_NAMES}
        if self.name in ("alpha", "beta"):
            return {f"controllers.DASCS.{self.name}": value}
        if self.name == "noise":
            return {"sensor_noise": {"position_std": value, "velocity_std": value * NOISE_RATE,
                                     "seed": 1}}
        if self.name == "lag":
            return {"plant.actuator_time_constant": value}
        if self.name in ("coulomb", "viscous"):
            return {f"plant.friction.{self.name}": value}
        if self.name == "reflected_mass":
            # m = J (2 pi / lead)^2 along the leg (docs/model.md, Leg drives)
            lead = DRIVE_FIXED["screw_lead"]
            return {"plant.actuator.rotor_inertia": value * (lead / (2.0 * math.pi)) ** 2}
        raise ValueError(f"unknown calibration parameter {self.name!r}")


#: Velocity noise per position noise (1/s): 1 mm/s per um, as the tuning's noise member.
NOISE_RATE = 1e3
#: Ranges: wide enough to hold the paper's magnitudes (errors up to 10x ours) and the
#: tuned values, narrow enough that most samples run. A first pass over 1e-4..10 x the
#: rates, k0(0) up to 1e6, k1(0) up to 3e4, alpha, beta up to 100 and lags up to 50 ms saw
#: 58 of 64 samples diverge (the studies put the stable region at rates <= 3x and lags
#: < 2 ms), but its best fit had beta = 29 (R = 0.97); a second with alpha <= 20 and
#: beta <= 3 as well fitted worse (R = 1.13), its best on the bounds of beta, k1(0), the
#: lag and the proportional rates: the paper's ATE ratios of 3.5-4 need a strong DASCS
#: term (the alpha-beta study: beta >= 10 or alpha >= 20), so alpha and beta keep their
#: wide ranges, and those three bounds are widened.
PARAMETERS = (
    Parameter("rate_scale", 1e-3, 3.0, "every adaptation rate of eq. (25), times the config's"),
    Parameter("proportional_time", 1e-6, 0.03,
              "proportional rates = this time (s) x the integral rates, per gain"),
    Parameter("k0_initial", 1e3, 1e5, "k0(0), N/m"),
    Parameter("k1_initial", 3.0, 3e3, "k1(0), N s/m"),
    Parameter("leakage", 1e-4, 1.0, "sigma of every gain, 1/s"),
    Parameter("alpha", 0.5, 100.0, "DASCS alpha, 1/s"),
    Parameter("beta", 0.1, 100.0, "DASCS beta, m/s"),
    Parameter("noise", 1e-8, 1e-5, "leg-length noise, m (rates: 1e3 x, m/s)"),
    Parameter("lag", 1e-4, 1e-2, "actuator time constant, s"),
)
#: The drive's parameters (issue 25), searched with `dascs-repro calibrate --drives`:
#: Coulomb and viscous friction of every leg and the rotor's mass reflected along it, over
#: ranges that hold the catalog drive of scenario `paper_drives` (28 N, 20 N s/m,
#: 13.6 kg) and reach well past it (the friction studies: every run stable up to 100 N
#: and 500 N s/m; the reflected-mass study up to 50 kg). The lag above is the drive's
#: electrical time constant.
DRIVE_PARAMETERS = (
    Parameter("coulomb", 1.0, 200.0, "Coulomb friction of every leg, N"),
    Parameter("viscous", 1.0, 1000.0, "viscous friction of every leg, N s/m"),
    Parameter("reflected_mass", 0.5, 60.0, "the rotor's mass reflected along every leg, kg"),
)
#: What the drive calibration does not search: the friction's tanh velocity scale and the
#: screw's lead, those of `paper_drives` (the reflected mass sets the rotor inertia).
DRIVE_FIXED = {"velocity_scale": 0.01, "screw_lead": 0.01}   # m/s, m
#: The scenario a drive calibration becomes.
RESULT_DRIVES = "paper_drives_calibrated"
#: Every parameter a point may carry.
ALL_PARAMETERS = PARAMETERS + DRIVE_PARAMETERS
#: The null model (issue 38 item 4, `dascs-repro calibrate --null-model`): the parameters
#: of the fit without drives (gains and unstated run settings) over the catalog drive of
#: this scenario, fixed (its `plant.*` overrides: friction and rotor inertia), to tell how
#: much of the drive fit's gain is the drive's mass and friction and how much its extra
#: freedom. A point of it names that scenario under DRIVE_KEY.
NULL_DRIVE = "paper_drives"
#: The key of a point that fixes the drive to a scenario's (:data:`NULL_DRIVE`).
DRIVE_KEY = "drive"
#: The scenario a null-model calibration becomes.
RESULT_NULL = "paper_drives_null_calibrated"


def space(drives: bool) -> tuple[Parameter, ...]:
    """The continuous parameters of a calibration, with the drive's or without."""
    return ALL_PARAMETERS if drives else PARAMETERS


#: The discrete choices: scenario key -> values.
CHOICES = {"initial_condition": ("desired", "rest"),
           "sample_period": (0.001, 0.002, 0.004, 0.005)}


def variant_values(config: dict, point: dict) -> dict:
    """The dotted keys of a calibration point (parameter name -> value, and choices)."""
    values = {k: point[k] for k in CHOICES if k in point}
    values["controllers.DASCS.type"] = "dascs"
    if DRIVE_KEY in point:
        if any(p.name in point for p in DRIVE_PARAMETERS):
            raise ValueError(f"a calibration point fixes the drive to scenario "
                             f"{point[DRIVE_KEY]!r} and searches it too")
        values.update(catalog_drive(config, point[DRIVE_KEY]))
    if any(p.name in point for p in DRIVE_PARAMETERS):
        values["plant.friction"] = {"coulomb": 0.0, "viscous": 0.0,
                                    "velocity_scale": DRIVE_FIXED["velocity_scale"]}
        values["plant.actuator"] = {"rotor_inertia": 0.0,
                                    "screw_lead": DRIVE_FIXED["screw_lead"]}
    for p in ALL_PARAMETERS:
        if p.name in point:
            values.update(p.keys(point[p.name], config))
    return values


def catalog_drive(config: dict, scenario: str = NULL_DRIVE) -> dict:
    """The plant keys of ``scenario``'s overrides (the drive of :data:`NULL_DRIVE`: its
    friction and actuator), as that scenario states them."""
    overrides = config["scenarios"][scenario].get("overrides") or {}
    return {k: v for k, v in overrides.items() if k == "plant" or k.startswith("plant.")}


def table_cells(controllers=CONTROLLERS, statistics=("max", "mean"), rows=QUANTITIES
                ) -> tuple[tuple[str, str], ...]:
    """Table 2 values as cells ``(quantity, "{controller}_{statistic}")``, the index and
    column of the calibration's ratios, in the order of the table."""
    return tuple((q, f"{c}_{s}") for q in rows for c in controllers for s in statistics)


@dataclass(frozen=True)
class Stage:
    """One stage of a fit: R taken over ``cells`` only (None: all 60, the fit without a
    split), with ``parameters`` free (names; None: every parameter of the space,
    ``exclude`` left out) and the others fixed at the previous stage's best."""

    cells: tuple[tuple[str, str], ...] | None
    parameters: tuple[str, ...] | None = None
    exclude: tuple[str, ...] = ()

    def free(self, parameters: tuple[Parameter, ...]) -> tuple[Parameter, ...]:
        """The parameters of ``parameters`` (a space) this stage moves."""
        return tuple(p for p in parameters if p.name not in self.exclude
                     and (self.parameters is None or p.name in self.parameters))


@dataclass(frozen=True)
class Split:
    """A held-out fit (issue 38 item 1): its stages, in order, and groups of cells
    reported beside the held-out ones (name -> cells). The held-out cells are those no
    stage fits."""

    description: str
    stages: tuple[Stage, ...]
    reported: dict = field(default_factory=dict)

    def fitted(self) -> tuple[tuple[str, str], ...]:
        """Every cell some stage fits, in the order of the table."""
        seen = {c for stage in self.stages for c in stage.cells}
        return tuple(c for c in table_cells() if c in seen)

    def held_out(self) -> tuple[tuple[str, str], ...]:
        """The cells no stage fits, in the order of the table."""
        seen = set(self.fitted())
        return tuple(c for c in table_cells() if c not in seen)


_POSE_AND_LEGS = tuple(q for q in QUANTITIES if not q.startswith("eps"))
#: The held-out fits of `dascs-repro calibrate --fit-on NAME` (issue 38 item 1): fit on
#: part of Table 2, and report R and the count within the goal on the rest. The first
#: stage is the whole procedure (coarse pass, Nelder-Mead, over the stage's parameters;
#: the coarse samples are those of the full fit, the parameters a stage leaves out kept
#: at the best sample's values); a later stage is Nelder-Mead from the previous best,
#: with the same local budget. Each parameter's identifiability scan is judged by the R
#: of the stage that fitted it.
SPLITS = {
    "means": Split(
        "fit the means of X, Y, Z and q_e1-q_e6 (18 values: 9 rows x 2 controllers); "
        "held out: every maximum and the eps rows (42 values)",
        (Stage(table_cells(statistics=("mean",), rows=_POSE_AND_LEGS)),)),
    "smrac": Split(
        "fit SMRAC's 30 values with every parameter but alpha and beta (which do not act "
        "on SMRAC), then alpha and beta alone on DASCS's 15 means, the common values "
        "kept; held out: DASCS's 15 maxima, never fitted; DASCS's 30 reported too, its "
        "means fitted by alpha and beta only",
        (Stage(table_cells(controllers=("SMRAC",)), exclude=("alpha", "beta")),
         Stage(table_cells(controllers=("DASCS",), statistics=("mean",)),
               parameters=("alpha", "beta"))),
        reported={"DASCS": table_cells(controllers=("DASCS",))}),
}


def evaluation_count(budget: dict = BUDGET, drives: bool = False,
                     split: Split | None = None) -> int:
    """The most evaluations :func:`calibrate` makes (each: both controllers on the paper
    scenario): the coarse and local budgets (one local budget per stage of a ``split``),
    the best point again and the full scans."""
    scans = 2 * len(space(drives)) * budget["scan_per_direction"]
    stages = 1 if split is None else len(split.stages)
    return budget["coarse"] + stages * budget["local"] + 1 + scans


def calibrated_scenario(config: dict, record: dict) -> dict:
    """The scenario :data:`RESULT`: the paper scenario with a calibration record's values,
    exactly (the calibrated point can lie where a small change makes a run diverge), run
    by the paper's two controllers and set against the paper's Table 2, as its experiment
    is the paper's."""
    scenario = variant_scenario(config["scenarios"][BASE], record["scenario_values"],
                                f"scenarios.{RESULT}")
    return {**scenario, "controllers": list(CONTROLLERS), "compare_with_paper": True}
