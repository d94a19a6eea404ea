"""What `make mutation` asks mutmut to run, module by module: the mutants that have no
verdict yet in the ``.meta`` file a run left in ``mutants/``, and, by pattern, every
mutant of a function changed since its mutants were made (mutmut resets their verdicts
when it makes them again); a module without a ``.meta`` (never run) by its pattern,
``dascs_repro.<module>.*``. A function added since gets its mutants from this run and
its verdicts from the next.

mutmut 3.8.1 reruns every mutant whose name matches one given on its command line, scored
or not (``mutmut run`` lets a verdict stand only when no name is given), so a run named
by the modules' patterns starts again from the first mutant; naming these resumes it
(docs/mutation.md). Prints one name per line; nothing when there is nothing to run.

Usage: ``.venv/bin/python tools/mutation_names.py model.plant run.closed_loop``
"""

from __future__ import annotations

import sys
from pathlib import Path

from mutmut_state import MUTANTS, ROOT, stale_functions, verdicts


def names_to_run(modules: list[str], mutants: Path = MUTANTS, root: Path = ROOT) -> list[str]:
    """The unscored mutants of ``modules`` (dotted, below ``dascs_repro``) and the
    patterns of their changed functions, or a module's pattern where ``mutants`` holds no
    verdicts of it."""
    names = []
    for module in modules:
        found = verdicts(module, mutants)
        if found is None:
            names.append(f"dascs_repro.{module}.*")
            continue
        stale = stale_functions(module, mutants, root)
        names += [name for name, code in found.items()
                  if code is None and name.rsplit(".", 1)[-1].split("__mutmut_")[0] not in stale]
        names += [f"dascs_repro.{module}.{stem}__mutmut_*" for stem in stale
                  if any(n.rsplit(".", 1)[-1].startswith(f"{stem}__mutmut_") for n in found)]
    return names


if __name__ == "__main__":
    names = names_to_run(sys.argv[1:])
    if names:
        print("\n".join(names))
