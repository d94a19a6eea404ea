"""Adapter: the paper audit (see dascs_repro.audit)."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.audit.claims.runs import read_runs
from dascs_repro.audit.runner import audit_files

i, p = snakemake.input, snakemake.params
runs, run_configs = read_runs(p.runs, i.metrics, i.meta)
# config/paper: the folder of the declared paper files
audit_files(Path(i.paper[0]).parent, runs, run_configs, p.metrics,
            (snakemake.output.json, snakemake.output.md, snakemake.output.claims),
            probe=i.probe, calibration=i.calibration,
            comparison=i.comparison[0] if i.comparison else None, settings=p.config)
