"""Adapter: the paper audit (see dascs_repro.audit)."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.audit import run_audit, write_audit
from dascs_repro.metrics import read_metrics

groups = {"paper": {}, "literal": {}}
for key, path in snakemake.input.items():
    group, _, controller = key.partition("__")
    if group in groups:
        groups[group][controller] = read_metrics(path)
extra = {"literal_layout": groups["literal"]} if groups["literal"] else None
result = run_audit(Path("config/paper"), groups["paper"], snakemake.params.geometry,
                   snakemake.params.payload_time, extra)
write_audit(result, snakemake.output.json, snakemake.output.md)
