"""Adapter: the calibration against the paper's Table 2 (see dascs_repro.search.calibration)."""
import sys
from pathlib import Path

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.outputs.table2 import read_paper_table2
from dascs_repro.run.output_capture import output_to
from dascs_repro.search.calibration import calibrate, write_calibration

out = Path(snakemake.output[0])
with output_to(sys.stderr):  # progress (`tail -f` the log) and failing samples' solver output
    # finished evaluations are kept beside the output: a rerun after an interruption
    # continues where it stopped
    result = calibrate(snakemake.params.config, read_paper_table2(snakemake.input.paper),
                       workers=snakemake.threads, checkpoint=out.with_suffix(".evaluations.jsonl"))
write_calibration(result, out)
