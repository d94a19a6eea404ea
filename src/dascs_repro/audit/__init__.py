"""The audit of the paper: its numbers and equations checked against each other
(``paper``), its claims tested on our runs (``claims``), and the report (``report``), run
by ``runner``; beside them the paper as data (``paper_data``, its schemas ``schema``), the
records the audit produces (``records``), the calibration record as quoted
(``calibration_record``), the fair comparison's verdicts as claims
(``comparison_claims``) and the paper's sentences about Figures 8-14 beside our figures
(``figure_descriptions``).

May import: model, control, analysis, outputs.
"""
