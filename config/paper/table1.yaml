# Table 1 of the paper, transcribed exactly as printed (labels, values and units as
# strings; the label spacing "Platform radius(m)" and "kg*m ²" are the paper's).
# `key` is our name for the row; the other readers of this file use only `key` and
# `value`. Checked cell by cell against the paper in tests/test_audit_paper_data.py.
caption: "Table 1. Parameters of the 6-DOF CKCM manipulator."
location: "Section 4.2, Table 1"
rows:
  - {key: base_radius, label: "Base radius (m)", value: "0.36", unit: "m"}
  - {key: platform_radius, label: "Platform radius(m)", value: "0.27", unit: "m"}
  - {key: initial_height, label: "Initial height (m)", value: "0.5", unit: "m"}
  - {key: base_offset_angle, label: "Base offset angle (deg)", value: "2.5", unit: "deg"}
  - {key: platform_offset_angle, label: "Platform offset angle (deg)", value: "10", unit: "deg"}
  - {key: platform_mass, label: "Mass of the platform (kg)", value: "4.92", unit: "kg"}
  - {key: leg_cylinder_mass, label: "Mass of the leg cylinder (kg)", value: "10.29", unit: "kg"}
  - {key: platform_Ixx, label: "Inertia coefficient of the platform, I_{xx} (kg*m ²)", value: "0.09", unit: "kg*m ²"}
  - {key: platform_Iyy, label: "Inertia coefficient of the platform, I_{yy} (kg*m ²)", value: "0.09", unit: "kg*m ²"}
  - {key: platform_Izz, label: "Inertia coefficient of the platform, I_{zz} (kg*m ²)", value: "0.18", unit: "kg*m ²"}
