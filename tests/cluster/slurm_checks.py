"""The workflow and a search on a real SLURM (issues #15, #26), as docs/cluster.md tells a
user to run them: the workflow through `--executor slurm` and the project's profile
profiles/slurm, a search through Dask workers that are SLURM jobs.

Run by tests/cluster/run.sh (`make cluster-test`), which starts a one-node SLURM, sets
DASCS_SLURM_DIR (its files) and DASCS_SLURM_PARTITION, and names this file to pytest
(its name is not test_*.py, so that `make test`, which has no SLURM, never collects it). Each test works in copies of the
workflow (tests/workflow_helpers.make_repo) plus the profiles, with short runs:

* a study of 9 runs (3 payload masses x 3 controllers of a 1 s scenario) in 3 batch
  jobs, plus its summary: every job goes through SLURM (its SLURM job id in Snakemake's
  output, and SLURM's own queue and job-completion record know it, as COMPLETED), and
  the results are byte-identical to the same study run locally (`--cores 2`);
* a run that fails at its first sample: the Snakemake run fails, names the job's log,
  SLURM records the job as FAILED, and no output is left behind. It runs in the
  background: most of a SLURM run here is the executor's polling, and that overlaps
  the study's runs (its job has ended before they start);
* a small calibration (`dascs-repro calibrate --executor slurm`) on two Dask workers that
  are SLURM jobs, stopped and resumed from its checkpoint, one worker job cancelled
  mid-search: its record equals the local run's."""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from workflow_helpers import (ROOT, make_repo, output_checksums, parse_jobs, short_config,
                              snakemake_command, snakemake_env)

SLURM_DIR = Path(os.environ["DASCS_SLURM_DIR"])
PARTITION = os.environ["DASCS_SLURM_PARTITION"]
#: What a user puts in their own profile for this cluster (docs/cluster.md): the
#: partition; `squeue` as the status command, because this cluster keeps
#: no accounting database (`sacct` is there but answers nothing, docs/cluster.md); the
#: first status check after 1 s instead of 40 s, because these jobs take seconds.
SITE_PROFILE = {
    "default-resources": [f"slurm_partition={PARTITION}"],
    "slurm-status-command": "squeue",
    "slurm-init-seconds-before-status-checks": 1,
}
#: Bound of one Snakemake call (s): SIGTERM, then SIGKILL KILL_AFTER_S later (a hung
#: Snakemake ignored SIGTERM, docs/cluster.md).
SNAKEMAKE_LIMIT_S = 240
KILL_AFTER_S = 10
#: Bound of one SLURM client call (s).
CLIENT_LIMIT_S = 20
#: The study: one axis of the 1 s `paper` scenario of short_config, every controller at
#: every point (the payload moves them all), three runs a batch job.
STUDY = {"description": "payload mass (cluster test)", "base": "paper",
         "values": {"payload.mass": [20.0, 40.0, 60.0]}}
STUDY_RUNS = 9
BATCH_SIZE = 3
#: SLURM job states of a job that has not ended.
ACTIVE_STATES = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING"}
#: A run of the scenario `second` (PID only), which failing_config makes fail.
FAILING_TARGET = "results/sim/second/PID.csv.gz"
#: Snakemake's line for a job the SLURM executor submitted (plugin 2.8.0).
SUBMITTED = re.compile(r"Job (\d+) has been submitted with SLURM jobid (\d+) \(log: (\S+)\)\.")


def cluster_repo(dest: Path, config: dict) -> Path:
    """A workflow copy with the project's profiles, as a user's checkout has them."""
    repo = make_repo(dest, config)
    shutil.copytree(ROOT / "profiles", repo / "profiles")
    return repo


def site_profile(dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "config.yaml").write_text(yaml.safe_dump(SITE_PROFILE, sort_keys=False))
    return dest


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


# run.sh ends this pytest with SIGTERM when it is itself stopped: unwind, so that every
# running Snakemake's process group is ended too (Run.finish).
signal.signal(signal.SIGTERM, _raise_interrupt)


class Run:
    """One Snakemake call in ``repo``, started at once in its own process group, its
    output (stdout and stderr) in ``repo/snakemake.out``. It is bounded by
    SNAKEMAKE_LIMIT_S from its start: past that, or on any interruption while waiting
    for it, its whole group gets SIGTERM, and SIGKILL KILL_AFTER_S later."""

    def __init__(self, repo: Path, *args: str):
        self.repo, self.args = repo, args
        self.out = repo / "snakemake.out"
        self.start = time.perf_counter()
        with self.out.open("w") as out:
            self.proc = subprocess.Popen(snakemake_command(*args), cwd=repo, env=snakemake_env(),
                                         stdout=out, stderr=subprocess.STDOUT,
                                         start_new_session=True)

    def finish(self) -> tuple[subprocess.CompletedProcess, float]:
        """Wait for it; the result (returncode, stdout) and its wall time (s)."""
        left = SNAKEMAKE_LIMIT_S - (time.perf_counter() - self.start)
        try:
            self.proc.wait(timeout=max(left, 0.0))
        except subprocess.TimeoutExpired:
            self.end()
            raise AssertionError(f"snakemake {' '.join(self.args)} hit its {SNAKEMAKE_LIMIT_S} s "
                                 f"bound:\n{self.out.read_text()[-4000:]}") from None
        except BaseException:
            self.end()
            raise
        wall = time.perf_counter() - self.start
        return subprocess.CompletedProcess(self.args, self.proc.returncode,
                                           self.out.read_text()), wall

    def end(self) -> None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGTERM)
        with contextlib.suppress(subprocess.TimeoutExpired):
            self.proc.wait(timeout=KILL_AFTER_S)
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait()


def through_slurm(repo: Path, profile: Path, *targets: str) -> Run:
    """The command of docs/cluster.md, with the user's profile for this cluster."""
    return Run(repo, "--workflow-profile", "profiles/slurm", "--profile", str(profile), *targets)


def slurm_states(job_ids) -> dict[str, tuple[str, str]]:
    """SLURM job id -> (state, comment) as SLURM's queue reports it (it keeps finished
    jobs for MinJobAge = 300 s; the executor writes `rule_<name>...` as the comment)."""
    out = subprocess.run(["timeout", "-k", "5", str(CLIENT_LIMIT_S), "squeue", "-h",
                          "--states=all", "-j", ",".join(job_ids), "-o", "%i|%T|%k"],
                         capture_output=True, text=True, check=True).stdout
    return {i: (state, comment) for i, state, comment in
            (line.split("|", 2) for line in out.splitlines())}


def completion_records() -> dict[str, str]:
    """SLURM job id -> JobState in SLURM's job-completion log (jobcomp/filetxt)."""
    text = (SLURM_DIR / "log" / "jobcomp.log").read_text()
    return dict(re.findall(r"JobId=(\d+) .*?JobState=(\S+)", text))


def submitted(output: str) -> dict[int, tuple[str, str]]:
    """Snakemake job id -> (SLURM job id, SLURM log) of every job sent to SLURM."""
    return {int(job): (slurm_id, log) for job, slurm_id, log in SUBMITTED.findall(output)}


def wait_until_ended(run: Run) -> None:
    """Until the SLURM job that ``run`` submitted has ended (bounded by the run's own
    bound); its Snakemake may still be polling."""
    while True:
        sent = submitted(run.out.read_text())
        if sent and all(slurm_states([i])[i][0] not in ACTIVE_STATES for i, _ in sent.values()):
            return
        if run.proc.poll() is not None:
            return
        if time.perf_counter() - run.start > SNAKEMAKE_LIMIT_S:
            run.end()
            raise AssertionError(f"the SLURM job of {run.args} did not end in {SNAKEMAKE_LIMIT_S} s")
        time.sleep(0.5)


def study_config() -> dict:
    config = short_config()
    config["studies"] = {"probe": STUDY}
    config["study_batch_size"] = BATCH_SIZE
    return config


def failing_config() -> dict:
    """An actuator force limit of 1 N: every run breaks it at its first sample."""
    config = short_config()
    config["plant"]["actuator_force_limit"] = 1.0
    return config


@dataclass
class Results:
    local: Path
    local_s: float
    slurm: Path
    slurm_result: subprocess.CompletedProcess
    slurm_s: float
    failing: Path
    failing_result: subprocess.CompletedProcess


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> Results:
    """The failing run through SLURM, in the background; once its job has ended (its
    Snakemake goes on polling for a while), the study locally, then through SLURM."""
    base = tmp_path_factory.mktemp("runs")
    profile = site_profile(base / "site-profile")
    print("\n[cluster test] a run that fails at its first sample, through SLURM, in the "
          "background ...", flush=True)
    failing = through_slurm(cluster_repo(base / "failing", failing_config()), profile,
                            FAILING_TARGET)
    try:
        wait_until_ended(failing)   # so that it does not share the cores with the study
        config = study_config()
        print(f"[cluster test] the study ({STUDY_RUNS} runs) locally, --cores 2 ...", flush=True)
        local = cluster_repo(base / "local", config)
        local_result, local_s = Run(local, "--cores", "2", "studies").finish()
        assert local_result.returncode == 0, local_result.stdout[-4000:]
        print("[cluster test] the same study through SLURM ...", flush=True)
        slurm = cluster_repo(base / "slurm", config)
        slurm_result, slurm_s = through_slurm(slurm, profile, "studies").finish()
        failing_result, _ = failing.finish()
    except BaseException:
        failing.end()
        raise
    return Results(local, local_s, slurm, slurm_result, slurm_s, failing.repo, failing_result)


def test_a_study_through_slurm_is_byte_identical_to_the_local_run(results):
    result, local, repo = results.slurm_result, results.local, results.slurm
    assert result.returncode == 0, result.stdout[-4000:]

    # Every job but the target rule `studies` (a local rule, it runs nothing) was
    # submitted, and SLURM ran each as the job of that rule.
    jobs = parse_jobs(result.stdout)
    work = {i: job.name for i, job in jobs.items() if job.name != "studies"}
    expected = {f"study_probe_batch{k}" for k in range(STUDY_RUNS // BATCH_SIZE)}
    assert set(work.values()) == expected | {"study_probe_summary", "studies_summary"}
    sent = submitted(result.stdout)
    assert set(sent) == set(work), f"jobs not sent to SLURM: {set(work) - set(sent)}"
    states = slurm_states([sent[i][0] for i in work])
    records = completion_records()
    for i in sorted(work):
        slurm_id = sent[i][0]
        assert states[slurm_id][0] == "COMPLETED", (work[i], slurm_id, states.get(slurm_id))
        assert states[slurm_id][1] == f"rule_{work[i]}", (work[i], states[slurm_id])
        assert records.get(slurm_id) == "COMPLETED", (work[i], slurm_id, records.get(slurm_id))
    print("\n[cluster test] SLURM job ids: "
          + ", ".join(f"{sent[i][0]} ({work[i]})" for i in sorted(work)), flush=True)

    # The same files with the same bytes (run metadata with wall times left out).
    points = (local / "results" / "studies" / "probe" / "points.csv").read_text()
    assert "status" in points and ",failed," not in points
    local_sums, slurm_sums = output_checksums(local), output_checksums(repo)
    assert "results/studies/probe/points.csv" in local_sums
    assert len([f for f in local_sums if f.startswith("results/metrics/")]) == STUDY_RUNS
    differing = sorted(f for f in local_sums.keys() | slurm_sums.keys()
                       if local_sums.get(f) != slurm_sums.get(f))
    assert not differing, f"SLURM and local results differ: {differing}"
    print(f"[cluster test] {len(local_sums)} files byte-identical; the study took "
          f"{results.local_s:.1f} s locally (--cores 2) and {results.slurm_s:.1f} s through "
          "SLURM", flush=True)


def test_a_failed_job_fails_the_run_and_names_its_log(results):
    result, repo = results.failing_result, results.failing
    assert result.returncode == 1, result.stdout[-4000:]
    log = "logs/simulate/second/PID.log"
    assert re.search(rf"Error in rule simulate:(\n\s+.*)*\n\s+log: {re.escape(log)}",
                     result.stdout), result.stdout[-4000:]
    assert "exceeds plant.actuator_force_limit" in (repo / log).read_text()
    (slurm_id, slurm_log), = submitted(result.stdout).values()
    assert f"SLURM-job '{slurm_id}' failed" in result.stdout
    assert slurm_states([slurm_id])[slurm_id][0] == "FAILED"
    assert completion_records().get(slurm_id) == "FAILED"
    assert slurm_log in result.stdout and Path(slurm_log).is_file()   # kept for a failure
    for output in (FAILING_TARGET, "results/sim/second/PID.json"):
        assert not (repo / output).exists(), f"a failed job left {output}"
    print(f"\n[cluster test] SLURM job {slurm_id} FAILED, as it must; Snakemake named "
          f"{log} and {slurm_log}", flush=True)


#: The search: a calibration of the 1 s scenario with a small budget (the `calibrate`
#: command of docs/cluster.md), both controllers of each point at once on two workers.
SEARCH_BUDGET = "coarse=16,local=6,scan_per_direction=0"
SEARCH_WORKERS = 2
#: What a user puts in ~/.config/dask/jobqueue.yaml for this cluster (docs/cluster.md),
#: here as Dask's environment variables: one core and 1 GiB per worker job.
DASK_SLURM = {"QUEUE": PARTITION, "CORES": "1", "MEMORY": "1GiB", "WALLTIME": "00:10:00"}


def search_config(dest: Path) -> Path:
    """The short config with the robustness check of the calibrated point cut to the
    nominal run (it runs in the search's own process, not on the workers)."""
    config = short_config()
    config["tuning"]["robustness"] = {"nominal": {}}
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    return dest / "config.yaml"


def calibrate(config: Path, out: Path, executor: str) -> subprocess.Popen:
    """`dascs-repro calibrate` as docs/cluster.md runs it, from the repository (the config
    names its example controller), in its own process group."""
    env = os.environ | {f"DASK_JOBQUEUE__SLURM__{k}": v for k, v in DASK_SLURM.items()}
    env["DASK_JOBQUEUE__SLURM__LOG_DIRECTORY"] = str(out.parent / "worker-logs")
    return subprocess.Popen(
        [str(Path(sys.executable).with_name("dascs-repro")), "calibrate", "--config", str(config),
         "--paper", str(ROOT / "config" / "paper" / "table2.csv"), "--budget", SEARCH_BUDGET,
         "--executor", executor, "--workers", str(SEARCH_WORKERS), "--out", str(out)],
        cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        start_new_session=True, preexec_fn=_interruptible)


def _interruptible() -> None:
    """Ctrl-C (SIGINT) as a terminal gives it: run.sh runs the tests in the background,
    where the shell ignores SIGINT, and its children would inherit that."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def checkpoint_lines(out: Path) -> list[str]:
    path = out.with_suffix(".evaluations.jsonl")
    return path.read_text().splitlines() if path.exists() else []


def dask_worker_jobs(states: str = "RUNNING") -> list[str]:
    """SLURM job ids of the Dask workers (dask-jobqueue names them dask-worker) in
    ``states`` (all: finished ones too, for MinJobAge = 300 s)."""
    out = subprocess.run(["timeout", "-k", "5", str(CLIENT_LIMIT_S), "squeue", "-h", "-t",
                          states, "-n", "dask-worker", "-o", "%i"],
                         capture_output=True, text=True, check=True).stdout
    return out.split()


def wait_for(condition, proc: subprocess.Popen, what: str) -> None:
    start = time.perf_counter()
    while not condition():
        if proc.poll() is not None:
            raise AssertionError(f"the search ended before {what}:\n{proc.stdout.read()[-4000:]}")
        if time.perf_counter() - start > SNAKEMAKE_LIMIT_S:
            proc.kill()
            raise AssertionError(f"no {what} within {SNAKEMAKE_LIMIT_S} s")
        time.sleep(0.2)


def finished(proc: subprocess.Popen) -> str:
    try:
        output, _ = proc.communicate(timeout=SNAKEMAKE_LIMIT_S)
    except BaseException:
        os.killpg(proc.pid, signal.SIGKILL)
        raise
    assert proc.returncode == 0, output[-4000:]
    return output


def record(out: Path) -> dict:
    data = json.loads(out.read_text())
    data.pop("wall_time_s")
    return data


def test_a_search_through_slurm_workers_resumes_and_writes_the_local_record(tmp_path):
    """The calibration through Dask workers that are SLURM jobs: stopped (Ctrl-C) after
    two evaluations and started again, it replays them from its checkpoint; one of its
    worker jobs is cancelled mid-search; its record equals the local run's."""
    config = search_config(tmp_path)
    start = time.perf_counter()
    local = tmp_path / "local" / "calibration.json"
    local.parent.mkdir()
    finished(calibrate(config, local, "local"))
    local_s = time.perf_counter() - start

    start = time.perf_counter()
    out = tmp_path / "slurm" / "calibration.json"
    out.parent.mkdir()
    first = calibrate(config, out, "slurm")
    wait_for(lambda: len(checkpoint_lines(out)) >= 4, first, "four finished runs")
    os.killpg(first.pid, signal.SIGINT)       # the user's Ctrl-C: the worker jobs end too
    first.communicate(timeout=SNAKEMAKE_LIMIT_S)
    kept = len(checkpoint_lines(out))
    assert first.returncode == -signal.SIGINT, f"Ctrl-C ended the search with {first.returncode}"
    assert not out.exists(), "the stopped search wrote a record"

    first_jobs = set(dask_worker_jobs("all"))
    second = calibrate(config, out, "slurm")
    wait_for(lambda: len(dask_worker_jobs()) == SEARCH_WORKERS
             and len(checkpoint_lines(out)) > kept, second, "both workers running")
    cancelled = dask_worker_jobs()[0]
    subprocess.run(["scancel", cancelled], check=True, timeout=CLIENT_LIMIT_S)
    assert second.poll() is None, "the search ended before a worker could be cancelled"
    finished(second)
    # whether dask-jobqueue submits a job in place of the cancelled one depends on timing
    # (seen in one run of two): the other worker taking over is what is checked
    second_jobs = sorted(set(dask_worker_jobs("all")) - first_jobs, key=int)
    slurm_s = time.perf_counter() - start

    lines = checkpoint_lines(out)
    keys = [json.loads(line)["key"] for line in lines]
    assert len(keys) == len(set(keys)), "an evaluation of the first search ran again"
    assert record(out) == record(local)
    print(f"\n[cluster test] a calibration of {len(record(local)['history'])} points "
          f"({len(lines)} runs) through {SEARCH_WORKERS} Dask workers as SLURM jobs, stopped "
          f"after {kept} runs and resumed, worker job {cancelled} cancelled mid-search "
          f"(the resumed search's worker jobs: {', '.join(second_jobs)}): "
          f"record equal to the local run's; {local_s:.1f} s locally, {slurm_s:.1f} s "
          "through SLURM", flush=True)
