"""Adapter: fresh metrics vs tests/baselines (see dascs_repro.pipeline.baselines); fails on a violation."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.pipeline.baselines import compare_baselines, format_comparison

p = snakemake.params
comparison = compare_baselines(p.config, p.metrics_dir, p.sim_dir, p.baselines_dir)
report = format_comparison(comparison)
print(report)
print(report, file=sys.stderr)
Path(snakemake.output[0]).write_text(report + "\n")
sys.exit(0 if comparison.passed else 1)
