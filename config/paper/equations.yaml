# Equations of the paper that follow from earlier ones, as algebraic identities the audit
# checks numerically (random positive values for every symbol, both sides compared).
#
# `printed`: the equation as printed, in plain arithmetic (symbols spelled out: Delta1 for
# Δ_1, rd/rdd for ṙ/r̈, es/esd/Ies for e*, ė*, ∫e*). `reference`: the same quantity derived
# from the equations named in `derivation`, after the `definitions` (evaluated in order).
# `corrected` (optional): the printed form with the slip fixed; the audit requires it to
# equal the reference. A value may be a scalar expression or a matrix (list of rows); a
# matrix is compared entry by entry. `quote` is the printed LaTeX, for the reader and for
# tests/test_audit_paper_data.py.
identities:
  - id: EQ16-error-equation
    kind: equation
    severity: major
    location: "Section 3, eq. (16)"
    what: "r̈ from the error equation (16), solved for r̈"
    derivation: "eq. (12) m q̈ + d = T with q = u - r (eq. 14), so q̈ = ü - r̈, and T of eq. (15)"
    quote: 'm\ddot{r}(t) + k_1(t)\dot{r}(t) + k_0(t)r(t) = d - f(t) - a(t)u(t) - b(t)\dot{u}(t) + (m - c)\ddot{u}(t)'
    definitions:
      T: "f + k0*r + k1*rd + a*u + b*ud + c*udd"
    printed: "(d - f - a*u - b*ud + (m - c)*udd - k1*rd - k0*r) / m"
    reference: "udd + (d - T) / m"
  - id: EQ17-state-space
    kind: equation
    severity: major
    location: "Section 3, eq. (17) and the definitions of Δ_0 ... Δ_5 below it"
    what: "second row of eq. (17): r̈ in terms of the Δ_k"
    derivation: "eq. (16) divided by m"
    quote: '\Delta_1 = \frac{k_0}{m}$; $\Delta_2 = \frac{k_1}{m}$; $\Delta_0 = \frac{d-f}{m}$; $\Delta_3 = \frac{-a}{m}$; $\Delta_4 = \frac{-b}{m}$; $\Delta_5 = \frac{(m-c)}{m}$'
    definitions:
      Delta0: "(d - f) / m"
      Delta1: "k0 / m"
      Delta2: "k1 / m"
      Delta3: "-a / m"
      Delta4: "-b / m"
      Delta5: "(m - c) / m"
    printed: "-Delta1*r - Delta2*rd + Delta0 + Delta3*u + Delta4*ud + Delta5*udd"
    reference: "(d - f - a*u - b*ud + (m - c)*udd - k1*rd - k0*r) / m"
  - id: EQ22-X-coefficient
    kind: equation
    severity: minor
    location: "Section 3, eq. (22), the matrix multiplying X(t)"
    what: "coefficient matrix of X(t) in the adaptation-error equation (22)"
    derivation: "E = X_m - X (eq. 21); Ė = D X_m - A X - (forcing) = D E + (D - A) X - (forcing), with D of eq. (19) and A the matrix of eq. (17)"
    quote: '\begin{pmatrix} 0 & 1 \\ \Delta_1 - D_1 & \Delta_1 - D_1 \end{pmatrix} X(t)'
    definitions:
      D11: "0"
      D12: "1"
      D21: "-D1"
      D22: "-D2"
      A11: "0"
      A12: "1"
      A21: "-Delta1"
      A22: "-Delta2"
    printed: [["0", "1"], ["Delta1 - D1", "Delta1 - D1"]]
    reference: [["D11 - A11", "D12 - A12"], ["D21 - A21", "D22 - A22"]]
    corrected: [["0", "0"], ["Delta1 - D1", "Delta2 - D2"]]
  - id: EQ-feedback-term
    kind: equation
    severity: minor
    location: "Section 3, second bullet after eq. (25), 'The second term τ_i^fb(t) = ... represents the PID feedback controller'"
    what: "expansion of the feedback term k_0 r + k_1 ṙ of eq. (15) in e*"
    derivation: "r = e* + α ∫e* (eq. 14), so ṙ = ė* + α e*"
    quote: '\tau_i^{fb}(t) = [k_{0i}(t)r_i(t) + k_{1i}(t)\dot{r}_i(t)] = [k_{0i}(t) + \alpha]e_i^*(t) + \alpha k_{0i}(t) \int_0^t e_i^*(w) dw + k_{1i}(t)\dot{e}_i^*(t)'
    definitions:
      r: "es + alpha*Ies"
      rd: "esd + alpha*es"
    printed: "(k0 + alpha)*es + alpha*k0*Ies + k1*esd"
    reference: "k0*r + k1*rd"
    corrected: "(k0 + alpha*k1)*es + alpha*k0*Ies + k1*esd"
