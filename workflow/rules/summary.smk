# The front page's numbers: results/summary.md (dascs_repro.pipeline.front_page) from the
# Table 2 and the audit of every scenario that reproduces the paper's experiment (part of
# `all` when there is one), and results/studies/summary.md
# (dascs_repro.pipeline.studies_overview) from every study's points and claims (part of
# `studies`). The README and docs/ quote them; `make docs` copies them in
# (dascs_repro.pipeline.quotes).


rule summary:
    input:
        tables=[f"results/tables/table2_{s}.csv" for s in claim_scenarios()],
        audit="results/audit/paper_audit.json",
        claims="results/audit/paper_audit_claims.json",
    output:
        "results/summary.md",
    log:
        "logs/summary/summary.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["pipeline"],
        scenarios=claim_scenarios(),
    script:
        "../scripts/summary.py"


rule studies_summary:
    input:
        points=[f"results/studies/{s}/points.csv" for s in STUDY_PLANS],
        claims=[f"results/studies/{s}/claims.csv" for s in STUDY_PLANS],
    output:
        "results/studies/summary.md",
    log:
        "logs/summary/studies_summary.log",
    conda:
        "../envs/dascs_repro.yaml"
    resources:
        **LIGHT_JOB,
    params:
        code=CODE["pipeline"],
        studies=list(STUDY_PLANS),
        descriptions={s: config["studies"][s]["description"] for s in STUDY_PLANS},
        # What the studies ran: a page that quotes this summary names it, and a test
        # compares it with the config's (tests/pipeline/test_summary.py).
        fingerprint=studies_fingerprint(
            {s: list(p.run_configs.values()) for s, p in STUDY_PLANS.items()}
        ),
    script:
        "../scripts/studies_summary.py"
