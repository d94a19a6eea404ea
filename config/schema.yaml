$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the DASCS reproduction pipeline. Every key is required unless marked
  optional; unknown keys are rejected (a typo such as `paylod` is an error, not a
  silently ignored key). SI units unless the key's name says otherwise. The checks a
  schema cannot express (finite numbers, steps that fit together, reachable trajectories,
  ...) are in dascs_repro.config.validation; docs/bad_inputs.md lists every rejected case.
type: object
additionalProperties: false
required: [plant, solver, controllers, scenarios, metrics]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  name:
    description: "letters, digits, _ and -: it becomes a file name and a Snakemake wildcard"
    pattern: "^[A-Za-z0-9_-]+$"
  built_in_controller:
    description: "The keys of a built-in controller type (smrac, dascs, dascs_ablation, pid, pid_feedforward)."
    type: object
    additionalProperties: false
    properties:
      type: {description: "the controller family (checked above)"}
      alpha: {$ref: "#/$defs/nonnegative",
              description: "DASCS alpha, 1/s; required for dascs (> 0) and dascs_ablation (>= 0)"}
      beta: {$ref: "#/$defs/nonnegative",
             description: "DASCS beta, m/s; required for dascs (> 0) and dascs_ablation (>= 0)"}
      coupling_reading: {enum: [consistent, literal], default: consistent,
                         description: "optional, DASCS: reading of eq. (13); see config.yaml"}
      kp: {$ref: "#/$defs/nonnegative", description: "PID proportional gain, N/m; required for pid and pid_feedforward"}
      ki: {$ref: "#/$defs/nonnegative", description: "PID integral gain, N/(m s); required for pid and pid_feedforward"}
      kd: {$ref: "#/$defs/nonnegative", description: "PID derivative gain, N s/m; required for pid and pid_feedforward"}
      model_error:
        description: >-
          optional, pid_feedforward only (issue 37 item 3): the errors of the nominal model it
          feeds forward, as scale factors on the plant's values (dascs_repro.model.nominal_dynamics);
          null or absent: the exact model, the simulated plant's own dynamics (an upper bound)
        default: null
        anyOf:
          - {type: "null"}
          - type: object
            additionalProperties: false
            properties:
              platform_mass: {$ref: "#/$defs/positive", default: 1.0,
                              description: "scale on plant.platform.mass; 1: exact"}
              platform_inertia: {$ref: "#/$defs/positive", default: 1.0,
                                 description: "scale on plant.platform.inertia; 1: exact"}
              leg_mass: {$ref: "#/$defs/positive", default: 1.0,
                         description: "scale on plant.leg.cylinder_mass and piston_mass, their inertias with them; 1: exact"}
      model_drive:
        description: >-
          optional, pid_feedforward only (issue 37): the leg drives its nominal model believes,
          friction and actuator as plant.friction and plant.actuator state them (each null:
          none); null or absent: the run's own plant's. The verdicts' plant draws set it to the
          undrawn scenario's drives, so that the model does not know the drawn ones
        default: null
        anyOf:
          - {type: "null"}
          - type: object
            additionalProperties: false
            required: [friction, actuator]
            properties:
              friction: {$ref: "#/properties/plant/properties/friction"}
              actuator: {$ref: "#/properties/plant/properties/actuator"}
  range:
    description: "[low, high], each a finite number >= 0"
    type: array
    items: {type: number, minimum: 0}
    minItems: 2
    maxItems: 2
  vector3:
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
  positive_vector3:
    type: array
    items: {type: number, exclusiveMinimum: 0}
    minItems: 3
    maxItems: 3
  gain_set:
    description: One value per adaptive gain of eq. (15)/(25).
    type: object
    additionalProperties: false
    required: [f, k0, k1, a, b, c]
    properties:
      f: {type: number, description: "auxiliary signal f, N"}
      k0: {type: number, description: "position feedback gain k0, N/m"}
      k1: {type: number, description: "velocity feedback gain k1, N s/m"}
      a: {type: number, description: "feedforward gain a (on u), N/m"}
      b: {type: number, description: "feedforward gain b (on u'), N s/m"}
      c: {type: number, description: "feedforward gain c (on u''), N s^2/m"}
  rate_set:
    description: Proportional adaptation rates of eq. (25); "zero or positive" (after eq. 25).
    type: object
    additionalProperties: false
    required: [f, k0, k1, a, b, c]
    properties:
      f: {$ref: "#/$defs/nonnegative", description: "rate of f (eta_2)"}
      k0: {$ref: "#/$defs/nonnegative", description: "rate of k0 (gamma_2)"}
      k1: {$ref: "#/$defs/nonnegative", description: "rate of k1 (lambda_2)"}
      a: {$ref: "#/$defs/nonnegative", description: "rate of a (mu_2)"}
      b: {$ref: "#/$defs/nonnegative", description: "rate of b (rho_2)"}
      c: {$ref: "#/$defs/nonnegative", description: "rate of c (sigma_2)"}
  positive_rate_set:
    description: Integral adaptation rates of eq. (25); "positive constant" (after eq. 25).
    type: object
    additionalProperties: false
    required: [f, k0, k1, a, b, c]
    properties:
      f: {$ref: "#/$defs/positive", description: "rate of f (eta_1), > 0"}
      k0: {$ref: "#/$defs/positive", description: "rate of k0 (gamma_1), > 0"}
      k1: {$ref: "#/$defs/positive", description: "rate of k1 (lambda_1), > 0"}
      a: {$ref: "#/$defs/positive", description: "rate of a (mu_1), > 0"}
      b: {$ref: "#/$defs/positive", description: "rate of b (rho_1), > 0"}
      c: {$ref: "#/$defs/positive", description: "rate of c (sigma_1), > 0"}
  leakage_set:
    description: sigma-modification of each gain's adaptation, 1/s; 0 = eq. (25) as printed.
    type: object
    additionalProperties: false
    required: [f, k0, k1, a, b, c]
    properties:
      f: {$ref: "#/$defs/nonnegative", description: "leakage of f, 1/s"}
      k0: {$ref: "#/$defs/nonnegative", description: "leakage of k0, 1/s"}
      k1: {$ref: "#/$defs/nonnegative", description: "leakage of k1, 1/s"}
      a: {$ref: "#/$defs/nonnegative", description: "leakage of a, 1/s"}
      b: {$ref: "#/$defs/nonnegative", description: "leakage of b, 1/s"}
      c: {$ref: "#/$defs/nonnegative", description: "leakage of c, 1/s"}
  study_axis:
    description: "one axis of a study: {dotted key: [values]}; the keys of an axis move together (lists of one length)"
    type: object
    minProperties: 1
    additionalProperties: {type: array, minItems: 1}
  sensor_noise:
    description: "white Gaussian noise on the controller's q and q' (the time series keeps the true q); null: none"
    anyOf:
      - {type: "null"}
      - type: object
        additionalProperties: false
        required: [position_std, velocity_std, seed]
        properties:
          position_std: {$ref: "#/$defs/nonnegative", description: "standard deviation on q, m"}
          velocity_std: {$ref: "#/$defs/nonnegative", description: "standard deviation on q', m/s"}
          seed: {type: integer, minimum: 0, description: "seed of the noise generator"}

properties:
  plant:
    description: The manipulator (Table 1 and the choices the paper leaves open).
    type: object
    additionalProperties: false
    required: [geometry, platform, leg, gravity, actuator_force_limit, actuator_time_constant]
    properties:
      geometry:
        description: Table 1 geometry.
        type: object
        additionalProperties: false
        required: [base_radius, platform_radius, home_height, base_offset_angle_deg,
                   platform_offset_angle_deg, joint_layout]
        properties:
          base_radius: {$ref: "#/$defs/positive", description: "r_B, m"}
          platform_radius: {$ref: "#/$defs/positive", description: "r_A, m"}
          home_height: {$ref: "#/$defs/positive", description: "height of {A} over {B} at home, m"}
          base_offset_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 120,
                                  description: "theta_B of eq. (29), deg"}
          platform_offset_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 120,
                                      description: "theta_A of eq. (29), deg"}
          joint_layout: {enum: [literal, conventional],
                         description: "reading of eqs. (28)-(29); see config.yaml"}
      platform:
        description: The moving platform.
        type: object
        additionalProperties: false
        required: [mass, inertia]
        properties:
          mass: {$ref: "#/$defs/positive", description: "kg"}
          inertia: {$ref: "#/$defs/positive_vector3", description: "I_xx, I_yy, I_zz, kg m^2"}
      leg:
        description: >
          Each leg: a cylinder from the base joint and a piston ending at the platform
          joint; the stroke [min_length, max_length] must fit these bodies.
        type: object
        additionalProperties: false
        required: [cylinder_mass, cylinder_length, cylinder_radius, piston_mass,
                   piston_length, piston_radius, min_length, max_length]
        properties:
          cylinder_mass: {$ref: "#/$defs/positive", description: "kg"}
          cylinder_length: {$ref: "#/$defs/positive", description: "m"}
          cylinder_radius: {$ref: "#/$defs/positive", description: "m"}
          piston_mass: {$ref: "#/$defs/positive", description: "kg"}
          piston_length: {$ref: "#/$defs/positive", description: "m"}
          piston_radius: {$ref: "#/$defs/positive", description: "m"}
          min_length: {$ref: "#/$defs/positive", description: "shortest leg, m"}
          max_length: {$ref: "#/$defs/positive", description: "longest leg, m"}
      gravity: {$ref: "#/$defs/nonnegative", description: "m/s^2 along -z"}
      actuator_force_limit:
        description: "largest |force| a leg may command, N; null = unlimited"
        anyOf: [{type: "null"}, {$ref: "#/$defs/positive"}]
      actuator_time_constant:
        description: "first-order lag from the commanded to the applied leg force, s; null or 0 = ideal actuators (the paper)"
        anyOf: [{type: "null"}, {$ref: "#/$defs/nonnegative"}]
      actuator_gain:
        description: >
          Optional. The force each drive applies over the force commanded (eq. 15): an
          actuator gain error, and the factor a gain margin is measured by. Absent or
          null: 1 (exact drives, the paper).
        default: null
        anyOf: [{type: "null"}, {$ref: "#/$defs/positive"}]
      actuator_delay:
        description: "optional: transport delay from the commanded to the applied leg force, before the lag and the gain, s; absent, null or 0 = none (the paper)"
        default: null
        anyOf: [{type: "null"}, {$ref: "#/$defs/nonnegative"}]
      friction:
        description: >
          Optional. Friction of each leg between cylinder and piston, opposing its
          extension rate q' (h_i of eqs. 9-11): F_f = coulomb tanh(q' / velocity_scale) +
          viscous q'. Absent or null: none (the paper's plant).
        default: null
        anyOf:
          - {type: "null"}
          - type: object
            additionalProperties: false
            required: [coulomb, viscous, velocity_scale]
            properties:
              coulomb: {$ref: "#/$defs/nonnegative", description: "Coulomb friction force, N"}
              viscous: {$ref: "#/$defs/nonnegative", description: "viscous friction coefficient, N s/m"}
              velocity_scale: {$ref: "#/$defs/positive",
                               description: "leg rate at which the Coulomb part reaches tanh(1) = 76 % of coulomb, m/s"}
      actuator:
        description: >
          Optional. Each leg's ball-screw drive: the inertia of what spins with the screw
          acts along the leg as the reflected mass rotor_inertia (2 pi / screw_lead)^2.
          Absent or null: none (the paper's plant).
        default: null
        anyOf:
          - {type: "null"}
          - type: object
            additionalProperties: false
            required: [rotor_inertia, screw_lead]
            properties:
              rotor_inertia: {$ref: "#/$defs/nonnegative",
                              description: "inertia of rotor, coupling and screw about the screw axis, kg m^2"}
              screw_lead: {$ref: "#/$defs/positive", description: "leg travel per screw turn, m"}
  solver:
    description: Exudyn implicit generalized-alpha integration with a fixed step.
    type: object
    additionalProperties: false
    required: [step, spectral_radius, newton_relative_tolerance, newton_absolute_tolerance,
               modified_newton, modified_newton_contractivity]
    properties:
      step: {$ref: "#/$defs/positive", description: "fixed time step, s"}
      spectral_radius: {type: number, minimum: 0, maximum: 1,
                        description: "rho_inf of generalized-alpha"}
      newton_relative_tolerance: {$ref: "#/$defs/positive", description: "Newton, relative"}
      newton_absolute_tolerance: {$ref: "#/$defs/positive", description: "Newton, absolute"}
      modified_newton: {type: boolean, description: "reuse the Jacobian while Newton contracts"}
      modified_newton_contractivity: {type: number, exclusiveMinimum: 0, maximum: 1,
                                      description: "contraction per Newton iteration required before the Jacobian is updated"}
      restart_each_step: {type: boolean, default: false,
                          description: "restart the integrator at every step, accelerations consistent with the new force: the held force then acts as a zero-order hold (model/solver.py)"}
  controllers:
    description: "`common`: gains shared by every controller; every other key names a controller."
    type: object
    required: [common]
    propertyNames: {$ref: "#/$defs/name"}
    properties:
      common:
        description: Gains shared by every controller (DASCS adds only alpha and beta).
        type: object
        additionalProperties: false
        required: [reference_model, lyapunov_Q, initial_gains, integral_rates,
                   proportional_rates, leakage, adaptation_rate_scale]
        properties:
          reference_model:
            description: "eq. (18) of every leg; omega, zeta > 0 make it Hurwitz"
            type: object
            additionalProperties: false
            required: [omega, zeta]
            properties:
              omega: {$ref: "#/$defs/positive",
                      description: "natural frequency, rad/s; > 0 for a Hurwitz reference model"}
              zeta: {$ref: "#/$defs/positive",
                     description: "damping ratio; > 0 for a Hurwitz reference model"}
          lyapunov_Q:
            description: "Q of eq. (24): 2x2 symmetric positive definite"
            type: array
            minItems: 2
            maxItems: 2
            items: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
          initial_gains: {$ref: "#/$defs/gain_set", description: "gains at t = 0"}
          integral_rates: {$ref: "#/$defs/positive_rate_set",
                           description: "integral adaptation rates eta_1 ... sigma_1 of eq. (25)"}
          proportional_rates: {$ref: "#/$defs/rate_set",
                               description: "proportional adaptation rates eta_2 ... sigma_2 of eq. (25)"}
          leakage: {$ref: "#/$defs/leakage_set",
                    description: "sigma-modification toward the initial gains, 1/s (0: the paper's law)"}
          adaptation_rate_scale: {$ref: "#/$defs/positive",
                                  description: "multiplies every rate of eq. (25), integral and proportional (1: as given; for studies)"}
    additionalProperties:
      description: >
        A controller; its name is used in file names and tables. A built-in type takes the
        keys of built_in_controller; a type python:<module>:<Class> (one's own,
        docs/controllers.md) the parameters its class's schema() admits, checked in
        dascs_repro.config.validation.
      type: object
      required: [type]
      properties:
        type:
          description: "controller family; dascs_ablation is DASCS admitting alpha = 0 or beta = 0; pid is a fixed-gain baseline, not in the paper; pid_feedforward the pid plus the nominal inverse dynamics along the desired motion, not in the paper; python:<module>:<Class> a class of one's own (docs/controllers.md)"
          anyOf:
            - {enum: [smrac, dascs, dascs_ablation, pid, pid_feedforward]}
            - {type: string, pattern: "^python:[A-Za-z_][A-Za-z0-9_.]*:[A-Za-z_][A-Za-z0-9_]*$"}
      if: {properties: {type: {type: string, pattern: "^python:"}}}
      else: {$ref: "#/$defs/built_in_controller"}
  scenarios:
    description: One entry per simulated scenario; `paper` reproduces Section 4.2 (compare_with_paper).
    type: object
    minProperties: 1
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties:
      description: A scenario.
      type: object
      additionalProperties: false
      required: [trajectory, payload, duration, sample_period, initial_condition, controllers]
      properties:
        trajectory:
          description: "desired platform pose; keys beyond type and center depend on type"
          type: object
          required: [type, center]
          properties:
            type: {enum: [circle, helix, rotation], description: "trajectory family"}
            center: {$ref: "#/$defs/vector3", description: "m"}
            radius: {$ref: "#/$defs/nonnegative", description: "circle/helix radius, m"}
            frequency: {$ref: "#/$defs/positive", description: "Hz"}
            phase_deg: {type: number, default: 0,
                        description: "optional, circle/helix: phase at t = 0, deg"}
            vertical_amplitude: {$ref: "#/$defs/nonnegative", description: "helix, m"}
            vertical_frequency: {$ref: "#/$defs/positive", description: "helix, Hz"}
            amplitude_deg: {$ref: "#/$defs/vector3",
                            description: "rotation: roll, pitch, yaw amplitude, deg"}
          additionalProperties: false
        payload:
          description: "null: no payload"
          anyOf:
            - {type: "null"}
            - type: object
              additionalProperties: false
              required: [mass, time, inertia]
              properties:
                mass: {$ref: "#/$defs/nonnegative", description: "kg (0: a payload event that adds nothing)"}
                time: {$ref: "#/$defs/nonnegative",
                       description: "s, a control sample time inside the run"}
                inertia:
                  type: array
                  items: {type: number, minimum: 0}
                  minItems: 3
                  maxItems: 3
                  description: "own inertia about its centre, kg m^2"
        duration: {$ref: "#/$defs/positive", description: "s, a multiple of sample_period"}
        sample_period: {$ref: "#/$defs/positive",
                        description: "controller sample period, s, a multiple of solver.step"}
        initial_condition: {enum: [desired, rest],
                            description: "start on the desired motion, or at rest on its pose"}
        controllers:
          description: names of `controllers` to run
          type: array
          items: {type: string}
          minItems: 1
          uniqueItems: true
        joint_layout: {enum: [literal, conventional],
                       description: "optional override of plant.geometry.joint_layout"}
        sensor_noise: {$ref: "#/$defs/sensor_noise", default: null,
                       description: "optional; null or absent: perfect sensors"}
        record_failure:
          type: boolean
          default: false
          description: "optional, default false: a failed run is recorded (a time series without samples, the cause in its metadata) instead of failing its job; study points set it"
        overrides:
          description: "optional: config values this scenario changes, {dotted path under plant, solver or controllers: value} (studies generate these)"
          type: object
        compare_with_paper:
          type: boolean
          default: false
          description: >
            optional, default false. true: the scenario reproduces the paper's experiment
            (circle of eq. 42: radius 0.1 m, 1 Hz, centre z = 0.5 m; a 40 kg payload at
            t = 3 s), which is checked, and its Table 2 is set against the paper's. false:
            its Table 2 compares the controllers with each other (ratios to the first of
            its controllers)
  metrics:
    description: Settling-time figures after the payload step.
    type: object
    additionalProperties: false
    required: [settling_reference, settling_band, settling_hold, absolute_settling_band,
               transient_window, envelope_window, trend_span, effort_cutoff_hz]
    properties:
      settling_reference:
        enum: [absolute, pre_payload]
        description: "absolute: settling_band in mm (1e-3 for eps); pre_payload: a factor of each row's max |error| in the settling_hold s before the payload"
      settling_band: {$ref: "#/$defs/positive", description: "band half-width (see settling_reference)"}
      settling_hold: {$ref: "#/$defs/nonnegative", description: "s inside the band; also the pre-payload window"}
      absolute_settling_band: {$ref: "#/$defs/positive", description: "mm: band of the second, absolute settling rule (eps rows: the band two legs inside it allow by eq. 7)"}
      transient_window: {$ref: "#/$defs/nonnegative", description: "s after the start and after the payload within which a maximum is a start or payload transient"}
      envelope_window: {$ref: "#/$defs/positive", description: "s: window of the error envelope (max |error| per window) at the end of the run"}
      trend_span: {$ref: "#/$defs/positive", description: "s: the last trend_span s of the run, over which the envelope trend is fitted; a whole multiple >= 2 of envelope_window"}
      effort_cutoff_hz: {$ref: "#/$defs/positive", description: "Hz: the forces' part above this is the high-frequency effort (rows force_hf1..6, the tuning's growth check); below the Nyquist frequency of every sample period"}
  tuning:
    description: "optional: the robust objective of `dascs-repro tune` (dascs_repro.search.tuning)"
    type: object
    additionalProperties: false
    required: [scenario, robustness, growth_check, rate_margin]
    properties:
      scenario: {type: string, description: "the scenario every robustness member varies"}
      rate_margin: {type: number, minimum: 1,
                    description: "a candidate counts only if it also survives the set with every adaptation rate times this"}
      robustness:
        description: "members of the robustness set: name -> {dotted scenario key: value} ({} = the scenario itself)"
        type: object
        minProperties: 1
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties: {type: object}
      growth_check:
        description: "a run grows, and fails, when over its last two windows max |q_e|, the forces' high-frequency RMS or a feedback gain's mean grows by more than allowed"
        type: object
        additionalProperties: false
        required: [window, max_growth, max_growth_under_noise, max_effort_growth, effort_floor, drift_gains, max_gain_drift]
        properties:
          window: {$ref: "#/$defs/positive", description: "window length, s"}
          max_growth: {$ref: "#/$defs/nonnegative", description: "largest allowed relative growth of max |q_e| from one window to the next"}
          max_growth_under_noise: {$ref: "#/$defs/nonnegative", description: "the same for a run with sensor noise"}
          max_effort_growth: {$ref: "#/$defs/nonnegative", description: "largest allowed relative growth of the high-frequency effort (largest leg RMS) from one window to the next"}
          effort_floor: {$ref: "#/$defs/nonnegative", description: "N: a high-frequency effort below this is not judged"}
          drift_gains:
            description: "the gains of eq. (25) whose drift is judged (runs of at least four windows)"
            type: array
            uniqueItems: true
            items: {enum: [f, k0, k1, a, b, c]}
          max_gain_drift: {$ref: "#/$defs/nonnegative", description: "largest allowed change of a drift gain's mean (over the legs and a window) from one window to the next, relative to its value"}
  margins:
    description: "optional: the stability margins of `dascs-repro margins` (dascs_repro.search.stability_margins)"
    type: object
    additionalProperties: false
    required: [scenario, duration, tolerance, delay, lag, gain, conditions, judge]
    properties:
      scenario: {type: string, description: "the scenario each margin's runs vary"}
      duration: {$ref: "#/$defs/positive", description: "s, every margin run (judged over its whole length by `judge`)"}
      solver:
        description: "the margin runs' solver settings, over `solver`"
        type: object
        additionalProperties: false
        default: {}
        properties:
          restart_each_step: {type: boolean, description: "as solver.restart_each_step"}
      start_from_frequency_domain:
        description: "optional: the fixed-gain loops' bisections start around their frequency-domain margins (dascs_repro.search.margin_starts); absent: every bisection starts at <margin>.start"
        type: object
        additionalProperties: false
        required: [poses]
        properties:
          poses: {type: integer, minimum: 1, description: "poses of the circle the plant is linearised at (the least margin over them)"}
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1,
                  description: "the bisection stops when the failing value is within this fraction above the surviving one"}
      delay:
        description: "the delay margin: plant.actuator_delay"
        type: object
        additionalProperties: false
        required: [start]
        properties:
          start: {$ref: "#/$defs/positive", description: "first transport delay tried, s"}
      lag:
        description: "the lag margin: plant.actuator_time_constant"
        type: object
        additionalProperties: false
        required: [start]
        properties:
          start: {$ref: "#/$defs/positive", description: "first actuator time constant tried, s"}
      gain:
        description: "the gain margin: plant.actuator_gain"
        type: object
        additionalProperties: false
        required: [start]
        properties:
          start: {$ref: "#/$defs/positive", description: "first factor on the commanded force tried"}
      conditions:
        description: "the operating conditions every margin is bisected under: name -> {dotted scenario key: value} ({} = the scenario itself); the reported margin is the least"
        type: object
        minProperties: 1
        propertyNames: {$ref: "#/$defs/name"}
        additionalProperties: {type: object}
      judge:
        description: "the whole-run verdict of a margin run (dascs_repro.analysis.run_verdict): bounds per window, growth between windows, drift of the integrating states"
        type: object
        additionalProperties: false
        required: [window, start_transient, max_error_mm, max_effort_n, growth, drift]
        properties:
          window: {$ref: "#/$defs/positive", description: "s, the windows the bounds and the growth are judged over"}
          start_transient: {$ref: "#/$defs/nonnegative", description: "s, left out of the bounds, the growth and the drift (not of the finiteness check)"}
          max_error_mm: {$ref: "#/$defs/positive", description: "mm, the largest max |q_e| a window may have"}
          max_effort_n: {$ref: "#/$defs/positive", description: "N, the largest RMS (largest leg) of the forces above metrics.effort_cutoff_hz a window may have"}
          growth:
            description: "a quantity grows, and the run fails, when it rises by more than max_growth in each of `windows` consecutive windows and ends above `floor` of its bound"
            type: object
            additionalProperties: false
            required: [windows, max_growth, floor]
            properties:
              windows: {type: integer, minimum: 1, description: "consecutive rises"}
              max_growth: {$ref: "#/$defs/positive", description: "rise per window, a fraction"}
              floor: {type: number, minimum: 0, maximum: 1, description: "the share of the bound the last window must reach"}
          stop_early:
            description: "optional: a margin run stops once its beginning settles a failure (dascs_repro.search.stability_margins.early_stop); absent: every run goes to its end"
            type: object
            additionalProperties: false
            required: [every, guard]
            properties:
              every: {$ref: "#/$defs/positive", description: "s of simulated time between two checks"}
              guard: {$ref: "#/$defs/nonnegative", description: "s, a failure counts only in windows that end this long before the check (the forces' zero-phase filter's edge)"}
          drift:
            description: "an integrating state drifts, and the run fails, when its mean over `window` s moves the same way in each of `windows` consecutive windows by more than max_drift of its largest mean, each move at least `keep` times the one before"
            type: object
            additionalProperties: false
            required: [window, windows, max_drift, keep]
            properties:
              window: {$ref: "#/$defs/positive", description: "s"}
              windows: {type: integer, minimum: 1, description: "consecutive moves"}
              max_drift: {$ref: "#/$defs/positive", description: "a move's least size, a fraction of the state's largest window mean"}
              keep: {$ref: "#/$defs/positive", description: "a move at least this fraction of the one before does not slow"}
  comparison:
    description: "optional: the fair comparison of `dascs-repro compare` (dascs_repro.search.comparison)"
    type: object
    additionalProperties: false
    required: [seed, matched_delay_margins, matched_gain_margins, skip_members, families]
    properties:
      seed: {type: integer, minimum: 0, description: "seed of the Latin-hypercube samples (family k: seed + k)"}
      samples: {type: integer, minimum: 1, maximum: 1000, description: "candidates per family besides the config's own point (exactly one of samples and effort)"}
      effort:
        description: "equal effort (issue 37; dascs_repro.search.effort, search.equal_effort): the budget rule of the samples and of a multistart refinement of every family at every level and objective; replaces samples, samples_by_family, refine and points by hand"
        type: object
        additionalProperties: false
        required: [rule, samples, evaluations, starts, best_starts, fresh_starts, seed, levels, objectives, first_step, last_step, min_gain, max_moves, check_batch]
        properties:
          rule: {enum: [per_parameter, equal], description: "per_parameter: samples and evaluations times the family's number of searched parameters; equal: the same for every family"}
          samples: {type: integer, minimum: 1, maximum: 1000, description: "Latin-hypercube samples (per parameter under per_parameter)"}
          evaluations: {type: integer, minimum: 1, maximum: 100000, description: "points measured (one nominal run each) per family, level and objective (per parameter under per_parameter)"}
          starts: {type: integer, minimum: 3, maximum: 100, description: "searches owed a share of the budget per family, level and objective (issue 37: at least three)"}
          best_starts: {type: integer, minimum: 0, maximum: 100, description: "the first starts: the family's best coarse candidates at the level; then the others in a seeded random order, then seeded random points"}
          fresh_starts: {type: integer, minimum: 0, maximum: 10000, description: "the most fresh random points measured per family, level and objective to find starts that hold the level (counted beside the budget, as the checks)"}
          seed: {type: integer, minimum: 0, description: "seed of the random starts"}
          levels:
            description: "[delay margin (s), gain margin (>= 1)] pairs at which every family is refined"
            type: array
            minItems: 1
            items:
              type: array
              minItems: 2
              maxItems: 2
              prefixItems: [{$ref: "#/$defs/positive"}, {type: number, minimum: 1}]
          objectives:
            description: "the measures each level is refined for (table columns)"
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [ate_mm, mte_mm]}
          first_step: {type: number, exclusiveMinimum: 1, description: "the first factor of the moves"}
          last_step: {type: number, exclusiveMinimum: 1, description: "a search ends when the factor falls below this"}
          min_gain: {type: number, minimum: 0, exclusiveMaximum: 1, description: "the fraction of the measure a move must save"}
          max_moves: {type: integer, minimum: 1, maximum: 1000, description: "moves taken at most per search"}
          check_batch: {type: integer, minimum: 1, maximum: 64, description: "moves checked at once"}
      variants:
        description: "a family that is a controller with fixed config values (e.g. DASCS with beta = 0, an ablation): name -> {controller, fixed, note}"
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [controller, fixed, note]
          properties:
            controller: {type: string, description: "the controller of `controllers` its candidates run"}
            fixed: {type: object, minProperties: 1, description: "dotted config keys and the values every candidate of the variant has"}
            note: {type: string, description: "what the variant asks"}
      matched_delay_margins:
        description: "s, the delay margins at which the families' best ATEs are set side by side"
        type: array
        minItems: 1
        items: {$ref: "#/$defs/positive"}
      matched_gain_margins:
        description: "the gain margins (factors on the commanded force, >= 1; 1 asks nothing) at which the matched tables and verdicts are given, each with every delay margin"
        type: array
        minItems: 1
        items: {type: number, minimum: 1}
      baseline_pick:
        description: "the rule that picks the config's point of each fixed-gain family from the committed run (docs/comparison.md; a test checks it)"
        type: object
        additionalProperties: false
        required: [families, references, gain_margin]
        properties:
          families: {type: array, minItems: 1, items: {type: string}, description: "the families whose config point is picked"}
          references: {type: array, minItems: 1, items: {type: string}, description: "the families whose config points' weakest delay margin the pick must have"}
          gain_margin: {type: number, minimum: 1, description: "the gain margin the pick must have"}
      refine:
        description: "phase 4: families refined by a pattern search at each level (dascs_repro.search.refinement)"
        type: object
        additionalProperties: false
        required: [families, levels, first_step, last_step, min_gain, max_moves, check_batch]
        properties:
          families: {type: array, minItems: 1, items: {type: string}, description: "the families refined"}
          levels:
            description: "[delay margin (s), gain margin (>= 1)] pairs at which each family's best is refined"
            type: array
            minItems: 1
            items:
              type: array
              minItems: 2
              maxItems: 2
              prefixItems: [{$ref: "#/$defs/positive"}, {type: number, minimum: 1}]
          first_step: {type: number, exclusiveMinimum: 1, description: "the first factor of the moves"}
          last_step: {type: number, exclusiveMinimum: 1, description: "the search ends when the factor falls below this"}
          min_gain: {type: number, minimum: 0, exclusiveMaximum: 1, description: "the fraction of ATE a move must save"}
          max_moves: {type: integer, minimum: 1, maximum: 1000, description: "moves taken at most per search"}
          check_batch: {type: integer, minimum: 1, maximum: 64, description: "moves checked at once"}
      samples_by_family:
        description: "a family's own number of samples, instead of `samples`"
        type: object
        additionalProperties: {type: integer, minimum: 1, maximum: 1000}
      verdicts:
        description: "name -> {first, other}: families compared at each matched delay margin"
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [first, other]
          properties:
            first: {type: array, minItems: 1, items: {type: string}, description: "the families whose best is compared"}
            other: {type: array, minItems: 1, items: {type: string}, description: "the families it is compared against"}
      skip_members:
        description: "members of tuning.robustness a candidate need not pass (the margin that takes their place)"
        type: array
        items: {type: string}
      by_hand:
        description: "points measured beside the samples, e.g. a PID tuned by hand: the family, the dotted config keys that define it, and a note"
        type: array
        items:
          type: object
          additionalProperties: false
          required: [controller, overrides, note]
          properties:
            controller: {type: string, description: "its family"}
            overrides: {type: object, minProperties: 1, additionalProperties: {type: number}, description: "dotted config keys and their values"}
            note: {type: string, description: "where the point comes from"}
      families:
        description: "controller of the config -> its parameters searched: name -> {keys: dotted config keys set to the value, range: [low, high], searched on a log scale}"
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          minProperties: 1
          additionalProperties:
            type: object
            additionalProperties: false
            required: [keys, range]
            properties:
              keys: {type: array, minItems: 1, items: {type: string}, description: "dotted config keys set to the parameter's value"}
              range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}, description: "[low, high], searched on a log scale"}
  studies:
    description: "optional: studies of where the paper's claims hold (`snakemake studies`, not part of `all`); a key is a dotted path into the config (under plant, solver, controllers) or into the base scenario"
    type: object
    propertyNames: {$ref: "#/$defs/name"}
    additionalProperties:
      description: "a study: exactly one of values, grid, random"
      type: object
      additionalProperties: false
      required: [description, base]
      properties:
        description: {type: string, description: "what the study asks, for its summary"}
        base: {type: string, description: "the scenario every point varies"}
        controllers:
          description: "controllers to run (default: the base scenario's)"
          type: array
          items: {type: string}
          minItems: 1
          uniqueItems: true
        fixed: {type: object, description: "{dotted key: value} applied to every point before the varied keys"}
        values: {$ref: "#/$defs/study_axis", description: "one axis: a list of values (several keys zipped)"}
        grid:
          description: "two axes: every combination of their values"
          type: array
          items: {$ref: "#/$defs/study_axis"}
          minItems: 2
          maxItems: 2
        random:
          description: "seeded uniform samples of each key in [low, high] (log-uniform for the keys in log)"
          type: object
          additionalProperties: false
          required: [samples, seed, ranges]
          properties:
            samples: {type: integer, minimum: 1, description: "number of points"}
            seed: {type: integer, minimum: 0, description: "seed of the sampler"}
            ranges:
              description: "{dotted key: [low, high]}"
              type: object
              minProperties: 1
              additionalProperties: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
            log:
              description: "keys sampled log-uniformly (low > 0)"
              type: array
              items: {type: string}
  animation:
    description: "optional: the animation of the paper scenario (make animation)"
    type: object
    additionalProperties: false
    default: {}
    properties:
      error_magnification:
        description: "optional, default 50: the platform is drawn at X_d + m (X - X_d)"
        type: number
        default: 50
        exclusiveMinimum: 0
  monte_carlo:
    description: >-
      optional (issue 37 item 5): the plant uncertainty of the verdicts' Monte Carlo, each
      quantity drawn uniformly from its [low, high] (dascs_repro.config.plant_draws)
    type: object
    additionalProperties: false
    required: [base_scenario, draws, seed, payload_mass, payload_time, payload_inertia_scale,
               friction, actuator, sensor_noise, actuator_delay_fraction]
    properties:
      base_scenario: {type: string, description: "the scenario every draw varies; it must carry a payload"}
      draws: {type: integer, minimum: 1, description: "number of draws per level"}
      seed: {type: integer, minimum: 0, description: "seed of the draws: the same seed, the same draws"}
      payload_mass: {$ref: "#/$defs/range", description: "[low, high] of the payload's mass, kg"}
      payload_time: {$ref: "#/$defs/range", description: "[low, high] of its landing time, s (before the base scenario's end)"}
      payload_inertia_scale: {$ref: "#/$defs/range", description: "[low, high] of a scale on the base scenario's payload inertia"}
      friction:
        description: "the drives' friction, plant.friction: the two parts drawn, the tanh scale fixed"
        type: object
        additionalProperties: false
        required: [coulomb, viscous, velocity_scale]
        properties:
          coulomb: {$ref: "#/$defs/range", description: "[low, high] of the Coulomb part, N"}
          viscous: {$ref: "#/$defs/range", description: "[low, high] of the viscous coefficient, N s/m"}
          velocity_scale: {$ref: "#/$defs/positive", description: "leg rate of the tanh, m/s (fixed)"}
      actuator:
        description: "the drives' reflected mass, plant.actuator: the rotor inertia drawn, the lead fixed"
        type: object
        additionalProperties: false
        required: [rotor_inertia, screw_lead]
        properties:
          rotor_inertia: {$ref: "#/$defs/range", description: "[low, high] of the rotor inertia, kg m^2"}
          screw_lead: {$ref: "#/$defs/positive", description: "leg travel per screw turn, m (fixed)"}
      sensor_noise:
        description: "the sensor noise: the position's standard deviation drawn, the rate's a fixed multiple, each draw its own seed"
        type: object
        additionalProperties: false
        required: [position_std, velocity_ratio]
        properties:
          position_std: {$ref: "#/$defs/range", description: "[low, high] of the standard deviation on q, m"}
          velocity_ratio: {$ref: "#/$defs/nonnegative", description: "velocity_std / position_std, 1/s"}
      actuator_delay_fraction: {$ref: "#/$defs/range", description: "[low, high] of plant.actuator_delay as a fraction of the level's delay margin, within [0, 1]"}
      scenarios:
        description: "optional: the named scenarios each pick of the verdicts runs on, name -> {base: a scenario of `scenarios`, set: dotted values of its variant}"
        type: object
        default:
          paper: {base: paper}
          paper_drives: {base: paper_drives}
          helix: {base: paper, set: {trajectory.type: helix, trajectory.vertical_amplitude: 0.05, trajectory.vertical_frequency: 0.5}}
          rest: {base: paper, set: {initial_condition: rest}}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [base]
          properties:
            base: {type: string, description: "the scenario varied"}
            set: {type: object, default: {}, description: "optional, default none: dotted keys of the scenario or the config -> values"}
      pairs:
        description: "optional: the pairs [first, other] of families of the comparison record the verdicts compare"
        type: array
        default: [[DASCS, SMRAC], [DASCS, DASCS_beta0], [DASCS, PID_FF], [DASCS, PID_FF_model_error], [DASCS, PID], [SMRAC, PID]]
        items: {type: array, items: {type: string}, minItems: 2, maxItems: 2}
        minItems: 1
      levels:
        description: "optional, default null (every matched level of the record): the matched levels [delay margin s, gain margin] the verdicts run"
        default: null
        anyOf:
          - {type: "null"}
          - {type: array, minItems: 1, items: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}}
  study_batch_size:
    description: "optional, default 10: runs of a study simulated by one job (its metrics too)"
    type: integer
    default: 10
    minimum: 1
