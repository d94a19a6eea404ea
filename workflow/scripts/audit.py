"""Adapter: the paper audit (see dascs_repro.audit)."""
import json
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.analysis.probe import read_probe
from dascs_repro.audit.comparison_claims import committed_comparison
from dascs_repro.audit.claims.runs import read_runs
from dascs_repro.audit.report import write_audit
from dascs_repro.audit.runner import run_audit

p = snakemake.params
runs, run_configs = read_runs(p.runs, snakemake.input.metrics, snakemake.input.meta)
extra = {"literal_layout": read_probe(snakemake.input.probe),
         "calibration": json.loads(Path(snakemake.input.calibration).read_text())}
if snakemake.input.comparison:
    extra["comparison"] = committed_comparison(p.config, snakemake.input.comparison[0])
result = run_audit(Path("config/paper"), runs, run_configs, p.metrics, extra)
write_audit(result, snakemake.output.json, snakemake.output.md, snakemake.output.claims)
