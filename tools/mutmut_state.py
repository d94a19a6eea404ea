"""What a ``make mutation`` run left in ``mutants/``, read for the two mutation tools
(``tools/mutation_names.py``, ``tools/rescore_survivors.py``): each module's verdicts
(its ``.meta`` file) and the functions whose mutants were made from other code than
today's (mutmut's copy of the original, ``x_f__mutmut_orig`` or
``xǁClassǁmethod__mutmut_orig``, against the function in ``src/``).

mutmut names a mutant ``x_f__mutmut_N`` (function ``f``) or ``xǁClassǁmethod__mutmut_N``
(a method of ``Class``).
"""

from __future__ import annotations

import ast
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MUTANTS = ROOT / "mutants"


def module_path(module: str) -> str:
    """``run.closed_loop`` -> ``src/dascs_repro/run/closed_loop.py``."""
    return f"src/dascs_repro/{module.replace('.', '/')}.py"


def qualified(mutant: str) -> tuple[str | None, str]:
    """A mutant's (or mutmut's ``__mutmut_orig``) function: (class or None, name)."""
    stem = mutant.rsplit(".", 1)[-1].split("__mutmut_")[0]
    if stem.startswith("xǁ"):
        _, cls, name = stem.split("ǁ")
        return cls, name
    return None, stem[2:]


def find(tree: ast.Module, cls: str | None, name: str) -> ast.FunctionDef | None:
    """The function ``name`` at module level (``cls`` None) or in class ``cls``."""
    scope = tree.body
    if cls is not None:
        scope = next((n.body for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls),
                     [])
    return next((n for n in scope if isinstance(n, ast.FunctionDef) and n.name == name), None)


def mutant_name(cls: str | None, name: str) -> str:
    """mutmut's stem of ``cls.name``'s mutants."""
    return f"xǁ{cls}ǁ{name}" if cls else f"x_{name}"


def source_of(source: str, node: ast.FunctionDef, renamed: str | None = None) -> str:
    """A function's source at column 0, its ``def`` renamed to ``renamed``."""
    text = ast.get_source_segment(source, node, padded=True)
    lines = [line[node.col_offset:] if line.strip() else line for line in text.splitlines()]
    text = "\n".join(lines)
    return text.replace(f"def {node.name}(", f"def {renamed}(", 1) if renamed else text


def stale_functions(module: str, mutants: Path = MUTANTS, root: Path = ROOT) -> list[str]:
    """The stems of the functions of ``module`` whose mutants in ``mutants`` were made
    from other code than today's, or that have none (new functions): every function of
    ``src/`` whose source differs from mutmut's ``__mutmut_orig`` copy of it. None where
    ``mutants`` holds no mutated copy of the module (only its ``.meta``, copied back from
    docs/mutation_progress/ into a fresh checkout): mutmut, making the mutants again,
    resets the verdicts of the functions it finds changed, and the next run names them."""
    path = mutants / module_path(module)
    if not path.is_file():
        return []
    source = (root / module_path(module)).read_text(encoding="utf-8")
    copied = path.read_text(encoding="utf-8")
    today, then = ast.parse(source), ast.parse(copied)
    stale = []
    for cls, node in _functions(today):
        stem = mutant_name(cls, node.name)
        orig = find(then, cls, f"{stem}__mutmut_orig")
        if orig is None or source_of(copied, orig, node.name) != source_of(source, node):
            stale.append(stem)
    return stale


def verdicts(module: str, mutants: Path = MUTANTS) -> dict[str, int | None] | None:
    """mutmut's exit code per mutant of ``module`` (None: not run), or None before its
    first run."""
    meta = mutants / (module_path(module) + ".meta")
    if not meta.is_file():
        return None
    return json.loads(meta.read_text(encoding="utf-8"))["exit_code_by_key"]


def _functions(tree: ast.Module):
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            yield None, node
        elif isinstance(node, ast.ClassDef):
            yield from ((node.name, n) for n in node.body if isinstance(n, ast.FunctionDef))
