"""Adapter: one scenario x controller run (see dascs_repro.execution)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.execution import simulate_to_files
from dascs_repro.simulate import SimulationError

try:
    simulate_to_files(snakemake.params.run_config, snakemake.output.series,
                      snakemake.output.meta, log=sys.stderr)
except SimulationError as err:
    # The traceback goes to the job's log; the cause also goes to the console, beside
    # Snakemake's "Error in rule simulate", so a failed run of a sweep is readable there.
    print(f"SimulationError: {err}", file=sys.__stderr__)
    raise
