# What the audit compares (dascs_repro.audit.consistency, .physics, .claims). Only
# the rules live here; the numbers come from table1.yaml, table2.csv and text_claims.yaml.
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
      reading: "the printed numbers are meaningful only as q_e in mm over q_d in m, i.e. 1000·ε; the claims compare them with our 1000·ε (unit '1e-3')"
    ratio: {dimension: dimensionless, basis: "a ratio of two tracking errors"}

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

# Our pipeline's geometry config (keys) against the paper (Table 1 entries).
setup:
  geometry:
    base_radius: table1:base_radius
    platform_radius: table1:platform_radius
    home_height: table1:initial_height
    base_offset_angle_deg: table1:base_offset_angle
    platform_offset_angle_deg: table1:platform_offset_angle
  payload_time: numbers:payload_time
