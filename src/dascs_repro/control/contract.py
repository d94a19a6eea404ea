"""The controller contract: what every controller, built-in or one's own, is to the run.

A controller is built as ``Class(params, sample_period)`` (``params``: a dict, its config
entry's other keys; ``sample_period`` in s) and has

* ``step(t, q, q_dot, q_d, q_d_dot, q_d_ddot)``, called once per control sample, in order
  from t = 0: ``t`` in s, then arrays of shape (6,), legs 1..6: measured leg lengths (m)
  and rates (m/s), desired lengths, rates and accelerations (m, m/s, m/s^2). It returns
  the six leg forces in N, held over the sample (:func:`checked_forces`).
* optional ``prepare(plan)``, called once before the first sample with the motion ahead
  (:class:`MotionPlan`), by the run and, the same way, by the pre-run check
  (:func:`dascs_repro.config.plugins.output_problems`).
* optional ``gains()``, a dict of arrays (name -> six values), recorded in the run's
  metadata every ``GAIN_RECORD_PERIOD`` = 0.1 s of :mod:`dascs_repro.run.closed_loop`
  (:func:`recorded_gains`).
* optional ``schema()``, callable on the class, a JSON schema of ``params`` applied when
  the config is read.

A controller of one's own is the config entry ``controllers.<Name>: {type:
"python:<module>:<Class>", <parameters>}`` (:func:`is_external`); the config layer
(:mod:`dascs_repro.config.plugins`) loads its class, checks it against this contract and
hashes its file for reruns. The built-in types (:mod:`dascs_repro.control.registry`) are
built and stepped the same way. ``docs/controllers.md`` walks through an example.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["PYTHON_PREFIX", "PAPER_TYPES", "N_FORCES", "INIT_ARGS", "STEP_ARGS",
           "ContractError", "MotionPlan", "is_external", "is_paper_type", "checked_forces",
           "recorded_gains"]

#: Prefix of the type of a controller of one's own: ``python:<module>:<Class>``.
PYTHON_PREFIX = "python:"
#: Types of the paper's controllers; every other one (the PID, one's own) is context.
PAPER_TYPES = ("smrac", "dascs", "dascs_ablation")
#: Leg forces a step returns.
N_FORCES = 6
#: Arguments of the constructor and of ``step``, after ``self`` (their names are free).
INIT_ARGS = ("params", "sample_period")
STEP_ARGS = ("t", "q", "q_dot", "q_d", "q_d_dot", "q_d_ddot")


class ContractError(ValueError):
    """A controller that does not keep the contract; the message is the reason."""


@dataclass(frozen=True)
class MotionPlan:
    """What a controller's optional ``prepare`` is given before the first sample: the
    sample times (s, shape (n,)), the desired pose and its first two derivatives (each
    (n, 6): x, y, z in m, roll, pitch, yaw in rad, Z-Y-X) and the nominal inverse
    dynamics along it (``nominal_forces``, (n, 6), N: the config's plant without the
    payload, :mod:`dascs_repro.model.nominal_dynamics`)."""

    t: np.ndarray
    pose: np.ndarray
    rate: np.ndarray
    acceleration: np.ndarray
    nominal_forces: np.ndarray


def is_external(kind: str) -> bool:
    """Whether a controller type names a class of one's own (``python:...``)."""
    return kind.startswith(PYTHON_PREFIX)


def is_paper_type(kind: str) -> bool:
    """Whether a controller type is one of the paper's (:data:`PAPER_TYPES`)."""
    return kind in PAPER_TYPES


def checked_forces(forces) -> np.ndarray:
    """``forces`` as a float array of shape (6,) (raises :class:`ContractError`); an
    ndarray of that shape and dtype is returned as it is."""
    try:
        array = np.asarray(forces, dtype=float)
    except (TypeError, ValueError) as err:
        raise ContractError(f"step returned {type(forces).__name__}, not six numbers ({err})") \
            from None
    if array.shape != (N_FORCES,):
        raise ContractError(f"step returned forces of shape {array.shape}, not ({N_FORCES},)")
    return array


def recorded_gains(controller) -> dict[str, list] | None:
    """The controller's ``gains()`` as the run's metadata records them (name -> list of
    floats), or None without ``gains``."""
    gains = getattr(controller, "gains", None)
    if not callable(gains):
        return None
    return {str(name): np.asarray(value, dtype=float).tolist() for name, value in gains().items()}
