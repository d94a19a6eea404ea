# The calibration of the unstated choices against the paper's Table 2
# (dascs_repro.search.calibration; `snakemake --cores 2 calibration`, not part of `all`). Its
# result is copied by hand into config/config.yaml as the scenario `paper_calibrated`
# (docs/calibration.md), as the tuning's is into the gains.
rule calibration:
    input:
        paper="config/paper/table2.csv",
    output:
        "results/calibration/calibration.json",
    log:
        "logs/calibration/calibration.log",
    conda:
        "../envs/dascs_repro.yaml"
    threads: 2  # both controllers of an evaluation at once; Snakemake caps it at --cores
    resources:
        # Its evaluations one after the other, each STABILITY_FACTOR times the scenario's
        # length (it runs two at once: that, and the margin of simulation_runtime, cover
        # the robustness check at the end). A function, so that a config without the
        # calibrated scenario is read until this job is asked for.
        runtime=lambda w: simulation_runtime(
            [run_config(config, CALIBRATED_SCENARIO, c) for c in CALIBRATED_CONTROLLERS]
            * round(CALIBRATION_STABILITY_FACTOR * evaluation_count())
        ),
        mem_mb=2 * SIMULATION_MEM_MB,
        cpus_per_task=2,
    params:
        code=CODE["search"],
        # what it reads: the calibrated scenario and the tuning's (its robustness check),
        # what their runs use, and the growth check and metrics settings
        config=lambda w: config_sections(
            "plant",
            "solver",
            "controllers",
            "metrics",
            "tuning",
            scenarios=dict.fromkeys([CALIBRATED_SCENARIO, config["tuning"]["scenario"]]),
        ),
    script:
        "../scripts/calibration.py"
