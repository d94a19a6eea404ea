"""Studies: a base scenario varied over points (``plan``: planned before the DAG is
built), and each study's points table, claim shares and summary (``summary``), figures
(``figures``) and outputs written from its runs' files (``report``).

May import: config, run, analysis, outputs, audit.
"""
