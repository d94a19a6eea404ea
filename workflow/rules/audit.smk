# The audit reads the paper as data (config/paper/), the metrics and run metadata of
# the scenarios the claims are tested on (claim_scenarios() in common.smk), and a probe
# of the paper scenario on the literal joint-angle reading of eqs. (28)-(29): does the
# printed geometry work at all? It runs the paper's controllers (not a baseline such as
# the PID or one's own, which are not the paper's).
PROBE_SCENARIO = "paper" if "paper" in SCENARIOS else None
PROBE_RUN_CONFIGS = {
    c: with_joint_layout(run_config(config, PROBE_SCENARIO, c), "literal")
    for c in (scenario_controllers(PROBE_SCENARIO) if PROBE_SCENARIO else [])
    if c not in scenario_context(PROBE_SCENARIO)
}


rule literal_layout_probe:
    output:
        "results/audit/literal_layout_probe.json",
    log:
        "logs/audit/literal_layout_probe.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **simulation_job(PROBE_RUN_CONFIGS.values()),
    params:
        code=CODE["analysis"],
        run_configs=PROBE_RUN_CONFIGS,
        metrics=config["metrics"],
    script:
        "../scripts/literal_layout_probe.py"


rule audit:
    input:
        metrics=[f"results/metrics/{s}/{c}.csv" for s, c in claim_runs()],
        meta=[f"results/sim/{s}/{c}.json" for s, c in claim_runs()],
        probe="results/audit/literal_layout_probe.json",
        calibration="docs/calibration_record.json",
        comparison=comparison_inputs(),
        paper=sorted(str(p) for p in Path("config/paper").glob("*") if p.is_file()),
    output:
        json="results/audit/paper_audit.json",
        md=report(
            "results/audit/paper_audit.md", caption="../report/audit.rst", category="Paper audit"
        ),
        claims="results/audit/paper_audit_claims.json",
    log:
        "logs/audit/audit.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["audit"],
        runs=claim_runs(),
        metrics=config["metrics"],
        config=comparison_verdict_settings(),
    script:
        "../scripts/audit.py"
