"""Searches over the config: the robust objective (``objective``), one search harness
(``harness``: progress and checkpoint; ``executors``), the gain tuning (``tuning``), the
calibration (``calibration``, what it varies ``calibration_space``), its margin check
(``calibration_margin``), its profiles (``calibration_profile``) and how its fits agree
(``calibration_spread``), the stability margins (``stability_margins``, where their
bisections start ``margin_starts``), the fair
comparison (``comparison``, its config check ``comparison_config``, its local refinement
``refinement``; under equal effort the budget rule ``effort``, the multistart
``multistart`` and its phase ``equal_effort``), the solver-step convergence of
metrics and margins (``step_convergence``) and the verdicts over plants: each pick of a
comparison run on scenarios and Monte Carlo draws (``verdicts``).

May import: config, run, analysis, outputs.
"""
