"""One closed-loop run: the controller sampled on the Exudyn plant (``closed_loop``), its
time series (``series``: one column contract) and its files, written atomically
(``files``); why a run stopped (``diagnosis``), the effort's drift (``effort``) and a
block's console output sent to a log (``output_capture``).

May import: model, control, config.
"""
