# The one file a user edits. Every value the paper leaves open is named and commented
# here; config/schema.yaml types, ranges and documents every key. Units: SI (m, kg, s,
# N, rad) unless a key's name says otherwise (_deg, _mm).

plant:
  geometry:                        # Table 1
    base_radius: 0.36              # r_B, m
    platform_radius: 0.27          # r_A, m
    home_height: 0.5               # initial height of frame {A} above {B}, m
    # theta_B, theta_A of eq. (29): the angular separation of the two joints of a pair
    # (literal: B1-B2, B3-B4, B5-B6; conventional: B6-B1, B2-B3, B4-B5 on the base and
    # A1-A2, A3-A4, A5-A6 on the platform).
    base_offset_angle_deg: 2.5
    platform_offset_angle_deg: 10
    # Reading of eqs. (28)-(29). "literal" (as printed: pairs at 0/120/240 deg on both
    # platforms) has leg-Jacobian condition number 30.6 at the home pose and its legs
    # 1, 3, 5 lie in radial planes (no moment about z); "conventional" (base pairs at
    # 0/120/240 deg, platform pairs at 60/180/300 deg, pair separated by the offset
    # angle) has 2.46. The paper's Figures 2-3 show a regular hexapod and it says each
    # pair is "distributed symmetrically with a separation angle of 120 deg", so the
    # conventional reading is the default. Condition numbers: rotational columns scaled
    # by r_A (geometry.condition_number).
    joint_layout: conventional
  platform:                        # Table 1 (a disk: I_zz = m r_A^2 / 2, I_xx = m r_A^2 / 4)
    mass: 4.92                     # kg
    inertia: [0.09, 0.09, 0.18]    # I_xx, I_yy, I_zz about the centre of mass, kg m^2
  leg:
    cylinder_mass: 10.29           # Table 1, kg
    # Not in the paper (chosen: a steel ball-screw actuator of the size that fits the
    # 0.54-0.64 m leg lengths of the circle): solid cylinders along the leg axis.
    cylinder_length: 0.40          # m, from the base joint b_i
    cylinder_radius: 0.04          # m
    piston_mass: 2.0               # kg (ball-screw shaft and rod end)
    piston_length: 0.40            # m, ending at the platform joint a_i
    piston_radius: 0.015           # m
    min_length: 0.45               # stroke limits of the leg, m: a desired leg length
    max_length: 0.75               # outside them is a configuration error
  gravity: 9.81                    # m/s^2, along -z
  # Largest actuator force magnitude, N; a run that commands more fails with a clear
  # error. null: unlimited (the paper states no limit).
  actuator_force_limit: null
  # First-order lag from the commanded to the applied leg force (a drive's bandwidth), s.
  # null: ideal actuators, as the paper models them.
  actuator_time_constant: null
  # Optional, absent here: actuator_gain, the force each drive applies over the force
  # commanded (a gain error; absent or null: 1, exact drives).
  # Optional, absent here: actuator_delay, a transport delay from the commanded to the
  # applied leg force, s (a drive's dead time; before the lag and the gain; absent, null
  # or 0: none, the paper; the delay margin of `margins` moves it).
  # Optional, absent here (ideal legs, the paper's simulation; docs/model.md "Leg
  # drives"): each leg's DC motor and ball screw (Section 4.1), set by scenario
  # paper_drives and the studies below:
  #   friction: {coulomb: N, viscous: N s/m, velocity_scale: m/s}  # h_i of eqs. (9)-(11):
  #     F_f = coulomb tanh(q'/velocity_scale) + viscous q', opposing the leg's extension
  #   actuator: {rotor_inertia: kg m^2, screw_lead: m}  # reflected mass J (2 pi/lead)^2
  #     along each leg's axis only
  # force1..6 of the time series stay the commanded thrust of eq. (15).

solver:                            # Exudyn implicit generalized-alpha, fixed step
  step: 0.001                      # s (the paper does not state its solver step)
  spectral_radius: 0.8             # rho_inf: 1 = no numerical damping
  # Newton stops when its residual falls below this fraction of the step's initial
  # residual (Exudyn starts every step with zero Lagrange multipliers, so that residual is
  # the ~400 N of unbalanced joint forces). Against a converged solve (1e-11) every metric
  # stays within 0.06 of its baseline tolerance (tests/test_solver_accuracy.py allows
  # 0.25). 1e-7 with contractivity 0.02 would be as accurate (0.04) and 12 % faster
  # (3.8 instead of 4.4 Newton iterations per step), but `make tune` would then no longer
  # reproduce alpha, beta below: the tuning's 2 T_s check of (alpha, beta) = (0, 3) is
  # marginal (docs/tuning.md) and flips with the Newton path.
  newton_relative_tolerance: 1.0e-8
  newton_absolute_tolerance: 1.0e-10
  modified_newton: true            # reuse the Jacobian while Newton contracts ...
  # ... by at least this factor per iteration, else update it. Exudyn's default 0.5 takes
  # 7.1 iterations per step on the circle; 0.05 takes 4.4 with 10x more Jacobian updates
  # and is 20 % faster (benchmarks/); results move by < 3e-10 m.
  modified_newton_contractivity: 0.05
  # restart_each_step (default false): restart the integrator at every step with
  # accelerations consistent with the force just set. One generalized-alpha run instead
  # carries its algorithmic acceleration across the force's steps and so blends each new
  # force with the last (about a third of a step of lag). The nominal ATE and MTE barely
  # notice (< 2 % from T_s to T_s/4), four of DASCS's Table 2 maxima do (12-16 %), and the
  # margins of stiff loops do most: restarted, they are converged at h = T_s and the
  # exact zero-order hold's within 5 % (docs/frequency.md). Off for the nominal runs (the
  # baselines), on for the margin runs (margins.solver). It costs 2.6x the solver's time
  # (benchmarks/restart_cost.py; 3.3x when restarted step by step, before Dec 25).

controllers:
  # Gains shared by every controller, so the comparison is fair: DASCS adds only alpha
  # and beta. The paper gives none of these numbers; they were chosen by the procedure
  # in docs/tuning.md (python -m dascs_repro tune).
  common:
    reference_model:               # eq. (18): omega, zeta of every leg (paper: 10, 1)
      omega: 10.0                  # rad/s
      zeta: 1.0
    # Q of the Lyapunov equation (24). diag(omega^2, 1) gives P2/P3 = omega, so that
    # Omega = P2 (r + r'/omega) weights position and velocity errors alike at the
    # reference model's bandwidth. Here P2 = 0.5, P3 = 0.05.
    lyapunov_Q: [[100.0, 0.0], [0.0, 1.0]]
    # f(0) N, k0(0) N/m, k1(0) N s/m, a(0) N/m, b(0) N s/m, c(0) N s^2/m. k0(0), k1(0):
    # a critically damped 10 Hz leg servo (1/100 of the 1 kHz sampling) for the nominal
    # moving mass of one leg, m = piston + platform/6 = 2.82 kg: k0 = m (2 pi 10)^2,
    # k1 = 2 m (2 pi 10). Not searched (docs/tuning.md). The other
    # gains start at zero and are left to adaptation.
    initial_gains:
      f: 0.0
      k0: 11133.0
      k1: 354.0
      a: 0.0
      b: 0.0
      c: 0.0
    # The rates and the leakage below are stage 1 of `dascs-repro tune` (the robust
    # objective of `tuning`, on SMRAC: J = 0.140 mm; docs/tuning.md;
    # the record of that run: docs/tuning_record.json).
    # eta_1, gamma_1, lambda_1, mu_1, rho_1, sigma_1 of eq. (25), > 0:
    integral_rates:
      f: 1.0e+6
      k0: 9.0e+12
      k1: 3.0e+7
      a: 1.0e+6
      b: 2.43e+7
      c: 300000.0
    proportional_rates:            # eta_2, gamma_2, lambda_2, mu_2, rho_2, sigma_2 of eq. (25)
      f: 10000.0
      k0: 9.0e+9
      k1: 300000.0
      a: 10000.0
      b: 27000.0
      c: 1000.0
    # Not in the paper: sigma-modification (Ioannou & Sun, Robust Adaptive Control, 8.4.1),
    # g' = (eq. 25)' - sigma (g - g(0)), 1/s; 0 is the paper's law. k0 and k1 get 0.1 /s
    # since the retune over minutes (issue 23): without it they drift under noise until
    # the sampled loop loses stability.
    leakage:
      f: 0.0
      k0: 0.1
      k1: 0.1
      a: 3.0
      b: 0.3
      c: 0.0
    # Multiplies every rate above, integral and proportional (1: as given). Studies vary it
    # to scale the adaptation of both controllers alike.
    adaptation_rate_scale: 1.0
  SMRAC:
    type: smrac                    # Seraji's decentralized MRAC, ref. [30]
  DASCS:
    type: dascs
    # Stage 2 of `dascs-repro tune`: the least J (0.080 mm) of the alpha x beta grid whose
    # eight neighbours are all stable (docs/tuning.md). The paper
    # requires alpha > 0, beta > 0 (type dascs; dascs_ablation admits 0).
    alpha: 5.0                     # eqs. (13)-(14), 1/s
    beta: 1.0                      # eq. (8), m/s (eps is dimensionless)
    # eq. (13) as printed uses eps_n - eps_(n-1) for every leg, which breaks eq. (14);
    # "consistent" uses eps_i - eps_(i-1) as eqs. (8) and (14) require. "literal" is
    # kept selectable.
    coupling_reading: consistent
  # Not in the paper: a decentralized PID on q_e with fixed gains, the baseline that shows
  # what adaptation itself adds. Gains: stage 3 of `dascs-repro tune`, the same robust
  # objective as the adaptive controllers' (J = 1.53 mm; docs/tuning.md).
  # The PID `paper` shows and PID_FF: the fair comparison's picks (comparison.baseline_pick
  # below; docs/comparison.md): the PID is its hand point #35 (the hand-tuned PID at half
  # its bandwidth), PID_FF the end of its refinement at 2 ms and 6 dB (from sample #17 by
  # seven moves), each to the digit so that its config point is that candidate's run. The tuning's PID before (kp = ki = 111330, kd = 354) had the
  # same delay margin as the adaptive points but ATE 1.17 mm.
  PID:
    type: pid
    kp: 278325.0                   # N/m
    ki: 13916.25                   # N/(m s)
    kd: 1770.0                     # N s/m
  # Not in the paper: a controller of one's own, from a file outside the package (the
  # contract and this example: docs/controllers.md). A boundary-layer sliding-mode law,
  # F = m (q_d'' + lambda e') + f0 + k s + K sat(s / phi), s = e' + lambda e. No scenario
  # below runs it, so the default outputs do not change; examples/sliding_mode.yaml adds
  # a scenario and a study that do (`snakemake --configfile examples/sliding_mode.yaml`).
  PID_FF:                          # not in the paper: the PID plus the nominal inverse dynamics (docs/controllers.md)
    type: pid_feedforward
    kp: 580560.0128681031          # N/m
    ki: 5156201.100559963          # N/(m s)
    kd: 2481.8984236851848         # N s/m
    # Optional, absent here: model_error, the errors of PID_FF's nominal model (issue 37
    # item 3), scale factors {platform_mass, platform_inertia, leg_mass} (each > 0, 1 when
    # absent) on the plant's values, e.g. 1.2 for a model 20 % heavy. Absent: the exact
    # model, the simulated plant's own dynamics, which no engineer has: PID_FF as
    # configured is the model-based baseline's upper bound (docs/comparison.md).
  SlidingMode:
    type: "python:examples.sliding_mode:SlidingMode"
    lambda: 200.0                  # 1/s, slope of the sliding surface
    mass: 2.82                     # kg, m: piston + platform/6, as k0(0), k1(0) above
    weight_force: 30.0             # N, f0 (about the weight one leg carries)
    k: 1000.0                      # N s/m, on s
    switching_gain: 200.0          # N, K
    boundary_layer: 0.1            # m/s, phi

scenarios:
  paper:                           # Section 4.2: circle, 40 kg payload at t = 3 s
    trajectory:
      type: circle                 # eq. (42)-(43)
      radius: 0.1                  # m
      frequency: 1.0               # Hz (x = 0.1 cos(2 pi t))
      center: [0.0, 0.0, 0.5]      # m
    payload: &paper_payload         # (margins.conditions uses it too)
      mass: 40.0                   # kg
      time: 3.0                    # s
      # Not in the paper: the payload's own inertia about its centre of mass, placed
      # at the platform's centre of mass (a solid cylinder r = 0.1 m, h = 0.1 m).
      inertia: [0.1333, 0.1333, 0.2]
    duration: 10.0                 # s (the paper's figures are not legible; its text
                                   # needs >= 8 s: "takes 5 s" after t = 3 s)
    sample_period: 0.001           # controller sample period, s (multiple of solver.step)
    # "desired": every body starts on the desired pose and velocity of t = 0, so
    # X(0) = X_m(0) = 0 as eq. (20) assumes; "rest": at the desired pose, at rest.
    initial_condition: desired
    # Not in the paper (ideal sensors): white Gaussian noise on the controller's q and q',
    # e.g. {position_std: 1.0e-6, velocity_std: 1.0e-3, seed: 1}; null: none.
    sensor_noise: null
    # PID is context, not part of the paper (its tables and figures label it so).
    controllers: [SMRAC, DASCS, PID]
    # This scenario reproduces the paper's experiment (eq. 42 and the 40 kg payload at
    # t = 3 s; checked when the config is read), so its Table 2 is set against the
    # paper's. Optional, default false: Table 2 then compares the controllers with each
    # other (ratios to the first of `controllers`).
    compare_with_paper: true
  # The paper's experiment at the point of the calibration (docs/calibration.md;
  # record docs/calibration_record.json): the choices the paper
  # leaves open set to the values that bring our Table 2 closest to its Table 2, the same
  # for both controllers but alpha and beta, among points that survive 1.5 x the run
  # without growing. Copied from `dascs-repro calibrate`'s output, exactly: this point
  # lies where a 25 % change of most values makes a run fail. Not robust (it fails a
  # start at rest): a fit, not a recommended tuning.
  paper_calibrated:
    trajectory:
      type: circle
      radius: 0.1
      frequency: 1.0
      center: [0.0, 0.0, 0.5]
    payload:
      mass: 40.0
      time: 3.0
      inertia: [0.1333, 0.1333, 0.2]
    duration: 10.0
    sample_period: 0.001
    initial_condition: desired
    sensor_noise:                  # calibrated: 0.17 um, and 1e3 x that in m/s
      position_std: 1.6625769344855342e-07
      velocity_std: 0.0001662576934485534
      seed: 1
    controllers: [SMRAC, DASCS]
    compare_with_paper: true
    overrides:
      controllers.DASCS.type: dascs
      controllers.DASCS.alpha: 2.1476635757557965   # 1/s
      controllers.DASCS.beta: 29.27340864188469    # m/s
      controllers.common.adaptation_rate_scale: 0.18527044197607728
      controllers.common.initial_gains.k0: 1701.9238166180717   # N/m
      controllers.common.initial_gains.k1: 14.336886570431652   # N s/m
      # one sigma for every gain, 1/s
      controllers.common.leakage.f: 0.0002517004598686325
      controllers.common.leakage.k0: 0.0002517004598686325
      controllers.common.leakage.k1: 0.0002517004598686325
      controllers.common.leakage.a: 0.0002517004598686325
      controllers.common.leakage.b: 0.0002517004598686325
      controllers.common.leakage.c: 0.0002517004598686325
      # the integral rates the search's rate scale multiplied (the config's before the
      # retune of issue 23), 1/s
      controllers.common.integral_rates.f: 1000000.0
      controllers.common.integral_rates.k0: 9000000000000.0
      controllers.common.integral_rates.k1: 30000000.0
      controllers.common.integral_rates.a: 1000000.0
      controllers.common.integral_rates.b: 8100000.0
      controllers.common.integral_rates.c: 100000.0
      # the integral rates times 87.7 us
      controllers.common.proportional_rates.f: 87.69211830512543
      controllers.common.proportional_rates.k0: 789229064.7461289
      controllers.common.proportional_rates.k1: 2630.763549153763
      controllers.common.proportional_rates.a: 87.69211830512543
      controllers.common.proportional_rates.b: 710.306158271516
      controllers.common.proportional_rates.c: 8.769211830512543
      plant.actuator_time_constant: 0.0011704410292599156   # s

  # The paper's experiment on leg drives of the size that fits Table 1 (docs/model.md
  # "Leg drives"; typical catalog values, recalled, not looked up): a Maxon RE 40
  # brushed DC motor (150 W; rotor inertia about 142 g cm^2 = 1.42e-5 kg m^2; max.
  # continuous torque about 0.18 N m) on a 16 mm rolled ball screw of 10 mm lead
  # (HIWIN R16-10 / THK BNK1610 class; efficiency about 0.9, preload drag torque about
  # 0.03 N m). Same gains as `paper`: no retuning for the drives.
  paper_drives:
    trajectory:
      type: circle
      radius: 0.1
      frequency: 1.0
      center: [0.0, 0.0, 0.5]
    payload:
      mass: 40.0
      time: 3.0
      inertia: [0.1333, 0.1333, 0.2]
    duration: 10.0
    sample_period: 0.001
    initial_condition: desired
    sensor_noise: null
    controllers: [SMRAC, DASCS, PID]
    compare_with_paper: true
    overrides:
      plant.friction:
        # the nut's preload drag 2 pi 0.03 N m / 0.01 m = 18.8 N, the motor's brushes
        # (no-load current ~0.07 A x 30 mN m/A: 1.3 N) and the screw's 10 % loss at the
        # static leg load (41 N before the payload, 117 N with it: 4-12 N; 8 N taken)
        coulomb: 28.0              # N
        # not a catalog value: an estimate, 7 N at the circle's 0.34 m/s peak leg rate
        # (lubricant and seal drag)
        viscous: 20.0              # N s/m
        # the Coulomb part reaches 76 % at 10 mm/s and 96 % at 20 mm/s (3 % and 6 % of
        # the circle's 0.34 m/s peak leg rate). Steeper is not better here: at 1 mm/s the
        # slope coulomb/velocity_scale (50 000 N s/m at 50 N) breaks the modified Newton of
        # `solver` on ideal legs when a leg reverses (DASCS at t = 0.039 s with 50 N; full
        # Newton converges), a numerical failure, not the controller's (docs/model.md)
        velocity_scale: 0.01       # m/s
      plant.actuator:
        # rotor 1.42e-5 + the steel screw shaft (d = 16 mm, 0.40 m: pi rho L d^4 / 32 =
        # 2.02e-5): 3.44e-5 kg m^2, reflected as 3.44e-5 (2 pi / 0.01)^2 = 13.6 kg per leg
        rotor_inertia: 3.44e-5     # kg m^2
        screw_lead: 0.01           # m

  # The paper's experiment at the point of the drive calibration (docs/calibration.md;
  # record docs/calibration_drives_record.json; `dascs-repro calibrate --drives`): the
  # calibration's choices and the drive's Coulomb and viscous friction and reflected rotor
  # mass, at the values that bring our Table 2 closest to the paper's among points that
  # survive 1.5 x the run without growing. Copied exactly from the command's output. A
  # fit, not a recommended tuning: beta and the viscous friction sit on their search
  # bounds, and its DASCS fails the noise member of the robustness set at 2 T_s.
  paper_drives_calibrated:
    trajectory:
      type: circle
      radius: 0.1
      frequency: 1.0
      center: [0.0, 0.0, 0.5]
    payload:
      mass: 40.0
      time: 3.0
      inertia: [0.1333, 0.1333, 0.2]
    duration: 10.0
    sample_period: 0.002
    initial_condition: rest
    sensor_noise:                  # calibrated: 0.32 um, and 1e3 x that in m/s
      position_std: 3.1548131055232557e-07
      velocity_std: 0.00031548131055232555
      seed: 1
    controllers: [SMRAC, DASCS]
    compare_with_paper: true
    overrides:
      controllers.DASCS.type: dascs
      plant.friction:                # zero here, set by the dotted keys below (the tanh scale of paper_drives)
        coulomb: 0.0
        viscous: 0.0
        velocity_scale: 0.01
      plant.actuator:                # the rotor inertia is set below (the lead of paper_drives)
        rotor_inertia: 0.0
        screw_lead: 0.01
      controllers.DASCS.alpha: 1.7821915116098102   # 1/s
      controllers.DASCS.beta: 100.00000000000004   # m/s (the search's upper bound)
      controllers.common.adaptation_rate_scale: 0.054586372705328866
      controllers.common.initial_gains.k0: 2082.0406243052225   # N/m
      controllers.common.initial_gains.k1: 14.579332361797706   # N s/m
      # the config's integral rates, which the search's rate scale multiplies, 1/s
      controllers.common.integral_rates.a: 1000000.0
      controllers.common.integral_rates.b: 24300000.0
      controllers.common.integral_rates.c: 300000.0
      controllers.common.integral_rates.f: 1000000.0
      controllers.common.integral_rates.k0: 9000000000000.0
      controllers.common.integral_rates.k1: 30000000.0
      # one sigma for every gain, 1/s
      controllers.common.leakage.a: 0.013519454169894678
      controllers.common.leakage.b: 0.013519454169894678
      controllers.common.leakage.c: 0.013519454169894678
      controllers.common.leakage.f: 0.013519454169894678
      controllers.common.leakage.k0: 0.013519454169894678
      controllers.common.leakage.k1: 0.013519454169894678
      # the integral rates times 11.3 us
      controllers.common.proportional_rates.a: 11.275411479001635
      controllers.common.proportional_rates.b: 273.99249893973973
      controllers.common.proportional_rates.c: 3.3826234437004907
      controllers.common.proportional_rates.f: 11.275411479001635
      controllers.common.proportional_rates.k0: 101478703.31101471
      controllers.common.proportional_rates.k1: 338.26234437004905
      plant.actuator.rotor_inertia: 0.00012074041369280697   # kg m^2: 47.7 kg reflected per leg on the 10 mm lead
      plant.actuator_time_constant: 0.0003939484254431771   # s
      plant.friction.coulomb: 27.810127790983096   # N
      plant.friction.viscous: 1.0   # N s/m (the search's lower bound)

metrics:
  # Settling after the payload: each row's |error| must return inside a band and stay
  # there for settling_hold seconds. "pre_payload": the band is settling_band times the
  # row's own max |error| over the settling_hold seconds before the payload, i.e. "back
  # to its steady state" (the paper's words), judged by the same rule for controllers
  # whose errors differ by orders of magnitude. "absolute": settling_band in mm (1e-3
  # for eps).
  settling_reference: pre_payload
  settling_band: 1.2               # 20 % above the pre-payload envelope
  settling_hold: 1.0               # s
  # A second settling rule, judged beside the first (columns settled_abs,
  # settling_time_abs): an absolute band, the same for every controller and run. Why
  # 0.023 mm: Section 4.1 builds each leg from a DC motor and a ball-screw drive, and
  # ±23 um over a travel of 200-315 mm is the mean-travel tolerance of the loosest
  # positioning class of ball screw (ISO 3408-3 / JIS B 1192 class 5, "C5"); the legs'
  # stroke is 0.30 m (plant.leg). A leg error inside it is below what such a drive
  # positions. X, Y, Z use the same band, an eps row the band two such legs allow by
  # eq. (7) (dascs_repro.analysis.metrics.compute_metrics).
  absolute_settling_band: 0.023    # mm
  # A maximum within this time of the start or of the payload is a "start" or
  # "payload" transient (column t_max_phase). The reference model of eq. (18) with
  # omega = 10 rad/s, zeta = 1 (Section 4.2) decays as (1 + omega t) exp(-omega t):
  # to 4 % of its initial value after 0.5 s.
  transient_window: 0.5            # s
  # Convergence toward zero at the end of the run (tail_envelope, tail_ratio): the
  # envelope of each row (its max |error| per window) over the last trend_span
  # seconds. A window is one period of the paper's circle (eq. 42, 1 Hz), so each
  # sees the whole periodic pattern; 4 windows give a trend, and in the 10 s paper
  # scenario they begin 3 s after the payload.
  envelope_window: 1.0             # s
  trend_span: 4.0                  # s, a whole multiple >= 2 of envelope_window
  # The control effort's high-frequency part (results/effort/, and the tuning's growth
  # check): the forces above 50 Hz, five times the legs' 10 Hz servo design
  # (controllers.common.initial_gains), so that the commanded motion (the 1 Hz circle and
  # its harmonics) and the payload response lie below it, and the 100-170 Hz oscillation
  # that grows before every divergence of these loops at 1-2 ms sampling lies above it.
  effort_cutoff_hz: 50.0           # Hz

# The robust objective of `dascs-repro tune` (docs/tuning.md): J is the
# worst, over these variants of `scenario`, of the mean over the legs of RMS(q_e) in mm; a
# run that fails, or grows by the growth check, makes J infinite.
tuning:
  scenario: paper
  # name: {scenario key (dotted path): value}, in the order they run (an evaluation stops
  # at the first member that fails): the short ones first. The two long members are what
  # a servo meets over minutes: noise at twice the sample period for 90 s, and a drive lag
  # for 60 s. With the previous gains (no leakage on k0, k1) both adaptive controllers
  # failed them (noise: SMRAC at 57.6 s, DASCS at 47.2 s; lag: 41.6 s, 24.2 s) while every
  # 30 s member passed; they replace the 30 s members (twice the sample period alone, 1 um
  # of noise), which are milder in every respect.
  robustness:
    nominal: {}
    rest_start: {initial_condition: rest}          # the worked example starts so
    rest_start_double_sample_period: {initial_condition: rest, sample_period: 0.002}
    noise_double_sample_period:    # 3 um on the leg lengths, 3 mm/s on their rates, 2 T_s
      sample_period: 0.002
      sensor_noise: {position_std: 3.0e-6, velocity_std: 3.0e-3, seed: 1}
      duration: 90.0
    actuator_lag:                  # a first-order drive lag of 1.5 ms (plant.actuator_time_constant)
      plant.actuator_time_constant: 0.0015
      duration: 60.0
  # A margin on the gains a controller is built on (stage 1: the common rates, on SMRAC;
  # stage 3: the PID's gains): a candidate counts only if it also survives the whole set
  # with every rate of eq. (25) (PID: every gain) times this factor. Without it the search
  # ends where the start at rest just survives (the previous tuning ended at the edge of
  # 2 T_s), and any added loop gain, such as a heavier plant, crosses that edge. DASCS's
  # alpha, beta are protected by the neighbour rule of stage 2 instead; the tuning record
  # reports the margin each chosen controller has (measured_margin).
  rate_margin: 3.0
  growth_check:                    # "bounded" made testable, over the last two windows
    window: 5.0                    # s
    max_growth: 0.10               # max |q_e| of the last window <= 1.1 x the one before
    # Under sensor noise a window's max |q_e| is an extreme of the noise: 25 % (a stable
    # loop's 5 s maxima under 3 um noise vary by up to 16 %, issue 23's runs).
    max_growth_under_noise: 0.25
    # The high-frequency effort (metrics.effort_cutoff_hz): its largest leg RMS may grow by
    # 25 % per window (a stable loop under noise: within 3 %; the loops that diverged: +19
    # to +53 % per window in their last 30 s), unless it stays below 1 N (no
    # high-frequency effort at all; the forces are 100-500 N).
    max_effort_growth: 0.25
    effort_floor: 1.0              # N
    # k0 and k1 multiply the errors: under noise their regressors Omega r, Omega r' have a
    # positive mean, so without leakage they drift (k1 x2.2 in 30 s) until the sampled loop
    # loses stability. Their mean over the legs and a window may move by at most 2 % of its
    # value from one window to the next (runs of at least four windows; settled leaky gains
    # move by < 1 %).
    drift_gains: [k0, k1]
    max_gain_drift: 0.02

# Stability margins, the same for every controller (`dascs-repro margins`; issues 24, 36):
# the largest transport delay of the commanded force (delay margin, plant.actuator_delay),
# the largest first-order actuator lag (lag margin, plant.actuator_time_constant) and the
# largest factor on the commanded force (gain margin, plant.actuator_gain) a controller's
# loop survives, judged over the whole of a run of `duration` s by `judge` (a lag survived
# for 15 s can fail at 24 s). Each is bracketed from `start` by factors of 2, then bisected
# on a log scale to `tolerance`, under every one of `conditions`: the margin reported is
# the least of them.
margins:
  scenario: paper
  duration: 60.0      # s, the long-horizon lag member's length
  tolerance: 0.05     # the failing value within 5 % of the surviving one
  # The margin runs' solver, over `solver`: restarted at every step, so that the held
  # force acts as a zero-order hold. One generalized-alpha run blends each new force with
  # the last, and its gain margins were converged at none of 1-16 steps a sample
  # (PID 37: 1.56 at T_s, 2.01 at T_s/16, 1.87 held exactly); restarted, every margin of
  # five fixed-gain rows is converged at T_s (docs/frequency.md). 2.6x a run's solver.
  solver: {restart_each_step: true}
  # Where the fixed-gain loops' bisections start: around their frequency-domain margins
  # (the sampled loop on the plant linearised at 4 poses, stepped as the restarted solver
  # steps it; within 2-5 % of these runs, docs/solver_step_frequency_restart.md), so that
  # a right prediction is bracketed in two runs instead of about seven. It moves only the
  # values tried, not the rule; the adaptive loops start at <margin>.start below.
  start_from_frequency_domain: {poses: 4}
  delay: {start: 0.0005}  # s (plant.actuator_delay; an independent sampled-loop model
                          # puts the delay margin at 0.4-0.65 x the lag margin, issue 36)
  lag: {start: 0.001}     # s (plant.actuator_time_constant)
  gain: {start: 1.0}      # the nominal drive
  # Variants of `scenario` (dotted keys, as tuning.robustness). The payload acts in
  # opposite directions on the two kinds of loop (issue 36): it stabilises the kd-limited
  # fixed-gain loops (the lightest leg-space modal mass rises from 3.3 to 4.1 kg) and is
  # what makes the adaptive ones fail, so a margin of one condition is that condition's.
  # The payload from t = 0 is the paper's (scenarios.paper.payload, by its YAML anchor),
  # whatever the scenario's own payload. A margin run computes no Table 2 metrics, so it
  # needs no pre-payload settling window (its variant is validated with
  # metrics.settling_reference absolute).
  conditions:
    no_payload: {payload: null}               # the lightest plant, the whole run
    payload_from_start:                       # the heaviest plant, the whole run
      payload: {<<: *paper_payload, time: 0.0}
    landing: {}                               # the scenario as configured (40 kg at 3 s)
  # The whole-run verdict (dascs_repro.analysis.run_verdict), the same for every family:
  # bounds in every window, growth between windows, drift of every integrating state.
  judge:
    window: 0.5             # s, the issue's acceptance window; half a period of the circle
    # The margin runs start on the desired motion (initial_condition: desired), so the
    # error's start is small (at most 0.9 mm in the first window, adaptive gains
    # settling) and judged like any window; the first 0.1 s are left out for the forces'
    # high-pass (order 4 at 50 Hz, zero phase: its edge response at the record's start
    # lasts about 4 periods of the cut-off, 0.08 s).
    start_transient: 0.1    # s
    # The issue's acceptance bound: about twice the largest MTE of a committed front row
    # (2.67 mm, the soft PID_FF 14), ten times DASCS's as configured (0.54 mm), far below
    # the 12-84 mm of the loops the old rule credited. A steady limit cycle of 5 mm or
    # more fails here.
    max_error_mm: 5.0
    # The largest leg's RMS of the forces above metrics.effort_cutoff_hz (the sampled
    # loop's 100-250 Hz oscillation): the loops that hold have at most 4.1 N in their first
    # window and 5.1 N at the landing, 1e-5 N otherwise (DASCS, SMRAC, PID, PID_FF on
    # `paper`, measured); a stable loop under 3 um of noise has 46-79 N (issue 23); the
    # forces themselves are 100-500 N. 500 N catches a stiff loop's oscillation while its
    # error is still under the error bound (PID 4 at an 8 ms lag: 805 N from 1.1 s, 5 mm
    # passed only at 1.6 s, 84 mm by 2.5 s).
    max_effort_n: 500.0     # N
    # Losing stability before a bound is reached: four rises in a row (2 s) of more than
    # 10 % each (x1.46), up to at least a tenth of the bound. The landing's jump is one
    # rise, a loop converging after it falls, the circle's half periods alternate.
    growth: {windows: 4, max_growth: 0.10, floor: 0.1}
    # Every row of the controller's gain record (the adaptive gains of eq. 25, the PID's
    # int q_e; fixed gains never move), per leg, over 5 s windows (the growth check's):
    # three moves in a row the same way, each more than 2 % of the state's largest mean
    # and at least 0.9 x the one before (an exponential approach with a time constant
    # below 47 s moves less and less, e^(-5/47) = 0.9; a ramp or a runaway does not).
    drift: {window: 5.0, windows: 3, max_drift: 0.02, keep: 0.9}
    # A run whose beginning already fails a bound or a growth fails at its end too (the
    # same windows), so it stops there: checked every 2 s of the run, in the windows that
    # end 1 s or more before the check (the forces' zero-phase high-pass sees the record's
    # end; its edge transient lasts about 0.08 s). Measured on the PID's margins: runs
    # failing on 866 N of oscillating force at 1.1 s went on to 60 s; a failing run is
    # about half of a bisection's runs. The drift is not checked early: its scale is the
    # whole run's.
    stop_early: {every: 2.0, guard: 1.0}

# The fair comparison (`make compare`, `dascs-repro compare`; docs/comparison.md; issue 24):
# every family (a controller of the config) at its best for the same robustness. Its
# candidates are the config's own point and `samples` seeded Latin-hypercube points of
# the log ranges below; each is run on tuning.scenario (ATE, MTE), judged on the whole
# tuning.robustness set, and, if it passes, given both margins of `margins`. The ranges
# hold the config's point and reach well past where the loops fail (the studies: rates
# <= 3x, beta <= 3 m/s; a hand-tuned PID at kp ~ 1e6 N/m, kd ~ 3.5e3 N s/m).
comparison:
  seed: 1
  samples: 11
  # The PIDs' three gains span three to five decades each, and most of that box is
  # unstable (of 11 samples, 3 PIDs and 1 PID_FF passed the set): more samples there.
  samples_by_family: {PID: 31, PID_FF: 31}
  matched_delay_margins: [0.0005, 0.001, 0.0015, 0.002]   # s
  # ... each with a gain margin of at least 1 (none asked: every robust candidate survives
  # its nominal drive), 2 (the textbook 6 dB) and 4 (12 dB): the first run found the
  # stiff fixed-gain loops with the least errors at gain margins of 1.5-1.7, the
  # adaptive config points at 5.
  matched_gain_margins: [1.0, 2.0, 4.0]
  # How the config's PID (the one `paper` shows) and PID_FF are chosen from the committed
  # run: the least ATE among robust candidates with at least the delay margin of the
  # weaker of the paper's controllers as configured and the textbook 6 dB gain margin
  # (the adaptive points have about 5, which only soft fixed-gain loops reach: the config's
  # old PID, ATE 1.17 mm). tests/search/test_committed_comparison.py checks it.
  baseline_pick: {families: [PID, PID_FF], references: [SMRAC, DASCS], gain_margin: 2.0}
  # Members of tuning.robustness a candidate need not pass: the 60 s run at a 1.5 ms lag
  # is the delay margin's own question (a margin >= 1.5 ms is that member passed), so
  # that the fronts reach below 1.5 ms and the margins stay an axis, not a filter.
  skip_members: [actuator_lag]
  # The verdicts at matched delay margins (results/comparison/matched.md): the first
  # families' best against the other's, in mean and maximum error, before and after the
  # payload.
  verdicts:
    "DASCS against SMRAC": {first: [DASCS], other: [SMRAC]}
    "adaptation against the fixed-gain baselines": {first: [SMRAC, DASCS], other: [PID, PID_FF]}
  # Each states all of its family's gains, so that a change of the config's own point
  # leaves the gains they run with as they are (not their checkpoint keys: every job
  # holds the whole `controllers` block; docs/comparison.md, "Carrying the checkpoint over").
  by_hand:                         # measured beside the samples, the same way
    - controller: PID
      note: "the PID tuned by hand in three tries when the issue was filed: kp, kd about 10x the config's"
      overrides: {controllers.PID.kp: 1113300.0, controllers.PID.ki: 111330.0, controllers.PID.kd: 3540.0}
    # Tried after the first run, to test its best PID (the one above) the way an engineer
    # would go on by hand: more integral action (the mean error of a stiff PD is the
    # payload's and gravity's static deflection), and the same gains with the feedforward.
    - controller: PID
      note: "the hand PID with 10x its integral gain"
      overrides: {controllers.PID.kp: 1113300.0, controllers.PID.ki: 1113300.0, controllers.PID.kd: 3540.0}
    - controller: PID
      note: "the hand PID with 30x its integral gain"
      overrides: {controllers.PID.kp: 1113300.0, controllers.PID.ki: 3339900.0, controllers.PID.kd: 3540.0}
    - controller: PID_FF
      note: "the hand PID's gains with the nominal feedforward"
      overrides: {controllers.PID_FF.kp: 1113300.0, controllers.PID_FF.ki: 111330.0, controllers.PID_FF.kd: 3540.0}
    # The first run's fixed-gain fronts stop near 1.5 ms of delay margin where the adaptive
    # controllers' config points have 2 ms: the same loops at half their bandwidth (kp/4,
    # ki/8, kd/2: the same damping, half the natural frequency) trade error for margin.
    - controller: PID
      note: "the hand PID at half its bandwidth (kp/4, ki/8, kd/2)"
      overrides: {controllers.PID.kp: 278325.0, controllers.PID.ki: 13916.25, controllers.PID.kd: 1770.0}
    - controller: PID_FF
      note: "the hand PID's gains at half their bandwidth (kp/4, ki/8, kd/2), with the feedforward"
      overrides: {controllers.PID_FF.kp: 278325.0, controllers.PID_FF.ki: 13916.25, controllers.PID_FF.kd: 1770.0}
    # After the second run, where the hand PID with x30 integral gain was the PID front's
    # best: does more integral action still buy more (the done-when's check of hand tuning)?
    - controller: PID
      note: "the hand PID with 100x its integral gain"
      overrides: {controllers.PID.kp: 1113300.0, controllers.PID.ki: 11133000.0, controllers.PID.kd: 3540.0}
    - controller: PID_FF
      note: "the hand PID's gains with 30x its integral gain, with the feedforward"
      overrides: {controllers.PID_FF.kp: 1113300.0, controllers.PID_FF.ki: 3339900.0, controllers.PID_FF.kd: 3540.0}
  # Phase 4, the check of hand tuning: the samples leave a family's best at a margin
  # unconverged (hand steps from the best PID of the first runs lowered its ATE by 6, 15,
  # 41 %). Each family below is refined at each level [delay margin (s), gain margin]
  # from its best robust candidate there by a pattern search on the logarithms of its
  # parameters (dascs_repro.search.refinement): each parameter and all together times
  # and divided by the step factor; a move is taken if it lowers the ATE by more than
  # min_gain and passes the robustness set and both margins of the level; when none
  # does the factor goes to its square root, and the search ends below last_step (so
  # the last factor tried is sqrt(2)) or after max_moves moves. The levels run in this
  # order: the hand PIDs' corner (delay margin 1.2-1.3 ms, gain margin 1.7) and the
  # textbook 6 dB at the adaptive config points' delay margin (about 2 ms; the baseline
  # pick's level). 12 dB ([0.002, 4.0]) is not refined in the committed run (its eight
  # searches did not fit the session's compute; docs/comparison.md). The adaptive
  # families are refined alike: refining only the baselines would compare unequal effort.
  refine:
    families: [PID, PID_FF, SMRAC, DASCS]
    levels: [[0.001, 1.0], [0.002, 2.0]]
    first_step: 2.0
    last_step: 1.4
    min_gain: 0.02       # a move must lower the ATE by 2 %
    max_moves: 20
    check_batch: 2       # moves checked at once (one per worker)
  families:
    SMRAC:
      rate_scale: {keys: [controllers.common.adaptation_rate_scale], range: [0.1, 10.0]}
      k0_initial: {keys: [controllers.common.initial_gains.k0], range: [3000.0, 100000.0]}    # N/m
      k1_initial: {keys: [controllers.common.initial_gains.k1], range: [100.0, 3000.0]}       # N s/m
      leakage_k0_k1: {keys: [controllers.common.leakage.k0, controllers.common.leakage.k1], range: [0.01, 1.0]}  # 1/s
    DASCS:
      alpha: {keys: [controllers.DASCS.alpha], range: [0.5, 50.0]}                            # 1/s
      beta: {keys: [controllers.DASCS.beta], range: [0.1, 10.0]}                              # m/s
      rate_scale: {keys: [controllers.common.adaptation_rate_scale], range: [0.1, 10.0]}
    PID:
      kp: {keys: [controllers.PID.kp], range: [10000.0, 1.0e+7]}                              # N/m
      ki: {keys: [controllers.PID.ki], range: [1000.0, 1.0e+8]}                               # N/(m s)
      kd: {keys: [controllers.PID.kd], range: [30.0, 30000.0]}                                # N s/m
    PID_FF:
      kp: {keys: [controllers.PID_FF.kp], range: [10000.0, 1.0e+7]}
      ki: {keys: [controllers.PID_FF.ki], range: [1000.0, 1.0e+8]}
      kd: {keys: [controllers.PID_FF.kd], range: [30.0, 30000.0]}

# The Monte Carlo over plant uncertainty of the verdicts (issue 37 item 5; not run by
# `all`): each family's pick at each matched level is run on `draws` variants of
# `base_scenario`, every quantity below drawn uniformly from its [low, high]
# (dascs_repro.config.plant_draws; the same seed, the same draws). Not drawn: the
# payload's centre-of-mass offset (the plant adds a payload at the platform's centre of
# mass only).
monte_carlo:
  base_scenario: paper
  draws: 100                       # per level: the issue's "at least 100"
  seed: 1
  payload_mass: [0.0, 60.0]        # kg: none up to 1.5 x the paper's 40 kg
  payload_time: [1.0, 5.0]         # s: after the start-up transient, before the run's last half
  payload_inertia_scale: [0.5, 1.5]   # x the base scenario's payload inertia (its shape unknown)
  friction:                        # from ideal legs to 1.5 x paper_drives' estimate (28 N, 20 N s/m)
    coulomb: [0.0, 42.0]           # N
    viscous: [0.0, 30.0]           # N s/m
    velocity_scale: 0.01           # m/s, paper_drives' (steeper breaks the modified Newton)
  actuator:                        # reflected mass 0 to 27 kg per leg: 2 x paper_drives' 13.6 kg
    rotor_inertia: [0.0, 6.88e-5]  # kg m^2
    screw_lead: 0.01               # m, paper_drives'
  sensor_noise:                    # none up to the 3 um of tuning's noise member
    position_std: [0.0, 3.0e-6]    # m
    velocity_ratio: 1000.0         # 1/s: 3 mm/s at 3 um, as that member and paper_calibrated
  # plant.actuator_delay as a fraction of the level's delay margin: anywhere inside it
  actuator_delay_fraction: [0.0, 1.0]
  # The verdicts (`dascs-repro verdicts`; docs/verdicts.md): each family's pick at each
  # matched level also runs on these variants of config scenarios, as configured (no
  # delay added): `set` takes dotted values as a study's or a margin condition's.
  # No config scenario has a second trajectory or a start at rest with the paper's
  # controllers' gains (paper_drives_calibrated starts at rest, at a calibrated fit), so
  # those two are variants of `paper`.
  scenarios:
    paper: {base: paper}
    paper_drives: {base: paper_drives}
    # the circle with a slow heave of 5 cm (z = 0.5 + 0.05 sin(pi t)): a vertical load
    # swing the circle has not, one period every 2 s
    helix:
      base: paper
      set: {trajectory.type: helix, trajectory.vertical_amplitude: 0.05,
            trajectory.vertical_frequency: 0.5}
    rest: {base: paper, set: {initial_condition: rest}}   # at the desired pose, at rest
  # The pairs [first, other] the verdicts compare (families of the comparison record).
  pairs:
    - [DASCS, SMRAC]               # the paper's claim
    - [DASCS, DASCS_beta0]         # synchronization (beta) against alpha alone
    - [DASCS, PID_FF]              # against the exact-model upper bound
    - [DASCS, PID_FF_model_error]  # against a model-based baseline without an oracle
    - [DASCS, PID]
    - [SMRAC, PID]
  # The matched levels [delay margin s, gain margin] to run; null: every matched level
  # of the record (matched_delay_margins x matched_gain_margins).
  levels: null

# Studies: where the paper's claims hold (`snakemake --cores 2 studies`; not part of `all`;
# docs/studies.md). A key is a dotted path into the config (under
# plant, solver, controllers) or into the base scenario. Each point is a generated
# scenario `{study}-{index:03d}`; a failed point is recorded, not an error.
studies:
  adaptation_rate:
    description: "every adaptation rate of eq. (25), for both controllers alike"
    base: paper
    values:
      controllers.common.adaptation_rate_scale: [0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0]
  alpha_beta:
    description: "DASCS's alpha and beta, zero included (an ablation outside the paper's alpha, beta > 0)"
    base: paper
    fixed: {controllers.DASCS.type: dascs_ablation}
    grid:
      - {controllers.DASCS.alpha: [0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0]}
      - {controllers.DASCS.beta: [0.0, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0]}
  sample_period:
    description: "the controller's sample period (the solver step follows it below 1 ms)"
    base: paper
    values:
      sample_period: [0.00025, 0.0005, 0.001, 0.002, 0.004, 0.005]
      solver.step: [0.00025, 0.0005, 0.001, 0.001, 0.001, 0.001]
  sensor_noise:
    description: "white noise on the measured leg lengths (and 1 mm/s per um on their rates), three seeds"
    base: paper
    fixed: {sensor_noise: {position_std: 0.0, velocity_std: 0.0, seed: 1}}
    grid:
      - sensor_noise.position_std: [0.0, 1.0e-6, 2.0e-6, 5.0e-6, 1.0e-5]
        sensor_noise.velocity_std: [0.0, 1.0e-3, 2.0e-3, 5.0e-3, 1.0e-2]
      - {sensor_noise.seed: [1, 2, 3]}
  payload:
    description: "the payload's mass and the time it lands"
    base: paper
    grid:
      - {payload.mass: [0.0, 10.0, 20.0, 40.0, 60.0, 80.0]}
      - {payload.time: [1.0, 2.0, 3.0, 5.0]}
  initial_condition:
    description: "a start on the desired motion against a start at rest"
    base: paper
    values:
      initial_condition: [desired, rest]
  masses:
    description: "the platform's and the legs' masses (and the platform's inertia) -50 % ... +50 %, gains fixed"
    base: paper
    values:
      plant.platform.mass: [2.46, 3.69, 4.92, 6.15, 7.38]
      plant.platform.inertia: [[0.045, 0.045, 0.09], [0.0675, 0.0675, 0.135], [0.09, 0.09, 0.18],
                               [0.1125, 0.1125, 0.225], [0.135, 0.135, 0.27]]
      plant.leg.cylinder_mass: [5.145, 7.7175, 10.29, 12.8625, 15.435]
      plant.leg.piston_mass: [1.0, 1.5, 2.0, 2.5, 3.0]
  actuator_lag:
    description: "a first-order lag on the commanded leg force (the paper's actuators are ideal)"
    base: paper
    values:
      plant.actuator_time_constant: [0.0, 0.001, 0.002, 0.005, 0.01, 0.02]
  # The leg drives (docs/model.md "Leg drives"), one term at a time on the paper's
  # ideal legs; velocity_scale and screw_lead as in scenario paper_drives.
  coulomb_friction:
    description: "Coulomb friction of every leg (h_i of eqs. 9-11), N; no viscous part"
    base: paper
    fixed: {plant.friction: {coulomb: 0.0, viscous: 0.0, velocity_scale: 0.01}}
    values:
      plant.friction.coulomb: [0.0, 5.0, 10.0, 20.0, 28.0, 50.0, 100.0]
  viscous_friction:
    description: "viscous friction of every leg (h_i of eqs. 9-11), N s/m; no Coulomb part"
    base: paper
    fixed: {plant.friction: {coulomb: 0.0, viscous: 0.0, velocity_scale: 0.01}}
    values:
      plant.friction.viscous: [0.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0]
  reflected_mass:
    description: "the drive's rotor inertia on a 10 mm lead: reflected mass 0, 2, 5, 10, 13.6, 20, 30, 50 kg per leg"
    base: paper
    fixed: {plant.actuator: {rotor_inertia: 0.0, screw_lead: 0.01}}
    values:
      # m_r / (2 pi / 0.01 m)^2 = m_r / 394784 kg m^2 per kg
      plant.actuator.rotor_inertia: [0.0, 5.066e-6, 1.2665e-5, 2.533e-5, 3.44e-5, 5.066e-5,
                                     7.599e-5, 1.2665e-4]

# How the studies run: this many runs a job, so that starting Python and importing
# Exudyn, numpy and pandas (1-2 s) is paid once per batch rather than once per run.
study_batch_size: 10

# The animation of the `paper` scenario (make animation; results/animation/, the report and
# the article's still): the platform is drawn at X_d + m (X - X_d), its tracking error m
# times larger, so that an error of about 1 mm on the 0.1 m circle is seen (5 cm at 50).
# Not in the paper. Optional (default 50).
animation:
  error_magnification: 50
