"""A copy of the workflow that runs on its own, for the tests, the benchmark and the
cluster test: the files of :data:`WORKFLOW_FILES`, nothing generated."""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

__all__ = ["WORKFLOW_FILES", "copy_workflow"]

#: What a copy holds: the workflow, its config, the committed calibration records that
#: the audit (part 3) and the article read, the example controller the config registers,
#: and the article's template and metadata (rule ``article``).
WORKFLOW_FILES = ("Snakefile", "workflow", "config", "docs/calibration_record.json",
                  "docs/calibration_drives_record.json",
                  "docs/calibration_seeds/drives_seed2026.json",
                  "docs/calibration_seeds/drives_seed2.json",
                  "docs/calibration_seeds/drives_seed3.json", "examples", "article/article.typ",
                  "metadata.yaml")


def copy_workflow(root: Path, dest: Path, config: dict | None = None,
                  extra: tuple[str, ...] = ()) -> Path:
    """Copy :data:`WORKFLOW_FILES` and ``extra`` (paths relative to the checkout ``root``)
    into ``dest``; with ``config``, write it as the copy's config/config.yaml."""
    for name in (*WORKFLOW_FILES, *extra):
        src, target = Path(root) / name, Path(dest) / name
        target.parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, target, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, target)
    if config is not None:
        (Path(dest) / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    return Path(dest)
