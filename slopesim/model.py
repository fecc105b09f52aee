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

from ._validate import as_rows
from .attitude import gravity_swing_frame, gravity_swing_from_pitch_roll
from .backends import get_backend
from .params import PARAM_NAMES, ArmParams, load_params

__all__ = ["ArmModel", "NQ", "NP"]

NQ = 3
NP = len(PARAM_NAMES)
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
        self.backend = get_backend(backend)

    def __repr__(self):
        return f"ArmModel(params={self.params.source!r}, backend={self.backend.name!r})"

    # ------------------------------------------------------------------ plumbing
    def _call(self, fname, named_inputs, out_shapes):
        """Validate inputs, broadcast the batch, evaluate, reshape outputs."""
        rows, singles, ns = [], [], []
        for name, value, width in named_inputs:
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
        qdd_rows, single = as_rows("qdd", qdd, NQ)
        D, h, G = self.all_terms(q, qd, g_s, p)
        n = 1 if D.ndim == 2 else D.shape[0]
        if not single and qdd_rows.shape[0] != n and n != 1:
            raise ValueError(f"batch sizes do not match (qdd: {qdd_rows.shape[0]}, the other inputs: {n})")
        with np.errstate(over="ignore", invalid="ignore"):
            tau = np.einsum("...ij,...j->...i", D, qdd_rows[0] if single else qdd_rows) + h + G
        if not np.isfinite(tau).all():   # as the generated functions: never pass inf on
            from .native import SlopesimError
            raise SlopesimError("ArmModel.inverse_dynamics", 4)
        return tau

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
