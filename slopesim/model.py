"""The arm model: D, h, G, kinematics and forward dynamics through the generated code.

    tau = D(q) qdd + h(q, qd) + G(q; g^S)        (paper eq. 5)

``h`` holds only the Coriolis/centrifugal torque (Pinocchio's ``nle`` would
also include gravity).  Every method accepts one state, shape (3,), or a batch,
shape (N, 3), and returns the matching shape; ``g_s`` and ``p`` may be one
vector shared by the batch or one per sample.  Angles are radians.

Example
-------
>>> from slopesim import ArmModel
>>> import numpy as np
>>> arm = ArmModel()                       # E20 parameters, compiled C backend
>>> q = np.radians([35.0, -50.0, 10.0])
>>> g_s = arm.gravity_vector(pitch=np.radians(10.0))
>>> G = arm.gravity_torque(q, g_s)         # [N m]
"""

import numpy as np

from ._validate import as_finite_array, as_rows
from .attitude import gravity_swing_frame, gravity_swing_from_pitch_roll
from .backends import get_backend
from .params import PARAM_NAMES, SWING_PARAM_NAMES, ArmParams, load_params

__all__ = ["ArmModel", "NQ", "NP", "NQ4", "NPS"]

NQ = 3
NP = len(PARAM_NAMES)
NQ4 = 4    # joints of the swing model: swing, boom, stick, tool
NPS = len(SWING_PARAM_NAMES)   # swing-model parameters ps (ArmParams.swing_vector)
_PREFIX = "slopesim_cg_"  # names of the generated functions (manifest keys)


class ArmModel:
    """Rigid-body model of the boom-stick-tool chain.

    Parameters
    ----------
    params : ArmParams, str or path, optional
        Parameters, or a TOML file to load; default: the E20 set (Table 2).
    backend : {'c', 'reference'}
        ``'c'`` (default) calls the generated C compiled into the package's
        native module, one C call per batch; ``'reference'`` evaluates the
        shipped CasADi Functions, the independent twin the C is tested
        against (:mod:`slopesim.backends`).
    """

    def __init__(self, params=None, backend="c"):
        if params is None or not isinstance(params, ArmParams):
            params = load_params(params)
        self.params = params
        self.p = params.vector()
        self.ps = params.swing_vector()
        self.backend = get_backend(backend)

    def __repr__(self):
        return f"ArmModel(params={self.params.source!r}, backend={self.backend.name!r})"

    # ------------------------------------------------------------------ plumbing
    def _call(self, fname, named_inputs, out_shapes):
        """Validate inputs, broadcast the batch, evaluate, reshape outputs."""
        rows, singles, ns = [], [], []
        for name, value, width in named_inputs:
            if width == 0:   # a scalar input (e.g. the swing angle): one value, or one per sample
                arr = as_finite_array(name, value)
                if arr.ndim > 1 or arr.size == 0:
                    raise ValueError(f"{name}: expected a number or shape (N,) with N >= 1, got {arr.shape}")
                value, width = arr.reshape(-1, 1), 1
                if arr.ndim == 0:
                    value = value[0]
            r, single = as_rows(name, value, width)
            rows.append(r)
            singles.append(single)
            ns.append(r.shape[0])
        batch = {n for n in ns if n != 1}
        if len(batch) > 1:
            desc = ", ".join(f"{nm}: {n}" for (nm, _, _), n in zip(named_inputs, ns))
            raise ValueError(f"batch sizes do not match ({desc})")
        n = batch.pop() if batch else 1
        single = all(singles)
        outs = self.backend.evaluate(_PREFIX + fname, rows, n)
        result = []
        for y, shape in zip(outs, out_shapes):
            # generated matrices are column-major per sample
            y = y.reshape((n,) + tuple(reversed(shape))).swapaxes(-1, -2) if len(shape) == 2 \
                else y.reshape((n,) + tuple(shape))
            result.append(y[0] if single else y)
        return result

    def _p(self, p):
        return self.p if p is None else p

    def _ps(self, ps):
        return self.ps if ps is None else ps

    # ------------------------------------------------------------------ gravity
    def gravity_vector(self, pitch=0.0, roll=0.0, swing=0.0, R_bw=None):
        """g^S for the chassis attitude: pitch/roll [rad] or a rotation matrix R_B^W (eq. 1)."""
        if R_bw is not None:
            return gravity_swing_frame(R_bw, swing, self.params.g)
        return gravity_swing_from_pitch_roll(pitch, roll, swing, self.params.g)

    def gravity_torque(self, q, g_s, p=None):
        """G(q; g^S) = dV/dq [N m]   (eq. 4)."""
        return self._call("gravity_torque", [("q", q, NQ), ("p", self._p(p), NP), ("g_s", g_s, 3)],
                          [(NQ,)])[0]

    # --------------------------------------------------------- kinetic-energy terms
    def inertia_matrix(self, q, p=None):
        """D(q) [kg m^2], symmetric positive definite, independent of attitude."""
        return self._call("inertia_matrix", [("q", q, NQ), ("p", self._p(p), NP)], [(NQ, NQ)])[0]

    def coriolis_vector(self, q, qd, p=None):
        """h(q, qd) [N m]: Coriolis/centrifugal torque, no gravity."""
        return self._call("coriolis_vector", [("q", q, NQ), ("qd", qd, NQ), ("p", self._p(p), NP)],
                          [(NQ,)])[0]

    def coriolis_matrix(self, q, qd, p=None):
        """Christoffel-form C(q, qd) with C qd = h and D_dot - 2C skew-symmetric."""
        return self._call("coriolis_matrix", [("q", q, NQ), ("qd", qd, NQ), ("p", self._p(p), NP)],
                          [(NQ, NQ)])[0]

    def all_terms(self, q, qd, g_s, p=None):
        """(D, h, G) in one call sharing subexpressions: the full recompute."""
        return tuple(self._call(
            "all_terms", [("q", q, NQ), ("qd", qd, NQ), ("p", self._p(p), NP), ("g_s", g_s, 3)],
            [(NQ, NQ), (NQ,), (NQ,)]))

    def forward_dynamics(self, q, qd, tau, g_s, p=None):
        """qdd = D^-1 (tau - h - G), solved numerically (LDL^T) in the generated code."""
        return self._call("forward_dynamics", [("q", q, NQ), ("qd", qd, NQ), ("tau", tau, NQ),
                                               ("p", self._p(p), NP), ("g_s", g_s, 3)], [(NQ,)])[0]

    def inverse_dynamics(self, q, qd, qdd, g_s, p=None):
        """tau = D qdd + h + G."""
        D, h, G = self.all_terms(q, qd, g_s, p)
        return _apply(D, qdd, [h, G], NQ, "ArmModel.inverse_dynamics")

    def kinetic_energy(self, q, qd, p=None):
        """T(q, qd) [J]."""
        return self._call("kinetic_energy", [("q", q, NQ), ("qd", qd, NQ), ("p", self._p(p), NP)],
                          [()])[0]

    def potential_energy(self, q, g_s, p=None):
        """V(q; g^S) = -sum m_k g^S . p_ck [J]   (eq. 3)."""
        return self._call("potential_energy", [("q", q, NQ), ("p", self._p(p), NP), ("g_s", g_s, 3)],
                          [()])[0]

    # ------------------------------------------------------------------ regressors
    def regressor(self, q, qd, qdd, g_s, p=None):
        """Y(q, qd, qdd; g^S), shape (3, 12): tau = D qdd + h + G = Y pi.

        pi: the standard inertial parameters (:data:`slopesim.regressor.STANDARD_NAMES`);
        Y uses only the geometry (lengths, boom pivot) of ``p``.
        """
        return self._call("regressor", [("q", q, NQ), ("qd", qd, NQ), ("qdd", qdd, NQ),
                                        ("p", self._p(p), NP), ("g_s", g_s, 3)], [(NQ, 12)])[0]

    def base_regressor(self, q, qd, qdd, g_s, p=None):
        """Y_b, shape (3, 9): tau = Y_b beta, beta the base parameters
        (:data:`slopesim.regressor.BASE_NAMES`)."""
        return self._call("base_regressor", [("q", q, NQ), ("qd", qd, NQ), ("qdd", qdd, NQ),
                                             ("p", self._p(p), NP), ("g_s", g_s, 3)], [(NQ, 9)])[0]

    def gravity_regressor(self, q, g_s):
        """Y_G(q; g^S), shape (3, 6): G = Y_G beta_G, beta_G the gravity base parameters
        (:data:`slopesim.regressor.GRAVITY_BASE_NAMES`); needs no parameters."""
        return self._call("gravity_regressor", [("q", q, NQ), ("g_s", g_s, 3)], [(NQ, 6)])[0]

    def energy_regressors(self, q, qd, g_s, p=None):
        """(Y_T, Y_V), each shape (12,): T = Y_T pi and V = Y_V pi."""
        return tuple(self._call("energy_regressor", [("q", q, NQ), ("qd", qd, NQ), ("p", self._p(p), NP),
                                                     ("g_s", g_s, 3)], [(12,), (12,)]))

    def inertial_parameters(self, p=None):
        """(pi, beta): standard (12) and base (9) inertial parameters of a parameter vector."""
        return tuple(self._call("inertial_parameters", [("p", self._p(p), NP)], [(12,), (9,)]))

    # ------------------------------------------------------------------ kinematics
    def com_positions(self, q, p=None):
        """CoM of each link in the swing frame: shape (3 links, 3 coords) per state [m]."""
        pc = self._call("com_kinematics", [("q", q, NQ), ("p", self._p(p), NP)],
                        [(3, NQ), (3, NQ), (3, NQ), (3, NQ)])[0]
        return np.swapaxes(pc, -1, -2)

    def com_jacobians(self, q, p=None):
        """Translational CoM Jacobians J_ck = dp_ck/dq: shape (3 links, 3, 3) per state."""
        _, *J = self._call("com_kinematics", [("q", q, NQ), ("p", self._p(p), NP)],
                           [(3, NQ), (3, NQ), (3, NQ), (3, NQ)])
        return np.stack(J, axis=-3)

    def tool_kinematics(self, q, p=None):
        """(tool point (x, z) [m], Jacobian d(x, z)/dq (2, 3), orientation q1+q2+q3 [rad])."""
        return tuple(self._call("tool_kinematics", [("q", q, NQ), ("p", self._p(p), NP)],
                                [(2,), (2, NQ), ()]))

    def tool_point(self, q, p=None):
        """Tool point (x, z) in the swing frame [m]."""
        return self.tool_kinematics(q, p)[0]

    def tool_orientation(self, q, p=None):
        """Absolute tool angle phi = q1 + q2 + q3 [rad]."""
        return self.tool_kinematics(q, p)[2]

    def inverse_kinematics(self, x, z, phi, branch="up", check_limits=True):
        """Closed-form IK for this model's geometry; see :func:`slopesim.ik.inverse_kinematics`."""
        from .ik import inverse_kinematics
        return inverse_kinematics(x, z, phi, self.params, branch=branch, check_limits=check_limits)

    # ------------------------------------------------- the swing model (4-DOF), parked chassis
    # q = (swing psi about z_B, boom, stick, tool); every vector in the chassis frame B
    # (docs/MODEL.md, derive/swing.py).  Lemma 1 holds for these: D and h do not depend on the
    # attitude, which enters only through g_b.
    def chassis_gravity(self, pitch=0.0, roll=0.0, R_bw=None):
        """g^B, the gravity vector in the chassis frame, for pitch/roll [rad] or R_B^W."""
        return self.gravity_vector(pitch, roll, 0.0, R_bw)

    def swing_gravity_torque(self, q, g_b, p=None, ps=None):
        """Swing model G(q; g^B) [N m], shape (4,); G[0] is the swing drive's gravity torque."""
        return self._call("swing_gravity_torque", [("q", q, NQ4), ("p", self._p(p), NP), ("ps", self._ps(ps), NPS),
                                                   ("g_b", g_b, 3)], [(NQ4,)])[0]

    def swing_inertia_matrix(self, q, p=None, ps=None):
        """Swing model D(q) [kg m^2], shape (4, 4), symmetric positive definite."""
        return self._call("swing_inertia_matrix", [("q", q, NQ4), ("p", self._p(p), NP), ("ps", self._ps(ps), NPS)],
                          [(NQ4, NQ4)])[0]

    def swing_coriolis_vector(self, q, qd, p=None, ps=None):
        """Swing model h(q, qd) [N m]: Coriolis/centrifugal torque, no gravity."""
        return self._call("swing_coriolis_vector", [("q", q, NQ4), ("qd", qd, NQ4), ("p", self._p(p), NP),
                                                    ("ps", self._ps(ps), NPS)], [(NQ4,)])[0]

    def swing_all_terms(self, q, qd, g_b, p=None, ps=None):
        """Swing model (D, h, G) in one call (parked chassis)."""
        return tuple(self._call("swing_all_terms", [("q", q, NQ4), ("qd", qd, NQ4), ("p", self._p(p), NP),
                                                    ("ps", self._ps(ps), NPS), ("g_b", g_b, 3)],
                                [(NQ4, NQ4), (NQ4,), (NQ4,)]))

    def swing_forward_dynamics(self, q, qd, tau, g_b, p=None, ps=None):
        """Swing model qdd = D^-1 (tau - h - G) on a parked chassis (a moving one: pass
        ``tau - swing_base_terms(...)``)."""
        return self._call("swing_forward_dynamics", [("q", q, NQ4), ("qd", qd, NQ4), ("tau", tau, NQ4),
                                                     ("p", self._p(p), NP), ("ps", self._ps(ps), NPS),
                                                     ("g_b", g_b, 3)], [(NQ4,)])[0]

    def swing_base_terms(self, q, qd, omega_b, alpha_b, a_b, p=None, ps=None):
        """Every base-motion torque of the swing model [N m], shape (4,).

        ``omega_b``, ``alpha_b``: angular velocity [rad/s] and acceleration [rad/s^2] of the
        chassis, in B; ``a_b``: acceleration of B's origin (on the swing axis), in B, gravity
        excluded [m/s^2].  Zero for a parked chassis; ``a_b`` alone gives G(q; -a_b).
        """
        return self._call("swing_base_terms", [("q", q, NQ4), ("qd", qd, NQ4), ("p", self._p(p), NP),
                                               ("ps", self._ps(ps), NPS), ("omega_b", omega_b, 3),
                                               ("alpha_b", alpha_b, 3), ("a_b", a_b, 3)], [(NQ4,)])[0]

    def swing_inverse_dynamics(self, q, qd, qdd, g_b, omega_b=None, alpha_b=None, a_b=None, p=None, ps=None):
        """tau = D qdd + h + G(g^B) + tau_base(omega_b, alpha_b, a_b) of the swing model (None: 0)."""
        D, h, G = self.swing_all_terms(q, qd, g_b, p, ps)
        rest = [h, G]
        motion = _base_motion(omega_b, alpha_b, a_b)
        if motion:
            rest.append(self.swing_base_terms(q, qd, *motion, p=p, ps=ps))
        return _apply(D, qdd, rest, NQ4, "ArmModel.swing_inverse_dynamics")

    def swing_com_kinematics(self, q, p=None, ps=None):
        """(CoM positions in B, shape (4 bodies, 3), Jacobians dp_ck/dq, shape (4 bodies, 3, 4)).

        Body 0 is the swing body (house), 1..3 boom, stick, tool.
        """
        pc, J = self._call("swing_com_kinematics", [("q", q, NQ4), ("p", self._p(p), NP), ("ps", self._ps(ps), NPS)],
                           [(3, 4), (3, 16)])
        J = np.stack([J[..., :, 4 * k:4 * k + 4] for k in range(4)], axis=-3)
        return np.swapaxes(pc, -1, -2), J

    def swing_tool_kinematics(self, q, p=None):
        """(tool point in B [m], shape (3,), its Jacobian d x_tool / dq, shape (3, 4))."""
        return tuple(self._call("swing_tool_kinematics", [("q", q, NQ4), ("p", self._p(p), NP)],
                                [(3,), (3, NQ4)]))

    # ------------------------------------------ the planar model on a moving chassis
    def base_terms(self, q, qd, swing, omega_b, alpha_b, a_b, p=None, ps=None):
        """Base-motion torques on boom, stick, tool at a locked swing angle [N m], shape (3,).

        The planar rows of :meth:`swing_base_terms` at psi = ``swing`` [rad], psi_dot = 0;
        base motion in B as there.  They need the link inertias out of the arm plane (``ps``).
        """
        return self._call("base_terms", [("q", q, NQ), ("qd", qd, NQ), ("p", self._p(p), NP),
                                         ("ps", self._ps(ps), NPS), ("swing", swing, 0), ("omega_b", omega_b, 3),
                                         ("alpha_b", alpha_b, 3), ("a_b", a_b, 3)], [(NQ,)])[0]

    def moving_base_inverse_dynamics(self, q, qd, qdd, g_s, swing=0.0, omega_b=None, alpha_b=None, a_b=None,
                                     p=None, ps=None):
        """tau = D qdd + h + G(g^S) + base_terms(...) of the planar model (base motion None: 0)."""
        D, h, G = self.all_terms(q, qd, g_s, p)
        rest = [h, G]
        motion = _base_motion(omega_b, alpha_b, a_b)
        if motion:
            rest.append(self.base_terms(q, qd, swing, *motion, p=p, ps=ps))
        return _apply(D, qdd, rest, NQ, "ArmModel.moving_base_inverse_dynamics")


def _base_motion(omega_b, alpha_b, a_b):
    """(omega_b, alpha_b, a_b) with None read as 0, or () for a parked chassis (all three None):
    the inverse dynamics then skip the base terms, which are exactly 0 there."""
    if omega_b is None and alpha_b is None and a_b is None:
        return ()
    return tuple(np.zeros(3) if x is None else x for x in (omega_b, alpha_b, a_b))


def _apply(D, qdd, rest, n, where):
    """D qdd + the sum of the terms ``rest`` for one state or a batch; never passes inf on (as the
    generated functions): a sum that overflows is SLOPESIM_E_RESULT."""
    qdd_rows, single = as_rows("qdd", qdd, n)
    nb = 1 if D.ndim == 2 else D.shape[0]
    if not single and qdd_rows.shape[0] != nb and nb != 1:
        raise ValueError(f"batch sizes do not match (qdd: {qdd_rows.shape[0]}, the other inputs: {nb})")
    with np.errstate(over="ignore", invalid="ignore"):
        tau = np.einsum("...ij,...j->...i", D, qdd_rows[0] if single else qdd_rows) + sum(rest)
    if not np.isfinite(tau).all():
        from .native import SlopesimError
        raise SlopesimError(where, 4)
    return tau
