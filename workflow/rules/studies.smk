# Studies (config `studies`, dascs_repro.studies): each one's runs in batches of
# study_batch_size per job (the batch writes each run's series, metadata and metrics,
# as the simulate and metrics rules would), then one summary per study. Not part of
# `all`: `snakemake --cores 2 studies`.
for _study, _plan in STUDY_PLANS.items():
    for _k, _runs in enumerate(_plan.batches(STUDY_BATCH_SIZE)):

        rule:
            name:
                f"study_{_study}_batch{_k}"
            output:
                [f for s, c in _runs for f in run_files(s, c)],
            log:
                f"logs/studies/{_study}/batch{_k}.log",
            conda:
                "../envs/dascs_repro.yaml"
            resources:
                **simulation_job(_plan.run_configs[run] for run in _runs),
            params:
                code=CODE["analysis"],
                run_configs=[_plan.run_configs[run] for run in _runs],
                metrics=config["metrics"],
            script:
                "../scripts/study_batch.py"

    rule:
        name:
            f"study_{_study}_summary"
        input:
            runs=[f for s, c in _plan.run_configs for f in run_files(s, c)],
            paper=sorted(str(p) for p in Path("config/paper").glob("*") if p.is_file()),
        output:
            points=f"results/studies/{_study}/points.csv",
            summary=report(
                f"results/studies/{_study}/summary.md",
                caption="../report/study.rst",
                category="Studies",
                subcategory=_study,
            ),
            claims=f"results/studies/{_study}/claims.csv",
            figures=[
                (
                    report(
                        f,
                        caption="../report/study_figure.rst",
                        category="Studies",
                        subcategory=_study,
                    )
                    if f.endswith(".png")
                    else f
                )
                for f in study_figure_files(_study)
            ],
        log:
            f"logs/studies/{_study}/summary.log",
        conda:
            "../envs/dascs_repro.yaml"
        resources:
            **LIGHT_JOB,
        params:
            code=CODE["studies"],
            study=_study,
            spec=config["studies"][_study],
            metrics=config["metrics"],
        script:
            "../scripts/study_summary.py"


rule studies:
    input:
        [f"results/studies/{s}/points.csv" for s in STUDY_PLANS],
        ["results/studies/summary.md"] if STUDY_PLANS else [],
