# The fair comparison's figure and table (docs/comparison.md), rendered from the committed
# run docs/comparison_front.csv; `make compare` makes a new run (not part of `all`).


rule comparison_fronts:
    input:
        COMPARISON_FRONT,
    output:
        png=report(
            "results/comparison/fronts.png",
            caption="../report/comparison.rst",
            category="Fair comparison",
        ),
        pdf="results/comparison/fronts.pdf",
        md="results/comparison/matched.md",
        csv="results/comparison/matched.csv",
    log:
        "logs/comparison/fronts.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["outputs"],
        delay_margins=config.get("comparison", {}).get("matched_delay_margins", []),
        gain_margins=config.get("comparison", {}).get("matched_gain_margins", [1.0]),
        verdicts=config.get("comparison", {}).get("verdicts", {}),
    script:
        "../scripts/comparison_fronts.py"
