"""Adapter: one scenario x controller run (see dascs_repro.simulate)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.simulate import run_closed_loop, write_run

series, meta = run_closed_loop(snakemake.params.run_config)
write_run(series, meta, snakemake.output.series, snakemake.output.meta)
print(f"wall time {meta['wall_time_s']:.2f} s, {meta['solver_statistics']}", file=sys.stderr)
