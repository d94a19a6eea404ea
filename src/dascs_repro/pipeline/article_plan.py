"""What the workflow plans of the article (:mod:`dascs_repro.pipeline.article_data`) when
it parses: the scenario the article and its animation follow. Kept apart from the article's
data so that a parse loads no pandas."""

__all__ = ["HEADLINE"]

#: The scenario that reproduces Section 4.2 (docs/data-contracts.md): the article's
#: Table 2, figures and title follow it.
HEADLINE = "paper"
