rule table2:
    input:
        unpack(lambda w: metrics_of(w.scenario)),
        paper="config/paper/table2.csv",
    output:
        csv=report(
            "results/tables/table2_{scenario}.csv",
            caption="../report/table2.rst",
            category="Table 2",
            subcategory="{scenario}",
        ),
        md="results/tables/table2_{scenario}.md",
        tex="results/tables/table2_{scenario}.tex",
    log:
        "logs/tables/{scenario}.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["outputs"],
        controllers=lambda w: scenario_controllers(w.scenario),
        # Those not in the paper (the PID, one's own), so labelled.
        context=lambda w: context_controllers(config, scenario_controllers(w.scenario)),
        # What each run was made with, overrides applied (the caption's gains).
        run_configs=lambda w: run_configs_of(w.scenario),
        # Only a scenario that reproduces the paper's experiment is set against the paper.
        compare_with_paper=lambda w: compares_with_paper(config["scenarios"][w.scenario]),
    script:
        "../scripts/table2.py"
