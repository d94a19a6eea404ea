"""The workflow's machinery: the config gate (``gate``), cluster resources
(``resources``), code fingerprints per layer (``fingerprints``), the baseline comparison
(``baselines``), workflow copies for tests (``workflow_copy``), and the generated front
page (``front_page``), studies' overview (``studies_overview``) and their quotes in the
docs (``quotes``), and the article: its scenario, which the workflow plans by (``article_plan``), its data
(``article_data``) and PDF (``article_pdf``).

May import: config, run, analysis, outputs, audit, studies, search (every layer below).
"""
