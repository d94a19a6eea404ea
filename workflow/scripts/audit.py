"""Adapter: the paper audit (see dascs_repro.audit)."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.audit import run_audit, write_audit
from dascs_repro.metrics import read_metrics
from dascs_repro.probe import read_probe

p = snakemake.params
metrics = {c: read_metrics(snakemake.input[c]) for c in p.controllers}
extra = {"literal_layout": read_probe(snakemake.input.probe)}
result = run_audit(Path("config/paper"), metrics, p.geometry, p.payload_time, extra)
write_audit(result, snakemake.output.json, snakemake.output.md, snakemake.output.claims)
