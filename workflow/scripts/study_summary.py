"""Adapter: a study's points table, claims shares, summary and figures (dascs_repro.studies.report)."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.studies.report import write_study_report

p = snakemake.params
# config/paper: the folder of the declared paper files
write_study_report(snakemake.config, p.study, Path(snakemake.input.paper[0]).parent,
                   snakemake.output)
