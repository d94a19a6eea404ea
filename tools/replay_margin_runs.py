"""Rerun a sample of the margin runs a comparison checkpoint holds with the code of today,
and compare each verdict with the stored one: a check that a change to how a run is
computed (not to what it computes) leaves a checkpoint under way valid.

It replays the comparison of ``--config`` from a copy of ``--checkpoint`` up to the first
batch of margin runs (the delay margins' round 1; phase 1 comes from the checkpoint, no
run is made), takes the batch's runs the checkpoint holds, and reruns ``--failed`` of the
failing ones and ``--held`` of the holding ones, spread over the batch, on one process,
printing each stored and new verdict and SAME or DIFFERENT. Exit code 1 if any differs.

Usage (from the repository root, inside the project venv)::

    .venv/bin/python tools/replay_margin_runs.py --failed 6 --held 3 \\
        --checkpoint docs/comparison_rerun/comparison_front.evaluations.jsonl

A failing run stops within seconds; a holding one is a whole 60 s margin run (about a
minute of CPU).
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor

import dascs_repro.search.harness as harness
from dascs_repro.config.loading import load_config
from dascs_repro.search.comparison import compare
from dascs_repro.search.stability_margins import survives


class _FirstMarginBatch(Exception):
    """Raised when the comparison submits its first batch of margin runs."""

    def __init__(self, stored):
        super().__init__("first margin batch")
        self.stored = stored


def _stored_margin_runs(config: dict, checkpoint: str) -> list[tuple]:
    """(job, stored verdict) of each run of the first margin batch the checkpoint holds."""
    replay = harness.Search.map

    def first_batch(search, fn, jobs, on_result=None):
        if fn is not survives:
            return replay(search, fn, jobs, on_result)
        raise _FirstMarginBatch([(job, value) for job in jobs for found, value in
                                 [search.checkpoint.get(harness.Checkpoint.key(fn, job))]
                                 if found])

    harness.Search.map = first_batch
    try:
        with tempfile.TemporaryDirectory() as tmp, open(os.devnull, "w") as quiet:
            copy = shutil.copy(checkpoint, os.path.join(tmp, "checkpoint.jsonl"))
            compare(config, workers=1, checkpoint=copy, stream=quiet)
    except _FirstMarginBatch as batch:
        return batch.stored
    finally:
        harness.Search.map = replay
    return []


def _timed(job) -> tuple[str, float]:
    start = time.process_time()
    return survives(job), time.process_time() - start


def _spread(items: list, n: int) -> list:
    return [items[i * len(items) // n] for i in range(min(n, len(items)))]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--checkpoint", required=True)
    parser.add_argument("--failed", type=int, default=6)
    parser.add_argument("--held", type=int, default=3)
    args = parser.parse_args()
    stored = _stored_margin_runs(load_config(args.config), args.checkpoint)
    failed = [run for run in stored if run[1]]
    held = [run for run in stored if not run[1]]
    print(f"{len(stored)} runs of the first margin batch in the checkpoint: "
          f"{len(failed)} failed, {len(held)} held", flush=True)
    sample = _spread(failed, args.failed) + _spread(held, args.held)
    differ = 0
    with ProcessPoolExecutor(1) as pool:
        for (job, value), (now, cpu) in zip(sample, pool.map(_timed, [j for j, _ in sample])):
            same = now == value
            differ += not same
            print(f"{job[1]} {job[2]} = {job[3]:.6g}, {job[4]}: stored {value!r}\n"
                  f"    now {now!r} ({cpu:.0f} s CPU) {'SAME' if same else 'DIFFERENT'}",
                  flush=True)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
