"""Searches over the config: the robust objective (``objective``), one search harness
(``harness``: progress and checkpoint; ``executors``), the gain tuning (``tuning``), the
calibration (``calibration``, what it varies ``calibration_space``) and its margin check
(``calibration_margin``), the stability margins (``stability_margins``) and the fair
comparison (``comparison``, its local refinement ``refinement``).

May import: config, run, analysis, outputs.
"""
