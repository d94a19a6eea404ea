"""The workflow's machinery: the config gate (``gate``), cluster resources
(``resources``), code fingerprints per layer (``fingerprints``), the baseline comparison
(``baselines``), the front page's numbers (``summary``) and workflow copies for tests
(``workflow_copy``).

May import: config, run, analysis, outputs, audit, studies, search (every layer below).
"""
