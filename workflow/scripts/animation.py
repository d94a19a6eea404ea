"""Adapter: the animation of the platform and its still (dascs_repro.outputs.animation)."""
import sys

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821 - injected by Snakemake

from dascs_repro.outputs.animation import render_animation

i, p, o = snakemake.input, snakemake.params, snakemake.output  # noqa: F821
render_animation({c: i[c] for c in p.controllers}, p.geometry, p.scenario["payload"],
                 p.magnification, o.gif, o.still)
