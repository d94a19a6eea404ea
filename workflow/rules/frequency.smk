# The frequency-domain check of the margins (docs/frequency.md; issue 36, item 5): the
# plant linearised along the paper circle without and with the payload, its modes and
# leg coupling, the fixed-gain loops' margins and those of the committed comparison's
# front rows, and the adaptive controllers frozen at the gains their nominal runs ended
# with. 3-6 min on the shared 2-core machine (docs/frequency.md, "The run"): not in
# `all`; `make frequency` and `make report` ask for it.
from dascs_repro.analysis.frequency_families import adaptive_names, fixed_gain_names

#: The job's time limit (minutes): about twice the 5.9 min it took under load.
FREQUENCY_RUNTIME_MIN = 12


# Along the paper scenario's circle: a config without it has no frequency check.
if "paper" in SCENARIOS:

    rule frequency:
        input:
            front=COMPARISON_FRONT,
            runs=expand("results/sim/paper/{controller}.json", controller=adaptive_names(config)),
        output:
            json="results/frequency/frequency.json",
            png=report(
                "results/frequency/coupling.png",
                caption="../report/coupling.rst",
                category="Frequency domain",
            ),
            pdf="results/frequency/coupling.pdf",
            page="results/frequency/margin_comparison.md",
            modal=report(
                "results/frequency/modal_table.csv",
                caption="../report/modal_table.rst",
                category="Frequency domain",
            ),
            frozen=report(
                "results/frequency/frozen_gain_margins.csv",
                caption="../report/frozen_gain_margins.rst",
                category="Frequency domain",
            ),
        log:
            "logs/frequency/frequency.log",
        conda:
            "../envs/dascs_repro.yaml"
        resources:
            runtime=FREQUENCY_RUNTIME_MIN,
            mem_mb=SIMULATION_MEM_MB,
            cpus_per_task=CPUS_PER_TASK,
        params:
            code=CODE["outputs"],
            # Poses along one period of the circle, each without and with the payload.
            poses=4,
            # The folder of the nominal runs (<sim>/paper/<controller>.json), from the input.
            sim=lambda w, input: str(Path(input.runs[0]).parents[1]) if input.runs else None,
            payload=config["scenarios"]["paper"]["payload"],
            sample_period=config["scenarios"]["paper"]["sample_period"],
            # The controller whose loop-at-a-time crossover the RGA is taken at.
            crossover_of=fixed_gain_names(config)[0],
        script:
            "../scripts/frequency.py"
