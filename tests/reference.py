"""Independent numerical reference for the planar 3-link excavator arm.

This module is an *independent* reference implementation used by the test
suite.  It deliberately shares no code with the symbolic (SymPy Lagrangian)
derivation of the project: the joint torques are computed with a genuine
recursive Newton-Euler algorithm (RNEA) written directly from rigid-body
mechanics (Newton's and Euler's equations per link), and the energies are
computed directly from analytic centre-of-mass velocities.  Only numpy is
used.

Conventions
-----------
* Swing frame S: x forward, y left, z up.  The arm lies in the x-z plane
  (y = 0).
* Joint angles ``q = (q1, q2, q3)`` [rad] are *relative*.  Absolute link
  angles are ``phi1 = q1``, ``phi2 = q1 + q2``, ``phi3 = q1 + q2 + q3``,
  measured in the x-z plane from +x toward +z.  The unit vector along link
  k is ``u_k = (cos phi_k, 0, sin phi_k)``.  A rotation from +x toward +z is
  a rotation about the **-y** axis, so every joint axis is ``(0, -1, 0)``
  and the angular velocity of link k is ``-dphi_k/dt * e_y``.
* Joint 1 is at the base offset ``(bx, 0, bz)``; joint k+1 = joint k +
  ``L_k u_k``; the tool point is joint 3 + ``L3 u3``.
* CoM of link k is joint k + ``c_k u_k + cn_k n_k`` with the in-plane
  normal ``n_k = (-sin phi_k, 0, cos phi_k)`` (``cn_k > 0`` is toward +z
  when the link points along +x).  Link k has mass ``m_k`` and a
  rotational inertia ``I_k`` about its CoM about the plane normal (the
  y axis is taken as a principal axis of each link).
* Gravity ``g_s = (gx, gy, gz)`` is given in the swing frame.  ``gy`` only
  produces constraint reactions (moments about x/z) and does no work on the
  planar coordinates; the RNEA projection onto the joint axes removes it
  automatically.
* Parameter vector (length 17)::

      p = [m1, m2, m3, c1, c2, c3, L1, L2, L3, I1, I2, I3, bx, bz,
           cn1, cn2, cn3]

  A vector of length 14 (the first 14 entries) means ``cn = 0``.
* Standard inertial parameters (linear in the dynamics), link by link::

      pi = [m1, mx1, mz1, jyy1, m2, mx2, mz2, jyy2, m3, mx3, mz3, jyy3]

  with ``mx_k = m_k c_k``, ``mz_k = m_k cn_k`` and
  ``jyy_k = I_k + m_k (c_k**2 + cn_k**2)`` (inertia about joint k).
  ``regressor`` gives ``tau = Y @ pi``; ``base_regressor`` /
  ``base_parameters`` the 9 identifiable combinations, the ``gravity_*``
  variants the 6 that enter ``G``.

* Manipulator equation::

      tau = D(q) qdd + h(q, qd) + G(q; g_s)

  with ``h`` the Coriolis/centrifugal terms only and ``G = dV/dq``,
  ``V = -sum_k m_k g_s . p_ck(q)``.  ``tau`` is the torque that must be
  applied at the joints; positive ``tau_i`` tends to increase ``q_i``.

All state functions broadcast over leading dimensions: ``q`` etc. may have
shape ``(3,)`` or ``(..., 3)``; ``p`` may have shape ``(14,)`` or
``(..., 14)`` / ``(..., 17)``; ``g_s`` may have shape ``(3,)`` or
``(..., 3)``.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "E20_PARAMS",
    "JOINT_LIMITS_RAD",
    "PARAM_NAMES",
    "STANDARD_PARAM_NAMES",
    "BASE_PARAM_NAMES",
    "GRAVITY_BASE_PARAM_NAMES",
    "rnea",
    "inertia_matrix",
    "coriolis_vector",
    "gravity_torque",
    "kinetic_energy",
    "potential_energy",
    "com_positions",
    "joint_positions",
    "tool_point",
    "com_jacobians",
    "standard_parameters",
    "regressor",
    "gravity_regressor_standard",
    "energy_regressors",
    "base_parameters",
    "base_regressor",
    "gravity_base_parameters",
    "gravity_base_regressor",
    "random_params",
    "random_states",
    "random_gravity",
]

#: Names of the entries of the parameter vector, in order.
PARAM_NAMES = (
    "m1", "m2", "m3",
    "c1", "c2", "c3",
    "L1", "L2", "L3",
    "I1", "I2", "I3",
    "bx", "bz",
    "cn1", "cn2", "cn3",
)

#: Names of the standard inertial parameters (:func:`standard_parameters`).
STANDARD_PARAM_NAMES = tuple(f"{n}{k}" for k in (1, 2, 3)
                             for n in ("m", "mx", "mz", "jyy"))

#: Names of the base parameters (:func:`base_parameters`).
BASE_PARAM_NAMES = tuple(f"{n}{k}" for k in (1, 2, 3)
                         for n in ("MXR", "MZR", "YYR"))

#: Names of the gravity base parameters (:func:`gravity_base_parameters`).
GRAVITY_BASE_PARAM_NAMES = tuple(f"{n}{k}" for k in (1, 2, 3)
                                 for n in ("MXR", "MZR"))


def _make_e20_params() -> np.ndarray:
    m = np.array([119.285, 51.290, 15.0])
    c = np.array([0.729, 0.476, 0.319])
    L = np.array([1.620, 1.190, 0.638])
    inertia = m * L**2 / 12.0
    b = np.array([0.746, 0.551])
    return np.concatenate([m, c, L, inertia, b, np.zeros(3)])


#: Nominal E20 parameter vector ``[m(3), c(3), L(3), I(3), bx, bz, cn(3)]``,
#: with ``I_k = m_k L_k**2 / 12`` (slender rod about its centre), ``cn = 0``.
E20_PARAMS = _make_e20_params()
E20_PARAMS.setflags(write=False)

#: Joint limits [rad], rows boom, stick, tool; columns (min, max).
JOINT_LIMITS_RAD = np.deg2rad(np.array([[-20.0, 60.0],
                                        [-100.0, 50.0],
                                        [-120.0, 60.0]]))
JOINT_LIMITS_RAD.setflags(write=False)

_EY = np.array([0.0, 1.0, 0.0])
#: Joint axis of every joint (rotation from +x toward +z is about -y).
_AXIS = -_EY


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------
def _unpack(p):
    """Split a parameter vector into (m, c, L, I, bx, bz, cn).

    Each of m, c, L, I, cn has shape ``(..., 3)``; bx, bz shape ``(...)``.
    A length-14 vector gives ``cn = 0``.
    """
    p = np.asarray(p, dtype=float)
    if p.ndim == 0 or p.shape[-1] not in (14, 17):
        raise ValueError(f"parameter vector must have length 14 or 17, got {p.shape}")
    if p.shape[-1] == 17:
        cn = p[..., 14:17]
    else:
        cn = np.zeros(p.shape[:-1] + (3,))
    return (p[..., 0:3], p[..., 3:6], p[..., 6:9], p[..., 9:12], p[..., 12], p[..., 13],
            cn)


def _gravity(g_s):
    """Gravity as an array of shape (..., 3); a scalar (0) means ``(g, g, g)``."""
    g = np.asarray(g_s, dtype=float)
    return np.broadcast_to(g, (3,)) if g.ndim == 0 else g


def _unit_vectors(phi):
    """Link unit vectors ``u_k = (cos phi_k, 0, sin phi_k)``, shape (..., 3, 3).

    Axis -2 indexes the link, axis -1 the (x, y, z) component.
    """
    return np.stack([np.cos(phi), np.zeros_like(phi), np.sin(phi)], axis=-1)


def _normal_vectors(phi):
    """In-plane link normals ``n_k = (-sin phi_k, 0, cos phi_k)``, shape (..., 3, 3)."""
    return np.stack([-np.sin(phi), np.zeros_like(phi), np.cos(phi)], axis=-1)


def _vec(a):
    """Add a trailing axis so a scalar field broadcasts against 3-vectors."""
    return np.asarray(a, dtype=float)[..., None]


# ---------------------------------------------------------------------------
# geometry
# ---------------------------------------------------------------------------
def joint_positions(q, p):
    """Positions of joints 1..3 and the tool point in the swing frame.

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Relative joint angles [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 4, 3)
        Rows: joint 1, joint 2, joint 3, tool point; columns (x, y=0, z).
    """
    q = np.asarray(q, dtype=float)
    _, _, L, _, bx, bz, _ = _unpack(p)
    u = _unit_vectors(np.cumsum(q, axis=-1))
    bx, bz = np.broadcast_arrays(bx, bz)
    base = np.stack([bx, np.zeros_like(bx), bz], axis=-1)
    pts = [np.broadcast_to(base, u[..., 0, :].shape)]
    for k in range(3):
        pts.append(pts[-1] + _vec(L[..., k]) * u[..., k, :])
    return np.stack(pts, axis=-2)


def com_positions(q, p):
    """Centre-of-mass positions of the three links in the swing frame.

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Relative joint angles [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        Row k is the CoM of link k as ``(x, 0, z)``.
    """
    q = np.asarray(q, dtype=float)
    _, c, _, _, _, _, cn = _unpack(p)
    phi = np.cumsum(q, axis=-1)
    u = _unit_vectors(phi)
    n = _normal_vectors(phi)
    joints = joint_positions(q, p)
    return joints[..., :3, :] + c[..., :, None] * u + cn[..., :, None] * n


def tool_point(q, p):
    """Tool-point position ``(x, z)`` in the swing frame.

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Relative joint angles [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 2)
        ``(x, z)`` of the tool point.
    """
    tip = joint_positions(q, p)[..., 3, :]
    return tip[..., [0, 2]]


def com_jacobians(q, p):
    """Analytic CoM Jacobians ``d p_ck / d q``.

    ``d p_ck / d q_i = sum_{j=i}^{k-1} L_j n_j + c_k n_k - cn_k u_k`` for
    ``i <= k``, zero otherwise (``du/dphi = n``, ``dn/dphi = -u``).

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Relative joint angles [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3, 3)
        Axes: link k, component (x, y, z), joint i.
    """
    q = np.asarray(q, dtype=float)
    _, c, L, _, _, _, cn = _unpack(p)
    phi = np.cumsum(q, axis=-1)
    u = _unit_vectors(phi)
    n = _normal_vectors(phi)
    shape = np.broadcast_shapes(q.shape, c.shape)[:-1]
    J = np.zeros(shape + (3, 3, 3))
    for k in range(3):
        own = c[..., k, None] * n[..., k, :] - cn[..., k, None] * u[..., k, :]
        for i in range(k + 1):
            col = own
            for j in range(i, k):
                col = col + L[..., j, None] * n[..., j, :]
            J[..., k, :, i] = col
    return J


# ---------------------------------------------------------------------------
# recursive Newton-Euler
# ---------------------------------------------------------------------------
def rnea(q, qd, qdd, p, g_s):
    """Joint torques by the recursive Newton-Euler algorithm.

    Forward pass (base to tip): link angular velocity ``w_k`` and angular
    acceleration ``a_k`` (3-vectors along -y), linear acceleration of each
    joint origin and of each CoM.  Gravity is included by giving the base a
    fictitious acceleration ``-g_s``.  Backward pass (tip to base): the force
    ``f_k`` and moment ``n_k`` (about joint k) exerted on link k by link k-1,
    from Newton's and Euler's equations of link k (``r_ck = c_k u_k +
    cn_k n_k``, joint k to CoM k)::

        f_k = m_k a_ck + f_{k+1}
        n_k = I_k a_k + w_k x (I_k w_k) + n_{k+1}
              + r_ck x (m_k a_ck) + (L_k u_k) x f_{k+1}

    and the joint torque is the projection ``tau_k = n_k . axis``.

    Parameters
    ----------
    q, qd, qdd : array_like, shape (..., 3)
        Relative joint angles [rad], rates [rad/s], accelerations [rad/s^2].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector ``[m1..3, c1..3, L1..3, I1..3, bx, bz, cn1..3]``.
    g_s : array_like, shape (..., 3)
        Gravity vector in the swing frame [m/s^2]; pass 0 to disable gravity.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Required joint torques ``tau`` [N m].
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    qdd = np.asarray(qdd, dtype=float)
    g = _gravity(g_s)
    m, c, L, inertia, _, _, cn = _unpack(p)

    shape = np.broadcast_shapes(q.shape, qd.shape, qdd.shape, m.shape,
                                g.shape)[:-1]
    q, qd, qdd = (np.broadcast_to(x, shape + (3,)) for x in (q, qd, qdd))
    m, c, L, inertia, cn = (np.broadcast_to(x, shape + (3,))
                            for x in (m, c, L, inertia, cn))
    g = np.broadcast_to(g, shape + (3,))

    phi = np.cumsum(q, axis=-1)
    u = _unit_vectors(phi)     # (..., 3 links, 3 comps)
    nrm = _normal_vectors(phi)
    axis = np.broadcast_to(_AXIS, shape + (3,))

    # ---- forward pass ---------------------------------------------------
    w = np.zeros(shape + (3,))          # angular velocity of previous link
    dw = np.zeros(shape + (3,))         # angular acceleration of previous link
    a_joint = -g.copy()                 # linear acceleration of current joint
    ws, dws, a_coms, r_coms, r_ends = [], [], [], [], []
    for k in range(3):
        # revolute joint k: relative rotation about the fixed axis
        w_new = w + _vec(qd[..., k]) * axis
        dw_new = dw + _vec(qdd[..., k]) * axis + np.cross(w, _vec(qd[..., k]) * axis)
        w, dw = w_new, dw_new
        r_c = (_vec(c[..., k]) * u[..., k, :]     # joint k -> CoM k
               + _vec(cn[..., k]) * nrm[..., k, :])
        r_e = _vec(L[..., k]) * u[..., k, :]   # joint k -> joint k+1
        a_c = a_joint + np.cross(dw, r_c) + np.cross(w, np.cross(w, r_c))
        a_joint = a_joint + np.cross(dw, r_e) + np.cross(w, np.cross(w, r_e))
        ws.append(w)
        dws.append(dw)
        a_coms.append(a_c)
        r_coms.append(r_c)
        r_ends.append(r_e)

    # ---- backward pass --------------------------------------------------
    f_next = np.zeros(shape + (3,))
    n_next = np.zeros(shape + (3,))
    tau = np.zeros(shape + (3,))
    for k in (2, 1, 0):
        # inertia tensor about the CoM; only the y-y entry matters here
        # (angular velocity is always along y, a principal axis)
        Ik = _vec(inertia[..., k])
        I_w = Ik * _EY * np.sum(ws[k] * _EY, axis=-1, keepdims=True)
        I_dw = Ik * _EY * np.sum(dws[k] * _EY, axis=-1, keepdims=True)
        F = _vec(m[..., k]) * a_coms[k]          # Newton: m a_c
        N = I_dw + np.cross(ws[k], I_w)           # Euler: I dw + w x I w
        f = F + f_next
        n = N + n_next + np.cross(r_coms[k], F) + np.cross(r_ends[k], f_next)
        tau[..., k] = np.sum(n * axis, axis=-1)
        f_next, n_next = f, n
    return tau


def inertia_matrix(q, p):
    """Joint-space inertia matrix ``D(q)``.

    Column i is ``rnea(q, 0, e_i, p, 0)``.

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Relative joint angles [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 3, 3)
        Symmetric positive-definite inertia matrix [kg m^2].
    """
    q = np.asarray(q, dtype=float)
    zero = np.zeros_like(q)
    cols = []
    for i in range(3):
        e = np.zeros_like(q)
        e[..., i] = 1.0
        cols.append(rnea(q, zero, e, p, np.zeros(3)))
    return np.stack(cols, axis=-1)


def coriolis_vector(q, qd, p):
    """Coriolis/centrifugal torque vector ``h(q, qd) = rnea(q, qd, 0, p, 0)``.

    Parameters
    ----------
    q, qd : array_like, shape (..., 3)
        Relative joint angles [rad] and rates [rad/s].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Velocity-product torques [N m] (no gravity).
    """
    q = np.asarray(q, dtype=float)
    return rnea(q, qd, np.zeros_like(q), p, np.zeros(3))


def gravity_torque(q, p, g_s):
    """Gravity torque ``G(q; g_s) = rnea(q, 0, 0, p, g_s) = dV/dq``.

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Relative joint angles [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.
    g_s : array_like, shape (..., 3)
        Gravity vector in the swing frame [m/s^2]; ``gy`` has no effect.

    Returns
    -------
    numpy.ndarray, shape (..., 3)
        Torque [N m] the actuators must supply to hold the arm static.
    """
    q = np.asarray(q, dtype=float)
    zero = np.zeros_like(q)
    return rnea(q, zero, zero, p, g_s)


# ---------------------------------------------------------------------------
# energies (computed directly, not via RNEA)
# ---------------------------------------------------------------------------
def _com_velocities(q, qd, p):
    """Analytic CoM velocities (..., 3, 3) and absolute link rates (..., 3)."""
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    _, c, L, _, _, _, cn = _unpack(p)
    phi = np.cumsum(q, axis=-1)
    phid = np.cumsum(qd, axis=-1)
    # d u_k / dt = phid_k * (-sin phi_k, 0, cos phi_k) = phid_k n_k
    du = _unit_vectors(phi + np.pi / 2) * phid[..., :, None]
    # d n_k / dt = -phid_k u_k
    dn = -_unit_vectors(phi) * phid[..., :, None]
    v_joint = 0.0
    v_c = []
    for k in range(3):
        v_c.append(v_joint + c[..., k, None] * du[..., k, :]
                   + cn[..., k, None] * dn[..., k, :])
        v_joint = v_joint + L[..., k, None] * du[..., k, :]
    shape = np.broadcast_shapes(*(v.shape for v in v_c))
    return np.stack([np.broadcast_to(v, shape) for v in v_c], axis=-2), phid


def kinetic_energy(q, qd, p):
    """Kinetic energy ``T = sum_k (m_k |v_ck|^2 + I_k phid_k^2) / 2``.

    CoM velocities are obtained analytically from the chain geometry.

    Parameters
    ----------
    q, qd : array_like, shape (..., 3)
        Relative joint angles [rad] and rates [rad/s].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.

    Returns
    -------
    numpy.ndarray or float, shape (...)
        Kinetic energy [J].
    """
    m, _, _, inertia, _, _, _ = _unpack(p)
    v_c, phid = _com_velocities(q, qd, p)
    return 0.5 * np.sum(m * np.sum(v_c**2, axis=-1) + inertia * phid**2, axis=-1)


def potential_energy(q, p, g_s):
    """Gravitational potential ``V = -sum_k m_k g_s . p_ck(q)``.

    Parameters
    ----------
    q : array_like, shape (..., 3)
        Relative joint angles [rad].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector.
    g_s : array_like, shape (..., 3)
        Gravity vector in the swing frame [m/s^2].

    Returns
    -------
    numpy.ndarray or float, shape (...)
        Potential energy [J] (zero reference at the swing-frame origin).
    """
    m = _unpack(p)[0]
    pc = com_positions(q, p)
    g = np.asarray(g_s, dtype=float)
    return -np.sum(m * np.sum(pc * g[..., None, :], axis=-1), axis=-1)


# ---------------------------------------------------------------------------
# standard / base inertial parameters and regressors
# ---------------------------------------------------------------------------
#: Indices into ``pi`` of (m, mx, mz, jyy) of each link, rows = links.
_STD_IDX = np.arange(12).reshape(3, 4)
#: Columns of the standard regressor kept by the base regressor.
_BASE_COLS = _STD_IDX[:, 1:].ravel()         # mx1 mz1 jyy1 mx2 ... jyy3
_GRAV_BASE_COLS = _STD_IDX[:, 1:3].ravel()   # mx1 mz1 mx2 mz2 mx3 mz3


def standard_parameters(p):
    """Standard inertial parameters ``pi``, shape (..., 12).

    ``pi = [m_k, mx_k = m_k c_k, mz_k = m_k cn_k,
    jyy_k = I_k + m_k (c_k**2 + cn_k**2)]`` for k = 1, 2, 3 in turn;
    ``jyy_k`` is the inertia about joint k (parallel-axis theorem).
    """
    m, c, _, inertia, _, _, cn = _unpack(p)
    per_link = np.stack([m, m * c, m * cn, inertia + m * (c**2 + cn**2)], axis=-1)
    return per_link.reshape(per_link.shape[:-2] + (12,))


def _rnea_body(q, qd, qdd, mass, first, jyy, L, g_s):
    """Newton-Euler in terms of per-link parameters about the proximal joint.

    ``mass`` (..., 3), ``first`` (..., 3, 2) the first moment ``(sx, sz)``
    of each link about its proximal joint in link coordinates (world:
    ``sx u_k + sz n_k``), ``jyy`` (..., 3) the inertia about the joint axis.
    Per link, with ``a_o`` the acceleration of joint k (gravity as ``-g_s``)::

        F_k = m_k a_o + dw_k x s_k + w_k x (w_k x s_k)
        N_k = J_k dw_k + w_k x (J_k w_k) + s_k x a_o       (about joint k)
        f_k = F_k + f_{k+1},  n_k = N_k + n_{k+1} + (L_k u_k) x f_{k+1}

    Any values are allowed (e.g. ``m = 0`` with a nonzero first moment), so
    the function is linear in (mass, first, jyy).
    """
    q, qd, qdd, mass, jyy, L = (np.asarray(x, dtype=float)
                                for x in (q, qd, qdd, mass, jyy, L))
    first = np.asarray(first, dtype=float)
    g = _gravity(g_s)
    shape = np.broadcast_shapes(q.shape, qd.shape, qdd.shape, mass.shape,
                                jyy.shape, L.shape, g.shape,
                                first.shape[:-1])[:-1]
    q, qd, qdd, mass, jyy, L, g = (np.broadcast_to(x, shape + (3,))
                                   for x in (q, qd, qdd, mass, jyy, L, g))
    first = np.broadcast_to(first, shape + (3, 2))
    phi = np.cumsum(q, axis=-1)
    u = _unit_vectors(phi)
    nrm = _normal_vectors(phi)
    axis = np.broadcast_to(_AXIS, shape + (3,))

    w = np.zeros(shape + (3,))
    dw = np.zeros(shape + (3,))
    a_o = -g
    Fs, Ns, r_es = [], [], []
    for k in range(3):
        w_new = w + _vec(qd[..., k]) * axis
        dw = dw + _vec(qdd[..., k]) * axis + np.cross(w, _vec(qd[..., k]) * axis)
        w = w_new
        s = _vec(first[..., k, 0]) * u[..., k, :] + _vec(first[..., k, 1]) * nrm[..., k, :]
        r_e = _vec(L[..., k]) * u[..., k, :]
        J_w = _vec(jyy[..., k]) * _EY * np.sum(w * _EY, axis=-1, keepdims=True)
        J_dw = _vec(jyy[..., k]) * _EY * np.sum(dw * _EY, axis=-1, keepdims=True)
        Fs.append(_vec(mass[..., k]) * a_o + np.cross(dw, s) + np.cross(w, np.cross(w, s)))
        Ns.append(J_dw + np.cross(w, J_w) + np.cross(s, a_o))
        r_es.append(r_e)
        a_o = a_o + np.cross(dw, r_e) + np.cross(w, np.cross(w, r_e))

    f_next = np.zeros(shape + (3,))
    n_next = np.zeros(shape + (3,))
    tau = np.zeros(shape + (3,))
    for k in (2, 1, 0):
        f = Fs[k] + f_next
        n = Ns[k] + n_next + np.cross(r_es[k], f_next)
        tau[..., k] = np.sum(n * axis, axis=-1)
        f_next, n_next = f, n
    return tau


def regressor(q, qd, qdd, p, g_s):
    """Standard regressor ``Y`` with ``rnea(q, qd, qdd, p, g_s) = Y @ pi``.

    Column j is :func:`_rnea_body` with ``pi = e_j`` (only the geometry
    ``L`` of ``p`` is used; the masses, CoMs and inertias are not).

    Parameters
    ----------
    q, qd, qdd : array_like, shape (..., 3)
        Joint angles [rad], rates [rad/s], accelerations [rad/s^2].
    p : array_like, shape (..., 14) or (..., 17)
        Parameter vector (for ``L``).
    g_s : array_like, shape (..., 3)
        Gravity vector in the swing frame [m/s^2].

    Returns
    -------
    numpy.ndarray, shape (..., 3, 12)
        Columns ordered as :data:`STANDARD_PARAM_NAMES`.
    """
    L = _unpack(p)[2]
    e = np.eye(12).reshape(12, 3, 4)             # unit pi, per link (m, mx, mz, jyy)
    col = lambda x: np.asarray(x, dtype=float)[..., None, :]   # noqa: E731
    g = _gravity(g_s)
    tau = _rnea_body(col(q), col(qd), col(qdd), e[..., 0], e[..., 1:3], e[..., 3],
                     col(L), col(g))             # (..., 12, 3)
    return np.swapaxes(tau, -1, -2)


def gravity_regressor_standard(q, p, g_s):
    """Standard gravity regressor, ``gravity_torque(q, p, g_s) = Y_g @ pi``.

    :func:`regressor` at ``qd = qdd = 0``; shape (..., 3, 12).
    """
    zero = np.zeros_like(np.asarray(q, dtype=float))
    return regressor(q, zero, zero, p, g_s)


def energy_regressors(q, qd, p, g_s):
    """Energy regressors ``(Y_T, Y_V)``, each (..., 12): ``T = Y_T @ pi``, ``V = Y_V @ pi``.

    With ``o_k`` the position and ``v_k`` the velocity of joint k, per link::

        T_k = m_k |v_k|^2 / 2 + phid_k v_k . (mx_k n_k - mz_k u_k) + jyy_k phid_k^2 / 2
        V_k = -g_s . (m_k o_k + mx_k u_k + mz_k n_k)

    (``V`` is zero at the swing-frame origin, as :func:`potential_energy`.)
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    L = _unpack(p)[2]
    g = _gravity(g_s)
    phi = np.cumsum(q, axis=-1)
    phid = np.cumsum(qd, axis=-1)
    u = _unit_vectors(phi)
    nrm = _normal_vectors(phi)
    o = joint_positions(q, p)[..., :3, :]
    shape = np.broadcast_shapes(phid.shape, u.shape[:-1], L.shape, g.shape)[:-1]
    v = np.zeros(shape + (3,))            # velocity of joint k
    zero = np.zeros(shape)
    yt, yv = [], []
    for k in range(3):
        uk, nk, wk = u[..., k, :], nrm[..., k, :], phid[..., k]
        yt += [0.5 * np.sum(v * v, axis=-1),
               wk * np.sum(v * nk, axis=-1),
               -wk * np.sum(v * uk, axis=-1),
               0.5 * wk**2]
        yv += [-np.sum(g * o[..., k, :], axis=-1),
               -np.sum(g * uk, axis=-1),
               -np.sum(g * nk, axis=-1),
               zero]
        v = v + _vec(L[..., k] * wk) * nk
    return (np.stack(np.broadcast_arrays(zero, *yt)[1:], axis=-1),
            np.stack(np.broadcast_arrays(zero, *yv)[1:], axis=-1))


def base_parameters(p):
    """Base parameters, shape (..., 9): ``[MXR1, MZR1, YYR1, ..., YYR3]``.

    With ``M_k = sum_{i>k} m_i``: ``MXR_k = mx_k + L_k M_k``,
    ``MZR_k = mz_k``, ``YYR_k = jyy_k + L_k**2 M_k``.
    """
    pi = standard_parameters(p)
    L = _unpack(p)[2]
    m = pi[..., _STD_IDX[:, 0]]
    M = np.stack([m[..., 1] + m[..., 2], m[..., 2], np.zeros_like(m[..., 2])], axis=-1)
    per_link = np.stack([pi[..., _STD_IDX[:, 1]] + L * M,
                         pi[..., _STD_IDX[:, 2]],
                         pi[..., _STD_IDX[:, 3]] + L**2 * M], axis=-1)
    return per_link.reshape(per_link.shape[:-2] + (9,))


def base_regressor(q, qd, qdd, p, g_s):
    """Base regressor, shape (..., 3, 9): ``tau = Y_b @ base_parameters(p)``.

    The columns of (mx_k, mz_k, jyy_k) of :func:`regressor`; the mass
    columns are the combinations ``Y_{m1} = 0``, ``Y_{m_{k+1}} = Y_{m_k} +
    L_k Y_{mx_k} + L_k**2 Y_{jyy_k}`` and are regrouped into them.
    """
    return regressor(q, qd, qdd, p, g_s)[..., _BASE_COLS]


def gravity_base_parameters(p):
    """Gravity base parameters, shape (..., 6): ``[MXR1, MZR1, MXR2, MZR2, MXR3, MZR3]``."""
    return base_parameters(p)[..., [0, 1, 3, 4, 6, 7]]


def gravity_base_regressor(q, p, g_s):
    """Gravity base regressor, shape (..., 3, 6): ``G = Y_gb @ gravity_base_parameters(p)``."""
    return gravity_regressor_standard(q, p, g_s)[..., _GRAV_BASE_COLS]


# ---------------------------------------------------------------------------
# random test data
# ---------------------------------------------------------------------------
def random_params(rng, cn=False):
    """Draw a physically valid random parameter vector.

    Masses uniform in [1, 300] kg, lengths uniform in [0.2, 3] m, CoM
    distances uniform in [0, L_k], inertias log-uniform in [0.01, 100]
    kg m^2, base offsets uniform in [-1, 1] m; with ``cn=True`` also normal
    CoM offsets uniform in [-0.3, 0.3] L_k (drawn after the others, so the
    first 14 entries are the same draws as with ``cn=False``).

    Parameters
    ----------
    rng : numpy.random.Generator
        Random generator.
    cn : bool, optional
        Append ``cn1..3`` (length 17); default length 14 (``cn = 0``).

    Returns
    -------
    numpy.ndarray, shape (14,) or (17,)
        Parameter vector.
    """
    m = rng.uniform(1.0, 300.0, 3)
    L = rng.uniform(0.2, 3.0, 3)
    c = rng.uniform(0.0, 1.0, 3) * L
    inertia = 10.0 ** rng.uniform(-2.0, 2.0, 3)
    b = rng.uniform(-1.0, 1.0, 2)
    if not cn:
        return np.concatenate([m, c, L, inertia, b])
    return np.concatenate([m, c, L, inertia, b, rng.uniform(-0.3, 0.3, 3) * L])


def random_states(rng, n):
    """Draw random joint states.

    Parameters
    ----------
    rng : numpy.random.Generator
        Random generator.
    n : int
        Number of states.

    Returns
    -------
    q, qd, qdd : numpy.ndarray, each shape (n, 3)
        ``q`` uniform within :data:`JOINT_LIMITS_RAD`, ``qd`` uniform in
        [-2, 2] rad/s, ``qdd`` uniform in [-5, 5] rad/s^2.
    """
    lo, hi = JOINT_LIMITS_RAD[:, 0], JOINT_LIMITS_RAD[:, 1]
    q = rng.uniform(lo, hi, (n, 3))
    qd = rng.uniform(-2.0, 2.0, (n, 3))
    qdd = rng.uniform(-5.0, 5.0, (n, 3))
    return q, qd, qdd


def random_gravity(rng):
    """Draw a gravity vector for a randomly tilted machine.

    Pitch ``a`` and roll ``r`` uniform in [-30, 30] deg, magnitude ``g``
    uniform in [9.7, 9.9] m/s^2::

        g_s = -g * (sin a, cos a sin r, cos a cos r)

    which reduces to ``(-g sin a, 0, -g cos a)`` for zero roll.  ``gy`` is
    nonzero in general.

    Parameters
    ----------
    rng : numpy.random.Generator
        Random generator.

    Returns
    -------
    numpy.ndarray, shape (3,)
        Gravity vector in the swing frame [m/s^2].
    """
    a, r = np.deg2rad(rng.uniform(-30.0, 30.0, 2))
    g = rng.uniform(9.7, 9.9)
    return -g * np.array([np.sin(a), np.cos(a) * np.sin(r), np.cos(a) * np.cos(r)])
