"""Adapter: article/article.pdf and its data file (dascs_repro.pipeline.article_pdf)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.pipeline.article_data import HEADLINE
from dascs_repro.pipeline.article_pdf import build_article

i, p = snakemake.input, snakemake.params  # noqa: F821
build_article(snakemake.output.pdf, snakemake.output.data, i.template,  # noqa: F821
              scenario=HEADLINE, table2=i.table2, claims_json=i.claims, audit_json=i.audit,
              figures=list(i.figures), metadata_yaml=i.metadata,
              calibrations=dict(zip(p.calibration_names, i.calibrations)),
              compared_with_paper=p.compared_with_paper,
              animation={"still": i.still, **p.animation})
