"""Adapter: Table 2 metrics of one run (see dascs_repro.metrics)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

import pandas as pd

from dascs_repro.metrics import compute_metrics, write_metrics

p = snakemake.params
series = pd.read_csv(snakemake.input.series)
write_metrics(compute_metrics(series, p.payload_time, **p.metrics), snakemake.output[0])
