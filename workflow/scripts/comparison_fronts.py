"""Adapter: the comparison's fronts and matched table from its committed table
(dascs_repro.outputs.comparison_figure)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from pathlib import Path

import pandas as pd

from dascs_repro.outputs.comparison_figure import write_comparison_outputs

p = snakemake.params
write_comparison_outputs(pd.read_csv(snakemake.input[0]), p.delay_margins,
                         Path(snakemake.output.png).parent, p.verdicts, p.gain_margins)
