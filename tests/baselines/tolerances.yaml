# Tolerances of `dascs-repro baselines compare` (docs/baselines.md). Hand-edited, reviewed.
#
# A value passes if |now - baseline| <= abs + rel * |baseline|, in the unit of its row
# (mm for X Y Z qe1..qe6, 1e-3 for eps1..eps6, s for settling_time). NaN matches NaN
# only. `unit` and `settled` are compared exactly and need no entry. Every
# (quantity, statistic) of the metrics must be covered by exactly one entry below.
#
# How the numbers were chosen. Measured 2026-12-13 on scenario `paper`, both controllers
# (180 values per run), for two gain sets: A = initial_gains k0 1.0e4, k1 350 (the config
# before retuning) and B = k0 11133, k1 354 (after). docs/baselines.md "Measured spread"
# has the commands and the full tables. Largest change against the default run:
#   rerun, same machine (Snakemake and a plain Python process) ... bit-identical (A, B)
#   OPENBLAS_NUM_THREADS=1 ...................................... bit-identical (A, B)
#   numpy dispatch of an AVX2-only CPU (NPY_DISABLE_CPU_FEATURES) bit-identical (A, B)
#   Exudyn's AVX2 build (EXUDYN_MODULE=fast) ............ max rel 4.7e-12 (rounding)
#   Exudyn parallel.numberOfThreads = 2 ................. max rel 7.1e-12 (rounding; and
#                                  not reproducible from run to run, so the pipeline keeps 1)
#   solver.newton_relative_tolerance 1e-8 -> 1e-9, or full Newton (modified_newton: false):
#   the Newton-termination error of the default solve, by far the largest (max of A, B):
#                 peak (max_abs*)            average (mean_abs*, rms*)
#     pose X-Z    rel 3.84e-8 (5.8e-7 mm)    rel 8.47e-9 (1.6e-8 mm)
#     legs qe     rel 2.44e-8 (1.8e-7 mm)    rel 2.92e-9 (6.0e-9 mm)
#     sync eps    rel 3.05e-8 (3.5e-7)       rel 6.85e-9 (3.5e-8)      (eps in 1e-3)
#     settling_time: unchanged in every variant.
# Rounding-level changes (another CPU, BLAS, libm, thread count) stay near 1e-11: the
# closed loop does not amplify them. They can reach the Newton-termination level only by
# flipping the iteration count of some step, which the Newton variants bound. The spread
# of a group moved by up to 2.5x between gain sets A and B, hence the margin. Rule:
# rel = 50 x the largest measured relative spread of the group, rounded up to 1, 2 or 5
# x 10^n; abs = the same number in the unit of the row, a floor for values near zero.
# A real change is far above: the retuning A -> B (k0 +11 %, k1 +1 %) moved all 270
# peak/average values by 1.8e-4 to 7.0e-2 relative, 160 to 1.2e5 times their tolerance.

quantity_groups:
  pose: [X, Y, Z]
  leg: [qe1, qe2, qe3, qe4, qe5, qe6]
  sync: [eps1, eps2, eps3, eps4, eps5, eps6]

statistic_groups:
  peak: [max_abs, max_abs_before, max_abs_after, tail_envelope]
  average: [mean_abs, rms, mean_abs_before, rms_before, mean_abs_after, rms_after]
  settling: [settling_time, settling_time_abs, t_max]
  band: [absolute_band]
  trend: [tail_ratio]

tolerances:
  - {quantities: pose, statistics: peak, rel: 2.0e-6, abs: 2.0e-6}     # 50 x 3.84e-8
  - {quantities: leg, statistics: peak, rel: 2.0e-6, abs: 2.0e-6}      # 50 x 2.44e-8
  - {quantities: sync, statistics: peak, rel: 2.0e-6, abs: 2.0e-6}     # 50 x 3.05e-8
  - {quantities: pose, statistics: average, rel: 5.0e-7, abs: 5.0e-7}  # 50 x 8.47e-9
  - {quantities: leg, statistics: average, rel: 2.0e-7, abs: 2.0e-7}   # 50 x 2.92e-9
  - {quantities: sync, statistics: average, rel: 5.0e-7, abs: 5.0e-7}  # 50 x 6.85e-9
  # settling_time lies on the control-sample grid (0.001 s in the default scenarios) and
  # did not move; a threshold crossing can still shift it by one sample when the error
  # sits on the band edge at a sample. One sample plus half a sample for the rounding
  # of k * sample_period.
  - {quantities: [pose, leg, sync], statistics: settling, rel: 0.0, abs: 1.5e-3}
  # Columns added 2026-12-16 (issue #18), measured the same way with the Newton
  # variant of tests/test_solver_accuracy.py (relative tolerance 1e-11), gains B, both
  # controllers. t_max, settling_time_abs, t_max_phase, settled_abs: unchanged. t_max
  # lies on the sample grid and shares the settling tolerance; it would move by more
  # only if two separate peaks were equal to within the peak tolerance, and then the
  # violation says that the time of the maximum is not determined. tail_envelope (a
  # peak: the max over the last envelope window) moved by at most 4.5e-9 mm / 3.5e-9
  # (rel 1.8e-7: the envelope is 10-100 x smaller than the run's maximum), inside the
  # peak group's floor above. absolute_band comes from the config's band and the desired
  # leg lengths (inverse kinematics of the trajectory), which no solver setting moves:
  # unchanged, so rounding only.
  - {quantities: [pose, leg, sync], statistics: band, rel: 1.0e-12, abs: 1.0e-12}
  # tail_ratio = exp(b (c_K - c_1)), b the least-squares slope of the log envelope: it
  # moved by at most rel 1.7e-7 (abs 1.1e-7). 50 x 1.7e-7 = 8.4e-6, rounded up. (A
  # relative change d of every envelope moves it by less than 3 d: (K - 1) sum|x_k| /
  # sum x_k^2 < 3 for K centred windows x_k.)
  - {quantities: [pose, leg, sync], statistics: trend, rel: 1.0e-5, abs: 1.0e-5}
