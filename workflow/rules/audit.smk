# The audit reads the paper as data (config/paper/), the metrics of the scenario that
# reproduces Section 4.2 (named "paper"), and a probe of that scenario on the literal
# joint-angle reading of eqs. (28)-(29): does the printed geometry work at all?
AUDIT_SCENARIO = "paper" if "paper" in SCENARIOS else None


rule literal_layout_probe:
    output:
        "results/audit/literal_layout_probe.json",
    params:
        code=CODE,
        run_configs={c: with_joint_layout(run_config(config, AUDIT_SCENARIO, c), "literal")
                     for c in (scenario_controllers(AUDIT_SCENARIO) if AUDIT_SCENARIO else [])},
        settling_band=config["metrics"]["settling_band"],
        settling_hold=config["metrics"]["settling_hold"],
        settling_reference=config["metrics"]["settling_reference"],
    log:
        "logs/audit/literal_layout_probe.log",
    conda:
        "../envs/dascs_repro.yaml"
    script:
        "../scripts/literal_layout_probe.py"


rule audit:
    input:
        unpack(lambda w: metrics_of(AUDIT_SCENARIO) if AUDIT_SCENARIO else {}),
        probe="results/audit/literal_layout_probe.json",
        paper=sorted(str(p) for p in Path("config/paper").glob("*") if p.is_file()),
    output:
        json="results/audit/paper_audit.json",
        md=report("results/audit/paper_audit.md", caption="../report/audit.rst",
                  category="Paper audit"),
        claims="results/audit/paper_audit_claims.json",
    params:
        code=CODE,
        controllers=scenario_controllers(AUDIT_SCENARIO) if AUDIT_SCENARIO else [],
        geometry=config["plant"]["geometry"],
        payload_time=payload_time(AUDIT_SCENARIO) if AUDIT_SCENARIO else None,
    log:
        "logs/audit/audit.log",
    conda:
        "../envs/dascs_repro.yaml"
    script:
        "../scripts/audit.py"
