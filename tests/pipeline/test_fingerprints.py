"""Code fingerprints per layer (dascs_repro.pipeline.fingerprints): a job reruns when the
code of its layer, or of a layer below it, changed, and not otherwise."""
import shutil

import pytest

from dascs_repro.pipeline.fingerprints import (LAYERS, PACKAGE_DIR, layer_closure, layer_files,
                                               layer_fingerprint)
from workflow_helpers import RUN_ARGS, parse_jobs, snakemake


@pytest.fixture
def package(tmp_path):
    """A copy of the package's source, to edit."""
    return shutil.copytree(PACKAGE_DIR, tmp_path / "dascs_repro",
                           ignore=shutil.ignore_patterns("__pycache__"))


def test_every_subpackage_is_a_layer_and_every_layer_a_subpackage():
    packages = {p.parent.name for p in PACKAGE_DIR.glob("*/__init__.py")}
    assert packages == set(LAYERS)


def test_closure_follows_the_imports_down_and_never_up():
    assert layer_closure("model") == ("model",)
    assert layer_closure("run") == ("config", "control", "model", "run")
    assert "outputs" not in layer_closure("analysis") and "run" in layer_closure("outputs")
    for layer in LAYERS:
        assert all(set(layer_closure(dep)) < set(layer_closure(layer)) for dep in LAYERS[layer])


def test_a_figure_edit_leaves_the_simulation_fingerprint_and_a_plant_edit_moves_it(package):
    before = {layer: layer_fingerprint(layer, package) for layer in LAYERS}
    assert before == {layer: layer_fingerprint(layer, package) for layer in LAYERS}  # stable
    (package / "README.txt").write_text("not code")
    assert before == {layer: layer_fingerprint(layer, package) for layer in LAYERS}
    with open(package / "outputs" / "paper_figures.py", "a") as fh:
        fh.write("# a label fix\n")
    after = {layer: layer_fingerprint(layer, package) for layer in LAYERS}
    moved = {layer for layer in LAYERS if after[layer] != before[layer]}
    assert moved == {"outputs", "audit", "studies", "search", "pipeline"}
    with open(package / "model" / "plant.py", "a") as fh:
        fh.write("# a plant edit\n")
    final = {layer: layer_fingerprint(layer, package) for layer in LAYERS}
    assert {layer for layer in LAYERS if final[layer] != after[layer]} == set(LAYERS) - {"control"}


def test_the_foundation_is_in_every_fingerprint(package):
    assert all(package / "errors.py" in layer_files(layer, package) for layer in LAYERS)
    before = layer_fingerprint("model", package)
    with open(package / "errors.py", "a") as fh:
        fh.write("# edited\n")
    assert layer_fingerprint("model", package) != before


@pytest.mark.workflow
def test_snakemake_reruns_the_figures_for_a_figure_edit_and_every_run_for_a_plant_edit(
        reference_run, completed_copy, monkeypatch):
    """On a copy of the reference run with its own copy of the package (the same bytes,
    so the run stays up to date): a comment appended to the module that draws Figure 8
    plans no simulation (only the jobs of its layer, figures, Table 2 and the mechanism's
    figure), one appended to the plant plans all of them."""
    config, repo = reference_run.config, completed_copy
    source = shutil.copytree(PACKAGE_DIR, repo / "src" / "dascs_repro",
                             ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setenv("PYTHONPATH", str(repo / "src"))
    with open(source / "outputs" / "paper_figures.py", "a") as fh:
        fh.write("# a label fix\n")
    planned = {job.name for job in parse_jobs(snakemake(repo, "-n", *RUN_ARGS).stdout).values()}
    # the outputs layer: the figures and Table 2 of every scenario and the mechanism's
    # figure, nothing upstream
    assert planned == {f"figures_{s}" for s in config["scenarios"]} | {
        f"table2[scenario={s}]" for s in config["scenarios"]} | {"mechanism"}
    with open(source / "model" / "plant.py", "a") as fh:
        fh.write("# a plant edit\n")
    planned = {job.name for job in parse_jobs(snakemake(repo, "-n", *RUN_ARGS).stdout).values()}
    simulations = {f"simulate[scenario={s}, controller={c}]"
                   for s, sc in config["scenarios"].items() for c in sc["controllers"]}
    assert simulations <= planned
