# Claims of Section 4.2 (and their restatement in Section 5), tested on the paper's own
# Table 2 where it has the numbers, then on our runs of every scenario compared with the
# paper (dascs_repro.audit.claims.evaluation). Our numbers come from results/metrics/{scenario}/
# {controller}.csv; the paper's from Table 2 (`paper_columns`) or from text_claims.yaml
# (`bound`). A verdict on our runs says "holds here" / "does not reproduce here" /
# "cannot be tested": it speaks of our runs and their conditions, never of the paper.
#
# Tests (dascs_repro.audit.claims.claim_checks):
#   compare          every quantity: `lower` controller < `higher` controller, each metric
#   compare_rss      the root-sum-square over `quantities` of each RMS metric (for X, Y, Z
#                    the RMS of the 3-D distance from the desired point): lower < higher
#   ratio            every quantity: numerator/denominator within `min` .. inf, or within
#                    the paper's own Table 2 ratios (`paper_bound`: range | lower)
#   settled          every quantity: settled flag of `controller` equals `expected`
#   settling_within  every quantity settled, settling time <= the statement's value (s)
#   converges        every quantity of `controller`: converging toward zero equals
#                    `expected`, by `criterion`: band = the last envelope (max |error|
#                    over the last metrics.envelope_window) within the absolute band
#                    (small); trend = the envelope ratio across the last
#                    metrics.trend_span s <= `max_tail_ratio` (still shrinking); either =
#                    one of the two
# settled and settling_within are judged under both settling rules of the metrics
# (the configured relative rule and the absolute band); the audit says where they differ.
# `reading` says how we turn the paper's words into the test and `threshold_reason` why
# its threshold is what it is (our choices, not the paper's).
claims:
  - id: max-errors-lower
    location: "Section 4.2, paragraphs 3-5 and Table 2 (maximum errors)"
    statement: "The DASCS has lower maximum errors than the SMRAC on every row of Table 2"
    reading: "max |error| of the DASCS below that of the SMRAC for X, Y, Z, q_e1..q_e6 and ε_1..ε_6"
    threshold_reason: "none: the claim is comparative, so any margin counts"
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
    threshold_reason: "none: the claim is comparative, so any margin counts"
    test: compare
    quantities: [X, Y, Z, qe1, qe2, qe3, qe4, qe5, qe6, eps1, eps2, eps3, eps4, eps5, eps6]
    lower: DASCS
    higher: SMRAC
    metrics: [mean_abs]
    paper_columns: {mean_abs: {DASCS: DASCS_mean, SMRAC: SMRAC_mean}}
  - id: ate-ratio
    location: "Section 4.2, paragraph 5, sentence 'In other words, the ATEs of SMRAC are 383%, ... of those of the DASCs.'"
    statement: "The ATEs of the SMRAC are 3.5 to 4.0 times those of the DASCS"
    reading: "on every leg, SMRAC mean |q_e| / DASCS mean |q_e| within the range of Table 2's six ratios (the verdict's detail gives it); not the printed 321 % for leg 3, which Table 2 does not give (finding ATE-DASCS-vs-table: the text computed it from its stray 0.988)"
    threshold_reason: "the paper's own leg-to-leg spread of Table 2's ratios is the range it reports as one result; we add no further margin"
    test: ratio
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    numerator: SMRAC
    denominator: DASCS
    metric: mean_abs
    paper_columns: {SMRAC: SMRAC_mean, DASCS: DASCS_mean}
    paper_bound: range
  - id: ase-much-smaller
    location: "Section 4.2, paragraph 3, sentences 'As we can see, the synchronization errors of the DASCS are much smaller than those of the SMRAC.' and 'As tabulated in Table 2, the average synchronization errors (ASE) ...'"
    statement: "The synchronization errors of the DASCS are much smaller than those of the SMRAC"
    reading: "on every leg, SMRAC mean |ε| / DASCS mean |ε| at least the smallest of Table 2's six ratios (the verdict's detail gives it)"
    threshold_reason: "the paper supports 'much smaller' with the ASEs of Table 2; the least-separated of its legs shows what it calls much smaller"
    test: ratio
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    numerator: SMRAC
    denominator: DASCS
    metric: mean_abs
    paper_columns: {SMRAC: SMRAC_mean, DASCS: DASCS_mean}
    paper_bound: lower
  - id: dascs-legs-settle
    location: "Section 4.2, paragraph 3 ('the DASCS takes 5 s to make the legs converge to their steady states') and paragraph 5 ('the leg time trajectories with the DASCs enter the steady state')"
    statement: "After the payload, the DASCS makes the legs converge to their steady states"
    reading: "every leg's tracking error q_e1..q_e6 of the DASCS settles after the payload"
    threshold_reason: "the two settling rules of the metrics (each verdict names its rule): back to the row's own pre-payload level, and inside an absolute band set by the legs' positioning tolerance (config metrics)"
    test: settled
    controller: DASCS
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    expected: true
  - id: smrac-legs-fail-to-settle
    location: "Section 4.2, paragraph 3 ('... while the SMRAC fails to do so') and paragraph 5 ('... while those with the SMRAC fail to reach the steady state')"
    statement: "After the payload, the SMRAC fails to bring the legs to a steady state"
    reading: "no leg's tracking error q_e1..q_e6 of the SMRAC settles after the payload"
    threshold_reason: "the settling rules of the metrics, as for dascs-legs-settle, so that both controllers are judged alike"
    test: settled
    controller: SMRAC
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    expected: false
  - id: dascs-sync-small
    location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so.'"
    statement: "The synchronization errors of the DASCS end near zero"
    reading: "'converge to zero', its 'to zero': every ε_1..ε_6 of the DASCS ends inside the absolute band, its last envelope (max |ε| over metrics.envelope_window) at most what two legs within their positioning tolerance allow (metrics.absolute_settling_band). Smallness only: a flat envelope inside the band passes; dascs-sync-converges asks whether it is still converging"
    threshold_reason: "zero is judged against the absolute band: what two legs within their positioning tolerance allow (metrics.absolute_settling_band)"
    test: converges
    criterion: band
    controller: DASCS
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    expected: true
  - id: dascs-sync-converges
    location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so.'"
    statement: "The synchronization errors of the DASCS are still converging at the end of the run"
    reading: "'asymptotically converge', its convergence: the envelope of every ε_1..ε_6 of the DASCS at least halves across the tail (metrics.trend_span), whether or not it is already small (dascs-sync-small asks that)"
    threshold_reason: "an envelope that does not even halve across the tail (metrics.trend_span) is not converging on the run's time scale. With sensor noise (paper_calibrated) the envelope has a floor that it cannot halve below, so there a flat tail reads as 'small, no longer seen to converge': read the two claims together"
    test: converges
    criterion: trend
    controller: DASCS
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    expected: true
    max_tail_ratio: "0.5"
  - id: smrac-sync-fails
    location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so.'"
    statement: "The synchronization errors of the SMRAC do not converge to zero"
    reading: "no ε_1..ε_6 of the SMRAC converges toward zero in either sense of the DASCS's two claims: each last envelope lies outside the absolute band and shrinks by less than half across the tail (metrics.trend_span)"
    threshold_reason: "the two tests of dascs-sync-small and dascs-sync-converges, so that one rule judges both controllers; the SMRAC fails only if it passes neither (the strict reading of 'fails': an error that is small, or still shrinking, has not failed to converge). An error that returns to its own pre-payload level but stays away from zero counts as not converging"
    test: converges
    criterion: either
    controller: SMRAC
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    expected: false
    max_tail_ratio: "0.5"
  - id: dascs-settles-in-5s
    location: "Section 4.2, paragraph 3, sentence 'We also observe that after the introduction of the sudden payload, the DASCS takes 5 s ...'"
    statement: "The DASCS brings its synchronization errors to steady state within 5 s of the payload"
    reading: "'takes 5 s' read as an upper bound, about the synchronization errors of Figure 8 that the paragraph describes (finding AMBIGUOUS-dascs_settling_after_payload): every ε of the DASCS settled, settling time <= 5 s"
    threshold_reason: "the paper's own number; the settling rules of the metrics"
    test: settling_within
    controller: DASCS
    quantities: [eps1, eps2, eps3, eps4, eps5, eps6]
    bound: statements:settling-takes-5s
  - id: dascs-settles-by-3p5s
    location: "Section 4.2, paragraph 5, sentence 'Regarding reaction to the sudden payload change at t = 3 s, the leg time trajectories with the DASCs enter the steady state after t ≥ 3.5 s ...'"
    statement: "The DASCS legs are in steady state from t = 3.5 s, 0.5 s after the payload"
    reading: "about the tracking errors of Figures 11-12 that the paragraph describes: every q_e of the DASCS settled, settling time <= 3.5 s - 3 s = 0.5 s"
    threshold_reason: "the paper's own number; the settling rules of the metrics"
    test: settling_within
    controller: DASCS
    quantities: [qe1, qe2, qe3, qe4, qe5, qe6]
    bound: statements:settling-from-3p5s
  - id: xyz-after-payload-lower
    location: "Section 4.2, paragraph 6, sentences 'As the figures show, after the introduction of the sudden payload change, the SMRAC gets off track farther than the DASCs. Moreover, the DASCs has a better ability to track the motion with a much smaller deviation ...'"
    statement: "After the payload, the SMRAC gets off track farther than the DASCS"
    reading: "the overall path deviation of Figures 13-14 after the payload: RMS of the 3-D distance between the actual and desired platform position, sqrt(RMS(X)² + RMS(Y)² + RMS(Z)²), lower for the DASCS"
    threshold_reason: "none: 'farther' is comparative; Table 2 has no path-deviation row, so the paper gives no ratio for 'much smaller' here"
    test: compare_rss
    quantities: [X, Y, Z]
    lower: DASCS
    higher: SMRAC
    metrics: [rms_after]
  - id: better-with-and-without-payload
    location: "Section 5, paragraph 2, sentence 'Simulation results confirmed that the DASCS had better tracking performance for tracking desired motions with and without sudden payload changes as compared to the SMRAC.'"
    statement: "The DASCS tracks better than the SMRAC both before and after the payload change"
    reading: "the paper's single run read as 'without' before the payload and 'with' after it (finding SECTION5-with-and-without): mean |error| of X, Y, Z and q_e1..q_e6 lower for the DASCS in both windows"
    threshold_reason: "none: the claim is comparative, so any margin counts"
    test: compare
    quantities: [X, Y, Z, qe1, qe2, qe3, qe4, qe5, qe6]
    lower: DASCS
    higher: SMRAC
    metrics: [mean_abs_before, mean_abs_after]
