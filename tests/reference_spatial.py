"""Independent numerical reference for the 4-DOF swing model on a moving chassis.

This module is an *independent* reference implementation used by the test
suite.  It shares no code with the symbolic derivation (``derive/``), with
the package (``slopesim/``) or with the planar reference
``tests/reference.py`` (which the tests import only to compare against).
The joint torques come from a classic recursive Newton-Euler algorithm
(per-link Newton and Euler equations, every vector expressed in the chassis
frame B, with full 3x3 link inertia tensors); the energies come directly
from analytic centre-of-mass velocities and link angular velocities.  Only
numpy is used.

Conventions
-----------
* Body frame B (chassis): x forward, y left, z up.  The swing axis is
  ``z_B`` through B's origin.  Swing frame S = B rotated by the swing angle
  ``psi`` about ``z_B``: ``R_S^B = R_z(psi)`` (vectors:
  ``v^B = R_z(psi) v^S``).  S's origin = B's origin.
* Joints ``q4 = (psi, q1, q2, q3)`` = (swing, boom, stick, tool).  The
  planar chain lives in the ``x_S``-``z_S`` plane of S: joint 1 (boom
  pivot) at ``(bx, 0, bz)`` in S; absolute link angles ``phi1 = q1``,
  ``phi2 = q1 + q2``, ``phi3 = q1 + q2 + q3``, measured from ``+x_S``
  toward ``+z_S``, i.e. a rotation about ``-y_S``;
  ``d_k = (cos phi_k, 0, sin phi_k)``, ``n_k = (-sin phi_k, 0, cos phi_k)``
  in S; joint k+1 = joint k + ``L_k d_k``; CoM of link k = joint k +
  ``c_k d_k + cn_k n_k``.  The tool point = joint 3 + ``L3 d3``.  Positive
  joint torque tends to increase its angle (the boom/stick/tool joint axis
  is ``-y_S``, the swing axis is ``+z_B``).
* Each link k is a rigid body with mass ``m_k`` and a rotational inertia
  tensor about its CoM, diagonal in the link axes (x = ``d_k``,
  y = ``y_S``, z = ``n_k``; ``(d_k, y_S, n_k)`` is right-handed):
  ``diag(ia_k, I_k, it_k)`` with ``I_k`` the in-plane inertia of the planar
  model (about ``y_S``), ``ia_k`` "inertia_axial" (about ``d_k``), ``it_k``
  "inertia_transverse" (about ``n_k``).
* The swing body (house, cab, counterweight) is a rigid body fixed in S:
  mass ``m0``, CoM at ``(x0, 0, z0)`` in S, inertia tensor about its CoM
  ``diag(I0, I0, I0)`` in S axes (``I0`` = "inertia_zz" about the
  swing-axis-parallel line through its CoM; the other two principal moments
  are taken equal to it).  It moves with ``psi`` only.
* Parameters: ``p`` = the planar 17-vector of ``tests/reference.py``
  ``[m1, m2, m3, c1, c2, c3, L1, L2, L3, I1, I2, I3, bx, bz, cn1, cn2,
  cn3]`` (a 14-vector means ``cn = 0``) and a separate swing vector
  ``ps = [ia1, ia2, ia3, it1, it2, it3, m0, x0, z0, I0]`` (length 10).
* Base motion inputs, all expressed in B: ``omega_B`` (angular velocity of
  B w.r.t. the world), ``alpha_B`` (its time derivative, ``d/dt omega_B``;
  the same in B or W since ``omega x omega = 0``), ``a_B`` (linear
  acceleration of B's origin w.r.t. the world, gravity EXCLUDED), and
  gravity ``g_B`` (the gravity vector expressed in B, e.g. ``(0, 0, -9.81)``
  on flat ground).  The world frame is inertial.  The base velocity ``v_B``
  does not enter the torques (Galilean invariance); it is an input of the
  kinetic energy only.
* Output: ``tau`` (4) = the joint torques that realise ``(q, qd, qdd)``
  under that base motion and gravity (full inverse dynamics).  The swing
  torque is the ``z_B`` component of the moment, about B's origin, that the
  chassis must exert on everything distal of the swing bearing.

Decomposition (all with ``qd_psi``, ``qdd_psi`` as ordinary joint rates)::

    tau = M(q) qdd + h(q, qd) + G(q; g_B) + b(q, qd; omega_B, alpha_B, a_B)

with ``M`` = :func:`mass_matrix_swing`, ``h`` = :func:`coriolis_swing`,
``G`` = :func:`gravity_swing` and ``b`` = :func:`base_terms_swing` (which
contains the ``a_B`` term, the terms in ``omega_B`` / ``alpha_B`` and the
cross terms between ``omega_B`` and ``qd``).  The decomposition is exact:
``rnea_swing`` is affine in ``qdd`` and in ``(g_B, a_B)``, and the
``(g_B, a_B)`` part enters only through ``a_B - g_B``.

Energies: :func:`kinetic_energy_swing` is the world-frame kinetic energy
(world velocities, expressed in B, so the value is frame independent);
:func:`potential_energy_swing` is ``V = -sum_k m_k g_B . r_k`` over the four
bodies with ``r_k`` the CoM positions in B (zero at B's origin; add
``-M_total g . p_B^W`` for a world-frame value, which does not depend on
``q``).

Planar 3-DOF calls at a locked swing angle (``*_planar_locked``) are
*exactly* rows/blocks 1..3 of the 4-DOF result at ``qd_psi = qdd_psi = 0``;
they are implemented as such.

All functions broadcast over leading dimensions: ``q4`` etc. have shape
``(..., 4)``, ``p`` ``(..., 14 | 17)``, ``ps`` ``(..., 10)``, 3-vectors
``(..., 3)``; a scalar for a 3-vector (e.g. the default ``0``) means that
scalar in every component.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "SWING_PARAM_NAMES",
    "rot_z",
    "rnea_swing",
    "mass_matrix_swing",
    "gravity_swing",
    "coriolis_swing",
    "base_terms_swing",
    "forward_dynamics_swing",
    "kinetic_energy_swing",
    "potential_energy_swing",
    "com_positions_swing",
    "joint_positions_swing",
    "tool_point_swing",
    "rnea_planar_locked",
    "mass_matrix_planar_locked",
    "gravity_planar_locked",
    "forward_dynamics_planar_locked",
    "random_swing_params",
]

#: Names of the entries of the swing parameter vector ``ps``, in order.
SWING_PARAM_NAMES = ("ia1", "ia2", "ia3", "it1", "it2", "it3",
                     "m0", "x0", "z0", "I0")

_EZ = np.array([0.0, 0.0, 1.0])


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------
def _unpack_planar(p):
    """Split ``p`` into (m, c, L, I, bx, bz, cn); arrays (..., 3) or (...)."""
    p = np.asarray(p, dtype=float)
    if p.ndim == 0 or p.shape[-1] not in (14, 17):
        raise ValueError(f"planar parameter vector must have length 14 or 17, got {p.shape}")
    cn = p[..., 14:17] if p.shape[-1] == 17 else np.zeros(p.shape[:-1] + (3,))
    return (p[..., 0:3], p[..., 3:6], p[..., 6:9], p[..., 9:12],
            p[..., 12], p[..., 13], cn)


def _unpack_swing(ps):
    """Split ``ps`` into (ia, it, m0, x0, z0, I0); arrays (..., 3) or (...)."""
    ps = np.asarray(ps, dtype=float)
    if ps.ndim == 0 or ps.shape[-1] != 10:
        raise ValueError(f"swing parameter vector must have length 10, got {ps.shape}")
    return ps[..., 0:3], ps[..., 3:6], ps[..., 6], ps[..., 7], ps[..., 8], ps[..., 9]


def _v3(x):
    """A 3-vector field of shape (..., 3); a scalar means ``(x, x, x)``."""
    x = np.asarray(x, dtype=float)
    return np.broadcast_to(x, (3,)) if x.ndim == 0 else x


def _s(x):
    """Trailing axis so that a scalar field multiplies 3-vectors."""
    return np.asarray(x, dtype=float)[..., None]


def _dot(a, b):
    return np.sum(a * b, axis=-1)


_I1 = np.array([1, 2, 0])
_I2 = np.array([2, 0, 1])


def _cross(a, b):
    """Cross product ``a x b`` of broadcastable (..., 3) arrays."""
    return a[..., _I1] * b[..., _I2] - a[..., _I2] * b[..., _I1]


def rot_z(psi):
    """Rotation matrix ``R_z(psi)``, shape (..., 3, 3) (``v^B = R_z v^S``)."""
    psi = np.asarray(psi, dtype=float)
    c, s = np.cos(psi), np.sin(psi)
    o, z = np.ones_like(psi), np.zeros_like(psi)
    return np.stack([np.stack([c, -s, z], -1),
                     np.stack([s, c, z], -1),
                     np.stack([z, z, o], -1)], -2)


def _frames(psi, q):
    """Swing axes and link axes, all expressed in B.

    Returns ``ex, ey`` (..., 3) -- the x_S and y_S axes -- and ``d, n``
    (..., 3 links, 3) -- the link direction and in-plane normal.
    """
    c, s = np.cos(psi), np.sin(psi)
    z = np.zeros_like(psi)
    ex = np.stack([c, s, z], -1)
    ey = np.stack([-s, c, z], -1)
    phi = np.cumsum(q, axis=-1)
    cp, sp = _s(np.cos(phi)), _s(np.sin(phi))
    ez = np.broadcast_to(_EZ, ex.shape)
    d = cp * ex[..., None, :] + sp * ez[..., None, :]
    n = -sp * ex[..., None, :] + cp * ez[..., None, :]
    return ex, ey, d, n


def _geometry(q4, p, ps):
    """Broadcast everything and return a dict of positions (in B)."""
    q4 = np.asarray(q4, dtype=float)
    m, c, L, inertia, bx, bz, cn = _unpack_planar(p)
    ia, it, m0, x0, z0, I0 = _unpack_swing(ps)
    shape = np.broadcast_shapes(q4.shape[:-1], m.shape[:-1], ia.shape[:-1])
    b3 = lambda x: np.broadcast_to(x, shape + (3,))   # noqa: E731
    b1 = lambda x: np.broadcast_to(x, shape)          # noqa: E731
    q4 = np.broadcast_to(q4, shape + (4,))
    psi, q = q4[..., 0], q4[..., 1:]
    ex, ey, d, n = _frames(psi, q)
    ez = np.broadcast_to(_EZ, shape + (3,))
    g = dict(shape=shape, psi=psi, q=q, ex=ex, ey=ey, ez=ez, d=d, n=n,
             m=b3(m), c=b3(c), L=b3(L), I=b3(inertia), cn=b3(cn),
             ia=b3(ia), it=b3(it), m0=b1(m0), I0=b1(I0))
    g["r0"] = _s(b1(x0)) * ex + _s(b1(z0)) * ez           # swing-body CoM
    g["r01"] = _s(b1(bx)) * ex + _s(b1(bz)) * ez          # joint 1
    joints = [g["r01"]]
    coms = []
    for k in range(3):
        coms.append(joints[k] + _s(g["c"][..., k]) * d[..., k, :]
                    + _s(g["cn"][..., k]) * n[..., k, :])
        joints.append(joints[k] + _s(g["L"][..., k]) * d[..., k, :])
    g["joints"] = joints          # joint 1, 2, 3, tool point
    g["coms"] = coms              # link 1, 2, 3
    return g


def _link_inertia_times(ia, Iy, it, d, y, n, w):
    """``I_c w`` for the tensor ``ia d d^T + Iy y y^T + it n n^T``."""
    return (_s(ia * _dot(d, w)) * d + _s(Iy * _dot(y, w)) * y
            + _s(it * _dot(n, w)) * n)


# ---------------------------------------------------------------------------
# geometry
# ---------------------------------------------------------------------------
def joint_positions_swing(q4, p):
    """Positions in B of joints 1..3 and the tool point.

    Parameters
    ----------
    q4 : array_like, shape (..., 4)
        ``(psi, q1, q2, q3)`` [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Planar parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 4, 3)
        Rows: joint 1, joint 2, joint 3, tool point (B coordinates) [m].
    """
    g = _geometry(q4, p, np.zeros(10))
    return np.stack(g["joints"], axis=-2)


def tool_point_swing(q4, p):
    """Tool-point position in B, ``R_z(psi) (joint 3 + L3 d3)``.

    Parameters
    ----------
    q4 : array_like, shape (..., 4)
        ``(psi, q1, q2, q3)`` [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Planar parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Tool point ``(x, y, z)`` in B [m].
    """
    return joint_positions_swing(q4, p)[..., 3, :]


def com_positions_swing(q4, p, ps):
    """Centre-of-mass positions in B of the four bodies.

    Parameters
    ----------
    q4 : array_like, shape (..., 4)
        ``(psi, q1, q2, q3)`` [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Planar parameter vector.
    ps : array_like, shape (..., 10)
        Swing parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 4, 3)
        Rows: swing body, link 1 (boom), link 2 (stick), link 3 (tool) [m].
    """
    g = _geometry(q4, p, ps)
    return np.stack([g["r0"]] + g["coms"], axis=-2)


# ---------------------------------------------------------------------------
# recursive Newton-Euler
# ---------------------------------------------------------------------------
def rnea_swing(q4, qd4, qdd4, p, ps, g_B, omega_B=0.0, alpha_B=0.0, a_B=0.0):
    """Joint torques of the 4-DOF swing model by recursive Newton-Euler.

    Every vector is expressed in B; velocities and accelerations are
    absolute (w.r.t. the inertial world).  Forward pass, base to tip,
    starting from the chassis (``w = omega_B``, ``dw = alpha_B``, origin
    acceleration ``a_B - g_B`` -- gravity as a fictitious base
    acceleration).  For a revolute joint with axis ``u`` (fixed in the
    parent), rate ``qd`` and acceleration ``qdd``::

        w_child  = w + qd u
        dw_child = dw + qdd u + w x (qd u)

    and a point at offset ``r`` (fixed in a body with ``w``, ``dw``) from a
    point with acceleration ``a`` has ``a + dw x r + w x (w x r)``.  Swing
    axis ``u = z_B`` (origin unchanged), link axes ``u = -y_S``.  Backward
    pass, tip to base, with ``f_k`` / ``n_k`` the force / moment (about
    joint k) exerted on link k by its parent::

        F_k = m_k a_ck,   N_k = I_ck dw_k + w_k x (I_ck w_k)
        f_k = F_k + f_{k+1}
        n_k = N_k + n_{k+1} + r_ck x F_k + (L_k d_k) x f_{k+1}
        tau_k = n_k . (-y_S)

    and for the swing body (moment about B's origin, ``r01`` = joint 1)::

        n_S = I0 dw_S + w_S x (I0 w_S) + r_0 x (m0 a_c0) + n_1 + r01 x f_1
        tau_psi = n_S . z_B

    Parameters
    ----------
    q4, qd4, qdd4 : array_like, shape (..., 4)
        ``(psi, q1, q2, q3)``, their rates and accelerations.
    p : array_like, shape (..., 14) or (..., 17)
        Planar parameter vector.
    ps : array_like, shape (..., 10)
        Swing parameter vector ``[ia1..3, it1..3, m0, x0, z0, I0]``.
    g_B : array_like, shape (..., 3)
        Gravity in B [m/s^2]; 0 disables gravity.
    omega_B, alpha_B : array_like, shape (..., 3), optional
        Angular velocity of B w.r.t. the world and its derivative, in B.
    a_B : array_like, shape (..., 3), optional
        Acceleration of B's origin w.r.t. the world (gravity excluded), in B.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        ``(tau_psi, tau_1, tau_2, tau_3)`` [N m].
    """
    qd4 = np.asarray(qd4, dtype=float)
    qdd4 = np.asarray(qdd4, dtype=float)
    gB, w0, dw0, a0 = (_v3(x) for x in (g_B, omega_B, alpha_B, a_B))
    shape = np.broadcast_shapes(np.shape(q4)[:-1], qd4.shape[:-1], qdd4.shape[:-1],
                                np.shape(p)[:-1], np.shape(ps)[:-1], gB.shape[:-1],
                                w0.shape[:-1], dw0.shape[:-1], a0.shape[:-1])
    q4 = np.broadcast_to(np.asarray(q4, dtype=float), shape + (4,))
    G = _geometry(q4, p, ps)
    qd4 = np.broadcast_to(qd4, shape + (4,))
    qdd4 = np.broadcast_to(qdd4, shape + (4,))
    b3 = lambda x: np.broadcast_to(x, shape + (3,))   # noqa: E731
    w, dw, a = b3(w0), b3(dw0), b3(a0 - gB)
    ez, ey, d, n = G["ez"], G["ey"], G["d"], G["n"]

    # ---- swing joint (axis z_B through B's origin) ----------------------
    u = _s(qd4[..., 0]) * ez
    dw_S = dw + _s(qdd4[..., 0]) * ez + _cross(w, u)
    w_S = w + u
    a_S = a
    r0, r01 = G["r0"], G["r01"]
    a_c0 = a_S + _cross(dw_S, r0) + _cross(w_S, _cross(w_S, r0))
    a_j = a_S + _cross(dw_S, r01) + _cross(w_S, _cross(w_S, r01))

    # ---- links: forward pass -------------------------------------------
    axis = -ey
    w, dw = w_S, dw_S
    ws, dws, acs, rcs, res = [], [], [], [], []
    for k in range(3):
        u = _s(qd4[..., k + 1]) * axis
        dw = dw + _s(qdd4[..., k + 1]) * axis + _cross(w, u)
        w = w + u
        r_c = G["coms"][k] - G["joints"][k]
        r_e = G["joints"][k + 1] - G["joints"][k]
        acs.append(a_j + _cross(dw, r_c) + _cross(w, _cross(w, r_c)))
        a_j = a_j + _cross(dw, r_e) + _cross(w, _cross(w, r_e))
        ws.append(w)
        dws.append(dw)
        rcs.append(r_c)
        res.append(r_e)

    # ---- backward pass --------------------------------------------------
    tau = np.zeros(shape + (4,))
    f_next = np.zeros(shape + (3,))
    n_next = np.zeros(shape + (3,))
    for k in (2, 1, 0):
        args = (G["ia"][..., k], G["I"][..., k], G["it"][..., k],
                d[..., k, :], ey, n[..., k, :])
        F = _s(G["m"][..., k]) * acs[k]
        N = (_link_inertia_times(*args, dws[k])
             + _cross(ws[k], _link_inertia_times(*args, ws[k])))
        f = F + f_next
        mom = N + n_next + _cross(rcs[k], F) + _cross(res[k], f_next)
        tau[..., k + 1] = _dot(mom, axis)
        f_next, n_next = f, mom
    I0 = _s(G["I0"])
    F0 = _s(G["m0"]) * a_c0
    N0 = I0 * dw_S + _cross(w_S, I0 * w_S)
    n_S = N0 + _cross(r0, F0) + n_next + _cross(r01, f_next)
    tau[..., 0] = _dot(n_S, ez)
    return tau


def mass_matrix_swing(q4, p, ps):
    """Joint-space mass matrix ``M(q)``, shape (..., 4, 4).

    Column i is ``rnea_swing(q4, 0, e_i, p, ps, 0)`` (unit-acceleration
    RNEA, no gravity, no base motion); all four columns in one batched call.

    Parameters
    ----------
    q4 : array_like, shape (..., 4)
        ``(psi, q1, q2, q3)`` [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Planar parameter vector.
    ps : array_like, shape (..., 10)
        Swing parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 4, 4)
        Symmetric positive-definite mass matrix [kg m^2].
    """
    q4 = np.asarray(q4, dtype=float)[..., None, :]
    p = np.asarray(p, dtype=float)[..., None, :]
    ps = np.asarray(ps, dtype=float)[..., None, :]
    cols = rnea_swing(q4, 0.0, np.eye(4), p, ps, 0.0)   # (..., column i, row)
    return np.swapaxes(cols, -1, -2)


def gravity_swing(q4, p, ps, g_B):
    """Gravity torque ``G = rnea_swing(q4, 0, 0, p, ps, g_B)`` (no base motion).

    Equals ``dV/dq`` with ``V`` = :func:`potential_energy_swing`.

    Parameters
    ----------
    q4 : array_like, shape (..., 4)
        ``(psi, q1, q2, q3)`` [rad].
    p, ps : array_like
        Planar and swing parameter vectors.
    g_B : array_like, shape (..., 3)
        Gravity in B [m/s^2].

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        Holding torques [N m].
    """
    zero = np.zeros_like(np.asarray(q4, dtype=float))
    return rnea_swing(q4, zero, zero, p, ps, g_B)


def coriolis_swing(q4, qd4, p, ps):
    """Velocity-product torques ``h = rnea_swing(q4, qd4, 0, p, ps, 0)``.

    No gravity and no base motion.

    Parameters
    ----------
    q4, qd4 : array_like, shape (..., 4)
        Joint angles [rad] and rates [rad/s].
    p, ps : array_like
        Planar and swing parameter vectors.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        ``h(q, qd)`` [N m].
    """
    zero = np.zeros_like(np.asarray(qd4, dtype=float))
    return rnea_swing(q4, qd4, zero, p, ps, 0.0)


def base_terms_swing(q4, qd4, p, ps, omega_B, alpha_B, a_B):
    """Torques due to the chassis motion.

    ``b = rnea_swing(q4, qd4, 0, p, ps, 0, omega_B, alpha_B, a_B)
    - rnea_swing(q4, qd4, 0, p, ps, 0)``: the ``a_B`` term (equal to
    :func:`gravity_swing` with ``g_B = -a_B``), the terms linear in
    ``alpha_B`` and quadratic in ``omega_B``, and the cross terms between
    ``omega_B`` and ``qd4``.

    Parameters
    ----------
    q4, qd4 : array_like, shape (..., 4)
        Joint angles [rad] and rates [rad/s].
    p, ps : array_like
        Planar and swing parameter vectors.
    omega_B, alpha_B, a_B : array_like, shape (..., 3)
        Chassis angular velocity, angular acceleration, origin acceleration
        (gravity excluded), in B.

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        ``b`` [N m].
    """
    zero = np.zeros_like(np.asarray(qd4, dtype=float))
    return (rnea_swing(q4, qd4, zero, p, ps, 0.0, omega_B, alpha_B, a_B)
            - rnea_swing(q4, qd4, zero, p, ps, 0.0))


def _mass_and_bias(q4, qd4, p, ps, g_B, omega_B, alpha_B, a_B):
    """``M(q)`` and ``rnea_swing(q, qd, 0, ...)`` from one batched RNEA call."""
    x = lambda a: np.asarray(a, dtype=float)[..., None, :]   # noqa: E731
    qdd = np.concatenate([np.eye(4), np.zeros((1, 4))], axis=0)
    qd_b = np.concatenate([np.zeros((4, 4)), np.ones((1, 4))], axis=0)
    sel = np.array([0.0, 0, 0, 0, 1])[:, None]
    out = rnea_swing(x(q4), qd_b * x(qd4), qdd, x(p), x(ps),
                     sel * x(_v3(g_B)), sel * x(_v3(omega_B)),
                     sel * x(_v3(alpha_B)), sel * x(_v3(a_B)))
    return np.swapaxes(out[..., :4, :], -1, -2), out[..., 4, :]


def forward_dynamics_swing(q4, qd4, tau, p, ps, g_B, omega_B=0.0, alpha_B=0.0, a_B=0.0):
    """Joint accelerations ``qdd = M^-1 (tau - rnea_swing(q, qd, 0, ...))``.

    ``M`` and the bias come from one batched RNEA call (5 evaluations).

    Parameters
    ----------
    q4, qd4 : array_like, shape (..., 4)
        Joint angles [rad] and rates [rad/s].
    tau : array_like, shape (..., 4)
        Applied joint torques [N m].
    p, ps : array_like
        Planar and swing parameter vectors.
    g_B, omega_B, alpha_B, a_B : array_like, shape (..., 3)
        Gravity and chassis motion in B (see :func:`rnea_swing`).

    Returns
    -------
    numpy.ndarray, shape (..., 4)
        ``qdd4`` [rad/s^2].
    """
    M, bias = _mass_and_bias(q4, qd4, p, ps, g_B, omega_B, alpha_B, a_B)
    rhs = np.asarray(tau, dtype=float) - bias
    return np.linalg.solve(M, rhs[..., None])[..., 0]


# ---------------------------------------------------------------------------
# energies (computed directly from analytic velocities, not via RNEA)
# ---------------------------------------------------------------------------
def kinetic_energy_swing(q4, qd4, p, ps, omega_B=0.0, v_B=0.0):
    """World-frame kinetic energy of the four bodies.

    With ``r`` a CoM position in B and ``rdot`` its rate relative to B
    (analytic: ``rdot = psid z_B x r + sum_{j<k} L_j phid_j n_j + c_k
    phid_k n_k - cn_k phid_k d_k`` for link k, ``psid z_B x r_0`` for the
    swing body), the world velocity is ``v = v_B + omega_B x r + rdot`` and
    the angular velocities are ``omega_B + psid z_B`` (swing body) and
    ``omega_B + psid z_B - phid_k y_S`` (link k)::

        T = sum_bodies (m |v|^2 + w . I_c w) / 2

    Parameters
    ----------
    q4, qd4 : array_like, shape (..., 4)
        Joint angles [rad] and rates [rad/s].
    p, ps : array_like
        Planar and swing parameter vectors.
    omega_B : array_like, shape (..., 3), optional
        Angular velocity of B w.r.t. the world, in B [rad/s].
    v_B : array_like, shape (..., 3), optional
        Velocity of B's origin w.r.t. the world, in B [m/s].

    Returns
    -------
    numpy.ndarray or float, shape (...)
        Kinetic energy [J].
    """
    G = _geometry(q4, p, ps)
    qd4 = np.asarray(qd4, dtype=float)
    shape = np.broadcast_shapes(G["shape"], qd4.shape[:-1],
                                _v3(omega_B).shape[:-1], _v3(v_B).shape[:-1])
    qd4 = np.broadcast_to(qd4, shape + (4,))
    wB = np.broadcast_to(_v3(omega_B), shape + (3,))
    vB = np.broadcast_to(_v3(v_B), shape + (3,))
    psid = qd4[..., 0]
    phid = np.cumsum(qd4[..., 1:], axis=-1)
    ez, ey, d, n = G["ez"], G["ey"], G["d"], G["n"]
    w_S = wB + _s(psid) * ez

    r0 = G["r0"]
    v0 = vB + _cross(wB, r0) + _cross(_s(psid) * ez, r0)
    T = 0.5 * (G["m0"] * _dot(v0, v0) + G["I0"] * _dot(w_S, w_S))

    rel = 0.0        # sum_{j<k} L_j phid_j n_j
    for k in range(3):
        r = G["coms"][k]
        dk, nk, pk = d[..., k, :], n[..., k, :], _s(phid[..., k])
        rdot = (_cross(_s(psid) * ez, r) + rel
                + _s(G["c"][..., k]) * pk * nk - _s(G["cn"][..., k]) * pk * dk)
        v = vB + _cross(wB, r) + rdot
        w = w_S - pk * ey
        Iw = _link_inertia_times(G["ia"][..., k], G["I"][..., k], G["it"][..., k],
                                 dk, ey, nk, w)
        T = T + 0.5 * (G["m"][..., k] * _dot(v, v) + _dot(w, Iw))
        rel = rel + _s(G["L"][..., k]) * pk * nk
    return T


def potential_energy_swing(q4, p, ps, g_B):
    """Gravitational potential ``V = -sum_bodies m g_B . r_c`` (zero at B's origin).

    Parameters
    ----------
    q4 : array_like, shape (..., 4)
        ``(psi, q1, q2, q3)`` [rad].
    p, ps : array_like
        Planar and swing parameter vectors.
    g_B : array_like, shape (..., 3)
        Gravity in B [m/s^2].

    Returns
    -------
    numpy.ndarray or float, shape (...)
        Potential energy [J].
    """
    G = _geometry(q4, p, ps)
    g = _v3(g_B)
    V = -G["m0"] * _dot(g, G["r0"])
    for k in range(3):
        V = V - G["m"][..., k] * _dot(g, G["coms"][k])
    return V


# ---------------------------------------------------------------------------
# planar 3-DOF calls at a locked swing angle
# ---------------------------------------------------------------------------
def _lock(q3, psi):
    q3 = np.asarray(q3, dtype=float)
    psi = np.asarray(psi, dtype=float)
    shape = np.broadcast_shapes(q3.shape[:-1], psi.shape)
    return np.concatenate([np.broadcast_to(psi, shape)[..., None],
                           np.broadcast_to(q3, shape + (3,))], axis=-1)


def _pad(x3):
    x3 = np.asarray(x3, dtype=float)
    return np.concatenate([np.zeros(x3.shape[:-1] + (1,)), x3], axis=-1)


def rnea_planar_locked(q3, qd3, qdd3, psi, p, ps, g_B, omega_B=0.0, alpha_B=0.0, a_B=0.0):
    """Boom/stick/tool torques with the swing locked at ``psi``.

    Exactly rows 1..3 of :func:`rnea_swing` at ``qd_psi = qdd_psi = 0``
    (the swing-bearing torque, row 0, is whatever holds the lock).

    Parameters
    ----------
    q3, qd3, qdd3 : array_like, shape (..., 3)
        ``(q1, q2, q3)``, rates, accelerations.
    psi : array_like, shape (...)
        Locked swing angle [rad].
    p, ps : array_like
        Planar and swing parameter vectors.
    g_B, omega_B, alpha_B, a_B : array_like, shape (..., 3)
        Gravity and chassis motion in B (see :func:`rnea_swing`).

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        ``(tau_1, tau_2, tau_3)`` [N m].
    """
    return rnea_swing(_lock(q3, psi), _pad(qd3), _pad(qdd3), p, ps, g_B,
                      omega_B, alpha_B, a_B)[..., 1:]


def mass_matrix_planar_locked(q3, psi, p, ps):
    """Lower-right 3x3 block of :func:`mass_matrix_swing` (swing locked)."""
    return mass_matrix_swing(_lock(q3, psi), p, ps)[..., 1:, 1:]


def gravity_planar_locked(q3, psi, p, ps, g_B):
    """Rows 1..3 of :func:`gravity_swing` at the locked swing angle ``psi``."""
    return gravity_swing(_lock(q3, psi), p, ps, g_B)[..., 1:]


def forward_dynamics_planar_locked(q3, qd3, tau3, psi, p, ps, g_B, omega_B=0.0,
                                   alpha_B=0.0, a_B=0.0):
    """Accelerations of ``(q1, q2, q3)`` with the swing locked at ``psi``.

    Solves ``M_33 qdd3 = tau3 - rnea_planar_locked(q3, qd3, 0, ...)`` with
    ``M_33`` = :func:`mass_matrix_planar_locked` (the swing acceleration is
    held at zero by the bearing torque, row 0, which is not returned).

    Parameters
    ----------
    q3, qd3 : array_like, shape (..., 3)
        ``(q1, q2, q3)`` [rad] and rates [rad/s].
    tau3 : array_like, shape (..., 3)
        Applied boom/stick/tool torques [N m].
    psi : array_like, shape (...)
        Locked swing angle [rad].
    p, ps : array_like
        Planar and swing parameter vectors.
    g_B, omega_B, alpha_B, a_B : array_like, shape (..., 3)
        Gravity and chassis motion in B (see :func:`rnea_swing`).

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        ``qdd3`` [rad/s^2].
    """
    M, bias = _mass_and_bias(_lock(q3, psi), _pad(qd3), p, ps, g_B, omega_B, alpha_B, a_B)
    rhs = np.asarray(tau3, dtype=float) - bias[..., 1:]
    return np.linalg.solve(M[..., 1:, 1:], rhs[..., None])[..., 0]


# ---------------------------------------------------------------------------
# random test data
# ---------------------------------------------------------------------------
def random_swing_params(rng, p):
    """Draw a physically valid swing parameter vector for planar ``p``.

    ``ia_k = I_k * U(0.01, 1)`` and ``it_k = I_k + ia_k * U(-1, 1)``, which
    keeps ``(ia_k, I_k, it_k)`` positive and satisfying the triangle
    inequalities of a real body; ``m0`` uniform in [200, 3000] kg, ``x0`` in
    [-1.5, 0.5] m, ``z0`` in [0, 1.5] m, ``I0`` log-uniform in
    [10, 3000] kg m^2.

    Parameters
    ----------
    rng : numpy.random.Generator
        Random generator.
    p : array_like, shape (14,) or (17,)
        Planar parameter vector (for ``I_k``).

    Returns
    -------
    numpy.ndarray, shape (10,)
        ``[ia1..3, it1..3, m0, x0, z0, I0]``.
    """
    inertia = _unpack_planar(p)[3]
    ia = inertia * rng.uniform(0.01, 1.0, 3)
    it = inertia + ia * rng.uniform(-1.0, 1.0, 3)
    return np.concatenate([ia, it, [rng.uniform(200.0, 3000.0),
                                    rng.uniform(-1.5, 0.5),
                                    rng.uniform(0.0, 1.5),
                                    10.0 ** rng.uniform(1.0, np.log10(3000.0))]])
