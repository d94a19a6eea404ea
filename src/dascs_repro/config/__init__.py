"""The configuration: ``loading`` (reading), ``schema_check`` (the schema) and
``validation`` (the checks it cannot express), ``overrides`` (scenario overrides),
``study_points`` (study points), ``resolve`` (the config of one run), ``plugins`` (loading,
checking and hashing a controller of one's own), ``motion_plan`` (the motion ahead of
a run, which a controller's prepare receives) and ``plant_draws`` (the Monte Carlo's
seeded plant variations).

May import: model, control (numpy only: validating a config imports no simulator; the
motion plan's nominal dynamics import it when a controller has prepare).
"""
