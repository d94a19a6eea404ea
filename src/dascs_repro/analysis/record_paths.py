"""Repository paths of the committed records the analysis reads, in a module of their own:
the Snakefile's parse reads them and loads no pandas."""

__all__ = ["COMMITTED_RUN"]

#: The comparison's run behind the README, relative to the repository (make compare
#: writes results/comparison/comparison_front.csv; docs/comparison.md says how to commit it).
COMMITTED_RUN = "docs/comparison_front.csv"
