"""Adapter: Table 2 metrics and the control effort of one run (see
dascs_repro.analysis.measure)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.analysis.measure import measure_to_file

measure_to_file(snakemake.input.series, snakemake.input.meta, snakemake.params.metrics,
                snakemake.output.metrics, snakemake.output.effort)
