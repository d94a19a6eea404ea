# CI's regression check (docs/baselines.md): the fresh metrics of every default run
# against tests/baselines, with the tolerances of tests/baselines/tolerances.yaml. Fails
# on any violation; the report is printed and kept in the log (a failed job's output
# is deleted).
rule baselines_check:
    input:
        metrics=[m for s in SCENARIOS for m in metrics_of(s).values()],
        meta=[f"results/sim/{s}/{c}.json" for s in SCENARIOS for c in scenario_controllers(s)],
        manifest="tests/baselines/manifest.json",
        stored=sorted(str(p) for p in Path("tests/baselines").rglob("*") if p.is_file()),
    output:
        "results/baselines/comparison.md",
    log:
        "logs/baselines/comparison.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["pipeline"],
        # what it compares: every run's config (its runs and their run configs) and the
        # metrics settings
        config=config_sections("plant", "solver", "controllers", "metrics"),
        # results/metrics/{scenario}/{controller}.csv -> results/metrics, and so on
        metrics_dir=lambda w, input: str(Path(input.metrics[0]).parents[1]),
        sim_dir=lambda w, input: str(Path(input.meta[0]).parents[1]),
        baselines_dir=lambda w, input: str(Path(input.manifest).parent),
    script:
        "../scripts/baselines_check.py"
