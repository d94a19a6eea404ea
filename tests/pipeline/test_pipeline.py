"""The Snakemake workflow end to end on short scenarios, in temporary repository copies:
valid outputs of the session's reference run (tests/conftest.py), the DAG and what
reruns after an edit, byte-identical reruns, and a killed run that resumes without
redoing finished jobs."""

from __future__ import annotations

import copy
import json
import os
import signal
import stat
import subprocess
import time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pandas as pd
import pytest

from dascs_repro.analysis.metrics import QUANTITIES, read_metrics
from dascs_repro.run.series import TIME_SERIES_COLUMNS
from dascs_repro.outputs.table2 import read_paper_table2
from browser import Chromium, find_chromium
from workflow_helpers import (OMITTED_JOBS, ROOT, RUN_ARGS, SNAKEMAKE_TIMEOUT, Run, all_jobs,
                              base_config, edited_jobs, finished_job_ids, full_run,
                              incomplete_outputs, make_repo, output_checksums, parse_jobs,
                              planned_jobs, run_jobs, scenario_outputs, short_config, snakemake,
                              snakemake_command, snakemake_env, write_config)

pytestmark = pytest.mark.workflow

#: First and last bytes of a complete file (PNG signature and IEND chunk; PDF header and
#: end-of-file marker), so that an empty or truncated figure fails.
MAGIC = {".png": (b"\x89PNG\r\n\x1a\n", b"IEND\xaeB`\x82"), ".pdf": (b"%PDF-", b"%%EOF")}
PAPER_ROWS = len(read_paper_table2(ROOT / "config" / "paper" / "table2.csv"))
#: Keys and kinds of an audit finding (docs/data-contracts.md). The design's sixth kind,
#: `reproduction`, is never a finding: those verdicts are in paper_audit_claims.json.
FINDING_KEYS = {"id", "kind", "location", "paper_value", "expected_value", "detail", "severity"}
FINDING_KINDS = {"text_vs_table", "derived_claim", "internal", "equation", "unstated_parameter"}
#: Poll period while waiting for the moment to kill a run, s.
POLL = 0.01


def scenarios(run: Run):
    return run.config["scenarios"].items()


# --- every output exists and is valid --------------------------------------------------

def test_reference_run_executes_every_job(reference_run):
    assert reference_run.jobs == run_jobs(reference_run.config)


def test_expected_probe_failure_stays_in_its_log(reference_run):
    """The literal-layout probe's runs fail (as the audit expects): each failure is in the
    probe's record, whatever the runs print in the job's log (Exudyn's failure banner is
    silenced: the record names the failure), and the console has one line about it
    (issue 12). It runs the paper's controllers, not the PID baseline."""
    config = reference_run.config
    controllers = [c for c in config["scenarios"]["paper"]["controllers"]
                   if config["controllers"][c]["type"] != "pid"]
    assert "SOLVER FAILED" not in reference_run.console
    lines = [ln for ln in reference_run.console.splitlines() if "literal-layout probe" in ln]
    assert lines == [f"literal-layout probe: {', '.join(controllers)} failed, as the audit "
                     "expects (UNSTATED-joint-layout); the runs' console output is in "
                     "logs/audit/literal_layout_probe.log"]
    probe = json.loads((reference_run.repo / "results/audit/literal_layout_probe.json").read_text())
    assert sorted(probe) == sorted(controllers)
    assert all(o["status"] == "failed" and o["detail"] for o in probe.values())
    # a run can end in Exudyn's failure or in our own limit check: the record says which,
    # and no banner of the solver reaches the log or the console
    log = (reference_run.repo / "logs/audit/literal_layout_probe.log").read_text()
    assert "SOLVER FAILED" not in log


def test_time_series_and_metadata(reference_run):
    for name, sc in scenarios(reference_run):
        n = round(sc["duration"] / sc["sample_period"])
        for c in sc["controllers"]:
            series = pd.read_csv(reference_run.repo / f"results/sim/{name}/{c}.csv.gz")
            assert list(series.columns) == TIME_SERIES_COLUMNS
            assert len(series) == n and np.isfinite(series.to_numpy()).all()
            meta = json.loads((reference_run.repo / f"results/sim/{name}/{c}.json").read_text())
            assert (meta["run_config"]["scenario"], meta["run_config"]["controller"]) == (name, c)


def test_metrics(reference_run):
    for name, sc in scenarios(reference_run):
        for c in sc["controllers"]:
            metrics = read_metrics(reference_run.repo / f"results/metrics/{name}/{c}.csv")
            assert tuple(metrics["quantity"]) == QUANTITIES
            columns = ["max_abs", "mean_abs", "rms"]
            if sc["payload"] is not None:
                columns += [f"{s}_{w}" for s in ("max_abs", "mean_abs", "rms")
                            for w in ("before", "after")]
            assert np.isfinite(metrics[columns].to_numpy(float)).all()


def test_tables(reference_run):
    for name, sc in scenarios(reference_run):
        stem = reference_run.repo / f"results/tables/table2_{name}"
        table = pd.read_csv(f"{stem}.csv")
        assert len(table) == PAPER_ROWS == len(QUANTITIES)
        assert tuple(table["quantity"]) == QUANTITIES
        ours = [f"{c}_{s}_ours" for c in sc["controllers"] for s in ("max", "mean")]
        assert np.isfinite(table[ours].to_numpy(float)).all()
        # Not the paper's experiment: the controllers against the first, no paper column.
        assert not sc.get("compare_with_paper")
        first, *others = sc["controllers"]
        ratios = [f"{c}_{s}_ratio_to_{first}" for c in others for s in ("max", "mean")]
        assert set(table.columns) == {"quantity", "unit", *ours, *ratios}
        for c in others:
            np.testing.assert_array_equal(table[f"{c}_max_ratio_to_{first}"],
                                          table[f"{c}_max_ours"] / table[f"{first}_max_ours"])
        md_rows = [line for line in Path(f"{stem}.md").read_text().splitlines()
                   if line.startswith("|")]
        assert len(md_rows) == 2 + PAPER_ROWS  # header and rule
        tex = Path(f"{stem}.tex").read_text()
        body = tex.split(r"\midrule")[1].split(r"\bottomrule")[0]
        assert tex.startswith(r"\begin{tabular}") and body.count(r"\\") == PAPER_ROWS


@pytest.mark.slow
@pytest.mark.acceptance
def test_paper_experiment_table_sets_ours_against_the_paper(tmp_path):
    """A scenario with compare_with_paper (the paper's circle and 40 kg at 3 s, here cut
    to 3.2 s) gets the paper's columns: {controller}_{max|mean}_{paper|ours|ratio}; a
    controller the paper does not have (the PID baseline) gets its own values only."""
    config = short_config()
    paper = config["scenarios"]["paper"]
    paper.update(duration=3.2, payload=dict(paper["payload"], time=3.0), compare_with_paper=True)
    config["scenarios"] = {"paper": paper}
    repo = make_repo(tmp_path / "repo", config)
    snakemake(repo, "--cores", "2", "results/tables/table2_paper.csv")
    table = pd.read_csv(repo / "results/tables/table2_paper.csv", dtype={"quantity": str})
    printed = read_paper_table2(ROOT / "config" / "paper" / "table2.csv")
    in_paper = [c for c in paper["controllers"] if f"{c}_max" in printed.columns]
    assert in_paper == ["SMRAC", "DASCS"]
    expected = ["quantity", "unit"]
    for c in paper["controllers"]:
        kinds = ("paper", "ours", "ratio") if c in in_paper else ("ours",)
        expected += [f"{c}_{s}_{k}" for s in ("max", "mean") for k in kinds]
    assert table.columns.tolist() == expected
    for c in in_paper:
        np.testing.assert_array_equal(table[f"{c}_max_paper"], printed[f"{c}_max"].astype(float))
        np.testing.assert_array_equal(table[f"{c}_max_ratio"],
                                      table[f"{c}_max_ours"] / table[f"{c}_max_paper"])


def test_figures(reference_run):
    for name in reference_run.config["scenarios"]:
        figures = [f for f in scenario_outputs(reference_run.config, name)
                   if f.startswith("paper_figures/")]
        assert figures
        for f in figures:
            data = (reference_run.repo / f).read_bytes()
            head, tail = MAGIC[Path(f).suffix]
            assert data.startswith(head) and data.rstrip().endswith(tail), f


def test_outputs_follow_the_umask(reference_run):
    """Every output has the mode of any new file (0666 less the umask: 0644 under 022),
    not the 0600 of a private temporary file (issue 12)."""
    umask = os.umask(0)
    os.umask(umask)
    outputs = [p for top in ("results", "paper_figures") for p in (reference_run.repo / top).rglob("*")
               if p.is_file()]
    assert outputs
    assert {str(p.relative_to(reference_run.repo)): oct(stat.S_IMODE(p.stat().st_mode))
            for p in outputs if stat.S_IMODE(p.stat().st_mode) != 0o666 & ~umask} == {}


def test_audit(completed_copy):
    """The rest of the default target on top of the reference run: the audit and `all`."""
    result = snakemake(completed_copy, "--cores", "1")
    assert {job.name for job in parse_jobs(result.stdout).values()} == OMITTED_JOBS
    findings = json.loads((completed_copy / "results/audit/paper_audit.json").read_text())
    assert findings and all(FINDING_KEYS <= set(f) and f["kind"] in FINDING_KINDS
                            for f in findings)
    assert (completed_copy / "results/audit/paper_audit.md").stat().st_size > 0
    claims = json.loads((completed_copy / "results/audit/paper_audit_claims.json").read_text())
    assert all(v["conditions"]["scenario"] == "paper" and v["conditions"]["controllers"]
               for c in claims["claims"] for v in c["verdicts"])


# --- the DAG, and what an edit reruns ---------------------------------------------------

def test_default_dag(tmp_path):
    """From clean, the default config plans simulate and metrics per run, table2 and
    figures per scenario, the audit with its probe, and `all` (for `paper` x SMRAC,
    DASCS: simulate x2, metrics x2, table2, figures_paper, literal_layout_probe, audit,
    all)."""
    config = base_config()
    assert planned_jobs(make_repo(tmp_path / "repo", config)) == all_jobs(config)


def test_completed_run_is_up_to_date(completed_copy):
    assert planned_jobs(completed_copy) == OMITTED_JOBS


def _add_scenario(config):
    config["scenarios"]["extra"] = dict(config["scenarios"]["second"], duration=0.25)
    return "extra"


def _change_trajectory(config):
    config["scenarios"]["second"]["trajectory"]["radius"] *= 0.5
    return "second"


def _change_payload(config):
    config["scenarios"]["paper"]["payload"]["mass"] *= 0.5
    return "paper"


@pytest.mark.parametrize("edit", [_add_scenario, _change_trajectory, _change_payload],
                         ids=["add-scenario", "change-trajectory", "change-payload"])
def test_edit_plans_only_the_edited_scenario(reference_run, completed_copy, edit):
    """After a completed run, an edit of one scenario plans the jobs that read it and
    nothing else (beyond those the run left out)."""
    config = copy.deepcopy(reference_run.config)  # not config.yaml: it may have changed since
    scenario = edit(config)
    write_config(completed_copy, config)
    assert planned_jobs(completed_copy) == edited_jobs(config, scenario) | OMITTED_JOBS


# --- the report in a real browser ------------------------------------------------------

#: The DASCS gains of the scenario the report test adds, and the scenario: `second` (no
#: payload, 0.5 s) with both of the paper's controllers and these gains as overrides.
OWN_GAINS = {"alpha": 2.5, "beta": 7.5}
OWN_SCENARIO = "own_gains"
#: Its outputs whose captions print DASCS's alpha and beta (Figures 8, 9, 11, Table 2).
GAIN_CAPTIONS = [f"paper_figures/{OWN_SCENARIO}/{stem}.png" for stem in
                 ("fig08_sync_errors_both", "fig09_sync_errors_DASCS",
                  "fig11_tracking_errors_DASCS")] + [f"results/tables/table2_{OWN_SCENARIO}.csv"]
#: Run in the page: show every image of the report the way its eye button does
#: (app.setView, content "img"), wait for it to load, and give its natural size.
SHOW_EVERY_IMAGE = """(async () => {
  const shown = {};
  for (const [path, entry] of Object.entries(results)) {
    if (!(entry.mime_type || "").startsWith("image/")) continue;
    app.setView({content: "img", contentPath: entry.data_uri, resultPath: path});
    let img;
    for (let k = 0; k < 400; k++) {
      await new Promise(done => setTimeout(done, 25));
      img = [...document.querySelectorAll("#app img")].find(i => i.src === entry.data_uri);
      if (img && img.complete) break;
    }
    shown[path] = img ? [img.naturalWidth, img.naturalHeight] : null;
  }
  return shown;
})()"""


def _png_size(path: Path) -> list[int]:
    """Width and height from a PNG's IHDR chunk."""
    head = path.read_bytes()[16:24]
    return [int.from_bytes(head[:4], "big"), int.from_bytes(head[4:], "big")]


@pytest.mark.slow
@pytest.mark.acceptance
def test_report_opens_offline_in_chromium(reference_run, completed_copy, tmp_path):
    """`snakemake --report` of the reference run plus a scenario with its own DASCS gains,
    opened from disk in headless Chromium with the network off: the page loads without a
    script error or a request beyond the file itself and its data URIs, every figure's
    image displays (its natural size is the PNG's), and the captions of Figures 8, 9, 11
    and Table 2 give that scenario's alpha and beta, not the global ones."""
    executable = find_chromium()
    if executable is None:
        message = ("no Chromium to open the report in: install Debian's `chromium` "
                   "(apt-get install -y chromium), as .ci/run does")
        if os.environ.get("DASCS_REQUIRE_CHROMIUM"):
            pytest.fail(message + " (DASCS_REQUIRE_CHROMIUM is set: CI must run this test)")
        pytest.skip(message)
    config = copy.deepcopy(reference_run.config)
    common = config["controllers"]["DASCS"]
    assert all(common[k] != v for k, v in OWN_GAINS.items())   # the check below can tell
    config["scenarios"][OWN_SCENARIO] = dict(
        copy.deepcopy(config["scenarios"]["second"]), controllers=["SMRAC", "DASCS"],
        overrides={f"controllers.DASCS.{k}": v for k, v in OWN_GAINS.items()})
    write_config(completed_copy, config)
    snakemake(completed_copy, "--cores", "2")
    snakemake(completed_copy, "--cores", "1", "--report", "report.html")
    report = completed_copy / "report.html"
    figures = [f for name in config["scenarios"] for f in scenario_outputs(config, name)
               if f.startswith("paper_figures/") and f.endswith(".png")]
    figures.append("paper_figures/mechanism.png")

    with Chromium(executable, tmp_path / "profile") as browser:
        for domain in ("Network", "Page", "Runtime"):
            browser.send(f"{domain}.enable")
        browser.send("Network.emulateNetworkConditions", offline=True, latency=0,
                     downloadThroughput=-1, uploadThroughput=-1)
        browser.send("Page.navigate", url=report.as_uri())
        browser.wait_for("document.readyState === 'complete' && typeof app !== 'undefined'"
                         " && document.querySelector('#loading-screen').style.display === 'none'")
        assert browser.evaluate("document.title") == "Snakemake Report"
        shown = browser.evaluate(SHOW_EVERY_IMAGE)
        captions = {}
        for path in GAIN_CAPTIONS:
            browser.evaluate(f"app.showResultInfo({json.dumps(path)})")
            browser.wait_for(f"document.body.innerText.includes({json.dumps(path)})")
            captions[path] = browser.evaluate("document.body.innerText")
        events = browser.events

    assert sorted(shown) == sorted(figures)
    assert {f: size for f, size in shown.items() if size != _png_size(completed_copy / f)} == {}
    assert all(size[0] > 0 for size in shown.values())
    errors = [e["params"] for e in events if e.get("method") == "Runtime.exceptionThrown"]
    assert errors == []
    requests = {e["params"]["request"]["url"].split(":", 1)[0] for e in events
                if e.get("method") == "Network.requestWillBeSent"}
    assert requests <= {"file", "data"}, requests
    own = f"α = {OWN_GAINS['alpha']:.3g} 1/s, β = {OWN_GAINS['beta']:.3g} m/s"
    stale = f"α = {common['alpha']:.3g} 1/s"
    for path, text in captions.items():
        assert own in text and stale not in text, (path, own)


# --- determinism and interruption -------------------------------------------------------

@pytest.mark.slow
@pytest.mark.acceptance
def test_two_clean_runs_are_byte_identical(reference_run, tmp_path):
    again = full_run(make_repo(tmp_path / "repo", reference_run.config), reference_run.config)
    sums = output_checksums(again.repo)
    assert any(f.startswith("results/metrics/") for f in sums)
    assert any(f.startswith("results/tables/") for f in sums)
    assert sums == output_checksums(reference_run.repo)


def _first_job_finished(repo: Path, log: str) -> bool:
    return bool(finished_job_ids(log))


def _figures_being_written(repo: Path, log: str) -> bool:
    return any((repo / "paper_figures").glob("*/*.png"))


class Kill(NamedTuple):
    """When and how a run is killed, and what a plain rerun then refuses with, in order.

    Remedies (docs/bad_inputs.md): LockException -> ``snakemake --unlock``;
    IncompleteFilesException -> rerun with ``--rerun-incomplete``.
    """

    moment: Callable[[Path, str], bool]
    signal: int
    refusals: tuple[str, ...]


KILLS = {
    "ctrl-c-after-first-job": Kill(_first_job_finished, signal.SIGINT, ()),
    "kill-9-mid-figures": Kill(_figures_being_written, signal.SIGKILL,
                               ("IncompleteFilesException", "LockException")),
}


def _kill(repo: Path, kill: Kill) -> str:
    """Start a 1-core run, send ``kill.signal`` to its process group at ``kill.moment``;
    return the run's output."""
    log_path = repo / "killed.log"
    with open(log_path, "w") as log:
        proc = subprocess.Popen(snakemake_command("--cores", "1", *RUN_ARGS), cwd=repo,
                                env=snakemake_env(), stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
    try:
        while not kill.moment(repo, log_path.read_text()):
            assert proc.poll() is None, "the run ended before the moment to kill it"
            time.sleep(POLL)
    finally:
        os.killpg(proc.pid, kill.signal)
        proc.wait(timeout=SNAKEMAKE_TIMEOUT)
    return log_path.read_text()


@pytest.mark.parametrize("kill", KILLS.values(), ids=KILLS)
@pytest.mark.slow
@pytest.mark.acceptance
def test_killed_run_resumes_without_redoing_finished_jobs(reference_run, tmp_path, kill):
    repo = make_repo(tmp_path / "repo", reference_run.config)
    killed = _kill(repo, kill)
    assert finished_job_ids(killed), killed[-3000:]  # at least one job finished first
    # What the killed run finished: every output on disk that Snakemake does not mark
    # incomplete. (Read from the files, not from the log: Snakemake 9's log sometimes
    # omits a job's block, which made a log-based check flaky.)
    incomplete = incomplete_outputs(repo)
    mtimes = {f: (repo / f).stat().st_mtime_ns for f in output_checksums(repo)
              if f not in incomplete}
    assert mtimes, killed[-3000:]
    args = ("--cores", "1", *RUN_ARGS)
    for refusal in kill.refusals:
        refused = snakemake(repo, *args, check=False)
        assert refused.returncode != 0 and refusal in refused.stdout, refused.stdout[-3000:]
        if refusal == "LockException":
            snakemake(repo, "--unlock")
        else:
            assert "paper_figures/" in refused.stdout.split("Incomplete files:")[1]
            args += ("--rerun-incomplete",)
    # The final rerun is what `make reproduce` runs: with --rerun-incomplete, because a
    # Ctrl-C that lands just as a job has written its outputs leaves them marked
    # incomplete although they are whole (our writers are atomic).
    if "--rerun-incomplete" not in args:
        args += ("--rerun-incomplete",)
    snakemake(repo, *args)
    assert {f: (repo / f).stat().st_mtime_ns for f in mtimes} == mtimes  # none redone
    assert output_checksums(repo) == output_checksums(reference_run.repo)