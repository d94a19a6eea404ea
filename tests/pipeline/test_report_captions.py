"""Captions of the Snakemake report (workflow/report/*.rst): one per figure and per
table, each rendered as Snakemake renders it (Jinja2 with trim_blocks and lstrip_blocks,
then reStructuredText), from the scenario and the gains in the config."""

from __future__ import annotations

import re
from types import SimpleNamespace

import pytest
from docutils.core import publish_parts
from jinja2 import Environment

from dascs_repro.config.resolve import run_config
from dascs_repro.outputs.figure_names import FIGURE_STEMS, caption_name, paper_controllers
from workflow_helpers import ROOT, base_config

REPORT = ROOT / "workflow" / "report"
FIGURES_RULE = (ROOT / "workflow" / "rules" / "figures.smk").read_text()


def render(name: str, params: dict, config: dict, wildcards: dict | None = None) -> str:
    """The caption's HTML body; fails on any reStructuredText warning."""
    text = Environment(trim_blocks=True, lstrip_blocks=True).from_string(
        (REPORT / name).read_text(encoding="utf-8")).render(
        snakemake=SimpleNamespace(params=SimpleNamespace(**params), config=config,
                                  wildcards=SimpleNamespace(**(wildcards or {}))))
    html = publish_parts(text, writer="html",
                         settings_overrides={"report_level": 2, "halt_level": 2})["body"]
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", "", html)).strip()


def run_configs(config: dict, scenario: str) -> dict:
    """Each run's resolved config, by controller (workflow/rules/common.smk)."""
    return {c: run_config(config, scenario, c) for c in config["scenarios"][scenario]["controllers"]}


def figure_params(config: dict, scenario: str) -> dict:
    """What the figures rule passes (workflow/rules/figures.smk)."""
    sc = config["scenarios"][scenario]
    return {"scenario": {"name": scenario, **sc}, "controllers": sc["controllers"],
            "payload_time": sc["payload"]["time"] if sc["payload"] else None,
            "run_configs": run_configs(config, scenario),
            "paper_controllers": paper_controllers(sc["controllers"])}


def caption_file(stem: str) -> str:
    return f"{caption_name(stem)}.rst"


def test_rule_gives_each_figure_the_caption_of_its_number():
    assert 'caption=f"../report/{caption_name(Path(f).stem)}.rst"' in FIGURES_RULE
    assert sorted(p.name for p in REPORT.glob("fig*.rst")) == sorted(
        {caption_file(s) for s in FIGURE_STEMS})
    assert caption_file("context_baseline") == "context_baseline.rst"
    assert (REPORT / "context_baseline.rst").exists()


@pytest.mark.parametrize("stem", FIGURE_STEMS)
def test_figure_caption_names_figure_scenario_payload_and_gains(stem):
    config = base_config()
    caption = render(caption_file(stem), figure_params(config, "paper"), config)
    number = int(stem[3:5])
    payload = config["scenarios"]["paper"]["payload"]
    assert caption.startswith(f"Figure {number}, scenario paper.")
    assert f"{payload['mass']:g} kg payload" in caption
    assert f"t = {payload['time']:g} s" in caption
    if stem.endswith("DASCS") or number == 8:
        dascs = config["controllers"]["DASCS"]
        assert f"α = {dascs['alpha']:.3g} 1/s, β = {dascs['beta']:.3g} m/s" in caption


def test_figure_captions_take_the_gains_of_the_scenario_s_own_run_config():
    """A scenario whose overrides set DASCS's alpha and beta: its captions print those,
    not the global ones (issue 22: paper_calibrated's captions printed 5.0 and 1.0)."""
    config = base_config()
    config["scenarios"]["own"] = dict(config["scenarios"]["paper"], overrides={
        "controllers.DASCS.alpha": 2.15, "controllers.DASCS.beta": 29.3})
    params = figure_params(config, "own")
    for stem in ("fig08_sync_errors_both", "fig09_sync_errors_DASCS"):
        caption = render(caption_file(stem), params, config)
        assert "α = 2.15 1/s, β = 29.3 m/s" in caption
        assert f"α = {config['controllers']['DASCS']['alpha']:.3g} 1/s" not in caption
    table = render("table2.rst", {"compare_with_paper": True, "controllers": ["SMRAC", "DASCS"],
                                  "run_configs": params["run_configs"]}, config,
                   {"scenario": "own"})
    assert "α = 2.15 1/s, β = 29.3 m/s" in table


def test_figure_captions_differ_and_follow_the_scenario():
    config = base_config()
    config["scenarios"]["calm"] = dict(config["scenarios"]["paper"], payload=None)
    captions = {stem: render(caption_file(stem), figure_params(config, "calm"), config)
                for stem in FIGURE_STEMS}
    assert len(set(captions.values())) == len(FIGURE_STEMS)
    assert all("scenario calm" in c and "No payload in this scenario." in c
               for c in captions.values())
    assert "√((x_d − x)² + (y_d − y)²)" in captions["fig13_xy_tracking"]   # the X-Y error


@pytest.mark.parametrize("compare", [True, False])
def test_table2_caption_says_what_it_compares(compare):
    config = base_config()
    scenario = "paper" if compare else "heavy"
    config["scenarios"].setdefault("heavy", config["scenarios"]["paper"])
    caption = render("table2.rst", {"compare_with_paper": compare,
                                    "controllers": ["SMRAC", "DASCS"],
                                    "run_configs": run_configs(config, scenario)}, config,
                     {"scenario": "paper" if compare else "heavy"})
    if compare:
        assert "beside the paper's" in caption and "ours/paper" in caption
    else:
        assert "the paper's numbers are not shown" in caption
        assert "each controller's value over SMRAC's" in caption


def test_captions_name_a_controller_of_ones_own_as_not_in_the_paper():
    """The context figure's and Table 2's captions for a scenario with a controller whose
    type is not the paper's (the example of examples/sliding_mode.py)."""
    config = base_config()
    config["scenarios"]["own"] = dict(config["scenarios"]["paper"],
                                      controllers=["SMRAC", "SlidingMode"])
    params = figure_params(config, "own") | {"paper_controllers": ["SMRAC"]}
    caption = render("context_baseline.rst", params, config)
    assert "SlidingMode, a controller the paper does not have (a baseline for context), " \
        "beside SMRAC" in caption
    table = render("table2.rst", {"compare_with_paper": True, "context": ["SlidingMode"],
                                  "controllers": ["SMRAC", "SlidingMode"],
                                  "run_configs": params["run_configs"]}, config,
                   {"scenario": "own"})
    assert "Not in the paper: SlidingMode (for context; no common gains)." in table


def test_table2_caption_states_the_leg_drives():
    """paper_drives's caption gives its friction and rotor inertia (and the reflected mass
    J (2 pi / lead)^2); the ideal legs of `paper` get no such line."""
    config = base_config()
    captions = {s: render("table2.rst", {"compare_with_paper": True,
                                         "controllers": config["scenarios"][s]["controllers"],
                                         "run_configs": run_configs(config, s)}, config,
                          {"scenario": s})
                for s in ("paper", "paper_drives")}
    assert "Leg drives" not in captions["paper"]
    assert ("friction 28 N Coulomb and 20 N s/m viscous per leg (tanh scale 10 mm/s); rotor "
            "inertia 3.44e-05 kg m² on a 10 mm lead, reflected as 13.6 kg along each leg"
            in captions["paper_drives"])


def test_the_animation_caption_names_the_controllers_magnification_and_payload():
    config = base_config()
    sc = config["scenarios"]["paper"]
    caption = render("animation.rst", {"scenario": {"name": "paper", **sc},
                                       "controllers": ["SMRAC", "DASCS"],
                                       "magnification": 50}, config)
    assert caption.startswith("The platform on the circle, scenario paper")
    assert "SMRAC and DASCS side by side" in caption
    assert "drawn 50 times larger (the platform at X_d + 50 (X − X_d)" in caption
    assert f"the {sc['payload']['mass']:g} kg payload" in caption
    assert "animation.rst" in (ROOT / "workflow" / "rules" / "animation.smk").read_text()
