"""Adapter: the frequency-domain check (dascs_repro.outputs.frequency_check), progress in
the log."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.outputs.frequency_check import summary_lines, write_frequency_check
from dascs_repro.search.harness import Progress

p = snakemake.params
report, _ = write_frequency_check(snakemake.config, snakemake.output.json,
                                  snakemake.input.front, n_poses=p.poses,
                                  progress=Progress(), sim=p.sim)
print("\n".join(summary_lines(report)), file=sys.stderr)
