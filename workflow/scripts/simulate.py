"""Adapter: one scenario x controller run (see dascs_repro.simulate)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.simulate import SimulationError, run_closed_loop, write_run

try:
    series, meta = run_closed_loop(snakemake.params.run_config)
except SimulationError as err:
    # The traceback goes to the job's log; the cause also goes to the console, beside
    # Snakemake's "Error in rule simulate", so a failed run of a sweep is readable there.
    print(f"SimulationError: {err}", file=sys.__stderr__)
    raise
write_run(series, meta, snakemake.output.series, snakemake.output.meta)
print(f"wall time {meta['wall_time_s']:.2f} s, {meta['solver_statistics']}", file=sys.stderr)
