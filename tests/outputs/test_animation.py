"""The animation of the platform (dascs_repro.outputs.animation) on short synthetic runs:
its frames, the magnified pose it draws, the payload's mark, the GIF's size."""

from __future__ import annotations

import numpy as np
import pytest

from dascs_repro.model.geometry import geometry_from_config, leg_vectors
from dascs_repro.outputs import animation as anim
from dascs_repro.run.series import POSE_NAMES
from synthetic_series import make_series, uniform_time
from workflow_helpers import base_config

pytestmark = pytest.mark.filterwarnings("error")

GEOMETRY = base_config()["plant"]["geometry"]
PAYLOAD = {"mass": 40.0, "time": 0.2, "inertia": [0.1, 0.1, 0.2]}
#: A synthetic run of 1 s at 1 ms: 13 frames at 12.5 fps (t = 0, 0.08, ..., 0.96 s).
DURATION, DT, FRAMES = 1.0, 0.001, 13


def run(gain: float):
    """The circle of eq. (42) with a position error of ``gain`` mm and a tilt of
    ``gain`` mrad, both growing in time."""
    t = uniform_time(DURATION, DT)
    e = gain * 1e-3 * t
    series = make_series(t, {"X": e, "Y": -0.5 * e, "Z": 0.3 * e})
    series["roll"] = series["roll_d"] + e
    series["pitch"] = series["pitch_d"] - 0.5 * e
    return series


@pytest.fixture(scope="module")
def series():
    return {"SMRAC": run(2.0), "DASCS": run(1.0)}


def poses(frame, suffix=""):
    return frame[[f"{p}{suffix}" for p in POSE_NAMES]].to_numpy(dtype=float)


def test_the_frames_are_the_samples_nearest_to_the_frame_times():
    t = uniform_time(DURATION, DT)
    k = anim.frame_indices(t)
    assert len(k) == FRAMES
    np.testing.assert_allclose(t[k], np.arange(FRAMES) / anim.FRAME_RATE, atol=DT / 2)
    assert len(anim.frame_indices(uniform_time(10.0, DT))) == 125   # the paper's run


def test_platform_points_are_the_legs_ends_of_eq_30():
    g = geometry_from_config(GEOMETRY)
    pose = np.array([0.05, -0.02, 0.48, 0.01, -0.02, 0.03])
    np.testing.assert_allclose(anim.platform_points(g, pose) - g.base_joints,
                               leg_vectors(g, pose), atol=1e-15)


def test_the_shown_pose_is_the_error_magnified():
    desired, actual = np.array([0.1, 0, 0.5, 0, 0, 0]), np.array([0.099, 0, 0.5, 1e-3, 0, 0])
    np.testing.assert_allclose(anim.shown_pose(actual, desired, 50.0),
                               [0.05, 0, 0.5, 0.05, 0, 0], atol=1e-15)
    np.testing.assert_array_equal(anim.shown_pose(actual, desired, 1.0), actual)


@pytest.mark.parametrize("magnification", [1.0, 40.0])
def test_the_drawn_platform_is_at_the_series_pose_magnified(series, magnification):
    """At m = 1 the platform drawn is the run's own pose; at m = 40, X_d + 40 (X - X_d)."""
    a = anim.PlatformAnimation(series, GEOMETRY, PAYLOAD, magnification)
    g = geometry_from_config(GEOMETRY)
    k = 800
    for name, s in series.items():
        pose = anim.shown_pose(poses(s.iloc[k]), poses(s.iloc[k], "_d"), magnification)
        expected = anim.platform_points(g, pose)
        a.draw(k)
        for view, (h, v) in zip(a.artists[name], ((0, 1), (0, 2))):
            x, y = view["platform"].get_data()
            np.testing.assert_allclose(x[:6], expected[:, h], atol=1e-12)
            np.testing.assert_allclose(y[:6], expected[:, v], atol=1e-12)
            leg_x, leg_y = view["legs"][2].get_data()
            np.testing.assert_allclose([leg_x[1], leg_y[1]], expected[2, [h, v]], atol=1e-12)
        error = 1e3 * np.linalg.norm(poses(s.iloc[k])[:3] - poses(s.iloc[k], "_d")[:3])
        assert a.titles[name].get_text() == f"{name}: |error| {error:.2f} mm"


def test_the_payload_is_marked_from_its_time_and_named_at_its_landing(series):
    a = anim.PlatformAnimation(series, GEOMETRY, PAYLOAD, 50.0)
    before, at, later = (int(round(t / DT)) for t in (0.19, 0.22, 0.9))
    a.draw(before)
    assert not a.artists["DASCS"][0]["payload"].get_visible()
    assert a.clock.get_text() == "t =  0.19 s"
    a.draw(at)
    assert a.artists["DASCS"][0]["payload"].get_visible()
    assert a.clock.get_text() == "t =  0.22 s  \u2014  the 40 kg payload lands"
    a.draw(later)
    assert a.artists["SMRAC"][1]["payload"].get_visible()
    assert "payload" not in a.clock.get_text()


def test_the_gif_has_every_frame_and_stays_small(series, tmp_path):
    """13 frames of 560 x 448 pixels; at most 32 kB a frame, so the paper's 125 frames
    stay under 4 MB (measured there: 22.6 kB a frame, 2.8 MB)."""
    import imageio.v3 as iio

    path = anim.write_animation(anim.PlatformAnimation(series, GEOMETRY, PAYLOAD, 50.0),
                                tmp_path / "a.gif")
    assert iio.improps(path).shape == (FRAMES, 448, 560, 3)
    assert path.stat().st_size < 32_000 * FRAMES


def test_the_still_is_the_frame_after_the_payload(series, tmp_path):
    assert anim.still_time(PAYLOAD, DURATION) == PAYLOAD["time"] + 0.25
    assert anim.still_time(None, DURATION) == DURATION / 2
    a = anim.PlatformAnimation(series, GEOMETRY, PAYLOAD, 50.0)
    path = anim.write_still(a, tmp_path / "still.png", 0.95)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert a.clock.get_text() == "t =  0.95 s"


def test_one_palette_keeps_every_colour_of_few_colour_frames():
    rng = np.random.default_rng(1)
    colours = rng.integers(0, 256, size=(5, 3), dtype=np.uint8)
    frames = colours[rng.integers(0, 5, size=(3, 8, 10))]
    indices, palette = anim.palette_frames(frames, colors=8)
    rgb = np.frombuffer(palette, dtype=np.uint8).reshape(-1, 3)
    np.testing.assert_array_equal(rgb[indices], frames)


def test_a_bad_magnification_or_unequal_times_are_refused(series):
    with pytest.raises(ValueError, match="animation.error_magnification must be > 0"):
        anim.PlatformAnimation(series, GEOMETRY, PAYLOAD, 0.0)
    shifted = {"SMRAC": series["SMRAC"], "DASCS": series["DASCS"].assign(t=lambda s: s.t + DT)}
    with pytest.raises(ValueError, match="time series of DASCS has other sample times"):
        anim.PlatformAnimation(shifted, GEOMETRY, PAYLOAD, 50.0)


def test_the_magnification_is_the_config_s_or_the_schema_s_default():
    from dascs_repro.config.schema_check import schema
    default = schema()["properties"]["animation"]["properties"]["error_magnification"]["default"]
    assert anim.error_magnification({}) == default
    assert anim.error_magnification({"animation": {}}) == default
    assert anim.error_magnification({"animation": {"error_magnification": 7}}) == 7
