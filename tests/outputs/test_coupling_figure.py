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
        (text,) = [t for t in ax.texts if "RGA" in t.get_text()]
        # K = 0: G = -M^-1 / w^2, RGA = M^-1 .* M, diagonal (m + 1)(m + 5) / (m (m + 6))
        diagonal = (m + 1) * (m + 5) / (m * (m + 6))
        assert f"|RGA_ii| = {diagonal:.2f}-{diagonal:.2f}" in text.get_text()


def test_each_panel_names_the_restoring_and_the_diverging_modes():
    """Uncoupled legs of 2 kg, gravity +8 N/m on one and -18 N/m on the others:
    lambda = 4 (a resonance at 2 / 2 pi = 0.318 Hz) and -9 (a divergence rate of
    3 / 2 pi = 0.477 Hz)."""
    stiffness = np.diag([8.0, -18, -18, -18, -18, -18])
    model = LegSpaceModel(np.zeros(6), 0.0, 2.0 * np.eye(6), np.zeros((6, 6)), stiffness)
    (ax,) = coupling_figure([model], [300.0]).get_axes()
    (text,) = [t.get_text() for t in ax.texts if "gravity" in t.get_text()]
    assert text == ("gravity: 1 restoring mode(s), 0.318 Hz (the peak)\n"
                    "5 diverging (inverted pendulum), rates 0.477 Hz")
