"""The package's layers (dascs_repro.pipeline.fingerprints.LAYERS): every module imports
only its own layer, the layers below it and the shared foundation, in every import form;
no import circle inside a layer; each workflow script imports only the layers of its
rule's code fingerprint; each layer's docstring names its modules; configuration and the
workflow's DAG need no simulator.

The checker (:func:`imports`, :func:`module_violations`, :func:`layer_circles`,
:func:`script_violations`) is tested on small synthetic package trees first, so that the
suite shows it catches an upward ``from dascs_repro import X``, a relative upward import
and a circle inside a layer, then applied to the real tree."""
import ast
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from dascs_repro.pipeline.fingerprints import FOUNDATION, LAYERS, PACKAGE_DIR, layer_closure
from workflow_helpers import ROOT, make_repo, short_config, snakemake

PACKAGE = "dascs_repro"
#: Top-level modules besides the foundation: the command line (it may import any layer).
TOP = ("__main__.py", "cli.py")
WORKFLOW_DIR = ROOT / "workflow"


# --- the checker ---------------------------------------------------------------------

def module_index(package_dir: Path) -> dict[str, Path]:
    """Every module of the package under ``package_dir`` by its dotted name (a package
    by its ``__init__.py``)."""
    index = {}
    for path in sorted(package_dir.rglob("*.py")):
        parts = path.relative_to(package_dir).with_suffix("").parts
        index[".".join((PACKAGE, *parts[:-1 if parts[-1] == "__init__" else None]))] = path
    return index


def imports(path: Path, index: dict[str, Path], package: str | None) -> set[str]:
    """The modules of ``index`` that ``path`` imports, at any depth of the file (inside
    functions too), in every form: ``import dascs_repro.x.y``, ``from dascs_repro.x import
    y`` (y a module of x or a name in x), ``from dascs_repro import x`` (x a layer: its
    ``__init__``), and relative ones (``from . import y``, ``from ..model import y``),
    resolved against ``package``, the dotted package holding ``path`` (None: none)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".") if node.level and package else []
            base = base[:len(base) - node.level + 1] + ([node.module] if node.module else [])
            names = [".".join(base + [alias.name]) for alias in node.names]
        else:
            continue
        found.update(filter(None, (_resolve(name, index) for name in names)))
    return found


def module_violations(path: Path, package_dir: Path, index: dict[str, Path]) -> list[str]:
    """What ``path`` (a module under ``package_dir``) imports that its place may not: a
    foundation module any layer, a layer module a layer outside its closure
    (:func:`~dascs_repro.pipeline.fingerprints.layer_closure`) or a top-level module
    outside the foundation; the command line (:data:`TOP`) anything."""
    rel = path.relative_to(package_dir)
    package = ".".join((PACKAGE, *rel.parts[:-1]))
    targets = imports(path, index, package)
    if len(rel.parts) == 1:
        if rel.name in TOP:
            return []
        if rel.name not in FOUNDATION:
            return [f"{rel} is neither a layer's, the foundation's nor the command line's"]
        return [f"{rel} (the foundation) imports {t}" for t in sorted(targets) if _layer(t)]
    return _outside(targets, rel.parts[0], f"{rel} (layer {rel.parts[0]})")


def layer_circles(package_dir: Path, layer: str) -> list[list[str]]:
    """The import circles among ``layer``'s modules (each a sorted list of two or more
    modules that import each other, directly or round a loop), counting every import of
    :func:`imports`, those inside functions too."""
    index = module_index(package_dir)
    prefix = f"{PACKAGE}.{layer}"
    own = {name: path for name, path in index.items()
           if name == prefix or name.startswith(prefix + ".")}
    graph = {name: imports(path, index, _package_of(name, path)) & own.keys() - {name}
             for name, path in own.items()}
    reach = {name: _reachable(graph, name) for name in graph}
    circles = {tuple(sorted(m for m in reach[name] if name in reach[m]))
               for name in graph if name in reach[name]}
    return [list(circle) for circle in sorted(circles)]


def script_violations(workflow_dir: Path, package_dir: Path) -> dict[str, list[str]]:
    """Each workflow script (``scripts/*.py``) -> what it imports outside the layers of
    the code fingerprint of the rule that runs it (``code=CODE["<layer>"]`` in
    ``rules/*.smk``), or that no rule with a code fingerprint runs it."""
    index = module_index(package_dir)
    layers = _rule_code_layers(workflow_dir)
    found = {}
    for path in sorted((workflow_dir / "scripts").glob("*.py")):
        if not layers.get(path.name):
            found[path.name] = ["no rule with a code=CODE[...] parameter runs it"]
            continue
        targets = imports(path, index, None)
        found[path.name] = [v for layer in sorted(layers[path.name])
                            for v in _outside(targets, layer, f"{path.name} (rule code "
                                                                  f"{layer})")]
    return found


def _outside(targets: set[str], layer: str, who: str) -> list[str]:
    allowed = set(layer_closure(layer))
    foundation = {_module_name(name) for name in FOUNDATION}
    return [f"{who} imports {t}" for t in sorted(targets)
            if (_layer(t) not in allowed if _layer(t) else t not in foundation)]


def _rule_code_layers(workflow_dir: Path) -> dict[str, set[str]]:
    """Script file name -> the code layers of the rules that run it (a rule without a
    code parameter adds none)."""
    layers: dict[str, set[str]] = {}
    for smk in sorted((workflow_dir / "rules").glob("*.smk")):
        for block in re.split(r"^\s*rule\b", smk.read_text(), flags=re.M)[1:]:
            script = re.search(r'script:\s*"\.\./scripts/([\w.]+)"', block)
            if script:
                code = re.findall(r'code=CODE\["(\w+)"\]', block)
                layers.setdefault(script.group(1), set()).update(code)
    return layers


def _resolve(name: str, index: dict[str, Path]) -> str | None:
    """The module of ``index`` that dotted ``name`` (a module or a name in one) is."""
    parts = name.split(".")
    return next((".".join(parts[:n]) for n in range(len(parts), 0, -1)
                 if ".".join(parts[:n]) in index), None)


def _package_of(name: str, path: Path) -> str:
    return name if path.name == "__init__.py" else name.rsplit(".", 1)[0]


def _module_name(file_name: str) -> str:
    stem = file_name[:-3]
    return PACKAGE if stem == "__init__" else f"{PACKAGE}.{stem}"


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in LAYERS else None


def _reachable(graph: dict[str, set[str]], start: str) -> set[str]:
    seen, todo = set(), list(graph[start])
    while todo:
        name = todo.pop()
        if name not in seen:
            seen.add(name)
            todo.extend(graph[name])
    return seen


# --- the checker on synthetic trees: it bites ------------------------------------------

def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    """A package ``dascs_repro`` under ``tmp_path`` with ``files`` (path -> source) and
    an empty ``__init__.py`` in every folder that has none."""
    root = tmp_path / PACKAGE
    for rel, text in {"__init__.py": "", "errors.py": "", **files}.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    for folder in [root, *(p for p in root.rglob("*") if p.is_dir())]:
        (folder / "__init__.py").touch()
    return root


def _tree_violations(root: Path) -> list[str]:
    index = module_index(root)
    return [v for path in index.values() for v in module_violations(path, root, index)]


@pytest.mark.parametrize("source, target", [
    ("from dascs_repro import search\n", "search"),              # a layer by the package
    ("from dascs_repro import errors, search\n", "search"),
    ("import dascs_repro.search.tuning\n", "search.tuning"),
    ("from dascs_repro.search.tuning import tune\n", "search.tuning"),
    ("from ..search import tuning\n", "search.tuning"),           # relative, upward
    ("from .. import search\n", "search"),
    ("def later():\n    from ..search.tuning import tune\n", "search.tuning"),  # in a function
])
def test_the_checker_catches_every_form_of_an_upward_import(tmp_path, source, target):
    root = _tree(tmp_path, {"model/plant.py": source, "search/tuning.py": "def tune(): pass\n"})
    assert _tree_violations(root) == [f"model/plant.py (layer model) imports dascs_repro.{target}"]


def test_the_checker_passes_imports_of_the_own_layer_below_and_the_foundation(tmp_path):
    root = _tree(tmp_path, {
        "model/geometry.py": "from . import plant\nfrom .plant import X\nimport dascs_repro\n",
        "model/plant.py": "from dascs_repro import errors\nfrom dascs_repro.errors import E\n"
                          "X = 1\n",
        "run/closed_loop.py": "from ..model import geometry\nfrom dascs_repro import model\n"
                              "import dascs_repro.model.plant\n",
        "cli.py": "from dascs_repro import search\n"})
    assert _tree_violations(root) == []
    index = module_index(root)
    assert imports(root / "run" / "closed_loop.py", index, f"{PACKAGE}.run") == {
        "dascs_repro.model.geometry", "dascs_repro.model", "dascs_repro.model.plant"}


def test_the_checker_catches_a_layer_importing_a_top_level_module_outside_the_foundation(
        tmp_path):
    root = _tree(tmp_path, {"model/plant.py": "from dascs_repro import cli\n", "cli.py": ""})
    assert _tree_violations(root) == ["model/plant.py (layer model) imports dascs_repro.cli"]


def test_the_checker_finds_a_circle_inside_a_layer_through_a_function_s_import(tmp_path):
    root = _tree(tmp_path, {
        "control/controllers.py": "def make():\n    from .feedforward import F\n",
        "control/feedforward.py": "from dascs_repro.control.controllers import make\nF = 1\n",
        "control/contract.py": "from dascs_repro.control import feedforward\n",
        "control/a.py": "from . import b\n", "control/b.py": "import dascs_repro.control.c\n",
        "control/c.py": "from dascs_repro.control.a import x\n",   # a loop of three
        "model/plant.py": "from dascs_repro.model import geometry\n",
        "model/geometry.py": ""})
    assert layer_circles(root, "control") == [
        ["dascs_repro.control.a", "dascs_repro.control.b", "dascs_repro.control.c"],
        ["dascs_repro.control.controllers", "dascs_repro.control.feedforward"]]
    assert layer_circles(root, "model") == []


def test_the_checker_holds_each_workflow_script_to_its_rule_s_code_layers(tmp_path):
    root = _tree(tmp_path, {"outputs/figures.py": "", "search/tuning.py": "",
                            "pipeline/summary.py": ""})
    workflow = tmp_path / "workflow"
    (workflow / "scripts").mkdir(parents=True)
    (workflow / "rules").mkdir()
    (workflow / "rules" / "a.smk").write_text(
        'rule figures:\n    params:\n        code=CODE["outputs"],\n'
        '    script:\n        "../scripts/figures.py"\n\n'
        'rule check:\n    params:\n        x=1,\n    script:\n        "../scripts/check.py"\n'
        'for _s in S:\n\n    rule:\n        name:\n            f"tune_{_s}"\n'
        '        params:\n            code=CODE["search"],\n'
        '        script:\n            "../scripts/tune.py"\n')
    (workflow / "scripts" / "figures.py").write_text(
        "from dascs_repro.outputs.figures import f\nfrom dascs_repro.search import tuning\n")
    (workflow / "scripts" / "check.py").write_text("from dascs_repro.pipeline import summary\n")
    (workflow / "scripts" / "tune.py").write_text(
        "from dascs_repro.errors import E\nfrom dascs_repro.outputs import figures\n"
        "import dascs_repro.search.tuning\n")
    (workflow / "scripts" / "orphan.py").write_text("")
    assert script_violations(workflow, root) == {
        "check.py": ["no rule with a code=CODE[...] parameter runs it"],
        "figures.py": ["figures.py (rule code outputs) imports dascs_repro.search.tuning"],
        "orphan.py": ["no rule with a code=CODE[...] parameter runs it"],
        "tune.py": []}


# --- the real tree ---------------------------------------------------------------------

INDEX = module_index(PACKAGE_DIR)
MODULES = sorted(PACKAGE_DIR.rglob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=[str(p.relative_to(PACKAGE_DIR)) for p in MODULES])
def test_a_module_imports_only_the_layers_below_it(path):
    assert module_violations(path, PACKAGE_DIR, INDEX) == []


@pytest.mark.parametrize("layer", LAYERS)
def test_no_import_circle_inside_a_layer(layer):
    assert layer_circles(PACKAGE_DIR, layer) == []


SCRIPTS = script_violations(WORKFLOW_DIR, PACKAGE_DIR)


@pytest.mark.parametrize("script", SCRIPTS)
def test_each_workflow_script_imports_only_its_rule_s_code_layers(script):
    assert SCRIPTS[script] == []


def test_the_audit_checks_of_the_paper_and_its_claims_stay_apart():
    for part, other in (("paper", "claims"), ("claims", "paper")):
        for path in (PACKAGE_DIR / "audit" / part).glob("*.py"):
            package = f"{PACKAGE}.audit.{part}"
            assert not [t for t in imports(path, INDEX, package)
                        if t.split(".")[:3] == [PACKAGE, "audit", other]], path


def test_each_layer_says_what_lives_there_and_what_it_may_import():
    for layer, below in LAYERS.items():
        doc = ast.get_docstring(ast.parse((PACKAGE_DIR / layer / "__init__.py").read_text()))
        said = doc.split("May import:")[1]
        assert all(name in said for name in below), layer
        assert doc.split("May import:")[0].strip(), layer


PACKAGES = sorted(p.parent for p in PACKAGE_DIR.rglob("__init__.py") if p.parent != PACKAGE_DIR)


@pytest.mark.parametrize("package", PACKAGES,
                         ids=[str(p.relative_to(PACKAGE_DIR)) for p in PACKAGES])
def test_each_layer_s_docstring_names_every_module_it_holds(package):
    doc = ast.get_docstring(ast.parse((package / "__init__.py").read_text()))
    held = sorted([p.stem for p in package.glob("*.py") if p.name != "__init__.py"]
                  + [p.parent.name for p in package.glob("*/__init__.py")])
    assert [name for name in held if f"``{name}``" not in doc] == [], package.name


def test_at_most_six_top_level_modules_and_at_least_five_layers():
    assert len(list(PACKAGE_DIR.glob("*.py"))) <= 6 and len(LAYERS) >= 5


#: What a parse of the workflow must not import: the simulator, and the libraries that cost
#: most of a second each to load and are needed only by the jobs (plots, tables, solvers).
PARSE_BLOCKED = ("exudyn", "matplotlib", "pandas", "scipy")


def _blocked(tmp_path, packages=("exudyn",)) -> dict:
    """An environment in which importing any of ``packages`` fails, naming it."""
    for package in packages:
        fake = tmp_path / "blocked" / package
        fake.mkdir(parents=True)
        (fake / "__init__.py").write_text(f'raise ImportError("{package} imported: this step '
                                          'must not need it")\n')
    return os.environ | {"PYTHONPATH": os.pathsep.join(filter(None, (
        str(tmp_path / "blocked"), os.environ.get("PYTHONPATH"))))}


def test_resolving_and_validating_a_config_import_no_simulator_plots_or_tables(tmp_path):
    code = ("from dascs_repro.config.loading import load_config\n"
            "from dascs_repro.config.resolve import run_config\n"
            "from dascs_repro.studies.plan import plan_studies\n"
            f"c = load_config({str(ROOT / 'config' / 'config.yaml')!r})\n"
            "run_config(c, 'paper', 'DASCS'); plan_studies(c)\n")
    result = subprocess.run([sys.executable, "-c", code], env=_blocked(tmp_path, PARSE_BLOCKED),
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


@pytest.mark.workflow
def test_snakemake_builds_the_dag_without_the_simulator_plots_or_tables(tmp_path, monkeypatch):
    """Every Snakemake call parses the workflow (each test's, each cluster job's): a parse
    that loaded matplotlib, pandas or scipy would pay seconds for nothing."""
    repo = make_repo(tmp_path / "repo", short_config())
    for key, value in _blocked(tmp_path, PARSE_BLOCKED).items():
        if key == "PYTHONPATH":
            monkeypatch.setenv(key, value)
    assert "simulate" in snakemake(repo, "-n", "all", "studies").stdout
