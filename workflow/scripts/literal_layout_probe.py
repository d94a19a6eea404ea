"""Adapter: the paper scenario on the literal reading of eqs. (28)-(29) (dascs_repro.probe).

The runs are expected to fail: Exudyn's "DYNAMIC SOLVER FAILED" output goes to the job's
log (dascs_repro.output_capture), and the console gets one line saying what happened.
"""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.output_capture import output_to
from dascs_repro.probe import probe_run, probe_summary, write_probe

p = snakemake.params
with output_to(sys.stderr):
    outcomes = {c: probe_run(rc, p.metrics) for c, rc in p.run_configs.items()}
write_probe(outcomes, snakemake.output[0])
print(probe_summary(outcomes, snakemake.log[0]), file=sys.__stderr__)
