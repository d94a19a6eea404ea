"""Adapter: results/studies/summary.md, a line per study (dascs_repro.pipeline.studies_overview)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.pipeline.studies_overview import write_studies_summary

p = snakemake.params
write_studies_summary(dict(zip(p.studies, snakemake.input.points)),
                      dict(zip(p.studies, snakemake.input.claims)), p.descriptions,
                      p.fingerprint, snakemake.output[0])
