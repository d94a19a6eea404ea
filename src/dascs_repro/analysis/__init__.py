"""Numbers from runs: the Table 2 metrics of a time series (``metrics``; its rows and
units in ``quantities``) and its control
effort (``effort_metrics``), when each leg's maximum occurs (``maxima_timing``), the
whole-run verdict of a margin run (``run_verdict``), a
run measured from its files and study batches simulated
and measured (``measure``), probe runs whose failure is the finding (``probe``), and the
fair comparison's fronts and matched margins (``fronts``), its verdicts as claims
(``comparison_claims``; the committed run's path in ``record_paths``), what a rerun of it changed (``comparison_diff``) and over plant draws as win rates with intervals (``win_rates``), their tables per level and pair (``verdict_tables``); the frequency domain as an independent check of the margins:
the leg-space transfer matrix, its modes and RGA (``frequency``), the plant as the
solver steps it (``solver_step``), the sampled fixed-gain loop's margins
(``loop_margins``), the controllers it covers by type (``frequency_families``), the
adaptive ones frozen at a run's gains (``frozen_gains``), the report over poses and
payloads (``frequency_report``) and its comparison with the time-domain margins of the
committed comparison (``margin_comparison``); the margins against the solver step
(``step_margins``) and the rule judging a number's convergence in the step
(``convergence``).

May import: run (and what it imports).
"""
