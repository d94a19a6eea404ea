"""Numbers from runs: the Table 2 metrics of a time series, a run measured from its files,
study batches simulated and measured, probe runs whose failure is the finding, and the
fair comparison's fronts and its verdicts as claims.

May import: run (and what it imports).
"""
