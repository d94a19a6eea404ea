rule metrics:
    input:
        series="results/sim/{scenario}/{controller}.csv.gz",
    output:
        "results/metrics/{scenario}/{controller}.csv",
    params:
        code=CODE,
        payload_time=lambda w: payload_time(w.scenario),
        settling_band=config["metrics"]["settling_band"],
        settling_hold=config["metrics"]["settling_hold"],
        settling_reference=config["metrics"]["settling_reference"],
    log:
        "logs/metrics/{scenario}/{controller}.log",
    conda:
        "../envs/dascs_repro.yaml"
    script:
        "../scripts/metrics.py"


rule metrics_all:
    input:
        [m for s in SCENARIOS for m in metrics_of(s).values()],
