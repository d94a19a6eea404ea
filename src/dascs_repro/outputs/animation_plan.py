"""What the workflow plans of the animation (:mod:`dascs_repro.outputs.animation`) when it
parses: its file stems, its error magnification and the time of its still. Kept apart from
the drawing so that a parse loads no matplotlib."""

from __future__ import annotations

from collections.abc import Mapping

__all__ = ["ANIMATION_STEM", "STILL_STEM", "error_magnification", "still_time"]

#: File stems: the GIF and its still frame (PNG).
ANIMATION_STEM = "platform_circle"
STILL_STEM = "platform_circle_still"
#: The still: this long after the payload's time (s), while the platform still sags.
_STILL_AFTER_S = 0.25


def error_magnification(config: Mapping) -> float:
    """m of the config: ``animation.error_magnification``, when absent the schema's
    ``default:`` (config/schema.yaml; tests/config/test_schema_defaults.py keeps the two
    equal), read here only."""
    return config.get("animation", {}).get("error_magnification", 50)


def still_time(payload: Mapping | None, duration: float) -> float:
    """The time of the still (s): :data:`_STILL_AFTER_S` after the payload's time, else
    the middle of a run of ``duration`` s."""
    if payload is not None:
        return float(payload["time"]) + _STILL_AFTER_S
    return 0.5 * float(duration)
