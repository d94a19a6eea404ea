"""What a reader sees: Table 2 beside the paper's (``table2``), Figures 8-14
(``paper_figures``), their file names (``figure_names``) and their plot style
(``plotstyle``), the mechanism (``mechanism``) and its animation on the circle
(``animation``, what the workflow plans of it in ``animation_plan``), the fair comparison's fronts
(``comparison_figure``) and the legs' coupling in the frequency domain
(``coupling_figure``), the files of the frequency-domain check (``frequency_check``),
the solver-step convergence page (``solver_step_doc``), the verdicts' figure and tables
(``verdicts_report``) and a calibration profile's figure (``calibration_profile_figure``).

May import: analysis.
"""
