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

__all__ = ["RECORDED_PACKAGES", "GAIN_RECORD_PERIOD", "GainTrace", "package_versions",
           "initial_plant", "apply_payload_if_due",
           "run_closed_loop"]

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


def run_closed_loop(rc: dict) -> tuple[pd.DataFrame, dict]:
    """Simulate one resolved run config (:func:`~dascs_repro.config.resolve.run_config`).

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
        a leg outside its stroke (``plant.leg`` min/max length) or a force above
        ``plant.actuator_force_limit``; the message names scenario, controller, time and
        cause, and for a failure that does not name itself (a limit, the controller's
        contract), what the record shows of why
        (:func:`~dascs_repro.run.diagnosis.diagnose`: the loop went unstable, a gain ran
        away, or a numerical failure with the loop calm).
    """
    label = f"scenario {rc['scenario']!r}, controller {rc['controller']!r}"
    geometry = geometry_from_config(rc["plant"]["geometry"])
    h = float(rc["solver"]["step"])
    ts = float(rc["sample_period"])
    steps_per_sample = int(round(ts / h))
    n = int(round(rc["duration"] / ts))
    t = np.arange(n) * ts
    pose_d, rate_d, acc_d = desired_pose(rc["trajectory"], t)
    qd, qd_dot, qd_ddot = desired_leg_motion(geometry, pose_d, rate_d, acc_d)

    plant = initial_plant(rc, geometry)
    controller = prepared(make_controller(rc["controller_config"], rc["common_gains"], ts,
                                          load=load_class), rc)
    sensors = LegSensors(rc.get("sensor_noise"), n)
    actuators = ActuatorLag(rc["plant"].get("actuator_time_constant"), h,
                            rc["plant"].get("actuator_gain") or 1.0)
    payload = rc.get("payload") or None
    force_limit = rc["plant"].get("actuator_force_limit")
    stroke = (rc["plant"]["leg"]["min_length"], rc["plant"]["leg"]["max_length"])

    position = np.full((n, 3), np.nan)
    rotation = np.full((n, 3, 3), np.nan)
    q = np.full((n, 6), np.nan)
    q_dot = np.full((n, 6), np.nan)
    force = np.full((n, 6), np.nan)
    trace = GainTrace(controller, n)
    failure, named = [], []  # named: a stop that names its own cause (limit, contract)
    k_done = [-1]

    def pre_step(mbs, t_end):
        """Read the state, run the controller, apply and log its force (every sample);
        between samples, advance the actuator lag (if any) on the held command.

        This is the per-sample cost outside the solver: the checks sum ``tolist()`` in
        Python (~0.2 us against ~0.7 us for ``ndarray.sum``), and eps is not logged but
        recomputed from q and q_d after the run (same operations, same values).
        """
        step = int(round(t_end / h)) - 1  # Exudyn passes the time at the end of the step
        k, offset = divmod(step, steps_per_sample)
        if offset or k >= n:
            if not actuators.ideal and k_done[0] >= 0:
                plant.set_leg_forces(actuators.apply(force[k_done[0]]))
            return True
        try:
            state = plant.read_state()
            # NaN/inf propagate; q' is computed from every other state variable
            if not math.isfinite(sum(state.q_dot.tolist())):
                raise SimulationError("non-finite plant state")
            lengths = state.q.tolist()
            if min(lengths) < stroke[0] or max(lengths) > stroke[1]:
                leg = int(np.argmax(np.maximum(stroke[0] - state.q, state.q - stroke[1]))) + 1
                named.append(f"leg stroke limit: leg {leg} is {lengths[leg - 1]:.4f} m long, "
                             f"outside [plant.leg.min_length, plant.leg.max_length] = "
                             f"[{stroke[0]}, {stroke[1]}] m")
                raise SimulationError(named[-1])
            apply_payload_if_due(plant, payload, t[k], h)
            q_measured, q_dot_measured = sensors.measure(k, state.q, state.q_dot)
            try:
                out = checked_forces(controller.step(t[k], q_measured, q_dot_measured, qd[k],
                                                     qd_dot[k], qd_ddot[k]))
                trace.take(k)
            except ContractError as err:
                named.append(f"controller: {err}")
                raise SimulationError(named[-1]) from None
            except Exception as err:  # a controller of one's own may raise anything
                named.append(f"controller step raised {type(err).__name__}: {err}")
                raise SimulationError(named[-1]) from err
            forces = out.tolist()
            if not math.isfinite(sum(forces)):
                raise SimulationError("non-finite actuator force")
            if force_limit is not None and max(map(abs, forces)) > force_limit:
                leg = int(np.argmax(np.abs(out))) + 1
                named.append(f"actuator force {out[leg - 1]:.1f} N on leg {leg} "
                             f"exceeds plant.actuator_force_limit = {force_limit} N")
                raise SimulationError(named[-1])
            plant.set_leg_forces(actuators.apply(out))
        except SimulationError as err:
            failure.append(f"{err} at t = {t[k]:.4f} s")
            return False
        position[k], rotation[k] = state.position, state.rotation
        q[k], q_dot[k], force[k] = state.q, state.q_dot, out
        k_done[0] = k
        return True

    settings = simulation_settings(rc["solver"], rc["duration"])
    wall = time.perf_counter()
    try:
        finished = solve(plant, settings, pre_step)
    except Exception as err:  # Exudyn raises on Newton failure ("SolveDynamic terminated")
        finished = False
        failure.append(f"solver failure ({type(err).__name__}: {err}) after t = {t[max(k_done[0], 0)]:.4f} s")
    wall = time.perf_counter() - wall
    if failure or not finished or k_done[0] != n - 1:
        cause = failure[0] if failure else (
            f"solver stopped after t = {t[max(k_done[0], 0)]:.4f} s (Newton did not converge)")
        if named:  # a stroke or force limit, or the controller's contract
            raise SimulationError(f"{label}: {cause}")
        done = k_done[0] + 1
        why = diagnose(force[:done], trace.values[:done], ts, trace.names)
        raise SimulationError(f"{label}: {why} ({cause})")

    pose = np.concatenate([position, euler_zyx_from_rotation(rotation)], axis=1)
    data = {"t": t}
    for j, name in enumerate(POSE_NAMES):
        data[f"{name}_d"] = pose_d[:, j]
    for j, name in enumerate(POSE_NAMES):
        data[name] = pose[:, j]
    qe = qd - q
    for prefix, values in (("qd", qd), ("q", q), ("qdot", q_dot), ("qe", qe),
                           ("eps", synchronization_errors(qe, qd)), ("force", force)):
        for i in LEGS:
            data[f"{prefix}{i}"] = values[:, i - 1]
    series = pd.DataFrame(data, columns=TIME_SERIES_COLUMNS)

    meta = {
        "status": "ok",
        "run_config": rc,
        "versions": package_versions(),
        "wall_time_s": wall,
        "solver_statistics": newton_statistics(plant) | {"dof": plant.degrees_of_freedom()["degreeOfFreedom"]},
        "base_joints": geometry.base_joints.tolist(),
        "platform_joints": geometry.platform_joints.tolist(),
        "legs": rc["plant"]["leg"],
        "payload": payload,
        "sensor_noise": rc.get("sensor_noise"),
        "gains": trace.record(t),
    }
    return series, meta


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
            self.values[k] = [np.broadcast_to(np.asarray(gains[name], dtype=float), (6,))
                              for name in self.names]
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
