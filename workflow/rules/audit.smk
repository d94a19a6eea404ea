# The audit reads the paper as data (config/paper/), the metrics of the scenario that
# reproduces Section 4.2 (named "paper"), and, when the config has one, a scenario that
# simulates the literal joint-angle reading of eqs. (28)-(29) (joint_layout: literal).
AUDIT_SCENARIO = "paper" if "paper" in SCENARIOS else None
LITERAL_SCENARIO = next(
    (s for s in SCENARIOS if config["scenarios"][s].get("joint_layout") == "literal"), None)


def audit_metrics(wildcards):
    files = {}
    if AUDIT_SCENARIO:
        files |= {f"paper__{c}": f for c, f in metrics_of(AUDIT_SCENARIO).items()}
    if LITERAL_SCENARIO:
        files |= {f"literal__{c}": f for c, f in metrics_of(LITERAL_SCENARIO).items()}
    return files


rule audit:
    input:
        unpack(audit_metrics),
        paper=sorted(str(p) for p in Path("config/paper").glob("*") if p.is_file()),
    output:
        json="results/audit/paper_audit.json",
        md=report("results/audit/paper_audit.md", caption="../report/audit.rst",
                  category="Paper audit"),
    params:
        geometry=config["plant"]["geometry"],
        payload_time=payload_time(AUDIT_SCENARIO) if AUDIT_SCENARIO else None,
    log:
        "logs/audit.log",
    script:
        "../scripts/audit.py"
