# The paper's fourteen figures as the transcription has them: caption and every sentence
# of the text that says what a figure shows (dascs_repro.audit.paper.figures). Captions and
# quotes are verbatim (tests/audit/test_audit_paper_data.py); `shows` is our reading of
# what a caption or a sentence says the figure shows. A figure whose text descriptions
# read differently from its caption is a finding (FIG<n>-caption-vs-text).
#
# paper.md has the captions but none of the images, so what an image shows cannot be
# checked here: `unchecked` lists those statements, and part 1 of the report says so.

transcription: >-
  The transcription of the paper (paper.md) has every caption but none of the fourteen
  images, and no reference list. Statements about what an image shows (a colour, a time
  read off a plot, a convergence seen in a plot) therefore cannot be checked here, nor
  what the cited works (e.g. [30], on which eqs. (20), (23) and (25) rest) contain. The
  findings about figures compare captions with the text and the text with Table 2.

figures:
  - number: 1
    caption: "Decentralized adaptive synchronized control scheme of the i th active joint."
    caption_location: "Section 3, caption of Figure 1"
    shows: "the structure of the i-th joint's controller"
    descriptions:
      - location: "Section 3, sentence 'The structure of the controller is shown in Figure 1.'"
        quote: "The structure of the controller is shown in Figure 1."
        shows: "the structure of the i-th joint's controller"
  - number: 2
    caption: "The six DOF CKCM manipulator."
    caption_location: "Section 4.1, caption of Figure 2"
    shows: "the six-DOF manipulator"
    descriptions:
      - location: "Section 4.1, sentence 'Figure 2 shows the CKCM manipulator that possesses six DOFs ...'"
        quote: "Figure 2 shows the CKCM manipulator that possesses six DOFs"
        shows: "the six-DOF manipulator"
  - number: 3
    caption: "Frame assignment for the CKCM manipulator."
    caption_location: "Section 4.1, caption of Figure 3"
    shows: "the frames {A} and {B}"
    descriptions:
      - location: "Section 4.1, sentence 'Figure 3 illustrates the manipulator frame assignment.'"
        quote: "Figure 3 illustrates the manipulator frame assignment."
        shows: "the frames {A} and {B}"
  - number: 4
    caption: "Vector diagram for the i th actuator."
    caption_location: "Section 4.1, caption of Figure 4"
    shows: "the vectors of the i-th leg"
    descriptions:
      - location: "Section 4.1, sentence 'Referring to Figure 4, the position vectors a_i^A, b_i^A describe ...'"
        quote: 'Referring to Figure 4, the position vectors $\mathbf{a}_i^A$, $\mathbf{b}_i^A$ describe the position of the ball joints'
        shows: "the vectors of the i-th leg"
      - location: "Section 4.1, sentence 'The kinematic equations can be derived from the vector diagram for each actuator in Figure 4.'"
        quote: "The kinematic equations can be derived from the vector diagram for each actuator in Figure 4."
        shows: "the vectors of the i-th leg"
  - number: 5
    caption: "Position of the ball joints A_i with respect to the X_A -axis."
    caption_location: "Section 4.1, caption of Figure 5"
    shows: "the platform joints A_i"
    descriptions:
      - location: "Section 4.1, sentence 'In Figure 5, let θ_A represent the angle between ball joints A_1 and A_2 ...'"
        quote: "In Figure 5, let θ_A represent the angle between ball joints A_1 and A_2"
        shows: "the platform joints A_i"
  - number: 6
    caption: "Position of the ball joints B_i with respect to the X_B -axis."
    caption_location: "Section 4.1, caption of Figure 6"
    shows: "the base joints B_i"
    reason: "Minor: the step it supports (a_iz = b_iz = 0, eq. 38) follows from eqs. (26)-(27) anyway, and Figure 5 shows the platform joints."
    descriptions:
      - location: "Section 4.1, sentence 'Similarly, if the angle between BB_i and X_B-axis is denoted by Λ_i as seen in Figure 6, ...'"
        quote: "if the angle between BB_i and X_B -axis is denoted by Λ_i as seen in Figure 6"
        shows: "the base joints B_i"
      - location: "Section 4.1, sentence before eq. (38) 'In Figure 6, since a_i^A and b_i^B lie on the x_A - y_A plane and x_B - y_B plane, respectively, ...'"
        quote: 'In Figure 6, since a_i^A and b_i^B lie on the $x_A - y_A$ plane and $x_B - y_B$ plane, respectively'
        shows: "the platform joints A_i and the base joints B_i"
  - number: 7
    caption: "Simulink model of the 6-DOF CKCM."
    caption_location: "Section 4.2, caption of Figure 7"
    shows: "the Simulink model (the block diagram, which the paragraph calls 'interconnected blocks')"
    reason: "The two are different kinds of picture: a SimMechanics model is built as Simulink blocks, and its visualization is a rendering of the mechanism those blocks describe. Minor: no result depends on the figure."
    descriptions:
      - location: "Section 4.2, paragraph 1, sentence 'Figure 7 shows a visualization of the SimMechanics™ model of the manipulator.'"
        quote: "Figure 7 shows a visualization of the SimMechanics™ model of the manipulator."
        shows: "a visualization (rendering) of the SimMechanics model of the manipulator"
  - number: 8
    caption: "Time responses of synchronization errors for SMRAC and DASCS."
    caption_location: "Section 4.2, caption of Figure 8"
    shows: "the synchronization errors of both schemes over time"
    descriptions:
      - location: "Section 4.2, paragraph 3, sentence 'Figure 8 shows the time trajectories of the synchronization errors of the six legs ... for the DASCS and the SMRAC ...'"
        quote: 'Figure 8 shows the time trajectories of the synchronization errors of the six legs (actuator lengths, q_i for $i = 1, 2, \dots, 6$)'
        shows: "the synchronization errors of both schemes over time"
  - number: 9
    caption: "Synchronization errors of DASCs."
    caption_location: "Section 4.2, caption of Figure 9"
    shows: "the synchronization errors of the DASCS"
    descriptions:
      - location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors ...'"
        quote: "as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors"
        shows: "the synchronization errors of the DASCS"
  - number: 10
    caption: "Synchronization errors of the SMRAC."
    caption_location: "Section 4.2, caption of Figure 10"
    shows: "the synchronization errors of the SMRAC"
    descriptions:
      - location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, ... while the SMRAC fails to do so.'"
        quote: "as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so"
        shows: "the synchronization errors of the SMRAC"
  - number: 11
    caption: "Tracking error of the DASCs."
    caption_location: "Section 4.2, caption of Figure 11"
    shows: "the legs' tracking errors of the DASCS"
    descriptions:
      - location: "Section 4.2, paragraph 4, sentence 'Figures 11 and 12 show the time trajectories of the tracking errors of the manipulator legs for both control schemes.'"
        quote: "Figures 11 and 12 show the time trajectories of the tracking errors of the manipulator legs for both control schemes."
        shows: "the legs' tracking errors of the DASCS"
  - number: 12
    caption: "Tracking errors of the SMRAC."
    caption_location: "Section 4.2, caption of Figure 12"
    shows: "the legs' tracking errors of the SMRAC"
    descriptions:
      - location: "Section 4.2, paragraph 4, sentence 'Figures 11 and 12 show the time trajectories of the tracking errors of the manipulator legs for both control schemes.'"
        quote: "Figures 11 and 12 show the time trajectories of the tracking errors of the manipulator legs for both control schemes."
        shows: "the legs' tracking errors of the SMRAC"
  - number: 13
    caption: "Motion tracking in X-Y plane."
    caption_location: "Section 4.2, caption of Figure 13"
    shows: "the tracked path in the X-Y plane"
    descriptions:
      - location: "Section 4.2, paragraph 6, sentence 'Figures 13 and 14 show the time trajectories of the tracking of the two control schemes in the X-Y plane and the X-Y-Z space, respectively.'"
        quote: "Figures 13 and 14 show the time trajectories of the tracking of the two control schemes in the X-Y plane and the X-Y-Z space, respectively."
        shows: "the tracked path in the X-Y plane"
  - number: 14
    caption: "Motion tracking in 3-D (X-Y-Z)."
    caption_location: "Section 4.2, caption of Figure 14"
    shows: "the tracked path in X-Y-Z space"
    descriptions:
      - location: "Section 4.2, paragraph 6, sentence 'Figures 13 and 14 show the time trajectories of the tracking of the two control schemes in the X-Y plane and the X-Y-Z space, respectively.'"
        quote: "Figures 13 and 14 show the time trajectories of the tracking of the two control schemes in the X-Y plane and the X-Y-Z space, respectively."
        shows: "the tracked path in X-Y-Z space"

# The quantities Figures 8-14 plot, as the paper defines them: each quantity's name, the
# symbols the transcription writes it with, and the sentence that defines it (verbatim; it
# must hold the name and a symbol). A caption names its figure's quantity by these names;
# a sentence about a figure that names another of them (by name or symbol) names the
# wrong quantity (FIG<n>-named-quantity, dascs_repro.audit.paper.figures). `ours` is
# the column prefix of our time series that plots the quantity (docs/data-contracts.md).
quantities:
  - name: "synchronization error"
    symbols: ["ε_i", '\varepsilon_i']
    ours: eps
    location: "Section 2, sentence after eq. (7)"
    quote: "where ε_i represents the synchronization error of the i th active joint"
  - name: "tracking error"
    symbols: ["q_{ei}", "q_{e1}", "q_ei"]
    ours: qe
    location: "Section 2, sentence before eq. (7)"
    quote: "$q_{ei}(t)$, $q_{di}(t)$, $q_i(t)$ denote the tracking error trajectory, desired trajectory, and actual trajectory of the i th active joint"
  - name: "actuator length"
    symbols: ["q_i"]
    ours: q
    location: "Section 4.1, sentence after eq. (41)"
    quote: 'the actuator lengths q_i for $i = 1, 2, \dots, 6$ can be determined from the Cartesian configuration of the moving platform'

# Statements about figures that Table 2's numbers bear on. Table 2 gives whole-run
# numbers only (its maxima and averages over the run), so it can confirm or fail to
# support a statement; it cannot refute one about the time after the payload. `much`
# names the paper's own use of "much" elsewhere, whose least Table 2 ratio is the bound.
table2_statements:
  - id: FIG8-much-smaller
    figures: [8]
    location: "Section 4.2, paragraph 3, sentence 'As we can see, the synchronization errors of the DASCS are much smaller than those of the SMRAC.'"
    quote: "As we can see, the synchronization errors of the DASCS are much smaller than those of the SMRAC."
    statement: "the synchronization errors of the DASCS are much smaller than those of the SMRAC"
    rows: [eps1, eps2, eps3, eps4, eps5, eps6]
    statistics: [mean]
    lower: DASCS
    higher: SMRAC
    basis: "the averages of ε_1 ... ε_6, which the next sentence quotes ('As tabulated in Table 2, the average synchronization errors (ASE) ...') as the support of the statement"
    much:
      rows: [qe1, qe2, qe3, qe4, qe5, qe6]
      statistic: mean
      location: "Section 4.2, paragraph 4, sentence 'As illustrated in Table 2, ... while the ATEs of the SMRAC are much higher, ...'"
      quote: "while the ATEs of the SMRAC are much higher"
  - id: FIG11-12-better
    figures: [11, 12]
    location: "Section 4.2, paragraph 4, sentence 'From the figures, we see that the tracking errors of the DASCS have better transient and steady state responses than those of the SMRAC.'"
    quote: "From the figures, we see that the tracking errors of the DASCS have better transient and steady state responses than those of the SMRAC."
    statement: "the tracking errors of the DASCS have better transient and steady state responses than those of the SMRAC"
    rows: [qe1, qe2, qe3, qe4, qe5, qe6]
    statistics: [max, mean]
    lower: DASCS
    higher: SMRAC
    basis: "the maxima of q_e1 ... q_e6 for the transient, their averages for the steady state (Table 2 has no other statistics of the legs)"
  - id: FIG13-14-farther
    figures: [13, 14]
    location: "Section 4.2, paragraph 6, sentence 'As the figures show, after the introduction of the sudden payload change, the SMRAC gets off track farther than the DASCs.'"
    quote: "As the figures show, after the introduction of the sudden payload change, the SMRAC gets off track farther than the DASCs."
    statement: "after the introduction of the sudden payload change, the SMRAC gets off track farther than the DASCs"
    rows: [X, Y, Z]
    statistics: [max, mean]
    lower: DASCS
    higher: SMRAC
    basis: "X, Y, Z of Table 2 are the paper's only numbers for the platform's deviation; they span the whole run, so they bear on the time after the payload without isolating it (our claim xyz-after-payload-lower tests that window on our runs)"
  - id: FIG13-14-much-smaller
    figures: [13, 14]
    location: "Section 4.2, paragraph 6, sentence 'Moreover, the DASCs has a better ability to track the motion with a much smaller deviation from the desired trajectory until the end of the motion as compared to the SMRAC.'"
    quote: "Moreover, the DASCs has a better ability to track the motion with a much smaller deviation from the desired trajectory until the end of the motion as compared to the SMRAC."
    statement: "a much smaller deviation from the desired trajectory until the end of the motion"
    rows: [X, Y, Z]
    statistics: [max, mean]
    lower: DASCS
    higher: SMRAC
    basis: "the sentence quotes no number and does not say which deviation it means; X, Y, Z of Table 2, maxima and averages, are the paper's only numbers for the platform's deviation"
    much:
      rows: [qe1, qe2, qe3, qe4, qe5, qe6]
      statistic: mean
      location: "Section 4.2, paragraph 4, sentence 'As illustrated in Table 2, ... while the ATEs of the SMRAC are much higher, ...'"
      quote: "while the ATEs of the SMRAC are much higher"
    severity: minor
    reason: "Our position: the paper's own numbers support 'much smaller' for the averages of X and Y only; the largest deviations in Y (1.8 against 1.63 mm) differ by a tenth. Table 2 spans the whole run and the sentence speaks of the motion after the payload, so Table 2 cannot refute it; but the only numbers the paper gives do not show it, and the sentence should say which deviation is much smaller. Minor: the comparison itself (FIG13-14-farther) holds on every row."

# Statements about an image that the transcription cannot check (no image in paper.md).
unchecked:
  - figures: [8]
    location: "Section 4.2, paragraph 3, sentence 'Figure 8 shows the time trajectories of the synchronization errors ... for the DASCS and the SMRAC, indicated in red and blue, respectively.'"
    quote: "for the DASCS and the SMRAC, indicated in red and blue, respectively"
    what: "the colours of the two schemes' curves"
    why: "a property of the image only"
  - figures: [8]
    location: "Section 4.2, paragraph 3, sentence 'We also observe that after the introduction of the sudden payload, the DASCS takes 5 s to make the legs converge to their steady states while the SMRAC fails to do so.'"
    quote: "the DASCS takes 5 s to make the legs converge to their steady states while the SMRAC fails to do so"
    claims: [dascs-settles-in-5s, smrac-legs-fail-to-settle]
    what: "the 5 s the DASCS takes to settle after the payload, and that the SMRAC does not settle"
    why: "read off the plot; Table 2 has no settling times, and the paper states no settling criterion (UNSTATED-settling-criterion). The 5 s against 'after t ≥ 3.5 s' is finding AMBIGUOUS-dascs_settling_after_payload; our claims dascs-settles-in-5s and smrac-legs-fail-to-settle test it on our runs"
  - figures: [9, 10]
    location: "Section 4.2, paragraph 3, sentence 'Moreover, as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so.'"
    quote: "as shown in Figures 9 and 10, the DASC scheme enables the synchronization errors to globally and asymptotically converge to zero while the SMRAC fails to do so"
    claims: [dascs-sync-small, dascs-sync-converges, smrac-sync-fails]
    what: "that the DASCS's synchronization errors decay toward zero in the plots and the SMRAC's do not"
    why: "read off the plots; that one run cannot show 'globally' is finding CLAIM-global-convergence; our claims dascs-sync-small, dascs-sync-converges and smrac-sync-fails test the decay on our runs"
  - figures: [8, 9, 10]
    location: "Section 4.2, paragraph 3, sentence 'After observing the time trajectories of the synchronization errors of the DASCS and SMRAC in Figures 8–10, it is clear that the synchronization errors of the DASCS are “synchronized” while those of the SMRAC are not.'"
    quote: "it is clear that the synchronization errors of the DASCS are “synchronized” while those of the SMRAC are not"
    what: "that the DASCS's synchronization errors are “synchronized” and the SMRAC's are not"
    why: "read off the plots, and the paper defines synchronization (eq. 1) for the joints' motions, not for the synchronization errors, so it gives no measure to check it by"
  - figures: [11, 12]
    location: "Section 4.2, paragraph 5, sentence 'Regarding reaction to the sudden payload change at t = 3 s, the leg time trajectories with the DASCs enter the steady state after t ≥ 3.5 s while those with the SMRAC fail to reach the steady state.'"
    quote: 'the leg time trajectories with the DASCs enter the steady state after $t \geq 3.5$ s while those with the SMRAC fail to reach the steady state'
    claims: [dascs-settles-by-3p5s, smrac-legs-fail-to-settle]
    what: "that the DASCS's legs are in steady state from t = 3.5 s and the SMRAC's never"
    why: "read off the plots; Table 2 has no settling times. Our claims dascs-settles-by-3p5s and smrac-legs-fail-to-settle test it on our runs"
  - figures: [13, 14]
    location: "Section 4.2, paragraph 6, sentences 'As the figures show, after the introduction of the sudden payload change, the SMRAC gets off track farther than the DASCs. Moreover, ... until the end of the motion ...'"
    quote: "after the introduction of the sudden payload change, the SMRAC gets off track farther than the DASCs"
    claims: [xyz-after-payload-lower]
    what: "the deviations after the payload, which the two sentences describe"
    why: "Table 2 spans the whole run, so only the plots isolate the time after the payload (FIG13-14-farther and FIG13-14-much-smaller test the whole-run numbers); our claim xyz-after-payload-lower tests that window on our runs"
  - figures: [6]
    location: "Section 4.1, eqs. (28)-(29) and Figure 6"
    quote: '\Lambda_i = \Lambda_{i-1} + \theta_B \text{ deg}; \lambda_i = \lambda_{i-1} + \theta_A \text{ deg}, \text{ for } i = 2, 4, 6'
    what: "θ_B of eq. (29), which the text never defines"
    why: "Figure 6, the base joints' positions, may label θ_B and show how the pairs of the two platforms are turned against each other; without the image, finding UNSTATED-joint-layout rests on the text alone"
  - figures: [1]
    location: "Section 3, sentence 'The required inputs of the i th controller are the desired position, velocity, and acceleration of its active joint.'"
    quote: "The required inputs of the i th controller are the desired position, velocity, and acceleration of its active joint."
    what: "which signals enter the i-th controller"
    why: "Figure 1 may draw the neighbours' desired values that the sentence omits; without the image, finding FIG1-controller-inputs rests on the text alone"
