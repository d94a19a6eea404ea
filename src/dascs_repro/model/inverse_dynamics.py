"""Inverse dynamics of the Stewart platform, derived by hand (Kane), not by Exudyn: the
tests check the multibody plant against it (tests/model/test_inverse_dynamics.py), and the
model-based baseline feeds it forward (:mod:`dascs_repro.model.nominal_dynamics`).

The mechanism of ``dascs_repro.model.plant``, derived again by hand: a rigid platform (mass and
inertia of Table 1, plus the payload's after the event) carried by six legs. Leg i is a
cylinder on a Cardan joint at b_i and a piston that slides in it along the leg axis and
ends in a spherical joint at a_i. Gravity acts on every body; the actuator force F_i acts
along the leg between the two leg bodies (positive pushes the platform away).

Each leg is an open chain with coordinates theta = (phi1, phi2, d): in the joint frame
C_i (columns c1, c2, c3 fixed to the ground; the plant takes c3 along the leg at t = 0,
``plant.leg_frame``) the Cardan joint turns the leg by Rx(phi1) Ry(phi2) -- first about
c1 (fixed in the ground), then about the rotated c2 (fixed in the cylinder) -- so the leg
axis is u = (sin phi2, -sin phi1 cos phi2, cos phi1 cos phi2) in C_i and a_i = b_i + d u
(d = q_i, the leg length). The spin of the leg about its own axis is not zero: it is
phi1' sin phi2, the Cardan kinematics.

Notes
-----
Kane's equations (virtual power). For each leg body with mass m, centre of mass r
(from b_i), world inertia I (a solid cylinder along u), the effective force
F* = m (r'' - g) and torque T* = I alpha + omega x I omega. With the partial angular
velocities w1 = c1, w2 = Rx(phi1) c2, the generalized forces the motion needs are

    Q_j = w_j . H,  H = sum_bodies (r x F* + T*),  j = 1, 2      (moments about b_i)
    Q_3 = u . F*_piston.

They are supplied by the platform's force f_i on the piston at a_i and by F_i along u:
w_j . (d u x f_i) = Q_j and u . f_i + F_i = Q_3. That fixes the part of f_i normal to
the leg, and f_i = g_i - F_i u with g_i = f_perp,i + Q_3 u. The platform (mass m_p,
world inertia I_p, COM at p, rho_i = R a_i) obeys Newton-Euler under -f_i:

    sum_i F_i n_i           = m_p (p'' - g) + sum_i g_i
    sum_i F_i rho_i x n_i   = I_p alpha_p + omega_p x I_p omega_p + sum_i rho_i x g_i,

i.e. J^T F = [..] with J the leg Jacobian (rows [n_i, rho_i x n_i], paper eq. 41
differentiated): six equations for the six leg forces. Everything is vectorized over
samples (first axis) and legs.

The leg drives (``plant.friction``, ``plant.actuator``) add to each leg's thrust what its
own coordinate d needs: the screw turns by 2 pi d / lead, so a rotor inertia J adds the
kinetic energy J (2 pi d' / lead)^2 / 2 = m_r d'^2 / 2 and the generalized force m_r d''
along d; friction opposing d' adds coulomb tanh(d' / velocity_scale) + viscous d'. Both
act on d alone, so F_i = (rigid-body force)_i + m_r d_i'' + friction(d_i').
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from dascs_repro.model.geometry import Geometry, rotation_zyx
from dascs_repro.model.plant import leg_frame

__all__ = ["Mechanism", "PlatformMotion", "mechanism", "with_payload", "required_leg_forces",
           "leg_coordinates", "leg_friction", "kinetic_energy", "potential_energy"]


@dataclass(frozen=True)
class Mechanism:
    """Inertial data and joint geometry, SI units; legs on the first axis of arrays."""

    base_joints: np.ndarray  # b_i, (6, 3)
    platform_joints: np.ndarray  # a_i in the platform frame, (6, 3)
    joint_frames: np.ndarray  # C_i, (6, 3, 3): Cardan axes c1, c2 and the t = 0 leg axis c3
    platform_mass: float
    platform_inertia: np.ndarray  # principal moments in the platform frame, (3,)
    cylinder_mass: float
    cylinder_com: float  # distance of the cylinder's COM from b_i along the leg
    cylinder_inertia: tuple[float, float]  # (transverse, axial) about its COM
    piston_mass: float
    piston_com_from_top: float  # distance of the piston's COM from a_i along the leg
    piston_inertia: tuple[float, float]
    gravity: float
    reflected_mass: float = 0.0  # m_r = J (2 pi / lead)^2 of plant.actuator, kg
    friction: tuple[float, float, float] | None = None  # coulomb N, viscous N s/m, scale m/s


@dataclass(frozen=True)
class PlatformMotion:
    """Platform state and its accelerations at n instants, base frame.

    position, velocity, acceleration, angular_velocity, angular_acceleration: (n, 3);
    rotation: (n, 3, 3).
    """

    position: np.ndarray
    rotation: np.ndarray
    velocity: np.ndarray
    angular_velocity: np.ndarray
    acceleration: np.ndarray
    angular_acceleration: np.ndarray


def _cylinder_moments(mass: float, length: float, radius: float) -> tuple[float, float]:
    """Solid cylinder about its COM: transverse m (3 r^2 + L^2) / 12, axial m r^2 / 2."""
    return mass * (3 * radius**2 + length**2) / 12.0, mass * radius**2 / 2.0


def mechanism(geometry: Geometry, plant_cfg: dict, initial_pose) -> Mechanism:
    """The mechanism of the ``plant`` config, with Cardan axes set at ``initial_pose``.

    The plant lays every Cardan joint out with ``plant.leg_frame`` of the leg vector at
    t = 0; the same (pure geometry) function is used here so that both describe the same
    joints.
    """
    leg = plant_cfg["leg"]
    drive, friction = plant_cfg.get("actuator"), plant_cfg.get("friction")
    pose = np.asarray(initial_pose, dtype=float)
    a_world = geometry.platform_joints @ rotation_zyx(*pose[3:]).T + pose[:3]
    frames = np.array([leg_frame(a - b) for a, b in zip(a_world, geometry.base_joints)])
    return Mechanism(
        base_joints=geometry.base_joints, platform_joints=geometry.platform_joints,
        joint_frames=frames,
        platform_mass=float(plant_cfg["platform"]["mass"]),
        platform_inertia=np.asarray(plant_cfg["platform"]["inertia"], dtype=float),
        cylinder_mass=float(leg["cylinder_mass"]), cylinder_com=leg["cylinder_length"] / 2.0,
        cylinder_inertia=_cylinder_moments(leg["cylinder_mass"], leg["cylinder_length"],
                                           leg["cylinder_radius"]),
        piston_mass=float(leg["piston_mass"]), piston_com_from_top=leg["piston_length"] / 2.0,
        piston_inertia=_cylinder_moments(leg["piston_mass"], leg["piston_length"],
                                         leg["piston_radius"]),
        gravity=float(plant_cfg["gravity"]),
        reflected_mass=(drive["rotor_inertia"] * (2 * np.pi / drive["screw_lead"]) ** 2
                        if drive else 0.0),
        friction=(friction["coulomb"], friction["viscous"], friction["velocity_scale"])
        if friction else None)


def with_payload(mech: Mechanism, mass: float, inertia) -> Mechanism:
    """The mechanism after a rigid payload has joined the platform at its COM."""
    return replace(mech, platform_mass=mech.platform_mass + mass,
                   platform_inertia=mech.platform_inertia + np.asarray(inertia, dtype=float))


def _dot(a, b):
    return np.einsum("...k,...k->...", a, b)


def _in_joint_frames(mech: Mechanism, world):
    """World vectors (n, 6, 3) in the legs' joint frames C_i."""
    return np.einsum("ikj,nik->nij", mech.joint_frames, world)


def _to_world(mech: Mechanism, local):
    return np.einsum("ijk,nik->nij", mech.joint_frames, local)


def leg_coordinates(mech: Mechanism, motion: PlatformMotion):
    """Cardan angles, leg lengths and their first two derivatives, each (n, 6).

    Returns ``(phi1, phi2, d), (phi1', phi2', d'), (phi1'', phi2'', d'')`` from the
    platform motion: s = p + R a_i - b_i and its derivatives, in C_i, against
    s = d u(phi1, phi2). The columns d u_phi1, d u_phi2, u of ds/dtheta are orthogonal
    with norms d cos phi2, d, 1, so each rate is a projection.
    """
    rho = np.einsum("njk,ik->nij", motion.rotation, mech.platform_joints)  # R a_i
    w = motion.angular_velocity[:, None, :]
    s = motion.position[:, None, :] + rho - mech.base_joints
    s_dot = motion.velocity[:, None, :] + np.cross(w, rho)
    s_ddot = (motion.acceleration[:, None, :] + np.cross(motion.angular_acceleration[:, None, :], rho)
              + np.cross(w, np.cross(w, rho)))
    s, s_dot, s_ddot = (_in_joint_frames(mech, v) for v in (s, s_dot, s_ddot))
    d = np.linalg.norm(s, axis=-1)
    u = s / d[..., None]
    phi2 = np.arcsin(u[..., 0])
    phi1 = np.arctan2(-u[..., 1], u[..., 2])
    u1, u2, u11, u12, u22 = _axis_derivatives(phi1, phi2)
    c2 = np.cos(phi2)

    def rates(vector):
        return _dot(u1, vector) / (d * c2**2), _dot(u2, vector) / d, _dot(u, vector)

    p1, p2, dd = rates(s_dot)
    bias = (2 * dd[..., None] * (u1 * p1[..., None] + u2 * p2[..., None])
            + d[..., None] * (u11 * (p1**2)[..., None] + 2 * u12 * (p1 * p2)[..., None]
                              + u22 * (p2**2)[..., None]))
    return (phi1, phi2, d), (p1, p2, dd), rates(s_ddot - bias)


def _axis_derivatives(phi1, phi2):
    """du/dphi1, du/dphi2 and the second derivatives of u(phi1, phi2), each (n, 6, 3)."""
    s1, c1, s2, c2 = np.sin(phi1), np.cos(phi1), np.sin(phi2), np.cos(phi2)
    zero = np.zeros_like(phi1)
    stack = lambda *c: np.stack(c, axis=-1)  # noqa: E731
    return (stack(zero, -c1 * c2, -s1 * c2), stack(c2, s1 * s2, -c1 * s2),
            stack(zero, s1 * c2, -c1 * c2), stack(zero, c1 * s2, s1 * s2),
            stack(-s2, s1 * c2, -c1 * c2))


def _leg_kinematics(mech: Mechanism, motion: PlatformMotion):
    """Leg axis u, partial angular velocities w1, w2, omega and alpha of the leg (in C_i),
    and the leg coordinates with their rates."""
    (phi1, phi2, d), (p1, p2, dd), (a1, a2, ddd) = leg_coordinates(mech, motion)
    s1, c1, s2, c2 = np.sin(phi1), np.cos(phi1), np.sin(phi2), np.cos(phi2)
    zero, one = np.zeros_like(phi1), np.ones_like(phi1)
    u = np.stack([s2, -s1 * c2, c1 * c2], axis=-1)
    w1 = np.stack([one, zero, zero], axis=-1)
    w2 = np.stack([zero, c1, s1], axis=-1)  # Rx(phi1) c2
    omega = w1 * p1[..., None] + w2 * p2[..., None]
    w2_dot = np.stack([zero, -s1, c1], axis=-1) * p1[..., None]
    alpha = w1 * a1[..., None] + w2 * a2[..., None] + w2_dot * p2[..., None]
    return u, w1, w2, omega, alpha, (d, dd, ddd)


def _body_inertia(moments, u):
    """World inertia of a body symmetric about u: I_t (1 - u u^T) + I_a u u^T."""
    transverse, axial = moments
    return transverse * np.eye(3) + (axial - transverse) * np.einsum("...i,...j->...ij", u, u)


def _euler_torque(inertia, omega, alpha):
    """I alpha + omega x I omega."""
    return (np.einsum("...ij,...j->...i", inertia, alpha)
            + np.cross(omega, np.einsum("...ij,...j->...i", inertia, omega)))


def _leg_bodies(mech: Mechanism, u, omega, alpha, d, d_dot, d_ddot):
    """Cylinder and piston of every leg: ``(mass, inertia, r, v, a)`` with r the centre of
    mass from b_i (in C_i) and v, a its velocity and acceleration; the piston also slides,
    v += d' u and a += d'' u + 2 d' omega x u."""
    for mass, moments, com, slides in (
            (mech.cylinder_mass, mech.cylinder_inertia, np.full_like(d, mech.cylinder_com), 0.0),
            (mech.piston_mass, mech.piston_inertia, d - mech.piston_com_from_top, 1.0)):
        r = u * com[..., None]
        v = np.cross(omega, r) + slides * d_dot[..., None] * u
        a = (np.cross(alpha, r) + np.cross(omega, np.cross(omega, r))
             + slides * (d_ddot[..., None] * u + 2 * d_dot[..., None] * np.cross(omega, u)))
        yield mass, _body_inertia(moments, u), r, v, a


def required_leg_forces(mech: Mechanism, motion: PlatformMotion) -> np.ndarray:
    """Actuator forces (N, positive pushing) that produce ``motion``, shape (n, 6).

    See the module Notes for the derivation; ``mech`` holds the platform mass and inertia
    in force over the whole motion (use :func:`with_payload` after the event).
    """
    u, w1, w2, omega, alpha, (d, d_dot, d_ddot) = _leg_kinematics(mech, motion)
    g_local = _in_joint_frames(mech, np.broadcast_to([0.0, 0.0, -mech.gravity], u.shape))
    moment = np.zeros_like(u)  # H: moments of the effective forces about b_i
    for mass, inertia, r, _, a in _leg_bodies(mech, u, omega, alpha, d, d_dot, d_ddot):
        effective = mass * (a - g_local)
        moment += np.cross(r, effective) + _euler_torque(inertia, omega, alpha)
    q3 = _dot(u, effective)  # the piston's: the last body
    # f_perp from w_j . (d u x f) = w_j . H (j = 1, 2) and (d u x f) . u = 0
    rows = np.stack([w1, w2, u], axis=-2)
    rhs = np.stack([_dot(w1, moment), _dot(w2, moment), np.zeros_like(d)], axis=-1)
    joint_moment = np.linalg.solve(rows, rhs[..., None])[..., 0]  # d u x f
    g_leg = _to_world(mech, np.cross(joint_moment, u) / d[..., None] + u * q3[..., None])
    return (_solve_platform(mech, motion, _to_world(mech, u), g_leg)
            + mech.reflected_mass * d_ddot + leg_friction(mech, d_dot))


def leg_friction(mech: Mechanism, d_dot) -> np.ndarray:
    """Friction of each leg against its rate d' (N, opposing d'), shape of ``d_dot``."""
    if mech.friction is None:
        return np.zeros_like(d_dot)
    coulomb, viscous, scale = mech.friction
    return coulomb * np.tanh(d_dot / scale) + viscous * d_dot


def _solve_platform(mech: Mechanism, motion: PlatformMotion, n, g_leg) -> np.ndarray:
    """The six leg forces from the platform's Newton-Euler equations (module Notes)."""
    R = motion.rotation
    rho = np.einsum("njk,ik->nij", R, mech.platform_joints)
    inertia = np.einsum("nij,j,nkj->nik", R, mech.platform_inertia, R)  # R diag(I) R^T
    gravity = np.array([0.0, 0.0, -mech.gravity])
    force = mech.platform_mass * (motion.acceleration - gravity) + g_leg.sum(axis=1)
    torque = (_euler_torque(inertia, motion.angular_velocity, motion.angular_acceleration)
              + np.cross(rho, g_leg).sum(axis=1))
    jacobian = np.concatenate([n, np.cross(rho, n)], axis=-1)  # (n, 6 legs, 6)
    wrench = np.concatenate([force, torque], axis=-1)
    return np.linalg.solve(np.swapaxes(jacobian, -1, -2), wrench[..., None])[..., 0]


def kinetic_energy(mech: Mechanism, motion: PlatformMotion) -> np.ndarray:
    """Kinetic energy of platform, legs and the drives' reflected masses (J), shape (n,)."""
    u, _, _, omega, alpha, (d, d_dot, d_ddot) = _leg_kinematics(mech, motion)
    w_body = np.einsum("nji,nj->ni", motion.rotation, motion.angular_velocity)
    energy = (0.5 * mech.platform_mass * _dot(motion.velocity, motion.velocity)
              + 0.5 * _dot(w_body, mech.platform_inertia * w_body))
    for mass, inertia, _, v, _ in _leg_bodies(mech, u, omega, alpha, d, d_dot, d_ddot):
        spin = _dot(omega, np.einsum("...ij,...j->...i", inertia, omega))
        energy += (0.5 * mass * _dot(v, v) + 0.5 * spin).sum(axis=1)
    return energy + 0.5 * mech.reflected_mass * (d_dot**2).sum(axis=1)


def potential_energy(mech: Mechanism, motion: PlatformMotion) -> np.ndarray:
    """Gravitational potential energy of platform and legs (J), shape (n,)."""
    u, _, _, omega, alpha, (d, d_dot, d_ddot) = _leg_kinematics(mech, motion)
    energy = mech.platform_mass * motion.position[:, 2]
    for mass, _, r, _, _ in _leg_bodies(mech, u, omega, alpha, d, d_dot, d_ddot):
        z = mech.base_joints[:, 2] + _to_world(mech, r)[..., 2]
        energy += mass * z.sum(axis=1)
    return mech.gravity * energy
