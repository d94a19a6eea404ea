"""Code fingerprints per layer, so that a job reruns only when the code it runs changed.

Snakemake's ``code`` rerun trigger sees only a rule's own script; the logic lives in this
package, so every rule carries the fingerprint of the layer it runs as a parameter. A
layer's fingerprint covers its own files, those of every layer it may import
(:data:`LAYERS`, transitively) and the shared :data:`FOUNDATION` modules: editing the plant
reruns every simulation, editing the figures reruns the figures and nothing upstream.
A test checks that every module imports only the layers its own layer may import.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

__all__ = ["PACKAGE_DIR", "FOUNDATION", "LAYERS", "layer_closure", "layer_files",
           "layer_fingerprint"]

PACKAGE_DIR = Path(__file__).resolve().parents[1]
#: Modules at the package's top level that every layer may import.
FOUNDATION = ("__init__.py", "errors.py", "atomic.py", "text.py")
#: Each layer (a subpackage) -> the layers it may import, bottom to top.
LAYERS = {
    "model": (),
    "control": (),
    "config": ("model", "control"),
    "run": ("model", "control", "config"),
    "analysis": ("run",),
    "outputs": ("analysis",),
    "audit": ("model", "control", "analysis", "outputs"),
    "studies": ("config", "run", "analysis", "outputs", "audit"),
    "search": ("config", "run", "analysis", "outputs"),
    "pipeline": ("config", "run", "analysis", "outputs", "audit", "studies", "search"),
}


def layer_closure(layer: str) -> tuple[str, ...]:
    """``layer`` and every layer it may import, directly or through another, sorted."""
    seen, todo = set(), [layer]
    while todo:
        name = todo.pop()
        if name not in seen:
            seen.add(name)
            todo.extend(LAYERS[name])
    return tuple(sorted(seen))


def layer_files(layer: str, package_dir: Path = PACKAGE_DIR) -> list[Path]:
    """The ``.py`` files a job of ``layer`` runs: its closure's and the foundation's."""
    files = [package_dir / name for name in FOUNDATION]
    for name in layer_closure(layer):
        files += sorted((package_dir / name).rglob("*.py"))
    return sorted(files)


def layer_fingerprint(layer: str, package_dir: Path = PACKAGE_DIR) -> str:
    """sha256 over the relative paths and bytes of :func:`layer_files`."""
    digest = hashlib.sha256()
    for path in layer_files(layer, package_dir):
        digest.update(path.relative_to(package_dir).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()
