"""One harness for every search over the config: the tuning, the calibration and the
margin checks submit their evaluations through it.

* An **executor** runs a batch of evaluations and yields their results in the order of
  the batch, whatever order they finish in, so that a search is deterministic: the same
  record whatever the executor and the number of workers
  (:mod:`dascs_repro.search.executors`: this machine's processes by default, or a Dask
  cluster, SLURM's included).
* A **checkpoint** (:class:`Checkpoint`) keeps every finished evaluation, keyed by what it
  computed; a search rerun with the same file replays those and runs only the rest, so
  an interrupted search ends exactly as an uninterrupted one would.
* A **progress line** (:class:`Progress`) after each finished unit of work: done of
  total, the best so far and the time left.

:meth:`Search.map` puts the three together. A job that carries a config carries only
the part its runs read (:func:`config_sections`, the workflow's rule parameters too), so
that an edit elsewhere in the config keeps its checkpointed evaluations.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable, Iterable
from pathlib import Path

from dascs_repro.text import sha256_digest

__all__ = ["Checkpoint", "Progress", "Search", "config_sections"]


def config_sections(config: dict, *sections: str, scenarios=None) -> dict:
    """The part of ``config`` a job reads: its ``sections``, and of its ``scenarios`` only
    those named (all if None).

    A section may be dotted (``"tuning.growth_check"``: that value alone, under its
    path). What a job's checkpoint key (:meth:`Checkpoint.key`) or a rule's parameters
    (Snakemake's params rerun trigger) are computed from: an edit to the config changes
    them exactly when it changes what the job reads.
    """
    part = {}
    for name in sections:
        *parents, last = name.split(".")
        source, target = config, part
        for key in parents:
            source, target = _section(source, key, name), target.setdefault(key, {})
        target[last] = _section(source, last, name)
    part["scenarios"] = (config["scenarios"] if scenarios is None
                         else {s: _section(config["scenarios"], s, f"scenarios.{s}")
                               for s in scenarios})
    return part


class Checkpoint:
    """Finished evaluations of a search in a JSON-lines file, one ``{"key", "value"}``
    per line, ``key`` the sha256 of the evaluating function's name and its job.

    A line cut short by a crash is ignored (that evaluation runs again), and ended, so
    that the next evaluation's line does not join it. ``path=None`` keeps nothing. Values
    must be JSON (floats round-trip exactly; infinity is written as ``Infinity``).
    """

    def __init__(self, path: str | os.PathLike | None = None):
        self.path = None if path is None else Path(path)
        self._done: dict[str, object] = {}
        if self.path is not None and self.path.is_file():
            text = self.path.read_text()
            for line in text.splitlines():
                try:
                    entry = json.loads(line)
                except json.JSONDecodeError:
                    continue
                self._done[entry["key"]] = entry["value"]
            if text and not text.endswith("\n"):  # a line cut short: end it
                with open(self.path, "a") as fh:
                    fh.write("\n")

    def __len__(self) -> int:
        return len(self._done)

    @staticmethod
    def key(fn: Callable, job) -> str:
        """What identifies an evaluation: the function and its whole job."""
        return sha256_digest([f"{fn.__module__}.{fn.__qualname__}", job], prefix="",
                             json_options={"sort_keys": True, "default": str})

    def get(self, key: str) -> tuple[bool, object]:
        return (True, self._done[key]) if key in self._done else (False, None)

    def put(self, key: str, value) -> None:
        self._done[key] = value
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with open(self.path, "a") as fh:
                fh.write(json.dumps({"key": key, "value": value}) + "\n")
                fh.flush()
                os.fsync(fh.fileno())


class Progress:
    """One line per finished unit of work on ``stream``::

        [  3.2 min] stage 1 pass 2, coordinate: 5/19, best J 0.1402 mm, ~4.1 min left in this part

    A part is a run of calls with the same ``part`` label; its time left extrapolates the
    mean time per unit since the part began, over the units run: ``replayed`` of the
    ``done`` came from a checkpoint (a resumed search) and took no time. ``total`` None
    gives "5 done".
    """

    def __init__(self, stream=sys.stderr):
        self.stream = stream
        self.start = self._last = time.perf_counter()
        self._part, self._part_start = None, self.start

    def __call__(self, part: str, done: int, total: int | None, best: str = "",
                 replayed: int = 0) -> None:
        now = time.perf_counter()
        if part != self._part:
            self._part, self._part_start = part, self._last
        text = f"[{(now - self.start) / 60:5.1f} min] {part}: "
        text += f"{done}/{total}" if total else f"{done} done"
        if best:
            text += f", {best}"
        if total and done > replayed:
            left = (now - self._part_start) / (done - replayed) * max(total - done, 0)
            text += f", ~{left / 60:.1f} min left in this part"
        self.stream.write(text + "\n")
        self.stream.flush()
        self._last = now


class Search:
    """Evaluations through an executor, replayed from a checkpoint where done.

    Parameters
    ----------
    executor
        An object with ``map(fn, jobs)`` yielding results in job order
        (:mod:`dascs_repro.search.executors`).
    checkpoint : Checkpoint, optional
        Where finished evaluations are kept and found again.
    """

    def __init__(self, executor, checkpoint: Checkpoint | None = None):
        self.executor = executor
        self.checkpoint = Checkpoint() if checkpoint is None else checkpoint
        self.evaluated = 0  # evaluations run (not replayed) by this Search
        self.replayed = 0

    def map(self, fn: Callable, jobs: Iterable, on_result: Callable | None = None) -> list:
        """``[fn(job) for job in jobs]``, each from the checkpoint or the executor; jobs of
        the same key (two candidates with the same config, say) run once, the later ones
        taking the first one's result as a replay.

        ``on_result(index, result)`` runs as each result is known, in job order.
        """
        jobs = list(jobs)
        keys = [Checkpoint.key(fn, job) for job in jobs]
        results, todo, first = [None] * len(jobs), [], {}
        for i, key in enumerate(keys):
            found, value = self.checkpoint.get(key)
            if found:
                results[i] = value
                self.replayed += 1
            elif key in first:
                self.replayed += 1
            else:
                first[key] = i
                todo.append(i)
        fresh = self.executor.map(fn, [jobs[i] for i in todo]) if todo else iter(())
        pending = iter(todo)
        next_fresh = next(pending, None)
        for i in range(len(jobs)):
            if i == next_fresh:
                results[i] = next(fresh)
                self.checkpoint.put(keys[i], results[i])
                self.evaluated += 1
                next_fresh = next(pending, None)
            elif first.get(keys[i], i) != i:
                results[i] = results[first[keys[i]]]
            if on_result is not None:
                on_result(i, results[i])
        return results


def _section(mapping: dict, key: str, name: str):
    if not isinstance(mapping, dict) or key not in mapping:
        raise KeyError(f"config key `{name}`: not in the config")
    return mapping[key]
