"""Desired platform trajectories (paper eqs. 42-43) and their leg-space images.

Every trajectory returns the pose and its first two time derivatives analytically,
shape ``(n, 6)`` for ``n`` times (columns x, y, z, roll, pitch, yaw). Leg-space
references q_d, q_d_dot, q_d_ddot come from the exact inverse kinematics (eq. 41) and
its derivatives, with no finite differencing.
"""

from __future__ import annotations

import numpy as np

from dascs_repro.model.geometry import Geometry, euler_rate_matrix, leg_vectors, rotation_zyx

__all__ = ["TRAJECTORY_TYPES", "desired_pose", "desired_leg_motion", "angular_velocity", "period"]


def _circle(cfg: dict, t: np.ndarray):
    """Circle in a horizontal plane (eq. 42): x = c_x + r cos(2 pi f t + phi), y likewise."""
    w = 2 * np.pi * cfg["frequency"]
    phase = w * t + np.deg2rad(cfg.get("phase_deg", 0.0))
    r = cfg["radius"]
    cx, cy, cz = cfg["center"]
    pose = np.zeros((t.size, 6))
    vel = np.zeros_like(pose)
    acc = np.zeros_like(pose)
    pose[:, 0], pose[:, 1], pose[:, 2] = cx + r * np.cos(phase), cy + r * np.sin(phase), cz
    vel[:, 0], vel[:, 1] = -r * w * np.sin(phase), r * w * np.cos(phase)
    acc[:, 0], acc[:, 1] = -r * w**2 * np.cos(phase), -r * w**2 * np.sin(phase)
    return pose, vel, acc


def _helix(cfg: dict, t: np.ndarray):
    """The circle of eq. (42) plus a vertical sinusoid z = c_z + h sin(2 pi f_z t)."""
    pose, vel, acc = _circle(cfg, t)
    wz = 2 * np.pi * cfg["vertical_frequency"]
    h = cfg["vertical_amplitude"]
    pose[:, 2] += h * np.sin(wz * t)
    vel[:, 2] = h * wz * np.cos(wz * t)
    acc[:, 2] = -h * wz**2 * np.sin(wz * t)
    return pose, vel, acc


def _rotation(cfg: dict, t: np.ndarray):
    """Pure rotation about the platform centre: each Euler angle a_k sin(2 pi f t)."""
    w = 2 * np.pi * cfg["frequency"]
    amp = np.deg2rad(np.asarray(cfg["amplitude_deg"], dtype=float))  # roll, pitch, yaw
    pose = np.zeros((t.size, 6))
    vel = np.zeros_like(pose)
    acc = np.zeros_like(pose)
    pose[:, :3] = cfg["center"]
    s, c = np.sin(w * t)[:, None], np.cos(w * t)[:, None]
    pose[:, 3:] = amp * s
    vel[:, 3:] = amp * w * c
    acc[:, 3:] = -amp * w**2 * s
    return pose, vel, acc


_TRAJECTORIES = {"circle": _circle, "helix": _helix, "rotation": _rotation}
TRAJECTORY_TYPES = tuple(_TRAJECTORIES)


def period(cfg: dict) -> float | None:
    """The time (s) after which the trajectory's poses repeat, or None if they never do.

    The circle and the rotation repeat after 1/f; the helix after 1/f when f_z is a whole
    multiple of f, after 1/f_z when f is one of f_z, and otherwise (an irrational or other
    ratio) it is taken as never repeating.
    """
    f = cfg["frequency"]
    if cfg["type"] != "helix":
        return 1.0 / f
    fz = cfg["vertical_frequency"]
    for slow, fast in ((f, fz), (fz, f)):
        ratio = fast / slow
        if abs(ratio - round(ratio)) <= 1e-12 * ratio:
            return 1.0 / slow
    return None


def desired_pose(cfg: dict, t):
    """Pose, pose rate and pose acceleration of the ``trajectory`` config at times ``t``."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    return _TRAJECTORIES[cfg["type"]](cfg, t)


def angular_velocity(pose, pose_rate):
    """omega (base frame) of Z-Y-X Euler angles: Rz Ry e_x roll' + Rz e_y pitch' + e_z yaw'."""
    return np.einsum("nij,nj->ni", euler_rate_matrix(pose), pose_rate[:, 3:])


def _angular_acceleration(pose, pose_rate, pose_acc):
    """Time derivative of :func:`angular_velocity`."""
    pitch, yaw = pose[:, 4], pose[:, 5]
    dr, dp, dy = pose_rate[:, 3], pose_rate[:, 4], pose_rate[:, 5]
    ddr, ddp, ddy = pose_acc[:, 3], pose_acc[:, 4], pose_acc[:, 5]
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    return np.stack([
        (-sy * dy * cp - cy * sp * dp) * dr + cy * cp * ddr - cy * dy * dp - sy * ddp,
        (cy * dy * cp - sy * sp * dp) * dr + sy * cp * ddr - sy * dy * dp + cy * ddp,
        -cp * dp * dr - sp * ddr + ddy,
    ], axis=-1)


def desired_leg_motion(geometry: Geometry, pose, pose_rate, pose_acc):
    """q_d, q_d_dot, q_d_ddot of the six legs for a pose trajectory, each shape (n, 6).

    With s_i = R a_i + d - b_i (eq. 34): q = |s|, q_dot = s . s_dot / q,
    q_ddot = (s_dot . s_dot + s . s_ddot - q_dot^2) / q, where s_dot and s_ddot follow
    from R_dot = [omega]x R applied to the platform joints (all analytic).
    """
    s = leg_vectors(geometry, pose)
    R = rotation_zyx(pose[:, 3], pose[:, 4], pose[:, 5])
    ra = np.einsum("njk,ik->nij", R, geometry.platform_joints)  # R a_i, shape (n, 6, 3)
    omega = angular_velocity(pose, pose_rate)[:, None, :]
    alpha = _angular_acceleration(pose, pose_rate, pose_acc)[:, None, :]
    s_dot = pose_rate[:, None, :3] + np.cross(omega, ra)
    s_ddot = (pose_acc[:, None, :3] + np.cross(alpha, ra) + np.cross(omega, np.cross(omega, ra)))
    q = np.linalg.norm(s, axis=-1)
    q_dot = np.einsum("nij,nij->ni", s, s_dot) / q
    q_ddot = (np.einsum("nij,nij->ni", s_dot, s_dot) + np.einsum("nij,nij->ni", s, s_ddot)
              - q_dot**2) / q
    return q, q_dot, q_ddot
