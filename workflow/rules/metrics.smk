rule metrics:
    input:
        series="results/sim/{scenario}/{controller}.csv.gz",
        meta="results/sim/{scenario}/{controller}.json",
    output:
        metrics="results/metrics/{scenario}/{controller}.csv",
        effort="results/effort/{scenario}/{controller}.csv",
    log:
        "logs/metrics/{scenario}/{controller}.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["analysis"],
        metrics=config["metrics"],
    script:
        "../scripts/metrics.py"


rule metrics_all:
    input:
        [m for s in SCENARIOS for m in metrics_of(s).values()],
