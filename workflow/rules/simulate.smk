rule simulate:
    output:
        series="results/sim/{scenario}/{controller}.csv.gz",
        meta="results/sim/{scenario}/{controller}.json",
    log:
        "logs/simulate/{scenario}/{controller}.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        runtime=lambda w: simulation_runtime([run_config(config, w.scenario, w.controller)]),
        mem_mb=SIMULATION_MEM_MB,
        cpus_per_task=CPUS_PER_TASK,
    params:
        code=CODE["run"],
        # The whole resolved run config: editing any value a run depends on reruns
        # exactly the runs that use it (Snakemake's params rerun trigger).
        run_config=lambda w: run_config(config, w.scenario, w.controller),
    script:
        "../scripts/simulate.py"
