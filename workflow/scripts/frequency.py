"""Adapter: the frequency-domain check (dascs_repro.outputs.frequency_check), a line in
the log as each part ends."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

import time

from dascs_repro.outputs.frequency_check import summary_lines, write_frequency_check

START = time.perf_counter()


def _progress(part, done, total):
    minutes = (time.perf_counter() - START) / 60
    print(f"[{minutes:5.1f} min] {part}: {done}/{total}", file=sys.stderr, flush=True)


p = snakemake.params
report, _ = write_frequency_check(snakemake.config, snakemake.output.json,
                                  snakemake.input.front, n_poses=p.poses,
                                  progress=_progress, sim=p.sim)
print("\n".join(summary_lines(report)), file=sys.stderr)
