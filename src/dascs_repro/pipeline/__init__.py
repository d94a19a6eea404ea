"""The workflow's machinery: the config gate, cluster resources, code fingerprints per
layer, the baseline comparison, workflow copies for tests, and the generated front page
(``front_page``), studies' overview (``studies_overview``) and their quotes in the docs
(``quotes``).

May import: config, run, analysis, outputs, audit, studies, search (every layer below).
"""
