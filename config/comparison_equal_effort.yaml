# The fair comparison under equal effort (issue 37 items 1, 2 and 4), for the one rerun that
# also does issue 36 item 6 (docs/comparison.md, "The equal-effort rerun"):
#
#   .venv/bin/dascs-repro compare --config config/config.yaml \
#       --comparison config/comparison_equal_effort.yaml --workers 2 \
#       --out results/comparison_equal_effort/comparison_front.csv
#
# A section of its own, not new keys in config.yaml's `comparison`: its families differ
# (DASCS's own knobs, the variants), so no defaults could keep the committed run as it is;
# until the rerun is committed, config.yaml's `comparison` stays the one that made
# docs/comparison_front.csv. The rerun then moves this section into config.yaml.
# tests/search/test_comparison_effort.py checks it against the schema and the issue.
comparison:
  seed: 1
  # The levels of the multistart's refinement (effort.levels), the true transport delay
  # of issue 36 (margins.delay).
  matched_delay_margins: [0.001, 0.00125, 0.0015, 0.00175, 0.002]   # s
  # 1: none asked; 2: the textbook 6 dB; 4 (12 dB) is not refined, so a verdict there
  # compares samples.
  matched_gain_margins: [1.0, 2.0, 4.0]
  baseline_pick: {families: [PID, PID_FF], references: [SMRAC, DASCS], gain_margin: 2.0}
  skip_members: [actuator_lag]
  verdicts:
    "DASCS against SMRAC": {first: [DASCS], other: [SMRAC]}
    # The ablation: whether DASCS's lead comes from synchronization (beta) or from alpha.
    "synchronization: DASCS against DASCS with beta = 0": {first: [DASCS], other: [DASCS_beta0]}
    "adaptation against the fixed-gain baselines": {first: [SMRAC, DASCS], other: [PID, PID_FF_model_error]}
    "adaptation against the exact-model upper bound": {first: [SMRAC, DASCS], other: [PID_FF]}
  # Equal effort: no point by hand for any family.
  by_hand: []
  effort:
    # Budgets in proportion to the number of searched parameters (dascs_repro.search.effort):
    # a poll of the pattern search has 2d + 2 moves, so every family gets nearly the same
    # number of polls and the same samples per knob; equal numbers would search DASCS's
    # six knobs more thinly than the PID's three.
    rule: per_parameter
    samples: 6          # per parameter: PID 18, SMRAC 24, DASCS 36 (the last run: 11-39)
    # Points measured per parameter, family, level and objective: 3 starts x one poll of
    # 2d + 2 moves needs 8 (d = 3) to 7 (d = 6); 10 buys the best start a second poll.
    evaluations: 10
    starts: 3           # the issue's "at least three"
    best_starts: 2      # the two best coarse candidates at the level, then random ones
    # Fresh random points measured, at most, to find the starts after the coarse ones
    # (each a nominal run and, if it holds the measure, the level's checks); counted beside
    # the budget, so that a family whose ranges are mostly unstable gets its starts too
    # (PID: about 3 in 11 coarse samples passed the robustness set). With no coarse start
    # at a level, 60 draws find fewer than three starts with a chance of 1e-5 at a pass
    # rate of 1 in 4, 0.004 at 0.15, 0.05 at 0.1 (binomial); the record says how many.
    fresh_starts: 60
    seed: 37
    levels: [[0.001, 1.0], [0.00125, 1.0], [0.0015, 1.0], [0.00175, 1.0], [0.002, 1.0],
             [0.001, 2.0], [0.00125, 2.0], [0.0015, 2.0], [0.00175, 2.0], [0.002, 2.0]]
    objectives: [ate_mm, mte_mm]
    first_step: 2.0
    last_step: 1.4      # the last factor polled: sqrt(2)
    min_gain: 0.02
    max_moves: 20
    check_batch: 2
  variants:
    DASCS_beta0:
      controller: DASCS
      note: "DASCS with beta = 0 (no synchronization), alpha kept and searched: the ablation of issue 37 item 2"
      fixed: {controllers.DASCS.type: dascs_ablation, controllers.DASCS.beta: 0.0}
    # The model-based baseline without an oracle (issue 37 item 3): its nominal model 20 %
    # off in the platform's mass and inertia (heavy) and the legs' masses (light); PID_FF
    # itself stays as the exact-model upper bound.
    PID_FF_model_error:
      controller: PID_FF
      note: "PID_FF with a nominal model 20 % off: platform mass and inertia x1.2, leg masses x0.8"
      fixed: {controllers.PID_FF.model_error: {platform_mass: 1.2, platform_inertia: 1.2, leg_mass: 0.8}}
  families:
    SMRAC: &adaptive_knobs
      rate_scale: {keys: [controllers.common.adaptation_rate_scale], range: [0.1, 10.0]}
      k0_initial: {keys: [controllers.common.initial_gains.k0], range: [3000.0, 100000.0]}    # N/m
      k1_initial: {keys: [controllers.common.initial_gains.k1], range: [100.0, 3000.0]}       # N s/m
      leakage_k0_k1: {keys: [controllers.common.leakage.k0, controllers.common.leakage.k1], range: [0.01, 1.0]}  # sigma, 1/s
    DASCS:
      <<: *adaptive_knobs                                                                     # SMRAC's knobs, and its own
      alpha: {keys: [controllers.DASCS.alpha], range: [0.5, 50.0]}                            # 1/s
      # 10 was the last run's bound, and its best (#12) had 9.25: widened a decade
      beta: {keys: [controllers.DASCS.beta], range: [0.1, 100.0]}                             # m/s
    DASCS_beta0:
      <<: *adaptive_knobs
      alpha: {keys: [controllers.DASCS.alpha], range: [0.5, 50.0]}
    PID:
      kp: {keys: [controllers.PID.kp], range: [10000.0, 1.0e+7]}                              # N/m
      ki: {keys: [controllers.PID.ki], range: [1000.0, 1.0e+8]}                               # N/(m s)
      kd: {keys: [controllers.PID.kd], range: [30.0, 30000.0]}                                # N s/m
    PID_FF: &pid_ff_knobs
      kp: {keys: [controllers.PID_FF.kp], range: [10000.0, 1.0e+7]}
      ki: {keys: [controllers.PID_FF.ki], range: [1000.0, 1.0e+8]}
      kd: {keys: [controllers.PID_FF.kd], range: [30.0, 30000.0]}
    PID_FF_model_error: *pid_ff_knobs
