# The reproduction as a ReScience C article (docs/article.md): article/article.pdf,
# typeset by Typst from a data file that dascs_repro.pipeline.article_data gathers from
# the headline scenario's Table 2 and figures, the audit (with the paper's sentences about
# each figure beside ours), the committed calibration records, metadata.yaml and the
# animation's still (animation.smk).
# Not part of `all`: `make article`.
from dascs_repro.outputs.animation_plan import still_time
from dascs_repro.pipeline.article_plan import HEADLINE as ARTICLE_SCENARIO

# A config without the article's scenario has no article.
if ARTICLE_SCENARIO in SCENARIOS:

    rule article:
        input:
            template="article/article.typ",
            table2=f"results/tables/table2_{ARTICLE_SCENARIO}.csv",
            audit="results/audit/paper_audit.json",
            claims="results/audit/paper_audit_claims.json",
            figures=[
                f
                for f in figure_files(ARTICLE_SCENARIO)
                if f.endswith(".png") and Path(f).stem in FIGURE_STEMS
            ],
            metadata="metadata.yaml",
            calibrations=[
                "docs/calibration_record.json",
                "docs/calibration_drives_record.json",
                "docs/calibration_seeds/drives_seed2026.json",
                "docs/calibration_seeds/drives_seed2.json",
                "docs/calibration_seeds/drives_seed3.json",
            ],
            still=f"results/animation/{STILL_STEM}.png",
        output:
            pdf="article/article.pdf",
            data="results/article/article_data.json",
        log:
            "logs/article/article.log",
        conda:
            "../envs/dascs_repro.yaml"
        resources:
            **LIGHT_JOB,
        params:
            code=CODE["pipeline"],
            compared_with_paper=compares_with_paper(config["scenarios"][ARTICLE_SCENARIO]),
            calibration_names=[
                "tables",
                "drives",
                "drives_seed2026",
                "drives_seed2",
                "drives_seed3",
            ],
            # what the still's caption prints (workflow/rules/animation.smk)
            animation={
                "magnification": ANIMATION_MAGNIFICATION,
                "controllers": ANIMATED,
                "time": still_time(
                    config["scenarios"][ARTICLE_SCENARIO]["payload"],
                    config["scenarios"][ARTICLE_SCENARIO]["duration"],
                ),
            },
        script:
            "../scripts/article.py"
