# The audit reads the paper as data (config/paper/) and the metrics of the scenario
# that reproduces Section 4.2 (config key audit_scenario: the scenario named "paper").
AUDIT_SCENARIO = "paper"


rule audit:
    input:
        unpack(lambda w: metrics_of(AUDIT_SCENARIO) if AUDIT_SCENARIO in SCENARIOS else {}),
        paper=sorted(str(p) for p in Path("config/paper").glob("*") if p.is_file()),
    output:
        json="results/audit/paper_audit.json",
        md=report("results/audit/paper_audit.md", caption="../report/audit.rst",
                  category="Paper audit"),
    params:
        controllers=scenario_controllers(AUDIT_SCENARIO) if AUDIT_SCENARIO in SCENARIOS else [],
        geometry=config["plant"]["geometry"],
        payload_time=payload_time(AUDIT_SCENARIO) if AUDIT_SCENARIO in SCENARIOS else None,
    log:
        "logs/audit.log",
    script:
        "../scripts/audit.py"
