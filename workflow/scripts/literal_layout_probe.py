"""Adapter: the paper scenario on the literal reading of eqs. (28)-(29) (dascs_repro.probe)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.probe import probe_run, write_probe

p = snakemake.params
outcomes = {c: probe_run(rc, p.metrics) for c, rc in p.run_configs.items()}
write_probe(outcomes, snakemake.output[0])
