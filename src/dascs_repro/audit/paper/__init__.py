"""Checks of the paper against itself: Table 2 against the text (``consistency``), derived
numbers and equations (``equations``, evaluated by ``expressions``), units
(``unit_readings``), reasoning (``reasoning``), statements (``statements``), figures
(``figures``) and physics (``physics``); the paper's numbers come from config/paper/.

May import: the audit's records and paper data, model, control.
"""
