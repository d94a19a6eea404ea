"""Where a search's evaluations run (dascs_repro.search.executors): the Dask executors give
the same results in the same order as the local pool, a worker that dies mid-search loses
no result, a real search's record does not depend on the executor, and a bad executor is
refused before anything runs."""
import importlib.util
import json
import os
import sys
import time

import cloudpickle
import pytest
import yaml
from distributed import LocalCluster

from dascs_repro.cli import main
from dascs_repro.search.executors import LocalPool, check_executor, open_executor
from dascs_repro.search.harness import Checkpoint, Search
from workflow_helpers import short_config

# Dask's workers are fresh interpreters that cannot import this test module: send its
# functions by value.
cloudpickle.register_pickle_by_value(sys.modules[__name__])


def _slow_square(x):
    time.sleep(0.05 * (3 - x % 3))  # later jobs finish first
    return x * x


def _dies_once(job):
    """Ends its worker process the first time it runs ``job`` (a marker file remembers)."""
    x, marker = job
    if x == 2 and not os.path.exists(marker):
        open(marker, "w").close()
        os._exit(1)
    return x * x


def test_dask_returns_results_in_job_order_like_the_local_pool():
    jobs = list(range(8))
    with LocalPool(2) as pool:
        local = list(pool.map(_slow_square, jobs))
    with open_executor("dask", 2) as pool:
        assert pool.workers == 2
        assert list(pool.map(_slow_square, jobs)) == local == [x * x for x in jobs]


def test_a_running_scheduler_is_used_by_its_address():
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        with open_executor(cluster.scheduler_address, 1) as pool:
            assert list(pool.map(_slow_square, [1, 2, 3])) == [1, 4, 9]


def test_a_worker_that_dies_mid_search_loses_no_result(tmp_path):
    # The worker running job 2 exits; Dask gives the job to a worker again (a new one,
    # started by its nanny) and the search ends with every result, each checkpointed.
    marker = tmp_path / "died"
    checkpoint = Checkpoint(tmp_path / "evaluations.jsonl")
    with open_executor("dask", 2) as pool:
        search = Search(pool, checkpoint)
        results = search.map(_dies_once, [(x, str(marker)) for x in range(6)])
    assert marker.exists(), "the worker never died: the test tested nothing"
    assert results == [x * x for x in range(6)] and len(checkpoint) == 6


@pytest.mark.parametrize("name, workers, message", [
    ("threads", 2, r"--executor = 'threads': must be one of local, dask, slurm or a Dask "
                   r"scheduler's address tcp://host:port"),
    ("local", 0, r"--workers = 0: must be an integer >= 1"),
])
def test_a_bad_executor_is_refused_with_what_is_allowed(name, workers, message):
    with pytest.raises(ValueError, match=message):
        check_executor(name, workers)
    with pytest.raises(ValueError, match=message), open_executor(name, workers):
        pass


def test_a_dask_executor_without_its_package_says_what_to_install(monkeypatch):
    find_spec = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name: None if name == "dask_jobqueue" else find_spec(name))
    with pytest.raises(ValueError, match=r"'slurm' needs the Python package `dask_jobqueue`: "
                                         r"pip install -c requirements.lock"):
        check_executor("slurm", 2)


@pytest.mark.exudyn
@pytest.mark.slow
@pytest.mark.acceptance
def test_a_calibration_through_dask_writes_the_local_record(tmp_path, capsys):
    # Two coarse points and one step of the local optimizer, both controllers, on the 1 s
    # scenario: the records (wall time aside) are equal.
    config = short_config()
    config["tuning"]["robustness"] = {"nominal": {}}
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    records = {}
    for executor in ("local", "dask"):
        out = tmp_path / f"{executor}.json"
        assert main(["calibrate", "--config", str(tmp_path / "config.yaml"), "--executor",
                     executor, "--budget", "coarse=2,local=1,scan_per_direction=0",
                     "--out", str(out)]) == 0
        records[executor] = json.loads(out.read_text())
        records[executor].pop("wall_time_s")
    assert len(records["local"]["history"]) >= 3
    assert records["dask"] == records["local"]
