"""The paper's claims (Sections 4.2 and 5) tested on our runs (``evaluation``, by the
checks of ``claim_checks``), with the conditions each verdict was measured under
(``conditions``) and our runs as the audit reads them (``runs``).

May import: the audit's records and paper data, analysis.
"""
