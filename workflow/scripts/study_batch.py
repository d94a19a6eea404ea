"""Adapter: a batch of a study's runs, each simulated and measured (dascs_repro.execution)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.execution import run_metrics, simulate_to_files
from dascs_repro.metrics import write_metrics
from dascs_repro.output_capture import output_to

files = iter(snakemake.output)
with output_to(sys.stderr):  # a diverging point's solver messages go to the job's log
    for rc in snakemake.params.run_configs:
        series_path, meta_path, metrics_path = next(files), next(files), next(files)
        series, meta = simulate_to_files(rc, series_path, meta_path, log=sys.stderr)
        write_metrics(run_metrics(series, meta, snakemake.params.metrics), metrics_path)
