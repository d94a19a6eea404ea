# Workflow profile for local runs; Snakemake reads it whenever no --workflow-profile is
# given (`snakemake --cores 2`, `make reproduce`). The cluster profile is profiles/slurm.
# Each rule's resources are declared in its rule (workflow/rules/*.smk); locally only
# cpus_per_task (through --cores) and, if you set --resources mem_mb=N, mem_mb limit
# what runs at once.
cores: 2
# After an interruption, redo the jobs whose outputs Snakemake had not registered yet
# (every output is written atomically).
rerun-incomplete: true
# Print the log of a failed job under its error.
show-failed-logs: true
