# How the Snakemake workflow catalog (https://snakemake.github.io/snakemake-workflow-catalog)
# shows this workflow's usage. The catalog's parameter table is built from
# config/schema.yaml (every optional key has a `default:`; tests/config/) and its
# configuration page is config/README.md.
usage:
  mandatory-flags:
    desc: >-
      None beyond the catalog's command. Run from the repository's root (the rules import
      the package dascs_repro from src/: `make reproduce` installs it with the pinned
      versions into .venv; with `--sdm conda`, workflow/envs/dascs_repro.yaml installs the
      same pins and the package). The default target writes the paper's Table 2, Figures
      8-14, the audit and the summary; `snakemake studies`, `snakemake animation` and
      `snakemake article/article.pdf` are further targets (README.md).
    flags: ""
  software-stack-deployment:
    conda: true # every rule names workflow/envs/dascs_repro.yaml (snakemake --lint checks it)
    apptainer: false # no container image is published
    apptainer+conda: false
    report: true # `snakemake --report report.html` (make report; workflow/report/)
