"""What `make mutation` asks mutmut to run: for each module, the names of its mutants that
have no verdict yet, read from the ``.meta`` file a run left in ``mutants/``; a module
without one (never run) by its pattern, ``dascs_repro.<module>.*``.

mutmut 3.8.1 reruns every mutant whose name matches one given on its command line, scored
or not (``mutmut run`` lets a verdict stand only when no name is given), so a run named
by the modules' patterns starts again from the first mutant. Naming the unscored ones
resumes it (docs/mutation.md). Prints one name per line, nothing when every mutant of the
modules has its verdict.

Usage: ``.venv/bin/python tools/mutation_names.py model.plant run.closed_loop``
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def names_to_run(modules: list[str], mutants: Path = ROOT / "mutants") -> list[str]:
    """The unscored mutants of ``modules`` (dotted, below ``dascs_repro``), or a module's
    pattern where ``mutants`` holds no verdicts of it."""
    names = []
    for module in modules:
        meta = mutants / "src" / "dascs_repro" / (module.replace(".", "/") + ".py.meta")
        if not meta.is_file():
            names.append(f"dascs_repro.{module}.*")
            continue
        verdicts = json.loads(meta.read_text(encoding="utf-8"))["exit_code_by_key"]
        names += [name for name, code in verdicts.items() if code is None]
    return names


if __name__ == "__main__":
    print("\n".join(names_to_run(sys.argv[1:])))
