"""Adapter: the paper scenario on the literal reading of eqs. (28)-(29)
(dascs_repro.analysis.probe).

The runs are expected to fail: what they print goes to the job's log (Exudyn's failure
banner is silenced; the record names each failure), and the console gets one line saying
what happened.
"""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.analysis.probe import probe_summary, run_probes, write_probe

outcomes = run_probes(snakemake.params.run_configs, snakemake.params.metrics, sys.stderr)
write_probe(outcomes, snakemake.output[0])
print(probe_summary(outcomes, snakemake.log[0]), file=sys.__stderr__)
