# The platform moving on the circle under the paper's two controllers, side by side
# (dascs_repro.outputs.animation): a GIF for the report and its still for the article,
# from the time series of the scenario the article reads. The tracking error is drawn
# `animation.error_magnification` times larger. Not part of `all` (about 25 s): `make
# animation`; `make report` and `make article` include it. Included before article.smk,
# which reads ANIMATED and ANIMATION_MAGNIFICATION for the still's caption.
from dascs_repro.outputs.animation_plan import ANIMATION_STEM, STILL_STEM, error_magnification
from dascs_repro.pipeline.article_plan import HEADLINE as ARTICLE_SCENARIO

# Of the article's scenario: a config without it has no animation (nor article).
if ARTICLE_SCENARIO in SCENARIOS:
    ANIMATION_MAGNIFICATION = error_magnification(config)
    # The paper's controllers of the scenario (not the context PID), in the config's order.
    ANIMATED = paper_controllers(
        scenario_controllers(ARTICLE_SCENARIO), scenario_context(ARTICLE_SCENARIO)
    )

    rule animation:
        input:
            **{c: f"results/sim/{ARTICLE_SCENARIO}/{c}.csv.gz" for c in ANIMATED},
        output:
            gif=report(
                f"results/animation/{ANIMATION_STEM}.gif",
                caption="../report/animation.rst",
                category="Animation",
            ),
            still=f"results/animation/{STILL_STEM}.png",
        log:
            "logs/animation/animation.log",
        conda:
            "../envs/dascs_repro.yaml"
        resources:
            **LIGHT_JOB,
        params:
            code=CODE["outputs"],
            geometry=config["plant"]["geometry"],
            scenario={"name": ARTICLE_SCENARIO, **config["scenarios"][ARTICLE_SCENARIO]},
            controllers=ANIMATED,
            magnification=ANIMATION_MAGNIFICATION,
        script:
            "../scripts/animation.py"
