rule metrics:
    input:
        series="results/sim/{scenario}/{controller}.csv.gz",
    output:
        "results/metrics/{scenario}/{controller}.csv",
    params:
        code=CODE,
        payload_time=lambda w: payload_time(w.scenario),
        metrics=config["metrics"],
    log:
        "logs/metrics/{scenario}/{controller}.log",
    conda:
        "../envs/dascs_repro.yaml"
    script:
        "../scripts/metrics.py"


rule metrics_all:
    input:
        [m for s in SCENARIOS for m in metrics_of(s).values()],
