"""The coupling figure: one panel per plant, units on the axes, the RGA at crossover."""
import numpy as np

from dascs_repro.model.linearization import LegSpaceModel
from dascs_repro.outputs.coupling_figure import coupling_figure


def _coupled(mass):
    """Six legs with equal coupling mass 1 kg between every two (RGA diagonal known)."""
    return LegSpaceModel(np.zeros(6), mass - 3.0, mass * np.eye(6) + np.ones((6, 6)),
                         np.zeros((6, 6)), np.zeros((6, 6)))


def test_the_figure_has_a_panel_per_plant_with_units_and_the_rga():
    fig = coupling_figure([_coupled(3.0), _coupled(43.0)], [300.0, 200.0])
    axes = fig.get_axes()
    assert len(axes) == 2
    assert all(ax.get_ylabel() == "|G|, m/N" for ax in axes)
    assert axes[-1].get_xlabel() == "frequency, Hz"
    assert [ax.get_title() for ax in axes] == ["no payload", "payload 40 kg"]
    for ax, m in zip(axes, (3.0, 43.0)):
        assert len(ax.get_lines()) == 13   # six |G_ii|, six couplings, the crossover
        (text,) = ax.texts
        # K = 0: G = -M^-1 / w^2, RGA = M^-1 .* M, diagonal (m + 1)(m + 5) / (m (m + 6))
        diagonal = (m + 1) * (m + 5) / (m * (m + 6))
        assert f"|RGA_ii| = {diagonal:.2f}-{diagonal:.2f}" in text.get_text()
