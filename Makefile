# Two entry points (README quick start): `make reproduce` and `make test`.
# Both create or refresh the local virtual environment .venv from the pinned
# versions in requirements.lock, so the numbers come from the tested stack.
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
CORES  ?= 2

.PHONY: reproduce test baselines-check baselines-update benchmark report tune clean mutation

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[test]'
	touch $(STAMP)

# --rerun-incomplete: after an interruption, jobs whose outputs Snakemake had not yet
# registered as complete are simply redone (every output is written atomically).
reproduce: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --rerun-incomplete

report: reproduce
	$(BIN)/snakemake --cores $(CORES) --report report.html

test: $(STAMP)
	$(BIN)/python -m pytest

baselines-check: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) baselines_check

baselines-update: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) metrics_all
	$(BIN)/dascs-repro baselines update --metrics results/metrics --config config/config.yaml --baselines tests/baselines

benchmark: $(STAMP)
	$(BIN)/python benchmarks/run_benchmark.py

clean:
	rm -rf mutants results/sim results/metrics results/tables results/audit results/tuning paper_figures/*/ logs .snakemake report.html

# Mutation testing (docs/mutation.md), not part of CI: mutmut 3 mutates the modules of
# [tool.mutmut] in pyproject.toml and runs the fast and the dynamics tests on each mutant,
# one at a time (the machine's 2 cores are shared). MODULES narrows the run, e.g.
# `make mutation MODULES="plant metrics"`; `.venv/bin/mutmut results` lists survivors.
MODULES ?= plant simulate controllers synchronization metrics
$(VENV)/.mutation-installed: $(STAMP)
	$(BIN)/python -m pip install --quiet -c requirements.lock -e '.[test,mutation]'
	touch $@

mutation: $(VENV)/.mutation-installed
	nice -n 10 $(BIN)/mutmut run --max-children 1 $(foreach m,$(MODULES),'dascs_repro.$(m).*')
	$(BIN)/mutmut export-cicd-stats
	$(BIN)/mutmut results

tune: $(STAMP)
	$(BIN)/dascs-repro tune --config config/config.yaml --out results/tuning/tuning.json
