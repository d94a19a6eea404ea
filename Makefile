# Two entry points (README quick start): `make reproduce` and `make test`.
# Both create or refresh the local virtual environment .venv from the pinned
# versions in requirements.lock, so the numbers come from the tested stack.
# The venv's Python: any 3.11-3.13 (tools/find-python tries python3.11, 3.12, 3.13,
# python3 and pyenv's versions, 3.11 first); `make reproduce PYTHON=/path/to/python3.13`
# chooses one (on a fresh clone, or after `rm -rf .venv`: an existing .venv is kept).
PYTHON ?= $(shell sh tools/find-python)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
# The venv plus the optional extra `slurm` (snakemake-executor-plugin-slurm): only the
# cluster test and a cluster user need it (docs/cluster.md).
SLURM_STAMP := $(VENV)/.installed-slurm
# The venv plus the optional extra `article` (typst, pypdf): `make article` and the
# article's acceptance test (so `make test-acceptance`) need it (docs/article.md).
ARTICLE_STAMP := $(VENV)/.installed-article
# The venv plus the optional extra `lint` (snakefmt, ruff): `make lint` needs it.
LINT_STAMP := $(VENV)/.installed-lint
CORES  ?= 2
# Where `make tune`, `make calibrate` and `make calibration-margin` run their evaluations,
# and how many workers (dascs-repro tune --help): local (default), dask, slurm (Dask
# workers as SLURM jobs, docs/cluster.md) or tcp://host:port. The record is the same.
EXECUTOR ?= local
WORKERS  ?= 2
SEARCH  = --executor $(EXECUTOR) --workers $(WORKERS)

.PHONY: reproduce article animation test test-acceptance lint baselines-check baselines-update benchmark report tune calibrate calibrate-drives calibration-margin compare verdicts margins frequency solver-step studies study studies-list docs docs-check clean cluster-test mutation

# Extras installed in the venv's own pip run, each stamped as if its rule had run: one
# resolution instead of one per extra (CI: `make .venv/.installed WITH=article,lint`: 52 s
# from no venv, against 59 s for the three rules one after the other; one busy machine).
WITH ?=
comma := ,
# Measured on fresh clones (2 shared cores, pip's cache warm): 33 s idle, 62 s busy.
$(STAMP): requirements.lock pyproject.toml
	@echo "Setting up $(VENV) with the versions pinned in requirements.lock: about 30 s to a"
	@echo "minute, once (again only when requirements.lock or pyproject.toml change) ..."
	@test -x $(BIN)/python || test -n "$(PYTHON)" || sh tools/find-python
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[test$(if $(WITH),$(comma)$(WITH))]'
	touch $(STAMP) $(foreach extra,$(subst $(comma), ,$(WITH)),$(VENV)/.installed-$(extra))
	@echo "$(VENV) is ready."

$(ARTICLE_STAMP): $(STAMP)
	@echo "Adding the article extra (typst, pypdf, pinned) to $(VENV) ..."
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[test,article]'
	touch $(ARTICLE_STAMP)

$(LINT_STAMP): $(STAMP)
	@echo "Adding the lint extra (snakefmt, ruff, pinned) to $(VENV) ..."
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[test,lint]'
	touch $(LINT_STAMP)

$(SLURM_STAMP): $(STAMP)
	@echo "Adding the slurm extra (snakemake-executor-plugin-slurm, pinned) to $(VENV) ..."
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[test,slurm]'
	touch $(SLURM_STAMP)

# --rerun-incomplete: after an interruption, jobs whose outputs Snakemake had not yet
# registered as complete are simply redone (every output is written atomically).
reproduce: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --rerun-incomplete

# The reproduction as a ReScience C article (docs/article.md): article/article.pdf from
# the pipeline's outputs (runs what is missing first; not part of `reproduce`).
article: $(ARTICLE_STAMP)
	$(BIN)/snakemake --cores $(CORES) --rerun-incomplete article/article.pdf

# The platform moving on the circle, DASCS and SMRAC side by side, its tracking error
# magnified (config animation.error_magnification): results/animation/platform_circle.gif
# and its still (.png). About 25 s on 2 shared cores, so not part of `reproduce`;
# `make report` includes it.
animation: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --rerun-incomplete animation

# The studies of config `studies` (docs/studies.md); not part of `reproduce`. The report
# then includes them. `make studies-list` lists them; `make study STUDY=payload` runs one
# (= snakemake --cores 2 results/studies/payload/summary.md).
studies: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --rerun-incomplete studies

studies-list: $(STAMP)
	$(BIN)/dascs-repro studies

study: $(STAMP)
	@test -n "$(STUDY)" || { echo "make study STUDY=<name>; the studies:"; $(BIN)/dascs-repro studies; exit 2; }
	$(BIN)/snakemake --cores $(CORES) --rerun-incomplete results/studies/$(STUDY)/summary.md

# The README and docs/ quote results/summary.md (make reproduce) and
# results/studies/summary.md (make studies) between markers: `make docs` copies their
# current content in; `make docs-check` exits 1 if a quote differs from its file.
docs: $(STAMP)
	$(BIN)/dascs-repro docs sync

docs-check: $(STAMP)
	$(BIN)/dascs-repro docs check

# The report also holds the frequency-domain check (`make frequency`) and the animation
# (`make animation`), which `all` leaves out.
report: reproduce frequency animation
	$(BIN)/snakemake --cores $(CORES) --report report.html all $(FREQUENCY) animation

# Writes nothing inside the repository (besides the venv): the workflow tests run in
# temporary copies, pytest keeps no cache and Python (here and in every subprocess) no
# bytecode. `make test` leaves out the tests marked `acceptance` (pyproject.toml: the
# long end-to-end checks); `make test-acceptance` runs them; CI runs both. Both run on
# CORES pytest-xdist workers; the tests of the session's reference run form one group
# (--dist loadgroup, tests/conftest.py), so that one worker makes it once.
# `make test ACCEPTANCE=1` runs every test, the acceptance ones too, in one session (one
# collection, one reference run, both workers busy to the end): what CI runs.
test: $(STAMP) $(if $(ACCEPTANCE),$(ARTICLE_STAMP))
	PYTHONDONTWRITEBYTECODE=1 $(BIN)/python -m pytest -p no:cacheprovider -n $(CORES) --dist loadgroup $(if $(ACCEPTANCE),-m "")

test-acceptance: $(ARTICLE_STAMP)
	PYTHONDONTWRITEBYTECODE=1 $(BIN)/python -m pytest -p no:cacheprovider -m acceptance -n $(CORES) --dist loadgroup

# A real one-node SLURM from Debian's packages (needs root), a small study through
# `--executor slurm` compared byte for byte with the local run, and a failing job; about
# 2 min (tests/cluster/run.sh installs the slurm extra itself and prints its wall time).
cluster-test: $(STAMP)
	bash tests/cluster/run.sh

# Snakemake's linter (catalog style: conda environments, functions in common.smk, logs),
# snakefmt's format check of the Snakefile and the rules (the catalog shows both) and
# ruff's pyflakes rules on the Python (pyproject.toml [tool.ruff]); exits 1 on any finding.
# `.venv/bin/snakefmt Snakefile workflow/rules` reformats the rules.
lint: $(LINT_STAMP)
	$(BIN)/snakemake --lint
	$(BIN)/snakefmt --check Snakefile workflow/rules
	$(BIN)/ruff check src tests benchmarks tools workflow/scripts

baselines-check: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) baselines_check

baselines-update: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) metrics_all
	$(BIN)/dascs-repro baselines update --metrics results/metrics --config config/config.yaml --baselines tests/baselines

# The tables of docs/performance.md: a run's cost (run_benchmark.py), the solver's cost and error
# per setting (solver_settings.py), where the restarted solver's time goes (restart_cost.py),
# the searches' executors (search_scaling.py).
benchmark: $(STAMP)
	$(BIN)/python benchmarks/run_benchmark.py
	$(BIN)/python benchmarks/solver_settings.py
	$(BIN)/python benchmarks/restart_cost.py
	$(BIN)/python benchmarks/search_scaling.py

clean:
	rm -rf mutants results/sim results/metrics results/tables results/audit results/tuning results/studies results/calibration results/baselines results/summary.md results/article results/animation article/article.pdf paper_figures/*/ logs .snakemake report.html

# Mutation testing (docs/mutation.md), not part of CI: mutmut 3 mutates the modules of
# [tool.mutmut] in pyproject.toml and runs the tests that are neither slow nor workflow
# runs on each mutant, one at a time (the machine's 2 cores are shared). MODULES narrows
# the run, e.g. `make mutation MODULES="model.plant analysis.metrics"`;
# `.venv/bin/mutmut results` lists survivors. A second run resumes the first: it names
# only the mutants without a verdict in mutants/ and those of functions changed since
# (tools/mutation_names.py; mutmut reruns any mutant it is given by name or pattern).
MODULES ?= model.plant run.closed_loop control.controllers control.registry control.adaptive_law control.synchronization analysis.metrics
$(VENV)/.mutation-installed: $(STAMP)
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[test,mutation]'
	touch $@

mutation: $(VENV)/.mutation-installed
	@names=$$($(BIN)/python tools/mutation_names.py $(MODULES)) || exit 1; \
	if [ -n "$$names" ]; then \
		printf '%s\n' "$$names" | xargs -d '\n' nice -n 10 $(BIN)/mutmut run --max-children 1; \
	else echo "every mutant of $(MODULES) has its verdict"; fi
	$(BIN)/mutmut export-cicd-stats
	$(BIN)/mutmut results

# The fair comparison (docs/comparison.md): every family of config `comparison`, measured
# alike (hours on 2 cores; progress on the terminal; resumes from its checkpoint).
compare: $(STAMP)
	$(BIN)/dascs-repro compare --config config/config.yaml $(SEARCH) --out results/comparison/comparison_front.csv

# The verdicts over plants (docs/verdicts.md): each family's pick of the comparison record
# RECORD on the scenarios and draws of config `monte_carlo` (hours; resumes from its
# checkpoint).
RECORD ?= docs/comparison_front.csv
verdicts: $(STAMP)
	$(BIN)/dascs-repro verdicts --config config/config.yaml $(SEARCH) --comparison-record $(RECORD) --out results/verdicts

tune: $(STAMP)
	$(BIN)/dascs-repro tune --config config/config.yaml $(SEARCH) --out results/tuning/tuning.json

# The search of the unstated choices against Table 2 (docs/calibration.md); progress on
# the terminal. `snakemake calibration` runs the same.
calibrate: $(STAMP)
	$(BIN)/dascs-repro calibrate --config config/config.yaml $(SEARCH) --out results/calibration/calibration.json

# The same search with the leg drive's friction and reflected mass among its parameters
# (issue 25; the result is the scenario paper_drives_calibrated; hours on 2 cores).
calibrate-drives: $(STAMP)
	$(BIN)/dascs-repro calibrate --drives --config config/config.yaml $(SEARCH) --out results/calibration/calibration_drives.json

# How far the config's paper_calibrated lies from divergence, and the best point of the
# calibration record that passes the same check (minutes; progress on the terminal).
# The delay and gain margins of SMRAC, DASCS and the PID, measured alike (config
# `margins`; dascs_repro.search.stability_margins; minutes, progress on the terminal).
margins: $(STAMP)
	$(BIN)/dascs-repro margins --config config/config.yaml $(SEARCH) --out results/margins/margins.json

# The frequency-domain check of the margins: modes, coupling figure, the fixed-gain loops'
# margins and the front's beside the time-domain ones, the adaptive controllers frozen at
# the gains of their nominal paper runs (docs/frequency.md; Snakemake's rule `frequency`,
# which makes those runs first if they are missing).
FREQUENCY = results/frequency/frequency.json
frequency: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --rerun-incomplete $(FREQUENCY)

# The nominal metrics and the margins of a few committed comparison rows at solver steps
# T_s, T_s/2, T_s/4 (docs/solver_step.md and its record docs/solver_step.json; progress on
# the terminal, resumes from results/solver_step/). Measured on 2 cores shared with other
# jobs (load ~8): 7 min the nominal runs, 23 min the gain margins, 11 min the delay margin
# (one worker); the lag margin 4 min on a quieter machine.
solver-step: $(STAMP)
	$(BIN)/dascs-repro solver-step --config config/config.yaml $(SEARCH)

calibration-margin: $(STAMP)
	$(BIN)/dascs-repro calibration-margin --config config/config.yaml $(SEARCH) --out results/calibration/margin.json
	$(BIN)/dascs-repro calibration-margin --config config/config.yaml $(SEARCH) --stable-fit 30 --out results/calibration/stable_fit.json
