"""What a reader sees: Table 2 beside the paper's (``table2``), Figures 8-14
(``paper_figures``) and their plot style (``plotstyle``), the mechanism (``mechanism``)
and the fair comparison's fronts (``comparison_figure``).

May import: analysis.
"""
