"""The closed loop: Exudyn plant + desired trajectory + controller + payload event.

One call of :func:`run_closed_loop` simulates one resolved run config
(:func:`dascs_repro.config.resolve.run_config`) under its controller and returns the time
series (one row per control sample, :data:`~dascs_repro.run.series.TIME_SERIES_COLUMNS`)
and the run's metadata (``docs/data-contracts.md``). :mod:`dascs_repro.run.files` writes
them.
"""

from __future__ import annotations

import math
import platform as _platform
import time
from importlib import metadata as _metadata
from typing import Callable, NamedTuple

import numpy as np
import pandas as pd

from dascs_repro.config.motion_plan import prepared
from dascs_repro.config.plugins import load_class
from dascs_repro.control.contract import ContractError, checked_forces
from dascs_repro.control.registry import make_controller
from dascs_repro.control.synchronization import synchronization_errors
from dascs_repro.errors import SimulationError
from dascs_repro.model.actuators import ActuatorLag
from dascs_repro.model.geometry import euler_zyx_from_rotation, geometry_from_config
from dascs_repro.model.plant import build_plant
from dascs_repro.model.sensors import LegSensors
from dascs_repro.model.solver import newton_statistics, simulation_settings, solve
from dascs_repro.model.trajectories import angular_velocity, desired_leg_motion, desired_pose
from dascs_repro.run.diagnosis import diagnose
from dascs_repro.run.series import LEGS, POSE_NAMES, TIME_SERIES_COLUMNS

__all__ = ["RECORDED_PACKAGES", "GAIN_RECORD_PERIOD", "Watch", "GainTrace", "SampleLoop",
           "package_versions", "initial_plant", "apply_payload_if_due", "run_closed_loop"]

#: Packages whose versions are recorded with every run (they can move the numbers).
RECORDED_PACKAGES = ("exudyn", "numpy", "scipy", "pandas")
#: The controller's gains go into the metadata every this many seconds (the gains'
#: drift: metrics and the growth check), s.
GAIN_RECORD_PERIOD = 0.1


def package_versions() -> dict:
    """Python's version and those of :data:`RECORDED_PACKAGES` (a run's metadata)."""
    versions = {"python": _platform.python_version()}
    for name in RECORDED_PACKAGES:
        versions[name] = _metadata.version(name)
    return versions


def initial_plant(rc: dict, geometry):
    """The plant on the desired pose of t = 0, with its desired twist or at rest."""
    pose, rate, _ = desired_pose(rc["trajectory"], 0.0)
    if rc["initial_condition"] == "rest":
        rate = np.zeros_like(rate)
    return build_plant(geometry, rc["plant"], pose[0], rate[0, :3],
                       angular_velocity(pose, rate)[0])


def apply_payload_if_due(plant, payload: dict | None, t_sample: float, step: float) -> None:
    """Add the payload at the first control sample at or after its time (once)."""
    if payload and payload["mass"] > 0 and not plant.payload_added \
            and t_sample >= payload["time"] - 0.5 * step:
        plant.add_payload(payload["mass"], payload["inertia"])


class Watch(NamedTuple):
    """A check of a run while it runs: every ``every`` s of simulated time,
    ``check(t, qe, force)`` on the samples so far (s; q_d - q, m; N, one row a sample); a
    non-empty answer stops the run with it (a margin run whose verdict is already settled,
    :func:`dascs_repro.analysis.run_verdict.early_failure`)."""

    every: float
    check: Callable[[np.ndarray, np.ndarray, np.ndarray], str]


def run_closed_loop(rc: dict, watch: Watch | None = None) -> tuple[pd.DataFrame, dict]:
    """Simulate one resolved run config (:func:`~dascs_repro.config.resolve.run_config`),
    checked by ``watch`` while it runs, if given (a stop of the run when it answers).

    Returns
    -------
    series : DataFrame
        Columns :data:`TIME_SERIES_COLUMNS`, rows at t_k = k * sample_period,
        k = 0 .. duration/sample_period - 1 (the state at the start of each control
        interval and the force held over it).
    meta : dict
        Resolved config, package versions, wall time, solver statistics, the simulated
        geometry (``base_joints``, ``platform_joints``) and the controller's ``gains()``
        every :data:`GAIN_RECORD_PERIOD` s (``gains``: ``names``, ``t``, ``values`` of
        shape (n, n_gains, 6); None for a controller without ``gains``).

    Raises
    ------
    SimulationError
        Solver failure, non-finite state or force, forces of a shape other than (6,),
        a leg outside its stroke (``plant.leg`` min/max length), a force above
        ``plant.actuator_force_limit`` or the ``watch``'s answer; the message names
        scenario, controller, time and cause, and for a failure that does not name itself
        (a limit, the controller's contract, the watch), what the record shows of why
        (:func:`~dascs_repro.run.diagnosis.diagnose`: the loop went unstable, a gain ran
        away, or a numerical failure with the loop calm).
    """
    loop = SampleLoop(rc, watch)
    settings = simulation_settings(rc["solver"], rc["duration"])
    wall = time.perf_counter()
    try:
        finished = solve(loop.plant, settings, loop.pre_step, loop.restart_each_step)
    except Exception as err:  # Exudyn raises on Newton failure ("SolveDynamic terminated")
        finished = False
        loop.stop(f"solver failure ({type(err).__name__}: {err}) after t = "
                  f"{loop.desired.t[max(loop.k_done, 0)]:.4f} s")
    wall = time.perf_counter() - wall
    loop.raise_if_stopped(finished)
    return _series(loop), _meta(loop, wall)


class SampleLoop:
    """One run's closed loop, sample by sample: what it needs (the desired motion, the
    plant, the controller, the sensors and actuators at their boundary, the limits), what
    it logs (one row per control sample), and how it stopped.

    :meth:`pre_step` is Exudyn's pre-step hook (:func:`~dascs_repro.model.solver.solve`).
    A stop records its cause (:meth:`stop`, the first one counts) and whether the cause
    names itself (a stroke or force limit, the controller's contract), which
    :meth:`raise_if_stopped` then turns into the run's :class:`SimulationError`.
    """

    def __init__(self, rc: dict, watch: Watch | None = None):
        self.label = f"scenario {rc['scenario']!r}, controller {rc['controller']!r}"
        self.rc = rc
        self.geometry = geometry_from_config(rc["plant"]["geometry"])
        self.h = float(rc["solver"]["step"])
        self.ts = float(rc["sample_period"])
        self.steps_per_sample = int(round(self.ts / self.h))
        self.n = n = int(round(rc["duration"] / self.ts))
        self.desired = _desired_motion(rc, self.geometry, np.arange(n) * self.ts)

        self.plant = initial_plant(rc, self.geometry)
        self.controller = prepared(make_controller(rc["controller_config"], rc["common_gains"],
                                                   self.ts, load=load_class), rc)
        self.sensors = LegSensors(rc.get("sensor_noise"), n)
        self.restart_each_step = rc["solver"].get("restart_each_step", False)
        self.actuators = ActuatorLag(rc["plant"].get("actuator_time_constant"), self.h,
                                     rc["plant"].get("actuator_gain") or 1.0,
                                     rc["plant"].get("actuator_delay"),
                                     mean_over_step=self.restart_each_step)
        self.payload = rc.get("payload") or None
        self.force_limit = rc["plant"].get("actuator_force_limit")
        self.stroke = (rc["plant"]["leg"]["min_length"], rc["plant"]["leg"]["max_length"])

        self.position = np.full((n, 3), np.nan)
        self.rotation = np.full((n, 3, 3), np.nan)
        self.q = np.full((n, 6), np.nan)
        self.q_dot = np.full((n, 6), np.nan)
        self.force = np.full((n, 6), np.nan)
        self.trace = GainTrace(self.controller, n)
        self.failure: str | None = None  # the first stop's cause
        self.named = False               # a stop that names its own cause (limit, contract)
        self.k_done = -1                 # the last sample logged
        self.watch = watch
        self.watch_samples = max(1, int(round(watch.every / self.ts))) if watch else 0

    def pre_step(self, mbs, t_end) -> bool:
        """Read the state, run the controller, apply and log its force (every sample);
        between samples, advance the actuators' delay and lag (if any) on the held command
        (:class:`~dascs_repro.model.actuators.ActuatorLag`). False
        stops the solver (the cause in :attr:`failure`).

        This is the per-sample cost outside the solver: the checks sum ``tolist()`` in
        Python (~0.2 us against ~0.7 us for ``ndarray.sum``), and eps is not logged but
        recomputed from q and q_d after the run (same operations, same values).
        """
        step = int(round(t_end / self.h)) - 1  # Exudyn passes the time at the end of the step
        k, offset = divmod(step, self.steps_per_sample)
        if offset or k >= self.n:
            if not self.actuators.ideal and self.k_done >= 0:
                self.plant.set_leg_forces(self.actuators.apply(self.force[self.k_done]))
            return True
        t_k = self.desired.t[k]
        try:
            state = self.plant.read_state()
            _check_state(state, self.stroke)
            apply_payload_if_due(self.plant, self.payload, t_k, self.h)
            out = self._control(k, t_k, state)
            _check_forces(out, self.force_limit)
            self.plant.set_leg_forces(self.actuators.apply(out))
        except SimulationError as err:
            self.stop(f"{err} at t = {t_k:.4f} s", isinstance(err, _NamedStop))
            return False
        self.position[k], self.rotation[k] = state.position, state.rotation
        self.q[k], self.q_dot[k], self.force[k] = state.q, state.q_dot, out
        self.k_done = k
        return self._watched(k + 1)

    def _watched(self, m: int) -> bool:
        """False (the watch's answer a named stop) if the watch, due after ``m`` samples,
        answers on them."""
        if not self.watch_samples or m % self.watch_samples or m >= self.n:
            return True
        answer = self.watch.check(self.desired.t[:m], self.desired.q[:m] - self.q[:m],
                                  self.force[:m])
        if answer:
            self.stop(f"stopped at t = {self.desired.t[m - 1]:.4f} s: {answer}", named=True)
        return not answer

    def stop(self, cause: str, named: bool = False) -> None:
        """Record a stop: its cause (the first one stays) and whether it names itself."""
        if self.failure is None:
            self.failure = cause
        self.named = self.named or named

    def raise_if_stopped(self, finished: bool) -> None:
        """The run's :class:`SimulationError` unless the solver ``finished`` with every
        sample logged: the cause, and for a stop that does not name itself, the
        diagnosis of the record up to it (:func:`~dascs_repro.run.diagnosis.diagnose`)."""
        if self.failure is None and finished and self.k_done == self.n - 1:
            return
        cause = self.failure if self.failure is not None else (
            f"solver stopped after t = {self.desired.t[max(self.k_done, 0)]:.4f} s "
            "(Newton did not converge)")
        if self.named:  # a stroke or force limit, or the controller's contract
            raise SimulationError(f"{self.label}: {cause}")
        done = self.k_done + 1
        why = diagnose(self.force[:done], self.trace.values[:done], self.ts, self.trace.names)
        raise SimulationError(f"{self.label}: {why} ({cause})")

    def _control(self, k: int, t_k: float, state):
        """The controller's forces at sample ``k`` (time ``t_k``) on the measured ``state``
        (its gains traced); a controller that breaks its contract or raises is a named
        stop."""
        q_measured, q_dot_measured = self.sensors.measure(k, state.q, state.q_dot)
        d = self.desired
        try:
            out = checked_forces(self.controller.step(t_k, q_measured, q_dot_measured,
                                                      d.q[k], d.q_dot[k], d.q_ddot[k]))
            self.trace.take(k)
        except ContractError as err:
            raise _NamedStop(f"controller: {err}") from None
        except Exception as err:  # a controller of one's own may raise anything
            raise _NamedStop(f"controller step raised {type(err).__name__}: {err}") from err
        return out


class GainTrace:
    """The controller's ``gains()`` at every control sample (for the diagnosis of a stop)
    and every :data:`GAIN_RECORD_PERIOD` s (for the metadata): each gain over the six legs
    (a scalar stands for all six), the names those of the first sample's ``gains()``."""

    def __init__(self, controller, n_samples: int):
        self.read = getattr(controller, "gains", None)
        self.names: list[str] = []
        self.values = np.full((n_samples, 0, 6), np.nan)

    def take(self, k: int) -> None:
        """Record sample ``k``'s gains (nothing for a controller without ``gains``);
        :class:`~dascs_repro.control.contract.ContractError` for gains not per leg."""
        if not callable(self.read):
            return
        gains = self.read()
        if not self.names and gains:
            self.names = [str(name) for name in gains]
            self.values = np.full((len(self.values), len(self.names), 6), np.nan)
        try:
            self.values[k] = _per_leg_rows([gains[name] for name in self.names])
        except (KeyError, ValueError) as err:
            raise ContractError(f"gains() gave {sorted(gains)} with shapes other than (6,) "
                                f"or a scalar ({err})") from None

    def record(self, t: np.ndarray) -> dict | None:
        """The record every :data:`GAIN_RECORD_PERIOD` s from t = 0 (None without gains)."""
        if not self.names:
            return None
        every = max(1, int(round(GAIN_RECORD_PERIOD / (t[1] - t[0])))) if len(t) > 1 else 1
        return {"names": self.names, "t": t[::every].tolist(),
                "values": self.values[::every].tolist()}


def _per_leg_rows(gains: list) -> np.ndarray:
    """Gains as rows of six values, a scalar standing for all six legs; ValueError for any
    other shape. Six values each (the built-in laws) cost one conversion, ~1 us."""
    try:
        rows = np.array(gains, dtype=float)
    except ValueError:  # ragged: scalars among arrays
        rows = None
    if rows is None or rows.shape != (len(gains), 6):
        rows = np.array([np.broadcast_to(np.asarray(g, dtype=float), (6,)) for g in gains])
    return rows


class _Desired(NamedTuple):
    """The desired motion at the control samples: the pose (rows of x, y, z, roll, pitch,
    yaw; the series' ``*_d`` columns) and the legs' lengths, rates and accelerations (eq.
    41 and its derivatives), which the controller reads."""

    t: np.ndarray
    pose: np.ndarray
    q: np.ndarray
    q_dot: np.ndarray
    q_ddot: np.ndarray


def _desired_motion(rc: dict, geometry, t: np.ndarray) -> _Desired:
    """The run's desired motion at the sample times ``t`` (eqs. 41-43)."""
    pose, rate, acc = desired_pose(rc["trajectory"], t)
    return _Desired(t, pose, *desired_leg_motion(geometry, pose, rate, acc))


class _NamedStop(SimulationError):
    """A stop whose message names its own cause (a limit, the controller's contract):
    the run's error then gives no diagnosis."""


def _check_state(state, stroke: tuple[float, float]) -> None:
    """A finite plant state with every leg inside its stroke ``(min, max)`` length, m."""
    # NaN/inf propagate; q' is computed from every other state variable
    if not math.isfinite(sum(state.q_dot.tolist())):
        raise SimulationError("non-finite plant state")
    lengths = state.q.tolist()
    if min(lengths) < stroke[0] or max(lengths) > stroke[1]:
        leg = int(np.argmax(np.maximum(stroke[0] - state.q, state.q - stroke[1]))) + 1
        raise _NamedStop(f"leg stroke limit: leg {leg} is {lengths[leg - 1]:.4f} m long, "
                         f"outside [plant.leg.min_length, plant.leg.max_length] = "
                         f"[{stroke[0]}, {stroke[1]}] m")


def _check_forces(out: np.ndarray, force_limit: float | None) -> None:
    """Finite forces ``out`` (shape (6,), N), none above ``force_limit`` in magnitude."""
    forces = out.tolist()
    if not math.isfinite(sum(forces)):
        raise SimulationError("non-finite actuator force")
    if force_limit is not None and max(map(abs, forces)) > force_limit:
        leg = int(np.argmax(np.abs(out))) + 1
        raise _NamedStop(f"actuator force {out[leg - 1]:.1f} N on leg {leg} "
                         f"exceeds plant.actuator_force_limit = {force_limit} N")


def _series(loop: SampleLoop) -> pd.DataFrame:
    """The time series of a finished loop (:data:`TIME_SERIES_COLUMNS`); eps is eq. (7)
    of the logged errors."""
    pose = np.concatenate([loop.position, euler_zyx_from_rotation(loop.rotation)], axis=1)
    d = loop.desired
    data = {"t": d.t}
    for j, name in enumerate(POSE_NAMES):
        data[f"{name}_d"] = d.pose[:, j]
    for j, name in enumerate(POSE_NAMES):
        data[name] = pose[:, j]
    qe = d.q - loop.q
    for prefix, values in (("qd", d.q), ("q", loop.q), ("qdot", loop.q_dot), ("qe", qe),
                           ("eps", synchronization_errors(qe, d.q)), ("force", loop.force)):
        for i in LEGS:
            data[f"{prefix}{i}"] = values[:, i - 1]
    return pd.DataFrame(data, columns=TIME_SERIES_COLUMNS)


def _meta(loop: SampleLoop, wall: float) -> dict:
    """The metadata of a finished loop that took ``wall`` s (``docs/data-contracts.md``)."""
    rc, plant = loop.rc, loop.plant
    return {
        "status": "ok",
        "run_config": rc,
        "versions": package_versions(),
        "wall_time_s": wall,
        "solver_statistics": newton_statistics(plant) | {"dof": plant.degrees_of_freedom()["degreeOfFreedom"]},
        "base_joints": loop.geometry.base_joints.tolist(),
        "platform_joints": loop.geometry.platform_joints.tolist(),
        "legs": rc["plant"]["leg"],
        "payload": loop.payload,
        "sensor_noise": rc.get("sensor_noise"),
        "gains": loop.trace.record(loop.desired.t),
    }
