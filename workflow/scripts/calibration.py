"""Adapter: the calibration against the paper's Table 2 (see dascs_repro.calibration)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.calibration import calibrate, write_calibration
from dascs_repro.output_capture import output_to
from dascs_repro.tables import read_paper_table2

with output_to(sys.stderr):  # progress (`tail -f` the log) and failing samples' solver output
    result = calibrate(snakemake.config, read_paper_table2(snakemake.input.paper),
                       workers=snakemake.threads)
write_calibration(result, snakemake.output[0])
