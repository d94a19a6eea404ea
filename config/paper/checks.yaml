# What the audit compares (dascs_repro.audit.paper.consistency, .unit_readings, .physics,
# .conditions). Only the rules live here; the numbers come from table1.yaml, table2.csv
# and text_claims.yaml.
# References: table1:<key>, numbers:<id>, lists:<id>, table2:<quantity>:<column>.

# Each text list must equal a Table 2 column, row by row. A value printed with fewer
# decimals than the table counts as equal when it is the table value rounded half-up.
text_vs_table:
  - {list: ASE-DASCS, column: DASCS_mean, rows: [eps1, eps2, eps3, eps4, eps5, eps6]}
  - {list: ASE-SMRAC, column: SMRAC_mean, rows: [eps1, eps2, eps3, eps4, eps5, eps6]}
  - {list: ATE-DASCS, column: DASCS_mean, rows: [qe1, qe2, qe3, qe4, qe5, qe6]}
  - {list: ATE-SMRAC, column: SMRAC_mean, rows: [qe1, qe2, qe3, qe4, qe5, qe6]}
  - {list: MTE-DASCS, column: DASCS_max, rows: [qe1, qe2, qe3, qe4, qe5, qe6]}
  - {list: MTE-SMRAC, column: SMRAC_max, rows: [qe1, qe2, qe3, qe4, qe5, qe6]}

# Printed numbers the text derives from the table, recomputed as
# scale * numerator / denominator and rounded by the candidate rule that reproduces the
# most printed values (the paper's own rule). `alternatives` are the text lists tried,
# leg by leg and also shifted by a power of ten, to explain a value the table does not
# reproduce.
derived:
  - id: ATE-percent
    list: ATE-percent
    numerator: {column: SMRAC_mean, rows: [qe1, qe2, qe3, qe4, qe5, qe6]}
    denominator: {column: DASCS_mean, rows: [qe1, qe2, qe3, qe4, qe5, qe6]}
    scale: "100"
    rounding_candidates: [half_up, floor]
    alternatives: {numerator: ATE-SMRAC, denominator: ATE-DASCS}

# Equal values within one column of Table 2 (or one text list) are suspicious only when
# printed with many significant digits: two 2-digit values agree by chance often.
duplicates:
  min_significant_digits: 4
  columns: [SMRAC_max, DASCS_max, SMRAC_mean, DASCS_mean]

# A leg's value far from its other five legs' in one Table 2 column and row kind: the six
# legs are alike (Table 1), so on the circle their errors differ by the motion alone
# (elsewhere in Table 2 a leg is 0.38-1.78 of the others' mean). Below 1/factor or above
# factor times that mean is suspicious (a misprint or an unstated asymmetry), not an
# inconsistency.
leg_outliers:
  factor: 4
  columns: [SMRAC_max, DASCS_max, SMRAC_mean, DASCS_mean]
  rows:
    q_e: [qe1, qe2, qe3, qe4, qe5, qe6]
    eps: [eps1, eps2, eps3, eps4, eps5, eps6]

# Dimension of each printed unit, and of each quantity by the paper's own definitions.
units:
  printed:
    "mm": length
    "m": length
    "%": dimensionless
  quantities:
    X: {dimension: length, basis: "platform position error (eq. 31)"}
    Y: {dimension: length, basis: "platform position error (eq. 31)"}
    Z: {dimension: length, basis: "platform position error (eq. 31)"}
    qe: {dimension: length, basis: "q_e = q_d - q, a leg-length error (eq. 6)"}
    eps:
      dimension: dimensionless
      basis: "ε_i = p_i q_ei - p_(i+1) q_e(i+1) with p_i = 1/q_di (eq. 7): length over length"
      reading: "the printed numbers are meaningful only as q_e in mm over q_d in m, i.e. 1000·ε; the claims compare them with our 1000·ε (unit '1e-3'). Minor: the paper's comparisons of DASCS with SMRAC are ratios, which no unit changes, and the scale can be recovered (the readings below)"
      severity: minor
    ratio: {dimension: dimensionless, basis: "a ratio of two tracking errors"}

# What the printed ε "mm" can mean. By eq. (7), |ε_i| <= |q_ei|/q_di + |q_e(i+1)|/q_d(i+1),
# so each reading bounds ε_i by the errors a, b (Table 2, same column) of the two legs
# it couples (eq. 7: ε_6 couples legs 6 and 1). The bound holds for the max and the
# mean of |.| alike (triangle inequality). L is the shortest desired leg (m) on the
# circle of eq. (42). A Table 2 value above its bound refutes the reading.
unit_readings:
  id: UNIT-eps-reading
  location: "Section 4.2, Table 2, rows ε_1 ... ε_6 against rows q_e1 ... q_e6"
  rows: [eps1, eps2, eps3, eps4, eps5, eps6]
  legs: [[qe1, qe2], [qe2, qe3], [qe3, qe4], [qe4, qe5], [qe5, qe6], [qe6, qe1]]
  columns: [SMRAC_max, DASCS_max, SMRAC_mean, DASCS_mean]
  readings:
    - {name: "a difference of the two legs' errors in mm, q_ei - q_e(i+1)", bound: "a + b"}
    - {name: "1000·ε, q_e in mm over q_d in m", bound: "(a + b) / L"}
  circle: {radius: numbers:circle_radius, height: numbers:circle_height}

# Physical parameters of Table 1 recomputed from others; the printed value must equal the
# formula rounded half-up to the printed decimals.
physics:
  - id: PHYS-platform-Izz
    what: "Izz of a uniform thin disk of the platform's mass and radius"
    formula: "m * r**2 / 2"
    inputs: {m: table1:platform_mass, r: table1:platform_radius}
    printed: table1:platform_Izz
  - id: PHYS-platform-Ixx
    what: "Ixx of a uniform thin disk of the platform's mass and radius"
    formula: "m * r**2 / 4"
    inputs: {m: table1:platform_mass, r: table1:platform_radius}
    printed: table1:platform_Ixx
  - id: PHYS-platform-Iyy
    what: "Iyy of a uniform thin disk of the platform's mass and radius"
    formula: "m * r**2 / 4"
    inputs: {m: table1:platform_mass, r: table1:platform_radius}
    printed: table1:platform_Iyy

# Our runs' set-up against the paper's (reported with every claim verdict, never a
# finding of the paper): run-config key (dotted path into results/sim/{scenario}/
# {controller}.json `run_config`; a number indexes a list) -> the paper's value.
setup:
  plant.geometry.base_radius: table1:base_radius
  plant.geometry.platform_radius: table1:platform_radius
  plant.geometry.home_height: table1:initial_height
  plant.geometry.base_offset_angle_deg: table1:base_offset_angle
  plant.geometry.platform_offset_angle_deg: table1:platform_offset_angle
  plant.platform.mass: table1:platform_mass
  plant.platform.inertia.0: table1:platform_Ixx
  plant.platform.inertia.1: table1:platform_Iyy
  plant.platform.inertia.2: table1:platform_Izz
  plant.leg.cylinder_mass: table1:leg_cylinder_mass
  common_gains.reference_model.omega: numbers:omega
  common_gains.reference_model.zeta: numbers:zeta
  trajectory.radius: numbers:circle_radius
  trajectory.center.2: numbers:circle_height
  payload.mass: numbers:payload_mass
  payload.time: numbers:payload_time
