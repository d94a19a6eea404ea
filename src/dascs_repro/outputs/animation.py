"""The platform moving on the circle of Section 4.2, DASCS and SMRAC side by side, as a GIF.

Each controller has a column: above, the platform seen from above (X-Y); below, seen from
the side (X-Z). Drawn in each frame: the base B_i (eq. 27, grey), the legs from B_i to the
platform joints A_i (eq. 30, in the colours of Figures 9-12), the platform at the pose the
run reached, and the desired path of its centre (eq. 42, black dashed). The tracking error
is a millimetre on a path of 0.1 m radius: the platform is drawn at the magnified pose

    X_shown = X_d + m (X - X_d)

(pose = x, y, z, roll, pitch, yaw of the time series; m = ``animation.error_magnification``),
so that it is seen; at m = 1 it is the pose of the run. From the payload's time on, a grey
square on the platform marks the payload; it is named in the frames around its landing.
The still (:func:`write_still`) is one such frame, for the article.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from dascs_repro.analysis.metrics import MM_PER_M
from dascs_repro.atomic import atomic_output
from dascs_repro.model.geometry import Geometry, geometry_from_config, rotation_zyx
from dascs_repro.outputs import plotstyle
from dascs_repro.outputs.animation_plan import (ANIMATION_STEM, STILL_STEM, error_magnification,
                                               still_time)
from dascs_repro.run.series import POSE_NAMES, read_series

__all__ = ["ANIMATION_STEM", "STILL_STEM", "FRAME_RATE", "GIF_COLORS", "error_magnification",
           "shown_pose",
           "platform_points", "frame_indices", "still_time", "palette_frames",
           "PlatformAnimation", "write_animation", "write_still", "render_animation"]

#: Frames per second of simulated time; the GIF plays at real time (12.5 fps: 12.5
#: frames per turn of the 1 Hz circle, an 80 ms delay, and GIF delays are whole
#: hundredths of a second; the 10 s paper run is then 125 frames, about 3 MB).
FRAME_RATE = 12.5
#: Frame size (in) and resolution (dots per inch): 560 x 448 pixels.
_WIDTH, _HEIGHT, _DPI = 7.0, 5.6, 80
#: Colours of the GIF's one palette (GIF allows up to 256); sampled from every
#: _PALETTE_EVERY-th frame.
GIF_COLORS = 128
_PALETTE_EVERY = 25
#: How long after the payload's time its landing is named in the frames (s).
_LANDING_NOTE_S = 0.6
#: How much of the shown path of the platform's centre trails behind it (s): one turn.
_TRAIL_S = 1.0
#: Margin around the base in the views (fraction of r_B).
_MARGIN = 0.12
_BASE_STYLE = {"color": "0.55", "linewidth": 1.2}
_PAYLOAD_STYLE = {"marker": "s", "markersize": 9, "markerfacecolor": "0.6",
                  "markeredgecolor": "black", "linestyle": "none", "zorder": 6}
#: The platform at the desired pose: thin black dashed, over the drawn one.
_DESIRED_PLATFORM_STYLE = {"color": "black", "linestyle": (0, (3, 2)), "linewidth": 0.7,
                           "zorder": 6}
_CENTRE_STYLE = {"marker": "o", "markersize": 3, "color": "black", "linestyle": "none",
                 "zorder": 7}
#: The view's name in its corner, on white: the legs drawn there do not cross it.
_VIEW_LABEL_BOX = {"facecolor": "white", "edgecolor": "none", "pad": 1.5, "alpha": 0.85}
#: Views: (title, index of the horizontal and of the vertical world axis).
_VIEWS = (("seen from above", 0, 1), ("seen from the side", 0, 2))
_AXIS_NAMES = "XYZ"


def shown_pose(pose: np.ndarray, desired: np.ndarray, magnification: float) -> np.ndarray:
    """The drawn pose X_d + m (X - X_d), shape of ``pose`` (``(..., 6)``; m, rad)."""
    return desired + magnification * (pose - desired)


def platform_points(geometry: Geometry, pose: np.ndarray) -> np.ndarray:
    """The platform joints A_i in {B}: R a_i + d (eq. 30), shape ``(6, 3)``, m."""
    pose = np.asarray(pose, dtype=float)
    return geometry.platform_joints @ rotation_zyx(*pose[3:6]).T + pose[:3]


def frame_indices(t: np.ndarray, frame_rate: float = FRAME_RATE) -> np.ndarray:
    """Sample index of each frame: the sample nearest to k / frame_rate, k = 0, 1, ...,
    while it lies within the run (``t`` in s, increasing)."""
    times = np.arange(0.0, t[-1] + 0.5 / frame_rate, 1.0 / frame_rate)
    times = times[times <= t[-1]]
    return np.unique(np.clip(np.searchsorted(t, times - 0.5 * (t[1] - t[0])), 0, len(t) - 1))


class PlatformAnimation:
    """The frames of the animation of one run per controller (:func:`write_animation`).

    Parameters
    ----------
    series : mapping of str to DataFrame
        Controller name -> its time series (``docs/data-contracts.md``: ``t``, the pose
        columns and their ``_d`` twins), in the order of the columns drawn.
    geometry_config : mapping
        ``plant.geometry`` (:func:`~dascs_repro.model.geometry.geometry_from_config`).
    payload : mapping or None
        The scenario's ``payload`` (``mass`` kg, ``time`` s), or None.
    magnification : float
        m of X_d + m (X - X_d), > 0.
    """

    def __init__(self, series: Mapping[str, pd.DataFrame], geometry_config: Mapping,
                 payload: Mapping | None, magnification: float):
        if not magnification > 0:
            raise ValueError(f"animation.error_magnification must be > 0, got {magnification}")
        self.names = list(series)
        first = series[self.names[0]]
        self.t = first["t"].to_numpy(dtype=float)
        for name, s in series.items():
            if not np.array_equal(s["t"].to_numpy(dtype=float), self.t):
                raise ValueError(f"the time series of {name} has other sample times "
                                 f"than that of {self.names[0]}")
        self.geometry = geometry_from_config(dict(geometry_config))
        self.payload = payload
        self.magnification = float(magnification)
        self.desired = first[[f"{p}_d" for p in POSE_NAMES]].to_numpy(dtype=float)
        #: Controller -> drawn pose per sample, shape (n_samples, 6).
        self.shown = {n: shown_pose(s[list(POSE_NAMES)].to_numpy(dtype=float),
                                    s[[f"{p}_d" for p in POSE_NAMES]].to_numpy(dtype=float),
                                    self.magnification)
                      for n, s in series.items()}
        #: Controller -> |position error| of the run per sample (mm, not magnified).
        self.error_mm = {n: MM_PER_M * np.linalg.norm(
            s[list(POSE_NAMES[:3])].to_numpy(dtype=float)
            - s[[f"{p}_d" for p in POSE_NAMES[:3]]].to_numpy(dtype=float), axis=1)
            for n, s in series.items()}
        self.figure = Figure(figsize=(_WIDTH, _HEIGHT), dpi=_DPI)
        FigureCanvasAgg(self.figure)
        with plotstyle.style_context():
            self._build()

    # -- frames -------------------------------------------------------------------------
    def frames(self, frame_rate: float = FRAME_RATE) -> Iterator[np.ndarray]:
        """RGB image (``(height, width, 3)`` uint8) of each frame of :func:`frame_indices`."""
        for k in frame_indices(self.t, frame_rate):
            yield self.frame(int(k))

    def frame(self, k: int) -> np.ndarray:
        """The RGB image of sample ``k``: the moving artists drawn over the still
        background, which is rendered once (blitting)."""
        canvas = self.figure.canvas
        with plotstyle.style_context():
            if self._background is None:
                canvas.draw()
                self._background = canvas.copy_from_bbox(self.figure.bbox)
            self.draw(k)
            canvas.restore_region(self._background)
            for artist in self._moving:
                self.figure.draw_artist(artist)
        return np.asarray(canvas.buffer_rgba())[..., :3].copy()

    def still(self, k: int, path: str | os.PathLike) -> None:
        """Save the frame of sample ``k`` as a PNG at ``path`` (the moving artists drawn
        as still ones: a plain ``savefig`` leaves animated artists out)."""
        self.draw(k)
        for artist in self._moving:
            artist.set_animated(False)
        try:
            with plotstyle.style_context():
                self.figure.savefig(path, format="png", dpi=_DPI, metadata={"Software": None})
        finally:
            for artist in self._moving:
                artist.set_animated(True)

    def draw(self, k: int) -> None:
        """Set every artist to sample ``k`` (no rendering)."""
        t = self.t[k]
        trail = slice(int(np.searchsorted(self.t, t - _TRAIL_S)), k + 1)
        landed = self.payload is not None and t >= float(self.payload["time"])
        for name, view_artists in self.artists.items():
            pose = self.shown[name][k]
            a = platform_points(self.geometry, pose)
            d = platform_points(self.geometry, self.desired[k])
            desired_ring = np.vstack([d, d[:1]])
            for (_, h, v), art in zip(_VIEWS, view_artists):
                for i, leg in enumerate(art["legs"]):
                    leg.set_data([self.geometry.base_joints[i, h], a[i, h]],
                                 [self.geometry.base_joints[i, v], a[i, v]])
                ring = np.vstack([a, a[:1]])
                art["platform"].set_data(ring[:, h], ring[:, v])
                art["desired"].set_data(desired_ring[:, h], desired_ring[:, v])
                art["trail"].set_data(self.shown[name][trail, h], self.shown[name][trail, v])
                art["centre"].set_data([pose[h]], [pose[v]])
                art["payload"].set_data([pose[h]], [pose[v]])
                art["payload"].set_visible(landed)
            self.titles[name].set_text(f"{name}: |error| {self.error_mm[name][k]:.2f} mm")
        note = ""
        if landed and t < float(self.payload["time"]) + _LANDING_NOTE_S:
            note = f"  \u2014  the {float(self.payload['mass']):g} kg payload lands"
        self.clock.set_text(f"t = {t:5.2f} s{note}")

    # -- layout -------------------------------------------------------------------------
    def _build(self) -> None:
        fig, g = self.figure, self.geometry
        grid = fig.add_gridspec(2, len(self.names), height_ratios=(1.0, 0.75),
                                left=0.08, right=0.99, bottom=0.08, top=0.85,
                                hspace=0.22, wspace=0.15)
        r_b = float(np.max(np.linalg.norm(g.base_joints[:, :2], axis=1)))
        lim = (1.0 + _MARGIN) * r_b
        z_top = float(np.max(self.desired[:, 2])) + 0.3 * r_b
        colors = plotstyle.controller_colors(self.names)
        self.artists, self.titles = {}, {}
        #: What changes from frame to frame, drawn over :attr:`_background`.
        self._moving, self._background = [], None
        for col, name in enumerate(self.names):
            view_artists = []
            for row, (view, h, v) in enumerate(_VIEWS):
                ax = fig.add_subplot(grid[row, col])
                ax.set_xlim(-lim, lim)
                ax.set_ylim((-lim, lim) if v == 1 else (-0.05 * r_b, z_top))
                ax.set_aspect("equal")
                ax.set_xlabel(f"{_AXIS_NAMES[h]} (m)")
                ax.set_ylabel(f"{_AXIS_NAMES[v]} (m)")
                base = np.vstack([g.base_joints, g.base_joints[:1]])
                ax.plot(base[:, h], base[:, v], **_BASE_STYLE)
                ax.plot(self.desired[:, h], self.desired[:, v], **plotstyle.DESIRED_STYLE,
                        zorder=2)
                legs = [ax.plot([], [], color=s["color"], linestyle=s["linestyle"],
                                linewidth=1.2)[0] for s in plotstyle.LEG_STYLES]
                view_artists.append({
                    "legs": legs,
                    "desired": ax.plot([], [], **_DESIRED_PLATFORM_STYLE)[0],
                    "platform": ax.plot([], [], color=colors[name], linewidth=2.0,
                                        zorder=5)[0],
                    "trail": ax.plot([], [], color=colors[name], linewidth=0.8,
                                     alpha=0.8, zorder=3)[0],
                    "centre": ax.plot([], [], **_CENTRE_STYLE)[0],
                    "payload": ax.plot([], [], **_PAYLOAD_STYLE)[0],
                })
                ax.text(0.02, 0.03, view, transform=ax.transAxes, fontsize="small",
                        bbox=_VIEW_LABEL_BOX, zorder=8)
                if row == 0:
                    self.titles[name] = ax.set_title(name, color=colors[name],
                                                     fontweight="bold")
            self.artists[name] = view_artists
            self._moving += [a for art in view_artists for value in art.values()
                             for a in (value if isinstance(value, list) else [value])]
        self.clock = fig.text(0.5, 0.962, "", ha="center", fontsize=11,
                              family="DejaVu Sans Mono")
        self._moving += [*self.titles.values(), self.clock]
        for artist in self._moving:
            artist.set_animated(True)
        fig.text(0.5, 0.935, f"tracking error drawn {self.magnification:g}\u00d7 larger: "
                 f"the platform at X_d + {self.magnification:g} (X \u2212 X_d)\nblack dashed: "
                 "the desired path and the platform at the desired pose; grey square: the "
                 "payload", ha="center", va="top", fontsize=7)


def write_animation(animation: PlatformAnimation, path: str | os.PathLike,
                    frame_rate: float = FRAME_RATE) -> Path:
    """Write the GIF of every frame (played at real time, looping) atomically."""
    import imageio.v3 as iio

    path = Path(path)
    indices, palette = palette_frames(np.stack(list(animation.frames(frame_rate))))
    with atomic_output(path) as tmp:
        iio.imwrite(tmp, indices, extension=".gif", mode="P", palette=palette,
                    duration=1000.0 / frame_rate, loop=0)
    return path


def palette_frames(frames: np.ndarray, colors: int = GIF_COLORS) -> tuple[np.ndarray, bytes]:
    """Every frame in one palette of ``colors`` colours, without dithering.

    ``frames``: shape ``(n, height, width, 3)``, uint8. Returns the palette indices
    (``(n, height, width)``, uint8) and the palette (RGB bytes). One palette, taken from
    every :data:`_PALETTE_EVERY`-th frame, keeps the still background the same in every
    frame, so the GIF stores only what moves: a third smaller and five times faster
    to write than a palette per frame (measured on the paper run: 2.7 instead of 3.2 MB,
    1.3 instead of 6.7 s).
    """
    from PIL import Image

    sample = Image.fromarray(np.concatenate(list(frames[::_PALETTE_EVERY]), axis=0))
    reference = sample.quantize(colors=colors, method=Image.Quantize.MEDIANCUT,
                                dither=Image.Dither.NONE)
    indices = np.stack([np.asarray(Image.fromarray(f).quantize(
        palette=reference, dither=Image.Dither.NONE)) for f in frames])
    return indices, bytes(reference.getpalette()[:3 * colors])


def write_still(animation: PlatformAnimation, path: str | os.PathLike, time: float) -> Path:
    """Write the frame of the sample nearest to ``time`` (s) as a PNG, atomically."""
    path = Path(path)
    k = int(np.argmin(np.abs(animation.t - time)))
    with atomic_output(path) as tmp:
        animation.still(k, tmp)
    return path


def render_animation(series_paths: Mapping[str, str | os.PathLike], geometry_config: Mapping,
                     payload: Mapping | None, magnification: float,
                     gif: str | os.PathLike, still: str | os.PathLike) -> None:
    """The GIF and its still (:func:`still_time`) of the runs ``series_paths``
    (controller -> time series file, in the order of the columns), timed on stderr."""
    import sys
    import time

    start = time.perf_counter()
    series = {name: read_series(path) for name, path in series_paths.items()}
    animation = PlatformAnimation(series, geometry_config, payload, magnification)
    write_still(animation, still, still_time(payload, animation.t[-1]))
    write_animation(animation, gif)
    print(f"animation: {len(frame_indices(animation.t))} frames of {', '.join(series)} "
          f"in {time.perf_counter() - start:.1f} s", file=sys.stderr)
