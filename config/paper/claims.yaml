# Claims of Section 4.2 (and their restatement in Section 5) tested against our runs by
# dascs_repro.audit.claims. Our numbers come from results/metrics/{scenario}/{controller}.csv
# (columns max_abs, mean_abs, *_before, *_after, settled, settling_time); the paper's from
# Table 2 (`paper_columns`) or from text_claims.yaml (`bound`, `range_from`).
#
# Tests:
#   compare          every quantity: `lower` controller < `higher` controller, for every metric
#   ratio            every quantity: numerator/denominator metric ratio within [min, max]
#   settled          every quantity: the `settled` flag of `controller` equals `expected`
#   settling_within  every quantity settled with settling_time <= the statement's value (s)
# `reading` says how we turn the paper's words into the test (our choice, not the paper's).
claims:
  - id: max-errors-lower
    location: "Section 4.2, paragraphs 3-5 and Table 2 (maximum errors)"
    statement: "The DASCS has lower maximum errors than the SMRAC on every row of Table 2"
    reading: "max |error| of the DASCS below that of the SMRAC for X, Y, Z, q_e1..q_e6 and ε_1..ε_6"
    test: compare
    quantities: [X, Y, Z, qe1, qe2, qe3, qe4, qe5, qe6, eps1, eps2, eps3, eps4, eps5, eps6]
    lower: DASCS
    higher: SMRAC
    metrics: [max_abs]
    paper_columns: {max_abs: {DASCS: DASCS_max, SMRAC: SMRAC_max}}
  - id: mean-errors-lower
    location: "Section 4.2, paragraphs 3-4 and Table 2 (average errors)"
    statement: "The DASCS has lower average errors than the SMRAC on every row of Table 2"
    reading: "mean |error| of the DASCS below that of the SMRAC for X, Y, Z, q_e1..q_e6 and ε_1..ε_6"
    test: compare
    quantities: [X, Y, Z, qe1, qe2, qe3, qe4, qe5, qe6, eps1, eps2, eps3, eps4, eps5, eps6]
    lower: DASCS
    higher: SMRAC
    metrics: [mean_abs]
    paper_columns: {mean_abs: {DASCS: DASCS_mean, SMRAC: SMRAC_mean}}
  - id: ate-ratio
    location: "Section 4.2, paragraph 5, sentence 'In other words, the ATEs of SMRAC are 383%, ... of those of the DASCs.'"
    statement: "The ATEs of the SMRAC are about 3.2 to 4 times those of the DASCS (321% to 397%)"
    reading: "on every leg, SMRAC mean |q_e| / DASCS mean |q_e| within the printed percentages' range widened by 10% ('about')"
    test: ratio
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    numerator: SMRAC
    denominator: DASCS
    metric: mean_abs
    paper_columns: {SMRAC: SMRAC_mean, DASCS: DASCS_mean}
    range_from: {list: ATE-percent, scale: "0.01"}
    relative_tolerance: "0.1"
  - id: ase-much-smaller
    location: "Section 4.2, paragraph 3, sentences 'As we can see, the synchronization errors of the DASCS are much smaller than those of the SMRAC.' and 'As tabulated in Table 2, the average synchronization errors (ASE) ...'"
    statement: "The synchronization errors of the DASCS are much smaller than those of the SMRAC"
    reading: "'much smaller' read as at least ten times smaller: SMRAC mean |ε| / DASCS mean |ε| >= 10 on every leg"
    test: ratio
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    numerator: SMRAC
    denominator: DASCS
    metric: mean_abs
    paper_columns: {SMRAC: SMRAC_mean, DASCS: DASCS_mean}
    min: "10"
  - id: dascs-legs-settle
    location: "Section 4.2, paragraph 3, sentence 'We also observe that after the introduction of the sudden payload, the DASCS takes 5 s to make the legs converge to their steady states ...'"
    statement: "After the payload, the DASCS makes the legs converge to their steady states"
    reading: "every leg's tracking error q_e1..q_e6 of the DASCS settles after the payload"
    test: settled
    controller: DASCS
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    expected: true
  - id: smrac-legs-fail-to-settle
    location: "Section 4.2, paragraph 3 ('... while the SMRAC fails to do so') and paragraph 5 ('... while those with the SMRAC fail to reach the steady state')"
    statement: "After the payload, the SMRAC fails to bring the legs to a steady state"
    reading: "no leg's tracking error q_e1..q_e6 of the SMRAC settles after the payload"
    test: settled
    controller: SMRAC
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    expected: false
  - id: dascs-sync-converges
    location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so.'"
    statement: "The synchronization errors of the DASCS converge to zero"
    reading: "every ε_1..ε_6 of the DASCS settles (stays in the settling band round zero) after the payload"
    test: settled
    controller: DASCS
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    expected: true
  - id: smrac-sync-fails
    location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so.'"
    statement: "The synchronization errors of the SMRAC do not converge to zero"
    reading: "no ε_1..ε_6 of the SMRAC settles after the payload"
    test: settled
    controller: SMRAC
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    expected: false
  - id: dascs-settles-in-5s
    location: "Section 4.2, paragraph 3, sentence 'We also observe that after the introduction of the sudden payload, the DASCS takes 5 s ...'"
    statement: "The DASCS brings the legs to steady state within 5 s of the payload"
    reading: "'takes 5 s' read as an upper bound: every q_e of the DASCS settled, settling time <= 5 s"
    test: settling_within
    controller: DASCS
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    bound: statements:settling-takes-5s
  - id: dascs-settles-by-3p5s
    location: "Section 4.2, paragraph 5, sentence 'Regarding reaction to the sudden payload change at t = 3 s, the leg time trajectories with the DASCs enter the steady state after t ≥ 3.5 s ...'"
    statement: "The DASCS legs are in steady state from t = 3.5 s, 0.5 s after the payload"
    reading: "every q_e of the DASCS settled, settling time <= 3.5 s - 3 s = 0.5 s"
    test: settling_within
    controller: DASCS
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    bound: statements:settling-from-3p5s
  - id: xyz-after-payload-lower
    location: "Section 4.2, paragraph 6, sentences 'As the figures show, after the introduction of the sudden payload change, the SMRAC gets off track farther than the DASCs. Moreover, the DASCs has a better ability to track the motion with a much smaller deviation ...'"
    statement: "After the payload, the SMRAC gets off track farther than the DASCS in X, Y and Z"
    reading: "max and mean |X|, |Y|, |Z| after the payload lower for the DASCS"
    test: compare
    quantities: [X, Y, Z]
    lower: DASCS
    higher: SMRAC
    metrics: [max_abs_after, mean_abs_after]
  - id: better-with-and-without-payload
    location: "Section 5, paragraph 2, sentence 'Simulation results confirmed that the DASCS had better tracking performance for tracking desired motions with and without sudden payload changes as compared to the SMRAC.'"
    statement: "The DASCS tracks better than the SMRAC both before and after the payload change"
    reading: "mean |error| of X, Y, Z and q_e1..q_e6 lower for the DASCS both before and after the payload"
    test: compare
    quantities: [X, Y, Z, qe1, qe2, qe3, qe4, qe5, qe6]
    lower: DASCS
    higher: SMRAC
    metrics: [mean_abs_before, mean_abs_after]
