"""Configuration validation (dascs_repro.config.validation, config/schema.yaml): every bad input of
docs/bad_inputs.md is rejected with a message naming the key, the value and what is
allowed, and the workflow's gate refuses it before any job."""

from __future__ import annotations

import itertools
import math
import re
import subprocess
import sys
from pathlib import Path
from typing import NamedTuple

import pytest
import yaml

from dascs_repro.config.loading import load_config
from dascs_repro.config.resolve import compares_with_paper
from dascs_repro.config.schema_check import SCHEMA_PATH
from dascs_repro.config.validation import PAPER_EXPERIMENT, validate_config
from dascs_repro.errors import ConfigError
from dascs_repro.pipeline.gate import (EXIT_STATUS, HEADER, refuse_invalid_config,
                                       refuse_unreadable_yaml)
from workflow_helpers import (EDGE_SCENARIOS, ROOT, base_config, edge_config, make_repo,
                              short_config, snakemake)

DOC = ROOT / "docs" / "bad_inputs.md"
DOC_HEADER = "| Case | Example edit | Message"
P = "scenarios.paper"
#: In a message pattern, "…" stands for any text (numbers that depend on the geometry).
ANY = "…"


class Case(NamedTuple):
    """A bad input: edits of the default config and the message it must raise.

    Edits: ``("set", key, value)``, ``("delete", key)``, ``("rename", key, new_name)``,
    ``("repeat", key, value)`` (a second ``key: value`` line in the YAML text),
    ``("indent", key)`` (that key's line two spaces deeper: a YAML syntax error) and
    ``("empty",)`` (an empty file); keys are dotted paths.
    """

    id: str
    edits: tuple
    message: str


STEPS_1MS = (("set", "solver.step", 0.001), ("set", f"{P}.sample_period", 0.001))
#: Literal layout with equal radii and offsets: every platform joint right above its base
#: joint, so at zero radius every leg is vertical and the leg Jacobian singular.
VERTICAL_LEGS = (("set", "plant.geometry.joint_layout", "literal"),
                 ("set", "plant.geometry.base_radius", 0.3),
                 ("set", "plant.geometry.platform_radius", 0.3),
                 ("set", "plant.geometry.base_offset_angle_deg", 10),
                 ("set", "plant.geometry.platform_offset_angle_deg", 10),
                 ("set", f"{P}.trajectory.radius", 0.0))
LEGS_04 = (("set", "plant.leg.cylinder_length", 0.4), ("set", "plant.leg.piston_length", 0.4))

#: The controller of one's own that config/config.yaml registers (examples/), and the
#: module of controllers that break its contract one way each (tests/broken_controllers.py).
OWN = "controllers.SlidingMode"
EXAMPLE = "python:examples.sliding_mode"
BROKEN = "python:broken_controllers"
RUN_OWN = ("set", f"{P}.controllers", ["SMRAC", "SlidingMode"])

BAD_INPUTS = [
    Case("empty-file", (("empty",),),
         "config key `<top level>` = null: must be a mapping with keys plant, solver"),
    Case("repeated-key", (("repeat", f"{P}.duration", 2.0),),
         "config key 'duration' appears twice in one mapping"),
    Case("yaml-syntax-error", (("indent", f"{P}.trajectory.radius"),),
         f"config.yaml, line {ANY}, column {ANY}: not valid YAML: mapping values are not "
         "allowed here: usually this line is indented deeper than the key above it"),
    Case("missing-key", (("delete", "solver.step"),),
         "config key `solver.step` is missing: required, a finite number > 0 (fixed time step, s)"),
    Case("typo-key", (("rename", f"{P}.payload", "paylod"),),
         "config key `scenarios.paper.paylod`: unknown key (did you mean `payload`?)"),
    Case("typo-top-level-key", (("rename", "solver", "solvr"),),
         "config key `solvr`: unknown key (did you mean `solver`?)"),
    Case("typo-controller-key", (("rename", "controllers.DASCS.alpha", "aplha"),),
         "config key `controllers.DASCS.aplha`: unknown key (did you mean `alpha`?)"),
    Case("model-error-not-positive",
         (("set", "controllers.PID_FF.model_error", {"platform_mass": 0.0}),),
         "config key `controllers.PID_FF.model_error.platform_mass` = 0.0: must be a finite "
         "number > 0 (scale on plant.platform.mass; 1: exact)"),
    Case("model-error-typo-key",
         (("set", "controllers.PID_FF.model_error", {"leg_masses": 1.2}),),
         "config key `controllers.PID_FF.model_error.leg_masses`: unknown key (did you mean "
         "`leg_mass`?); `controllers.PID_FF.model_error` takes: leg_mass, platform_inertia, "
         "platform_mass"),
    Case("model-error-without-a-model",
         (("set", "controllers.PID.model_error", {"leg_mass": 1.2}),),
         "config key `controllers.PID.model_error`: only a controller of type "
         "pid_feedforward has a model to be wrong, not pid"),
    Case("model-drive-without-a-model",
         (("set", "controllers.PID.model_drive", {"friction": None, "actuator": None}),),
         "config key `controllers.PID.model_drive`: only a controller of type "
         "pid_feedforward has a model of the drives, not pid"),
    Case("monte-carlo-range-reversed", (("set", "monte_carlo.payload_mass", [60.0, 0.0]),),
         "config key `monte_carlo.payload_mass` = [60.0, 0.0]: must be [low, high] with "
         "low <= high (kg)"),
    Case("monte-carlo-delay-outside-the-margin",
         (("set", "monte_carlo.actuator_delay_fraction", [0.0, 1.5]),),
         "config key `monte_carlo.actuator_delay_fraction` = [0.0, 1.5]: must lie in [0, 1] "
         "(a delay inside the level's margin)"),
    Case("string-for-number", (("set", "plant.platform.mass", "4.92 kg"),),
         'config key `plant.platform.mass` = "4.92 kg": must be a finite number > 0 (kg)'),
    Case("string-for-boolean", (("set", "solver.modified_newton", "yes"),),
         'config key `solver.modified_newton` = "yes": must be true or false'),
    Case("short-list", (("set", "plant.platform.inertia", [0.09, 0.09]),),
         "config key `plant.platform.inertia` = [0.09, 0.09]: must be a list of 3 items"),
    Case("not-a-number", (("set", "plant.gravity", math.nan),),
         "config key `plant.gravity` = .nan: must be a finite number"),
    Case("infinite", (("set", f"{P}.trajectory.radius", math.inf),),
         "config key `scenarios.paper.trajectory.radius` = .inf: must be a finite number"),
    Case("zero-mass", (("set", "plant.platform.mass", 0),),
         "config key `plant.platform.mass` = 0: must be a finite number > 0 (kg)"),
    Case("negative-payload-mass", (("set", f"{P}.payload.mass", -40),),
         "config key `scenarios.paper.payload.mass` = -40: must be a finite number >= 0 (kg"),
    Case("zero-radius", (("set", "plant.geometry.base_radius", 0),),
         "config key `plant.geometry.base_radius` = 0: must be a finite number > 0 (r_B, m)"),
    Case("negative-leg-radius", (("set", "plant.leg.piston_radius", -0.015),),
         "config key `plant.leg.piston_radius` = -0.015: must be a finite number > 0 (m)"),
    Case("zero-duration", (("set", f"{P}.duration", 0),),
         "config key `scenarios.paper.duration` = 0: must be a finite number > 0"),
    Case("negative-step", (("set", "solver.step", -0.001),),
         "config key `solver.step` = -0.001: must be a finite number > 0"),
    Case("zero-sample-period", (("set", f"{P}.sample_period", 0),),
         "config key `scenarios.paper.sample_period` = 0: must be a finite number > 0"),
    Case("step-above-sample-period",
         (("set", "solver.step", 0.002), ("set", f"{P}.sample_period", 0.001)),
         "config keys `scenarios.paper.sample_period` = 0.001 and `solver.step` = 0.002: the "
         "sample period must be a whole multiple >= 1 of the solver step (s)"),
    Case("sample-period-not-multiple-of-step",
         (("set", "solver.step", 0.001), ("set", f"{P}.sample_period", 0.0015)),
         "config keys `scenarios.paper.sample_period` = 0.0015 and `solver.step` = 0.001: the "
         "sample period must be a whole multiple >= 1 of the solver step (s)"),
    Case("duration-below-step", (*STEPS_1MS, ("set", f"{P}.duration", 0.0005)),
         "config keys `scenarios.paper.duration` = 0.0005 and `scenarios.paper.sample_period` = "
         "0.001: the duration must be a whole multiple >= 1 of the sample period (s)"),
    Case("duration-not-multiple", (*STEPS_1MS, ("set", f"{P}.duration", 1.0005)),
         "config keys `scenarios.paper.duration` = 1.0005 and `scenarios.paper.sample_period` = "
         "0.001: the duration must be a whole multiple >= 1 of the sample period (s)"),
    Case("sample-period-above-duration",
         (("set", f"{P}.duration", 10.0), ("set", f"{P}.sample_period", 20.0)),
         "config keys `scenarios.paper.duration` = 10.0 and `scenarios.paper.sample_period` = "
         "20.0: the duration must be a whole multiple >= 1 of the sample period (s); change "
         "one of them"),
    Case("unknown-controller-type", (("set", "controllers.DASCS.type", "lqr"),),
         'config key `controllers.DASCS.type` = "lqr": must be one of "smrac", "dascs", '
         '"dascs_ablation", "pid"'),
    Case("unknown-trajectory-type", (("set", f"{P}.trajectory.type", "square"),),
         'config key `scenarios.paper.trajectory.type` = "square": must be one of "circle", '
         '"helix", "rotation"'),
    Case("unknown-initial-condition", (("set", f"{P}.initial_condition", "zero"),),
         'config key `scenarios.paper.initial_condition` = "zero": must be one of "desired", '
         '"rest"'),
    Case("scenario-names-unknown-controller", (("set", f"{P}.controllers", ["SMRAC", "DASC"]),),
         "config key `scenarios.paper.controllers` names 'DASC' (did you mean `DASCS`?): must "
         "name controllers of `controllers`"),
    Case("empty-controller-list", (("set", f"{P}.controllers", []),),
         "config key `scenarios.paper.controllers` = []: must be a list of at least 1 item"),
    Case("repeated-controller", (("set", f"{P}.controllers", ["SMRAC", "SMRAC"]),),
         'config key `scenarios.paper.controllers` = ["SMRAC", "SMRAC"]: must be a list of at '
         "least 1 item, all different"),
    Case("dascs-without-alpha", (("delete", "controllers.DASCS.alpha"),),
         "config key `controllers.DASCS.alpha` is missing: required for a controller of type "
         "dascs"),
    Case("dascs-with-zero-alpha", (("set", "controllers.DASCS.type", "dascs"),
                                   ("set", "controllers.DASCS.alpha", 0.0)),
         'config key `controllers.DASCS.alpha` = 0.0: must be > 0 for a controller of type '
         'dascs (after eq. (13): "alpha is a positive constant"); an ablation with alpha = 0 or '
         "beta = 0 is `type: dascs_ablation`"),
    Case("controller-module-missing",
         (("set", f"{OWN}.type", "python:examples.no_such_module:SlidingMode"),),
         'config key `controllers.SlidingMode.type` = "python:examples.no_such_module:'
         'SlidingMode": controller SlidingMode: no module named examples.no_such_module '
         "importable from the repository root"),
    Case("controller-class-missing", (("set", f"{OWN}.type", f"{EXAMPLE}:SlidingModes"),),
         f'config key `controllers.SlidingMode.type` = "{EXAMPLE}:SlidingModes": controller '
         "SlidingMode: module examples.sliding_mode has no class SlidingModes (its classes: "
         "SlidingMode)"),
    Case("controller-type-malformed", (("set", f"{OWN}.type", "python:examples.sliding_mode"),),
         'config key `controllers.SlidingMode.type` = "python:examples.sliding_mode": must be '
         'one of "smrac", "dascs", "dascs_ablation", "pid", "pid_feedforward" or a string '
         'matching ^python:'),
    Case("controller-constructor-signature",
         (("set", f"{OWN}.type", f"{BROKEN}:OneArgument"),),
         "controller SlidingMode: OneArgument(params) cannot be called as "
         "OneArgument.__init__(self, params, sample_period)"),
    Case("controller-step-signature", (("set", f"{OWN}.type", f"{BROKEN}:ShortStep"),),
         "controller SlidingMode: ShortStep.step(self, q, q_dot) cannot be called as "
         "ShortStep.step(self, t, q, q_dot, q_d, q_d_dot, q_d_ddot)"),
    Case("controller-parameter-refused", (("set", f"{OWN}.boundary_layer", 0),),
         "config key `controllers.SlidingMode.boundary_layer`: controller SlidingMode: 0 is "
         "less than or equal to the minimum of 0 (SlidingMode.schema())"),
    Case("controller-parameter-unknown", (("rename", f"{OWN}.lambda", "lamda"),),
         "config key `controllers.SlidingMode`: controller SlidingMode: Additional properties "
         "are not allowed ('lamda' was unexpected) (SlidingMode.schema())"),
    Case("controller-forces-wrong-shape",
         (("set", f"{OWN}.type", f"{BROKEN}:ThreeForces"), RUN_OWN),
         "config key `controllers.SlidingMode` (run by `scenarios.paper`): controller "
         "SlidingMode: step returned forces of shape (3,), not (6,) at the first sample"),
    Case("controller-forces-not-finite", (("set", f"{OWN}.type", f"{BROKEN}:NaNForces"), RUN_OWN),
         "config key `controllers.SlidingMode` (run by `scenarios.paper`): controller "
         "SlidingMode: step returned non-finite forces [nan, nan, nan, nan, nan, nan] at the "
         "first sample"),
    Case("zero-integral-rate", (("set", "controllers.common.integral_rates.k1", 0),),
         "config key `controllers.common.integral_rates.k1` = 0: must be a finite number > 0 "
         "(rate of k1 (lambda_1), > 0)"),
    Case("negative-proportional-rate", (("set", "controllers.common.proportional_rates.f", -1),),
         "config key `controllers.common.proportional_rates.f` = -1: must be a finite number "
         ">= 0 (rate of f (eta_2))"),
    Case("negative-leakage", (("set", "controllers.common.leakage.k0", -0.1),),
         "config key `controllers.common.leakage.k0` = -0.1: must be a finite number >= 0 "
         "(leakage of k0, 1/s)"),
    Case("negative-noise", (("set", f"{P}.sensor_noise", {"position_std": -1e-6,
                                                          "velocity_std": 0.0, "seed": 1}),),
         "config key `scenarios.paper.sensor_noise.position_std` = -1e-06: must be a finite "
         "number >= 0 (standard deviation on q, m)"),
    Case("noise-without-seed", (("set", f"{P}.sensor_noise", {"position_std": 1e-6,
                                                              "velocity_std": 1e-3}),),
         "config key `scenarios.paper.sensor_noise.seed` is missing: required"),
    Case("tuning-unknown-scenario", (("set", "tuning.scenario", "papr"),),
         "config key `tuning.scenario` = 'papr' (did you mean `paper`?): must name a scenario "
         "of `scenarios`"),
    Case("tuning-member-typo", (("set", "tuning.robustness.rest_start",
                                 {"initial_conditon": "rest"}),),
         "config key `tuning.robustness.rest_start.initial_conditon`: unknown key (did you mean "
         "`initial_condition`?)"),
    Case("tuning-member-path-missing", (("set", "tuning.robustness.rest_start",
                                         {"payload.mass.value": 1}),),
         "config key `tuning.robustness.rest_start.payload.mass.value`: `payload.mass` is not a "
         "mapping (it is 40.0), so `payload.mass.value` does not exist"),
    Case("tuning-member-bad-period", (("set", "tuning.robustness.rest_start",
                                       {"sample_period": 0.0015}),),
         "config keys `tuning.robustness.rest_start.sample_period` = 0.0015 and `solver.step` = "
         "0.001: the sample period must be a whole multiple >= 1 of the solver step"),
    Case("margins-unknown-scenario", (("set", "margins.scenario", "papr"),),
         "config key `margins.scenario` = 'papr' (did you mean `paper`?): must name a scenario "
         "of `scenarios`"),
    Case("margins-condition-typo", (("set", "margins.conditions.landing",
                                     {"payload.tme": 3.0}),),
         "config key `margins.conditions.landing.payload.tme`: unknown key (did you mean "
         "`time`?)"),
    Case("non-hurwitz-damping", (("set", "controllers.common.reference_model.zeta", 0),),
         "config key `controllers.common.reference_model.zeta` = 0: must be a finite number > 0 "
         "(damping ratio; > 0 for a Hurwitz reference model)"),
    Case("non-hurwitz-frequency", (("set", "controllers.common.reference_model.omega", -10),),
         "config key `controllers.common.reference_model.omega` = -10: must be a finite number "
         "> 0 (natural frequency, rad/s; > 0 for a Hurwitz reference model)"),
    Case("q-not-positive-definite", (("set", "controllers.common.lyapunov_Q", [[1, 0], [0, -1]]),),
         "config key `controllers.common.lyapunov_Q` = [[1, 0], [0, -1]]: must be a symmetric "
         "positive definite 2x2 matrix"),
    Case("zero-force-limit", (("set", "plant.actuator_force_limit", 0),),
         "config key `plant.actuator_force_limit` = 0: must be null or a finite number > 0"),
    Case("negative-coulomb-friction", (("set", "plant.friction", {"coulomb": -10.0, "viscous": 0.0,
                                                               "velocity_scale": 0.001}),),
         "config key `plant.friction.coulomb` = -10.0: must be a finite number >= 0 "
         "(Coulomb friction force, N)"),
    Case("zero-friction-velocity-scale", (("set", "plant.friction", {"coulomb": 20.0, "viscous": 0.0,
                                                                  "velocity_scale": 0.0}),),
         "config key `plant.friction.velocity_scale` = 0.0: must be a finite number > 0"),
    Case("friction-without-viscous", (("set", "plant.friction", {"coulomb": 20.0,
                                                              "velocity_scale": 0.001}),),
         "config key `plant.friction.viscous` is missing: required, a finite number >= 0"),
    Case("zero-screw-lead", (("set", "plant.actuator", {"rotor_inertia": 3.4e-5, "screw_lead": 0.0}),),
         "config key `plant.actuator.screw_lead` = 0.0: must be a finite number > 0 "
         "(leg travel per screw turn, m)"),
    Case("negative-rotor-inertia", (("set", "plant.actuator", {"rotor_inertia": -1.0e-5,
                                                            "screw_lead": 0.01}),),
         "config key `plant.actuator.rotor_inertia` = -1e-05: must be a finite number >= 0"),
    Case("payload-after-run",
         (*STEPS_1MS, ("set", f"{P}.duration", 2.0), ("set", f"{P}.payload.time", 5.0)),
         "config key `scenarios.paper.payload.time` = 5.0: must be a control sample time "
         "k * sample_period in [0, 1.999] s"),
    Case("payload-at-end",
         (*STEPS_1MS, ("set", f"{P}.duration", 2.0), ("set", f"{P}.payload.time", 2.0)),
         "config key `scenarios.paper.payload.time` = 2.0: must be a control sample time"),
    Case("payload-between-samples", (*STEPS_1MS, ("set", f"{P}.payload.time", 0.0005)),
         "config key `scenarios.paper.payload.time` = 0.0005: must be a control sample time"),
    Case("payload-before-run", (("set", f"{P}.payload.time", -1),),
         "config key `scenarios.paper.payload.time` = -1: must be a finite number >= 0"),
    Case("payload-before-settling-window",
         (*STEPS_1MS, ("set", "metrics.settling_reference", "pre_payload"),
          ("set", "metrics.settling_hold", 1.0), ("set", f"{P}.payload.time", 0.5)),
         "config key `scenarios.paper.payload.time` = 0.5: must be >= metrics.settling_hold = "
         "1.0 s when metrics.settling_reference is pre_payload"),
    Case("unknown-settling-reference", (("set", "metrics.settling_reference", "relative"),),
         'config key `metrics.settling_reference` = "relative": must be one of "absolute", '
         '"pre_payload"'),
    Case("trend-span-not-whole-windows", (("set", "metrics.trend_span", 2.5),),
         "config key `metrics.trend_span` = 2.5: must be a whole multiple >= 2 of "
         "metrics.envelope_window = 1.0 s"),
    Case("absolute-band-zero", (("set", "metrics.absolute_settling_band", 0),),
         "config key `metrics.absolute_settling_band` = 0: must be a finite number > 0"),
    Case("leg-stroke-exceeded", (("set", f"{P}.trajectory.radius", 1.0),),
         f"config key `scenarios.paper.trajectory`: desired length of leg {ANY} outside the "
         "stroke [plant.leg.min_length, plant.leg.max_length]"),
    Case("leg-below-stroke", (("set", f"{P}.trajectory.center", [0.0, 0.0, 0.3]),),
         f"config key `scenarios.paper.trajectory`: desired length of leg {ANY} outside the "
         "stroke [plant.leg.min_length, plant.leg.max_length]"),
    Case("leg-length-zero",
         (*VERTICAL_LEGS, ("set", f"{P}.trajectory.center", [0, 0, 0])),
         f"config key `scenarios.paper.trajectory`: desired length of leg 1 is 0.0000 m {ANY} "
         f"outside the stroke {ANY} (eq. 7 divides by q_d > 0)"),
    Case("platform-below-base", (("set", f"{P}.trajectory.center", [0.0, 0.0, -0.55]),),
         f"config key `scenarios.paper.trajectory`: platform joint of leg {ANY} the platform "
         "must stay above the base plane (z > 0)"),
    Case("rotation-unreachable",
         (("set", f"{P}.trajectory", {"type": "rotation", "frequency": 1.0,
                                      "amplitude_deg": [60.0, 60.0, 60.0],
                                      "center": [0.0, 0.0, 0.5]}),),
         f"config key `scenarios.paper.trajectory`: desired length of leg {ANY} outside the "
         "stroke"),
    Case("helix-without-its-keys", (("set", f"{P}.trajectory.type", "helix"),),
         "config key `scenarios.paper.trajectory.vertical_amplitude` is missing: required for a "
         "helix trajectory"),
    Case("key-unused-by-trajectory-type", (("set", f"{P}.trajectory.vertical_amplitude", 0.05),),
         "config key `scenarios.paper.trajectory.vertical_amplitude`: not used by a circle "
         "trajectory"),
    Case("singular-geometry",
         (*VERTICAL_LEGS, ("set", f"{P}.trajectory.center", [0, 0, 0.5])),
         f"config key `scenarios.paper.trajectory`: leg Jacobian is singular at t = {ANY} "
         "(condition number inf > 10000)"),
    Case("stroke-min-above-max",
         (("set", "plant.leg.min_length", 0.8), ("set", "plant.leg.max_length", 0.75)),
         "config key `plant.leg.min_length` = 0.8: must be < plant.leg.max_length = 0.75 m"),
    Case("stroke-longer-than-leg", (*LEGS_04, ("set", "plant.leg.max_length", 0.9)),
         "config key `plant.leg.max_length` = 0.9: must be <= cylinder_length + piston_length = "
         "0.8 m"),
    Case("stroke-shorter-than-leg", (*LEGS_04, ("set", "plant.leg.min_length", 0.3)),
         "config key `plant.leg.min_length` = 0.3: must be >= max(cylinder_length, "
         "piston_length) = 0.4 m"),
    Case("paper-comparison-other-payload",
         (("set", f"{P}.compare_with_paper", True), ("set", f"{P}.payload.mass", 60.0)),
         "config key `scenarios.paper.payload.mass` = 60.0: must be 40.0 (kg, Section 4.2) in a "
         "scenario with `scenarios.paper.compare_with_paper: true`, which reproduces the paper's "
         "experiment; set it to false to compare the controllers with each other"),
    Case("paper-comparison-later-payload",
         (("set", f"{P}.compare_with_paper", True), ("set", f"{P}.payload.time", 4.0)),
         "config key `scenarios.paper.payload.time` = 4.0: must be 3.0 (s, Section 4.2)"),
    Case("paper-comparison-without-payload",
         (("set", f"{P}.compare_with_paper", True), ("set", f"{P}.payload", None)),
         "config key `scenarios.paper.payload` = null: must be the paper's payload, 40 kg at "
         "t = 3 s (Section 4.2)"),
    Case("paper-comparison-other-circle",
         (("set", f"{P}.compare_with_paper", True), ("set", f"{P}.trajectory.radius", 0.05),
          ("set", f"{P}.trajectory.phase_deg", 90.0)),
         "config key `scenarios.paper.trajectory.radius` = 0.05: must be 0.1 (m, eq. 42) in a "
         f"scenario with {ANY}config key `scenarios.paper.trajectory.phase_deg` = 90.0: must be "
         "0.0 (deg, eq. 42: x(0) = 0.1 m, y(0) = 0)"),
    Case("paper-comparison-other-trajectory",
         (("set", f"{P}.compare_with_paper", True),
          ("set", f"{P}.trajectory", {"type": "rotation", "frequency": 1.0,
                                      "amplitude_deg": [5.0, 5.0, 10.0],
                                      "center": [0.0, 0.0, 0.5]})),
         'config key `scenarios.paper.trajectory.type` = "rotation": must be "circle" (eq. 42)'),
    Case("string-for-compare-with-paper", (("set", f"{P}.compare_with_paper", "yes"),),
         'config key `scenarios.paper.compare_with_paper` = "yes": must be true or false'),
    Case("bad-scenario-name", (("rename", P, "paper run"),),
         "config key `scenarios` has an entry named 'paper run': names must match"),
    Case("no-scenario", (("set", "scenarios", {}),),
         "config key `scenarios` = {}: must be a mapping with at least 1 entry"),
]
CASES = {case.id: case for case in BAD_INPUTS}
#: Cases also run through the workflow's gate as the Snakefile runs it (:func:`gate`): a
#: typo, a schema range, a reachability check, two keys that do not fit together, and
#: the repeated key and the syntax error (caught on the YAML text, which Snakemake parses
#: on its own).
GATE_CASES = ("typo-key", "zero-mass", "leg-stroke-exceeded", "repeated-key",
              "yaml-syntax-error", "sample-period-above-duration", "controller-module-missing")


def pattern(message: str) -> str:
    """Regular expression of a documented message ("…" matches anything, line breaks
    between the messages of several errors too)."""
    return "(?s)" + ".*".join(re.escape(part) for part in message.split(ANY))


def config_text(config: dict, edits) -> str:
    """The YAML text of ``config`` after ``edits`` (see :class:`Case`)."""
    text_edits = []
    for op, *args in edits:
        if op == "empty":
            return ""
        *parents, leaf = args[0].split(".")
        node = config
        for part in parents:
            node = node[part]
        if op == "set":
            node[leaf] = args[1]
        elif op == "delete":
            del node[leaf]
        elif op == "rename":
            node[args[1]] = node.pop(leaf)
        else:
            text_edits.append((op, *args))
    text = yaml.safe_dump(config, sort_keys=False)
    for op, key, *value in text_edits:
        text = _edit_line(text, op, key.split("."), *value)
    return text


def _edit_line(text: str, op: str, path: list[str], value=None) -> str:
    """On the YAML text: after the line of the dotted ``path``, insert a second
    ``leaf: value`` line (``repeat``), or indent that line by two more spaces (``indent``)."""
    lines = text.splitlines(keepends=True)
    at = -1
    for depth, part in enumerate(path):
        prefix = "  " * depth + f"{part}:"
        at = next(i for i in range(at + 1, len(lines)) if lines[i].startswith(prefix))
    if op == "indent":
        lines[at] = "  " + lines[at]
    else:
        lines.insert(at + 1, "  " * (len(path) - 1) + f"{path[-1]}: {value}\n")
    return "".join(lines)


#: How docs/bad_inputs.md words each kind of edit.
EDIT_WORDS = {"empty": "empty the file", "set": "`{0}: {1}`", "delete": "delete `{0}`",
              "rename": "rename `{0}` to `{1}`", "repeat": "a second `{0}: {1}` line",
              "indent": "indent the `{0}` line by two more spaces"}


def edit_text(edits) -> str:
    """The edit column of docs/bad_inputs.md."""
    words = []
    for op, *args in edits:
        shown = [args[0], _yaml(args[1])] if op in ("set", "repeat") else args
        words.append(EDIT_WORDS[op].format(*shown))
    return "; ".join(words)


def _yaml(value) -> str:
    """``value`` in YAML flow style, on one line."""
    text = yaml.safe_dump(value, default_flow_style=True, width=1000)
    return text.removesuffix("\n...\n").strip()


def doc_row(case: Case) -> str:
    cells = (case.id, edit_text(case.edits), case.message)
    return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"


def bad_config_file(tmp_path: Path, case: Case) -> Path:
    path = tmp_path / "config.yaml"
    path.write_text(config_text(base_config(), case.edits))
    return path


def test_default_and_test_configs_are_valid():
    validate_config(base_config())
    validate_config(short_config())


def test_paper_comparison_allows_the_choices_the_paper_leaves_open():
    """compare_with_paper fixes only what Section 4.2 states: sample period, duration,
    initial condition, payload inertia and the rest may differ (and phase_deg 0 may be
    written out); the default scenario `paper` declares it."""
    config = base_config()
    paper = config["scenarios"]["paper"]
    assert paper["compare_with_paper"] is True and compares_with_paper(paper)
    paper.update(sample_period=0.002, duration=6.0, initial_condition="rest")
    paper["payload"]["inertia"] = [0.0, 0.0, 0.0]
    paper["trajectory"] = {"type": "circle", "radius": 0.1, "frequency": 1, "phase_deg": 0,
                           "center": [0, 0, 0.5]}
    validate_config(config)


def test_paper_experiment_matches_the_transcribed_paper():
    """PAPER_EXPERIMENT against the numbers of config/paper/text_claims.yaml, which
    tests/audit/test_audit_paper_data.py checks against the paper's text."""
    numbers = {n["id"]: float(n["value"]) for n in
               yaml.safe_load((ROOT / "config/paper/text_claims.yaml").read_text())["numbers"]}
    values = {key: value for key, (value, _) in PAPER_EXPERIMENT.items()}
    assert values["trajectory.radius"] == numbers["circle_radius"]
    assert values["trajectory.center"][2] == numbers["circle_height"]
    assert values["payload.mass"] == numbers["payload_mass"]
    assert values["payload.time"] == numbers["payload_time"]


def test_other_scenarios_do_not_compare_with_the_paper():
    config = base_config()
    other = dict(config["scenarios"]["paper"], payload={"mass": 60.0, "time": 4.0,
                                                       "inertia": [0.2, 0.2, 0.3]})
    del other["compare_with_paper"]
    config["scenarios"]["other"] = other
    validate_config(config)
    assert not compares_with_paper(other)
    assert not compares_with_paper(dict(other, compare_with_paper=False))


def test_readme_worked_example_is_valid():
    """The YAML of the README's "Adding a scenario", with `paper: {...}` the default paper."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Adding a scenario"):]
    block = section[section.index("```yaml\n") + 8:section.index("```\n", section.index("```yaml"))]
    added = yaml.safe_load(block.replace("paper: {...}", "paper: null"))["scenarios"]
    config = base_config()
    config["scenarios"].update({k: v for k, v in added.items() if k != "paper"})
    assert len(config["scenarios"]) > 1
    validate_config(config)
    assert any(sc["payload"] and set(sc["payload"]) == {"mass", "time", "inertia"}
               for sc in added.values() if sc)


@pytest.mark.parametrize("name", EDGE_SCENARIOS)
def test_edge_scenarios_are_valid(name):
    validate_config(edge_config(name))


@pytest.mark.parametrize("case", BAD_INPUTS, ids=[c.id for c in BAD_INPUTS])
def test_bad_input_is_rejected(tmp_path, case):
    """load_config = read_yaml (repeated keys) + validate_config (everything else)."""
    with pytest.raises(ConfigError, match=pattern(case.message)):
        load_config(bad_config_file(tmp_path, case))


#: A study whose points leave the schema in a scenario key and in an override: each point's
#: value alone is checked again, with the message a check of the whole variant gives.
STUDY_POINT_CASES = {
    "payload": ("payload.mass", [-10.0, 20.0],
                "config key `studies.payload.payload.mass` = -10.0: must be a finite number "
                ">= 0 (kg (0: a payload event that adds nothing))"),
    "actuator_lag": ("plant.actuator_time_constant", [0.0, -0.001],
                     "studies.actuator_lag.overrides: config key `plant.actuator_time_constant`"
                     " = -0.001: must be null or a finite number >= 0 (first-order lag from "
                     "the commanded to the applied leg force, s; null or 0 = ideal actuators "
                     "(the paper))"),
}


@pytest.mark.parametrize("study", STUDY_POINT_CASES)
def test_study_point_outside_the_schema_is_rejected_with_its_message(study):
    key, values, message = STUDY_POINT_CASES[study]
    config = base_config()
    validate_config(config, step_controllers=False)  # its sections' checks are remembered
    spec = config["studies"][study]
    for way in ("values", "grid", "random"):
        spec.pop(way, None)
    spec["values"] = {key: values}
    with pytest.raises(ConfigError) as err:
        validate_config(config, step_controllers=False)
    assert str(err.value) == message


@pytest.mark.parametrize("key, valid, other, message", [
    (("comparison", "seed"), 1, True, "`comparison.seed` = true: must be"),
    (("comparison", "matched_gain_margins"), [1.0, 2.0], (1.0, 2.0),
     "`comparison.matched_gain_margins` = [1.0, 2.0]: must be a list"),
])
def test_a_remembered_section_is_checked_again_for_a_value_of_another_type(key, valid, other,
                                                                           message):
    """The sections' remembered messages are keyed by type as well as content: the valid
    seed 1 does not let true (== 1 in Python) through, nor the valid list its tuple (the
    same as JSON); the schema refuses both."""
    config = base_config()
    *parents, last = key
    node = config
    for name in parents:
        node = node[name]
    node[last] = valid
    validate_config(config, step_controllers=False)  # its sections' checks are remembered
    node[last] = other
    with pytest.raises(ConfigError, match=re.escape(message)):
        validate_config(config, step_controllers=False)


def test_doc_table_lists_every_case():
    """The table of docs/bad_inputs.md has exactly one row per case, as the test states it."""
    lines = DOC.read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(DOC_HEADER))
    doc_rows = list(itertools.takewhile(lambda line: line.startswith("|"), lines[start + 2:]))
    expected = [doc_row(case) for case in BAD_INPUTS]
    assert doc_rows == expected, "docs/bad_inputs.md table should read:\n" + "\n".join(expected)


def _pointer(schema: dict, ref: str) -> dict:
    """The schema node a ``$ref`` (``#/...``) points at."""
    node = schema
    for part in ref.lstrip("#/").split("/"):
        node = node[part]
    return node


def test_every_schema_key_is_documented():
    """Every property of config/schema.yaml carries a description (or its $ref's)."""
    schema = yaml.safe_load(SCHEMA_PATH.read_text())
    undocumented = []

    def walk(node, path):
        for name, child in node.get("properties", {}).items():
            target = _pointer(schema, child["$ref"]) if "$ref" in child else child
            if "description" not in child and "description" not in target:
                undocumented.append(".".join([*path, name]))
            walk(target, [*path, name])
        extra = node.get("additionalProperties")
        if isinstance(extra, dict):
            walk(extra, [*path, "*"])
        for alternative in node.get("anyOf", []):
            walk(alternative, path)
        if "else" in node:  # a conditional mapping's keys (a built-in controller's)
            walk(schema["$defs"][node["else"]["$ref"].split("/")[-1]], path)

    walk(schema, [])
    assert not undocumented


def gate(path: Path) -> None:
    """What the workflow runs on its config file before it builds the DAG: the
    Snakefile's YAML check, Snakemake's ``configfile:`` and common.smk's config check."""
    refuse_unreadable_yaml(path)
    refuse_invalid_config([path], yaml.safe_load(path.read_text()))


@pytest.mark.parametrize("case_id", GATE_CASES)
def test_gate_refuses_bad_config_with_its_message_alone(tmp_path, capsys, case_id):
    """The refusal as the console shows it: the header, then the messages, status 1."""
    with pytest.raises(SystemExit) as raised:
        gate(bad_config_file(tmp_path, CASES[case_id]))
    assert raised.value.code == EXIT_STATUS
    err = capsys.readouterr().err
    assert err.startswith(f"{HEADER}\n")
    assert re.search(pattern(CASES[case_id].message), err.removeprefix(f"{HEADER}\n")), err
    assert "Traceback" not in err and 'File "' not in err, err


@pytest.mark.workflow
def test_snakemake_refuses_bad_config_before_any_job(tmp_path):
    """The gate is wired in before the DAG: a syntax error of config/config.yaml (the
    Snakefile's check) stops `snakemake -n` with the gate's message alone."""
    case = CASES["yaml-syntax-error"]
    repo = make_repo(tmp_path / "repo", config_text(base_config(), case.edits))
    result = snakemake(repo, "-n", check=False)
    assert result.returncode == EXIT_STATUS
    assert f"{HEADER}\n" in result.stdout
    assert re.search(pattern(case.message), result.stdout), result.stdout
    assert "Building DAG" not in result.stdout
    assert "Traceback" not in result.stdout and 'File "' not in result.stdout, result.stdout
    assert not any((repo / d).exists() for d in ("results", "logs", "paper_figures"))


@pytest.mark.workflow
def test_snakemake_checks_a_configfile_given_on_the_command_line(tmp_path):
    """A valid-YAML override with --configfile is merged, then validated like the default
    (common.smk's check); a key it repeats is caught on its own text."""
    repo = make_repo(tmp_path / "repo", base_config())
    (repo / "override.yaml").write_text("plant:\n  platform:\n    mass: 0\n    mass: 1\n")
    result = snakemake(repo, "-n", "--configfile", "override.yaml", check=False)
    assert result.returncode != 0
    assert re.search(r"override\.yaml, line 4: config key 'mass' appears twice", result.stdout)
    (repo / "override.yaml").write_text("plant:\n  platform:\n    mass: 0\n")
    result = snakemake(repo, "-n", "--configfile", "override.yaml", check=False)
    assert result.returncode != 0
    assert "config key `plant.platform.mass` = 0: must be a finite number > 0" in result.stdout
    assert "Traceback" not in result.stdout and 'File "' not in result.stdout, result.stdout


def syntax_error_file(tmp_path: Path) -> tuple[Path, int, int]:
    """The default config with `scenarios.paper.trajectory.radius` indented two spaces too
    deep; returns the file and the line and column (1-based) of that line's colon."""
    path = bad_config_file(tmp_path, CASES["yaml-syntax-error"])
    lines = path.read_text().splitlines()
    line = next(i for i, text in enumerate(lines) if text.startswith("        radius:"))
    return path, line + 1, lines[line].index(":") + 1


def test_syntax_error_names_file_line_and_column(tmp_path):
    path, line, column = syntax_error_file(tmp_path)
    with pytest.raises(ConfigError) as raised:
        load_config(path)
    assert str(raised.value).startswith(f"{path}, line {line}, column {column}: not valid YAML: ")


def test_validate_command_reports_syntax_error_without_traceback(tmp_path):
    path, line, column = syntax_error_file(tmp_path)
    result = subprocess.run([sys.executable, "-m", "dascs_repro", "validate", "--config",
                             str(path)], capture_output=True, text=True)
    assert result.returncode == 2 and not result.stdout
    assert result.stderr.startswith(f"configuration error: {path}, line {line}, column {column}: "
                                    "not valid YAML: mapping values are not allowed here")
    assert "Traceback" not in result.stderr and len(result.stderr.splitlines()) == 1


def test_missing_config_file_is_a_configuration_error(tmp_path):
    with pytest.raises(ConfigError, match=f"config file {re.escape(str(tmp_path))}/none.yaml "
                                          "not found"):
        load_config(tmp_path / "none.yaml")


def test_gate_prints_the_message_and_exits_1(tmp_path, capsys):
    """What the workflow shows: the header and the message on stderr, status 1, no
    traceback (dascs_repro.pipeline.gate)."""
    path, line, column = syntax_error_file(tmp_path)
    with pytest.raises(SystemExit) as raised:
        refuse_unreadable_yaml(path)
    assert raised.value.code == EXIT_STATUS == 1
    assert capsys.readouterr().err.startswith(f"{HEADER}\n{path}, line {line}, column {column}:")
    refuse_unreadable_yaml(tmp_path / "absent.yaml")          # left to Snakemake
    config = base_config()
    refuse_invalid_config([], config)                          # valid: returns
    config["plant"]["platform"]["mass"] = 0
    with pytest.raises(SystemExit):
        refuse_invalid_config([], config)
    assert capsys.readouterr().err == (f"{HEADER}\nconfig key `plant.platform.mass` = 0: must "
                                       "be a finite number > 0 (kg)\n")


def test_a_jobs_reparse_checks_a_controller_of_ones_own_without_stepping_it(capsys):
    """The Snakefile passes workflow.is_main_process: a job's re-parse (a cluster node, a
    remote job) imports and checks the entry but does not build or step it."""
    config = short_config()
    config["controllers"]["SlidingMode"]["type"] = f"{BROKEN}:NaNForces"
    config["scenarios"]["paper"]["controllers"] = ["SMRAC", "SlidingMode"]
    refuse_invalid_config([], config, step_controllers=False)      # not stepped: returns
    validate_config(config, step_controllers=False)
    with pytest.raises(ConfigError, match="step returned non-finite forces"):
        validate_config(config)
    config["controllers"]["SlidingMode"]["type"] = f"{BROKEN}:ShortStep"
    with pytest.raises(ConfigError, match=r"ShortStep.step\(self, q, q_dot\) cannot be called"):
        validate_config(config, step_controllers=False)             # still checked
    with pytest.raises(SystemExit):
        refuse_invalid_config([], config, step_controllers=False)
    assert "ShortStep.step(self, q, q_dot) cannot be called" in capsys.readouterr().err
