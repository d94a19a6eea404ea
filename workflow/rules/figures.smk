# One rule per scenario: which of figures 9-12 exist depends on the scenario's
# controllers (figure_stems), and a rule's outputs cannot depend on a wildcard's value.
for _scenario in SCENARIOS:

    rule:
        name:
            f"figures_{_scenario}"
        input:
            **series_of(_scenario),
        output:
            # Each figure its own caption: workflow/report/fig08.rst ... fig14.rst, and
            # context_baseline.rst for the context figure (the PID's, one's own: not in
            # the paper).
            [
                (
                    report(
                        f,
                        caption=f"../report/{caption_name(Path(f).stem)}.rst",
                        category=figure_category(Path(f).stem),
                        subcategory=_scenario,
                    )
                    if f.endswith(".png")
                    else f
                )
                for f in figure_files(_scenario)
            ],
        log:
            f"logs/figures/{_scenario}.log",
        conda:
            "../envs/dascs_repro.yaml"
        resources:
            **LIGHT_JOB,
        params:
            code=CODE["outputs"],
            # The scenario's block and name, for the captions (a mapping: Snakemake's lint
            # takes a plain "paper" for a hard-coded prefix of paper_figures/).
            scenario={"name": _scenario, **config["scenarios"][_scenario]},
            # What each run was made with, overrides applied (the captions' gains).
            run_configs=run_configs_of(_scenario),
            payload_time=payload_time(_scenario),
            controllers=scenario_controllers(_scenario),
            # Those Figures 8-14 show (the context figure shows every one), by type.
            paper_controllers=paper_controllers(
                scenario_controllers(_scenario), scenario_context(_scenario)
            ),
            context=scenario_context(_scenario),
        script:
            "../scripts/figures.py"


rule mechanism:
    output:
        pdf="paper_figures/mechanism.pdf",
        png=report(
            "paper_figures/mechanism.png", caption="../report/mechanism.rst", category="Mechanism"
        ),
    log:
        "logs/figures/mechanism.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["outputs"],
        geometry=config["plant"]["geometry"],
    script:
        "../scripts/mechanism.py"
