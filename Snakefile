# Reproduction of "Decentralized Adaptive Control of Closed-Kinematic Chain Mechanism
# Manipulators" (DASCS vs SMRAC on a 6-DOF Stewart platform). Run: `make reproduce`
# (or `snakemake --cores 2` inside the project's virtual environment).
from snakemake.utils import min_version

from dascs_repro.pipeline.gate import refuse_unreadable_yaml

min_version("9.0")

CONFIGFILE = "config/config.yaml"
# Snakemake's own parser reports a YAML syntax error without line or column: check first.
refuse_unreadable_yaml(CONFIGFILE)


configfile: CONFIGFILE


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/metrics.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/audit.smk"
include: "workflow/rules/baselines.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/comparison.smk"
include: "workflow/rules/frequency.smk"
include: "workflow/rules/summary.smk"
include: "workflow/rules/animation.smk"
include: "workflow/rules/article.smk"


rule all:
    input:
        all_outputs(),
