# Every number of the paper's text that the audit uses, transcribed exactly as printed
# (typos included), each with where it stands. Values are strings, as printed.
#
# `quote` is a verbatim excerpt of the paper text (LaTeX as in paper.md, whitespace runs
# collapsed) that holds the value(s); tests/test_audit_paper_data.py checks that every quote
# occurs in the paper and that the values occur in it in order. Fields named `reading`
# are ours: how we read a statement so that code can compare it; they are not the paper's.
#
# Section 4.2 paragraphs are counted as printed: 1 "Table 1 shows ...", 2 "For comparison
# purpose ...", 3 "Figure 8 shows ...", 4 "Figures 11 and 12 show ...", 5 "Leg 3, Leg 4,
# Leg 5, and Leg 6, respectively. In other words ..." (it opens with a repeated fragment
# of paragraph 4), 6 "Figures 13 and 14 show ...", 7 "In conclusion ...".

lists:
  - id: ASE-DASCS
    what: average synchronization errors (ASE) of the DASCS, one per leg
    quantity: eps
    unit: mm
    values: ["0.0021", "0.0122", "0.0156", "0.0176", "0.0117", "0.0211"]
    expected_count: 6
    count_basis: "the list ends 'for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively'"
    location: "Section 4.2, paragraph 3, sentence 'As tabulated in Table 2, the average synchronization errors (ASE) of the DASCS are ...'"
    quote: "the average synchronization errors (ASE) of the DASCS are 0.0021 mm, 0.0122 mm, 0.0156 mm, 0.0176 mm, 0.0117 mm, and 0.0211 mm for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively"
  - id: ASE-SMRAC
    what: average synchronization errors (ASE) of the SMRAC, one per leg
    quantity: eps
    unit: mm
    values: ["0.5109", "0.6245", "0.7342", "0.3961", "0.54", "0.8946"]
    expected_count: 6
    count_basis: "the list ends 'for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively'"
    location: "Section 4.2, paragraph 3, sentence 'As tabulated in Table 2, ...', clause 'while the ASEs of the SMRAC are ...'"
    quote: "while the ASEs of the SMRAC are 0.5109 mm, 0.6245 mm, 0.7342 mm, 0.3961 mm, 0.54 mm, and 0.8946 mm for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively"
  - id: ATE-DASCS
    what: average tracking errors (ATE) of the DASCS, one per leg
    quantity: qe
    unit: mm
    values: ["0.0988", "0.0905", "0.988", "0.0909", "0.0972", "0.0832", "0.0860"]
    expected_count: 6
    count_basis: "the list ends 'for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively'"
    location: "Section 4.2, paragraph 4, sentence 'As illustrated in Table 2, the average tracking errors (ATE) of the DASCS are ...'"
    quote: "the average tracking errors (ATE) of the DASCS are 0.0988 mm, 0.0905 mm, 0.988 mm, 0.0909 mm, 0.0972 mm, 0.0832 mm, and 0.0860 mm for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively"
  - id: ATE-SMRAC
    what: average tracking errors (ATE) of the SMRAC, one per leg
    quantity: qe
    unit: mm
    values: ["0.379", "0.323", "0.318", "0.375", "0.331", "0.34"]
    expected_count: 6
    count_basis: "the list ends 'for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively'"
    location: "Section 4.2, paragraph 4, sentence 'As illustrated in Table 2, ...', clause 'while the ATEs of the SMRAC are much higher, being ...'"
    quote: "while the ATEs of the SMRAC are much higher, being 0.379 mm, 0.323 mm, 0.318 mm, 0.375 mm, 0.331 mm, and 0.34 mm for Leg 1, Leg 2, Leg 3, Leg 4, Leg 5, and Leg 6, respectively"
  - id: ATE-percent
    what: ATE of the SMRAC as a percentage of the ATE of the DASCS, one per leg
    quantity: ratio
    unit: "%"
    values: ["383", "356", "321", "385", "397", "395"]
    expected_count: 6
    count_basis: "the sentence restates the six per-leg ATE lists of paragraph 4"
    location: "Section 4.2, paragraph 5, sentence 'In other words, the ATEs of SMRAC are 383%, ... of those of the DASCs.'"
    quote: "In other words, the ATEs of SMRAC are 383%, 356%, 321%, 385%, 397%, and 395% of those of the DASCs."
  - id: MTE-DASCS
    what: maximum tracking errors (MTE) of the DASCS, one per leg
    quantity: qe
    unit: mm
    values: ["3.0340", "3.0347", "3.3442", "3.2212", "2.93", "3.3394"]
    expected_count: 6
    count_basis: "'for the six actuator legs'"
    location: "Section 4.2, paragraph 5, sentence 'Finally, according to the simulation data obtained for the tracking errors, ... the maximum tracking errors (MTE) for the DASCs are ...'"
    quote: "the maximum tracking errors (MTE) for the DASCs are 3.0340 mm, 3.0347 mm, 3.3442 mm, 3.2212 mm, 2.93 mm, and 3.3394 mm for the six actuator legs"
  - id: MTE-SMRAC
    what: maximum tracking errors (MTE) of the SMRAC, one per leg
    quantity: qe
    unit: mm
    values: ["6.2", "6.1", "6.2", "5", "4.8", "6.3"]
    expected_count: 6
    count_basis: "the clause parallels the DASCs list 'for the six actuator legs'"
    location: "Section 4.2, paragraph 5, sentence 'Finally, ...', clause 'while the MTEs for the SMRAC are ...'"
    quote: "while the MTEs for the SMRAC are 6.2 mm, 6.1 mm, 6.2 mm, 5 mm, 4.8 mm, and 6.3 mm."

numbers:
  - id: omega
    what: natural frequency of the reference model (eq. 18), every leg
    value: "10"
    unit: rad/s
    location: "Section 4.2, paragraph 2, sentence 'For comparison purpose, the developed DASC Scheme (DASCS) and the traditional MRAC scheme (SMRAC) ...'"
    quote: '$\omega_i = 10$ rad/s; $\zeta_i = 1$, for $i = 1, 2, 3, \dots, 6$'
  - id: zeta
    what: damping ratio of the reference model (eq. 18), every leg
    value: "1"
    unit: "1"
    location: "Section 4.2, paragraph 2, sentence 'For comparison purpose, the developed DASC Scheme (DASCS) and the traditional MRAC scheme (SMRAC) ...'"
    quote: '$\omega_i = 10$ rad/s; $\zeta_i = 1$, for $i = 1, 2, 3, \dots, 6$'
  - id: circle_radius
    what: radius of the desired circle in the X-Y plane
    value: "0.1"
    unit: m
    location: "Section 4.2, paragraph 2, eq. (42)"
    quote: 'x(t) &= 0.1\cos(2\pi t) \quad (\text{m}) \\ y(t) &= 0.1\sin(2\pi t) \quad (\text{m})'
  - id: circle_height
    what: height z of the desired circle
    value: "0.5"
    unit: m
    location: "Section 4.2, paragraph 2, eq. (42)"
    quote: 'z(t) &= 0.5 \quad (\text{m})'
  - id: payload_mass
    what: mass of the payload applied suddenly
    value: "40"
    unit: kg
    location: "Section 4.2, paragraph 2, sentence 'To evaluate the adaptive ability of the above schemes, a 40 kg payload was suddenly applied ...'"
    quote: 'a 40 kg payload was suddenly applied at the center of the mass of the moving platform at time $t = 3$ s'
  - id: payload_time
    what: time the payload is applied
    value: "3"
    unit: s
    location: "Section 4.2, paragraph 2, sentence 'To evaluate the adaptive ability of the above schemes, a 40 kg payload was suddenly applied ...'"
    quote: 'a 40 kg payload was suddenly applied at the center of the mass of the moving platform at time $t = 3$ s'
  - id: payload_time_restated
    what: time of the payload change, restated
    value: "3"
    unit: s
    location: "Section 4.2, paragraph 5, sentence 'Regarding reaction to the sudden payload change at t = 3 s, ...'"
    quote: 'Regarding reaction to the sudden payload change at $t = 3$ s'
  - id: dascs_settling_duration
    what: time the DASCS takes after the payload to make the legs converge
    value: "5"
    unit: s
    location: "Section 4.2, paragraph 3, sentence 'We also observe that after the introduction of the sudden payload, the DASCS takes 5 s ...'"
    quote: 'after the introduction of the sudden payload, the DASCS takes 5 s to make the legs converge to their steady states while the SMRAC fails to do so'
  - id: dascs_steady_state_time
    what: time from which the DASCS leg trajectories are in the steady state
    value: "3.5"
    unit: s
    location: "Section 4.2, paragraph 5, sentence 'Regarding reaction to the sudden payload change at t = 3 s, the leg time trajectories with the DASCs enter the steady state after t ≥ 3.5 s ...'"
    quote: 'the leg time trajectories with the DASCs enter the steady state after $t \geq 3.5$ s while those with the SMRAC fail to reach the steady state'
  - id: pair_separation
    what: separation angle of the ball-joint pairs on each platform
    value: "120"
    unit: deg
    location: "Section 4.1, paragraph 2, sentence 'In addition, each pair of ball joints on the base and moving platform is distributed symmetrically with a separation angle of 120°.'"
    quote: 'distributed symmetrically with a separation angle of 120°'
  - id: joint_angle_step
    what: factor of (i - 1) in the joint angles of legs 1, 3, 5 (eq. 28), both platforms
    value: "60"
    unit: deg
    location: "Section 4.1, eq. (28)"
    quote: '\Lambda_i = 60(i-1) \text{ deg}; \lambda_i = 60(i-1) \text{ deg}, \text{ for } i = 1, 3, 5'
  - id: simmechanics_version
    what: version of SimMechanics used for the simulation
    value: "2019"
    unit: ""
    location: "Section 4.2, paragraph 1, sentence 'The computer simulation study is carried out using SimMechanics™, version 2019 ...'"
    quote: 'SimMechanics™, version 2019 which is one of the toolboxes in MATLAB-Simulink, version 19'
  - id: matlab_version
    what: version of MATLAB-Simulink used for the simulation
    value: "19"
    unit: ""
    location: "Section 4.2, paragraph 1, sentence 'The computer simulation study is carried out using SimMechanics™, version 2019 which is one of the toolboxes in MATLAB-Simulink, version 19.'"
    quote: 'SimMechanics™, version 2019 which is one of the toolboxes in MATLAB-Simulink, version 19'

# Statements about one quantity (`key`) made in different places. Each takes its value
# from a transcribed number (`ref`, optionally `scale`d and minus a `subtract`ed number)
# or, for a non-numeric reading, states it (`value`, with its own location and quote).
# Statements with the same key must agree; a disagreement is `major` when one of its
# statements says so (default `minor`).
statements:
  - id: settling-takes-5s
    key: dascs_settling_after_payload
    ref: numbers:dascs_settling_duration
    subject: "the synchronization errors of Figure 8, which paragraph 3 describes"
    reading: "'takes 5 s' after the payload: converged 5 s after the payload time"
    position: "ambiguous, not contradictory. The two sentences stand in paragraphs about different figures and signals (paragraph 3: the synchronization errors of Figure 8; paragraph 5: the leg trajectories of Figures 11-12), and those signals can settle at different times: ε_i (eq. 7) is a difference of two legs' scaled errors, in which a transient the legs share cancels only in part, and ε's own steady level is far below the legs' (Table 2, DASCS averages: ε 0.0021-0.0211 against q_e 0.083-0.099), so a transient already inside the legs' steady band can still be large against ε's. With no settling criterion stated (UNSTATED-settling-criterion), the text cannot tell whether 5 s and 0.5 s measure one thing; the parallel wording ('make the legs converge to their steady states', 'the leg time trajectories ... enter the steady state') suggests they do, which is why it is a finding at all. Minor: both say that the DASCS settles and the SMRAC does not; our claims dascs-settles-in-5s and dascs-settles-by-3p5s test each reading."
  - id: settling-from-3p5s
    key: dascs_settling_after_payload
    ref: numbers:dascs_steady_state_time
    subtract: numbers:payload_time
    subject: "the tracking errors of Figures 11-12, which paragraphs 4-5 describe"
    reading: "'after t ≥ 3.5 s' is an absolute time: converged 3.5 - 3 = 0.5 s after the payload"
  - id: payload-time-paragraph-2
    key: payload_time
    ref: numbers:payload_time
    reading: absolute time of the payload step
  - id: payload-time-paragraph-5
    key: payload_time
    ref: numbers:payload_time_restated
    reading: absolute time of the payload step
  - id: height-table1
    key: platform_height
    ref: table1:initial_height
    reading: height of the platform frame at the start (Table 1)
  - id: height-eq42
    key: platform_height
    ref: numbers:circle_height
    reading: height of the desired circle (eq. 42)
  - id: pair-separation-text
    key: pair_separation
    ref: numbers:pair_separation
    reading: angle between neighbouring joint pairs on one platform
  - id: pair-separation-eq28
    key: pair_separation
    ref: numbers:joint_angle_step
    scale: "2"
    reading: "eq. (28): Λ_3 - Λ_1 = 60(3-1) - 60(1-1) = 2 × 60 deg (likewise λ)"
  - id: alpha-axis-eq32
    key: axis_of_alpha
    value: z
    reading: "Z-Y-X Euler angles (α β γ) with the matrix of eq. (32) = Rz(α) Ry(β) Rx(γ): α turns about z"
    location: "Section 4.1, sentence 'If the orientation of the moving frame {A} ... is specified by Z-Y-X Euler angles (α β γ) ...' and eq. (32)"
    quote: 'specified by Z-Y-X Euler angles $(\alpha \ \beta \ \gamma)$'
  - id: alpha-axis-after-eq43
    key: axis_of_alpha
    value: x
    reading: "'α(t), β(t), γ(t) are rotations about the x(t), y(t), z(t) axes': α turns about x"
    location: "Section 4.2, paragraph 2, sentence after eq. (43) 'where α(t), β(t), γ(t) are rotations about the x(t), y(t), z(t) axes.'"
    quote: 'where $\alpha(t), \beta(t), \gamma(t)$ are rotations about the $x(t), y(t), z(t)$ axes'

# The same object printed in two places. `printed` and `reference` are compared with all
# whitespace removed; a reference that the paper does not print itself (a derivative) has
# no reference_quote.
restatements:
  - id: NOTATION-b-frame
    kind: internal
    severity: minor
    what: position vector of ball joint B_i in the base frame {B}
    printed: '\mathbf{b}_i^A'
    location: "Section 4.1, paragraph 3, sentence 'Referring to Figure 4, the position vectors a_i^A, b_i^A describe the position of the ball joints at A_i, B_i ...'"
    quote: 'the position vectors $\mathbf{a}_i^A$, $\mathbf{b}_i^A$ describe the position of the ball joints at A_i , B_i with reference to the moving frame $\{A\}$ and the stationary base frame $\{B\}$'
    reference: '\mathbf{b}_i^B'
    reference_location: "Section 4.1, eq. (27)"
    reference_quote: 'the position vector $\mathbf{b}_i^B = (b_{ix} \ b_{iy} \ b_{iz})^T$'
  - id: NOTATION-friction-argument
    kind: internal
    severity: minor
    what: friction term of the i-th subsystem
    printed: 'h_i(q)'
    location: "Section 3, sentence after eq. (10) 'As seen in (10), the i th subsystem not only contains ... namely n_i(q, q̇) + g_i(q) + h_i(q) ...'"
    quote: 'namely $n_i(q, \dot{q}) + g_i(q) + h_i(q)$ for the i th active joint'
    reference: 'h_i(\dot{q})'
    reference_location: "Section 3, eq. (10)"
    reference_quote: 'n_i(q, \dot{q}) + g_i(q) + h_i(\dot{q}) = T_i(t) \quad (10)'
  - id: NOTATION-joint-acceleration-index
    kind: internal
    severity: minor
    what: acceleration of active joint i in its own inertia term
    printed: 'm_{ii}(q)\ddot{q}_{ii}(t)'
    location: "Section 3, eqs. (10) and (12)"
    quote: 'm_{ii}(q)\ddot{q}_{ii}(t) + d_i(q, \dot{q}, \ddot{q}) = T_i(t) \quad (12)'
    reference: 'm_{ii}(q)\ddot{q}_{i}(t)'
    reference_location: "Section 3, eq. (10): the coupling sum of the same equation writes joint j's acceleration as q̈_j, so joint i's is q̈_i"
  - id: NOTATION-coupling-sum-limit
    kind: internal
    severity: minor
    what: upper limit of the coupling sum over the other active joints
    printed: '\sum_{\substack{j=1 \\ j \neq i}}^6'
    location: "Section 3, eqs. (10) and (11)"
    quote: 'd_i(q, \dot{q}, \ddot{q}) = \sum_{\substack{j=1 \\ j \neq i}}^6 m_{ij}(q)\ddot{q}_j(t)'
    reference: '\sum_{\substack{j=1 \\ j \neq i}}^n'
    reference_location: "Section 3, eq. (9) and the sentence before it: a manipulator with n active joints, q the n × 1 vector of joint displacement"
    reference_quote: 'q is the $n \times 1$ vector of joint displacement'
  - id: EQ-convergence-constant
    kind: equation
    severity: minor
    what: "X(t) = (r, ṙ) written out in the convergence argument"
    printed: 'e_i^*(t) + \beta \int_0^t e_i^*(w) dw \\ \dot{e}_i^*(t) + \beta e_i^*(t)'
    location: "Section 3, sentence after eq. (25) 'As a result, X(t) → 0 as t → ∞ results in [e_i^*(t) + β∫e_i^*; ė_i^*(t) + β e_i^*(t)] → 0 ...'"
    quote: 'e_i^*(t) + \beta \int_0^t e_i^*(w) dw \\ \dot{e}_i^*(t) + \beta e_i^*(t)'
    reference: 'e_i^*(t) + \alpha \int_0^t e_i^*(w) dw \\ \dot{e}_i^*(t) + \alpha e_i^*(t)'
    reference_location: "Section 3, eq. (14) r_i = e_i^* + α ∫ e_i^* and its time derivative (β is the coupling gain of eq. (8))"
  - id: EQ-barbalat-lemma
    kind: equation
    severity: major
    what: "Barbalat's lemma, on which the convergence ε_i → 0 rests and which is false as printed (f(t) = sin t is uniformly continuous with a bounded derivative and does not tend to 0)"
    printed: 'suppose that $f: [0, \infty] \rightarrow \mathbb{R}$ is uniformly continuous and its derivative is bounded. Then, $f(t) \rightarrow 0$ as $t \rightarrow \infty$ holds.'
    location: "Section 3, sentence 'From Barbalat's Lemma [36], suppose that f: [0, ∞] → R is uniformly continuous and its derivative is bounded. Then, f(t) → 0 as t → ∞ holds.'"
    quote: 'From Barbalat''s Lemma [36], suppose that $f: [0, \infty] \rightarrow \mathbb{R}$ is uniformly continuous and its derivative is bounded. Then, $f(t) \rightarrow 0$ as $t \rightarrow \infty$ holds.'
    reference: 'suppose that $f$ has a finite limit as $t \rightarrow \infty$ and $\dot{f}$ is uniformly continuous. Then, $\dot{f}(t) \rightarrow 0$ as $t \rightarrow \infty$.'
    reference_location: "Barbalat's lemma as usually stated (e.g. Slotine and Li, Applied Nonlinear Control, 1991, section on Barbalat's lemma); applied to ∫ε: ε → 0 needs ∫ε to converge and ε uniformly continuous"

# Indexed symbol families: the indices a passage names must lie in the family's range.
index_ranges:
  - id: INDEX-Delta-star
    kind: internal
    severity: minor
    family: 'Δ_k^* (targets of Δ_k in the Lyapunov function)'
    defined: [0, 5]
    defined_location: "Section 3, eqs. (17) and (23): Δ_0 ... Δ_5 and Q_0 (Δ_0 - Δ_0^*)^2 ... Q_5 (Δ_5 - Δ_5^*)^2"
    mentioned: [0, 6]
    location: "Section 3, sentence after eq. (23) 'where Δ_0^*, Δ_1^*, ..., Δ_6^* are function of time ...'"
    quote: 'where $\Delta_0^*, \Delta_1^*, \dots, \Delta_6^*$ are function of time'
  - id: INDEX-Q
    kind: internal
    severity: minor
    family: 'Q_k (weights of the Lyapunov function)'
    defined: [0, 5]
    defined_location: "Section 3, eq. (23)"
    mentioned: [0, 5]
    location: "Section 3, sentence after eq. (23) '... and Q_0, Q_1, ..., Q_5 are arbitrary positive scalar.'"
    quote: '$Q_0, Q_1, \dots, Q_5$ are arbitrary positive scalar'
