"""Adapter: results/summary.md, the front page's numbers (dascs_repro.pipeline.front_page)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.pipeline.front_page import write_summary

p = snakemake.params
write_summary(dict(zip(p.scenarios, snakemake.input.tables)), snakemake.input.audit,
              snakemake.input.claims, snakemake.output[0])
