"""The coupling figure of the frequency-domain check (issue 36, item 5): how diagonal the
leg-force -> leg-length transfer matrix G is, with the RGA at the loops' crossover.

A decentralized design (paper Section 2: one loop per leg) rests on each leg's own
response |G_ii| dominating the others' forces on it, max_j!=i |G_ij|, near the crossover.
Each panel also names the plant's modes under gravity (K u = lambda M u,
:func:`~dascs_repro.analysis.frequency.modes`): the restoring ones (lambda > 0), whose
resonances are the peaks, and the diverging ones (lambda < 0, the inverted pendulum),
which put no peak on the j omega axis.
"""

from __future__ import annotations

import numpy as np

from dascs_repro.analysis.frequency import frequency_matrix, modes, rga
from dascs_repro.text import value_range
from dascs_repro.outputs.plotstyle import COLUMN_WIDTH, new_figure, style_context

__all__ = ["coupling_figure"]

#: Frequencies drawn, Hz: from well below the loops' crossover to the Nyquist frequency
#: of a 1 ms sample period.
FREQUENCIES_HZ = np.logspace(-1, np.log10(500.0), 400)
#: Okabe-Ito blue and vermillion: a leg's own response, the coupling into it.
DIAGONAL_COLOR, COUPLING_COLOR = "#0072b2", "#d55e00"


def coupling_figure(models, crossovers_rad_s):
    """|G_ii| (solid) and the largest coupling max_j!=i |G_ij| (dashed) of each leg i
    over frequency, one panel per linearised plant (e.g. without and with the payload),
    the crossover marked and the RGA's diagonal there written in the panel.

    Parameters
    ----------
    models : sequence of LegSpaceModel
        :func:`~dascs_repro.model.linearization.linearize`'s, one per panel.
    crossovers_rad_s : sequence of float
        The loops' crossover of each model, rad/s.

    Returns
    -------
    matplotlib.figure.Figure
    """
    omega = 2 * np.pi * FREQUENCIES_HZ
    with style_context():
        fig = new_figure(2.4 * len(models), width=1.5 * COLUMN_WIDTH)
        axes = fig.subplots(len(models), 1, sharex=True, squeeze=False)[:, 0]
        for ax, model, crossover in zip(axes, models, crossovers_rad_s):
            _panel(ax, np.abs(frequency_matrix(model, omega)), model.payload_mass)
            _mark_crossover(ax, model, crossover)
            _name_modes(ax, model)
        axes[-1].set_xlabel("frequency, Hz")
        fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center",
                   ncols=1, fontsize="x-small")
    return fig


def _panel(ax, magnitude: np.ndarray, payload_kg: float) -> None:
    """One plant's |G_ii| and max_j!=i |G_ij| of the six legs (``magnitude``: shape
    (n, 6, 6), m/N), each kind in one colour (the legs differ little)."""
    coupling = np.where(np.eye(6, dtype=bool), 0.0, magnitude).max(axis=2)
    for leg in range(6):
        first = leg == 0
        ax.loglog(FREQUENCIES_HZ, magnitude[:, leg, leg], color=DIAGONAL_COLOR, lw=1.0,
                  label="|G_ii|, each leg i's own response" if first else None)
        ax.loglog(FREQUENCIES_HZ, coupling[:, leg], color=COUPLING_COLOR, lw=0.8, ls="--",
                  label="max over j != i of |G_ij|, the other legs' forces on leg i"
                  if first else None)
    ax.set_ylabel("|G|, m/N")
    ax.set_title(f"payload {payload_kg:g} kg" if payload_kg else "no payload", fontsize="small")
    ax.grid(True, which="both", alpha=0.3)


def _mark_crossover(ax, model, crossover_rad_s: float) -> None:
    """A vertical line at the crossover and the RGA's diagonal there."""
    diagonal = np.abs(np.diag(rga(frequency_matrix(model, [crossover_rad_s])[0])))
    ax.axvline(crossover_rad_s / (2 * np.pi), color="black", lw=0.8, ls=":",
               label="the loops' crossover")
    ax.text(0.02, 0.05, f"at the crossover ({crossover_rad_s / (2 * np.pi):.0f} Hz): "
            f"|RGA_ii| = {diagonal.min():.2f}-{diagonal.max():.2f}",
            transform=ax.transAxes, fontsize="x-small")


def _name_modes(ax, model) -> None:
    """The restoring modes' frequencies and the diverging modes' rates, bottom left above
    the RGA (the curves fall to the right, the corner is free)."""
    table = modes(model)
    frequency, restoring = table["mode_frequency_hz"], table["eigenvalue_per_s2"] > 0
    lines = [f"gravity: {restoring.sum()} restoring mode(s), "
             f"{value_range(frequency[restoring], unit=' Hz')} (the peak)" if restoring.any()
             else "gravity: no restoring mode",
             f"{(~restoring).sum()} diverging (inverted pendulum), rates "
             f"{value_range(frequency[~restoring], unit=' Hz')}" if (~restoring).any()
             else "no diverging mode"]
    ax.text(0.02, 0.14, "\n".join(lines), transform=ax.transAxes, fontsize="x-small",
            va="bottom")
