$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the DASCS reproduction pipeline. Every key is required unless marked
  optional; unknown keys are rejected (a typo such as `paylod` is an error, not a
  silently ignored key). SI units unless the key's name says otherwise. The checks a
  schema cannot express (finite numbers, steps that fit together, reachable trajectories,
  ...) are in dascs_repro.config; docs/bad_inputs.md lists every rejected case.
type: object
additionalProperties: false
required: [plant, solver, controllers, scenarios, metrics]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  name:
    description: "letters, digits, _ and -: it becomes a file name and a Snakemake wildcard"
    pattern: "^[A-Za-z0-9_-]+$"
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
    description: Adaptation rates of eq. (25); zero or positive.
    type: object
    additionalProperties: false
    required: [f, k0, k1, a, b, c]
    properties:
      f: {$ref: "#/$defs/nonnegative", description: "rate of f (eta)"}
      k0: {$ref: "#/$defs/nonnegative", description: "rate of k0 (gamma)"}
      k1: {$ref: "#/$defs/nonnegative", description: "rate of k1 (lambda)"}
      a: {$ref: "#/$defs/nonnegative", description: "rate of a (mu)"}
      b: {$ref: "#/$defs/nonnegative", description: "rate of b (rho)"}
      c: {$ref: "#/$defs/nonnegative", description: "rate of c (sigma)"}

properties:
  plant:
    description: The manipulator (Table 1 and the choices the paper leaves open).
    type: object
    additionalProperties: false
    required: [geometry, platform, leg, gravity, actuator_force_limit]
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
                   proportional_rates]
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
          integral_rates: {$ref: "#/$defs/rate_set", description: "integral adaptation rates"}
          proportional_rates: {$ref: "#/$defs/rate_set",
                               description: "proportional adaptation rates"}
    additionalProperties:
      description: A controller; its name is used in file names and tables.
      type: object
      additionalProperties: false
      required: [type]
      properties:
        type: {enum: [smrac, dascs], description: "controller family"}
        alpha: {$ref: "#/$defs/nonnegative", description: "DASCS alpha, 1/s; required for dascs"}
        beta: {$ref: "#/$defs/nonnegative", description: "DASCS beta, m/s; required for dascs"}
        coupling_reading: {enum: [consistent, literal],
                           description: "optional, DASCS: reading of eq. (13); see config.yaml"}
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
            phase_deg: {type: number, description: "optional, circle/helix: phase at t = 0, deg"}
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
                mass: {$ref: "#/$defs/positive", description: "kg"}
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
        compare_with_paper:
          type: boolean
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
    required: [settling_reference, settling_band, settling_hold]
    properties:
      settling_reference:
        enum: [absolute, pre_payload]
        description: "absolute: settling_band in mm (1e-3 for eps); pre_payload: a factor of each row's max |error| in the settling_hold s before the payload"
      settling_band: {$ref: "#/$defs/positive", description: "band half-width (see settling_reference)"}
      settling_hold: {$ref: "#/$defs/nonnegative", description: "s inside the band; also the pre-payload window"}
