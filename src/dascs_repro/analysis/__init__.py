"""Numbers from runs: the Table 2 metrics of a time series (``metrics``) and its control
effort (``effort_metrics``), a run measured from its files and study batches simulated
and measured (``measure``), probe runs whose failure is the finding (``probe``), and the
fair comparison's fronts and matched margins (``fronts``) and its verdicts as claims
(``comparison_claims``).

May import: run (and what it imports).
"""
