"""Low-overhead calls of the compiled generated C, one state per call (and batches).

:class:`~slopesim.ArmModel` validates and broadcasts every input in Python,
which costs ~20 us per call: right for analyses, too much inside a control
loop or an ODE right-hand side.  :class:`FastArm` calls the public C API
(``slopesim/csrc/api/slopesim.h``) through the package's native module
(:mod:`slopesim.native`) with preallocated output buffers and leaves the
checking to the C library: every call checks its inputs (NaN/inf, parameter
ranges) and its results, and a non-zero status is raised as
:class:`SlopesimError` naming the status.  The native side only checks what
it must to read the arguments (three numbers for a vector, a number for a
scalar): ~0.2 us per call.

The single-state methods return **views of buffers owned by the FastArm**,
overwritten by the next call of the same method (like Pinocchio's ``data.g``):
copy a result to keep it.  The ``*_batch`` methods return new arrays (or fill
``out``).  For the same reason a FastArm belongs to the thread that made
it: a one-state call from another thread raises ``RuntimeError`` (never a
silently overwritten result); give each thread its own FastArm (they are
cheap; the compiled code itself is reentrant, and batch calls, which return
new arrays, may be made from any thread and release the GIL).

Example
-------
>>> import numpy as np
>>> from slopesim import FastArm
>>> arm = FastArm()                                    # E20 parameters
>>> q = np.radians([35.0, -50.0, 10.0])
>>> G = arm.gravity_update(q, np.radians(10.0), 0.0)   # g^S from pitch/roll, then G [N m]
>>> G = G.copy()                                        # keep it beyond the next call
"""

import numpy as np

from . import native
from .native import STATUS_NAMES, SlopesimError
from ._validate import as_real_array
from .params import ArmParams, load_params

__all__ = ["FastArm", "SlopesimError", "STATUS_NAMES", "BRANCHES"]

#: enum slopesim_ik_branch: 'up' (stick angle q2 <= 0, the working posture) or 'down'.
BRANCHES = {"up": 0, "down": 1}


def _float_array(name, x):
    """A C-contiguous float64 array of ``x``; ValueError naming ``name`` for anything else
    (a dict, a set, strings), as the one-state calls do."""
    if isinstance(x, (dict, set, frozenset, str, bytes, bytearray)):
        raise ValueError(f"{name}: expected numbers (an array or a sequence), got {type(x).__name__}")
    a = as_real_array(name, x) if not (isinstance(x, np.ndarray) and x.dtype == np.float64) else x
    return a if a.ndim == 0 else np.ascontiguousarray(a)   # (ascontiguousarray makes 0-d 1-d)


def _raise_status(function, status):
    raise SlopesimError(function, status)


class FastArm:
    """The generated C API with minimal Python overhead.

    Parameters
    ----------
    params : ArmParams, str or path, optional
        Parameters, or a TOML file to load; default: the E20 set (Table 2).
    swing : float, optional
        Swing angle [rad] used by :meth:`gravity_update` (default 0).

    Raises
    ------
    SlopesimError
        If the C library rejects the parameter vector.

    Notes
    -----
    Single-state inputs are 3-sequences of real numbers (tuple, list or a (3,)
    array) and Python numbers: a vector of the wrong length or with a
    non-number (a string, a bool, a complex, a nested sequence) raises
    ``ValueError``, a scalar that is not a number ``TypeError``.  Everything
    else, including NaN/inf inputs, is checked by the C library.
    """

    def __init__(self, params=None, swing=0.0):
        if not isinstance(params, ArmParams):
            params = load_params(params)
        self.params = params
        p = np.ascontiguousarray(params.vector(), dtype=np.float64)
        native.raise_for_status("slopesim_check_params", native.check_params(p))
        p.flags.writeable = False
        self.p = p
        ps = np.ascontiguousarray(params.swing_vector(), dtype=np.float64)
        ps.flags.writeable = False
        self.ps = ps   # the swing-model parameters (checked by every swing_* / base_terms call)
        try:
            self.swing = float(swing)
        except (TypeError, ValueError):
            raise TypeError(f"swing: expected a number [rad], got {swing!r}") from None
        if not np.isfinite(self.swing):
            raise ValueError(f"swing: expected a finite angle [rad], got {swing!r}")

        # output buffers, filled by the native calls and returned as they are
        self._G, self._Gt, self._qdd, self._qik = (np.zeros(3) for _ in range(4))
        self._D9, self._h, self._Ga = np.zeros(9), np.zeros(3), np.zeros(3)
        # D is symmetric: its column-major buffer read row-major is the same matrix
        self._D = self._D9.reshape(3, 3)
        # the swing model's: D 4x4 (symmetric, as D above), h, G, qdd; the two base-term vectors
        self._sD16, self._sh, self._sG, self._sqdd = np.zeros(16), np.zeros(4), np.zeros(4), np.zeros(4)
        self._sb, self._b = np.zeros(4), np.zeros(3)
        self._sD = self._sD16.reshape(4, 4)
        bufs = (self._G, self._Gt, self._D9, self._h, self._Ga, self._qdd, self._qik,
                self._sD16, self._sh, self._sG, self._sqdd, self._sb, self._b)
        self._arm = native.Arm(p, ps, self.swing, float(params.g), bufs,
                               (self._G, self._Gt, (self._D, self._h, self._Ga), self._qdd, self._qik,
                                (self._sD, self._sh, self._sG), self._sqdd, self._sb, self._b),
                               _raise_status)
        for b in bufs:
            b.flags.writeable = False   # written only by the C code
        self.gravity_update = self._arm.gravity_update
        self.gravity_torque = self._arm.gravity_torque
        self.all_terms = self._arm.all_terms
        self.forward_dynamics = self._arm.forward_dynamics
        self.inverse_kinematics = self._arm.inverse_kinematics
        self.swing_all_terms = self._arm.swing_all_terms
        self.swing_forward_dynamics = self._arm.swing_forward_dynamics
        self.swing_base_terms = self._arm.swing_base_terms
        self.base_terms = self._arm.base_terms

    def __repr__(self):
        return f"FastArm(params={self.params.source!r}, swing={self.swing!r})"

    @staticmethod
    def status_string(status):
        """The C library's description of a status code."""
        return native.status_string(int(status))

    # ------------------------------------------------------------ one state
    # Each instance binds these names to the native methods directly (see __init__): the
    # definitions below document them and give the same results by the same C calls.
    def gravity_update(self, q, pitch, roll):
        """Gravity-only update: g^S from the chassis attitude, then G(q; g^S).

        Parameters
        ----------
        q : sequence of 3 float
            Joint angles (boom, stick, tool), relative [rad].
        pitch, roll : float
            Chassis attitude, R_B^W = R_y(-pitch) R_x(roll) [rad]; the swing
            angle is the one given to the constructor.

        Returns
        -------
        numpy.ndarray, shape (3,)
            G [N m]; a view overwritten by the next ``gravity_update`` call.
        """
        return self._arm.gravity_update(q, pitch, roll)

    def gravity_torque(self, q, g_s):
        """G(q; g^S) for a given swing-frame gravity vector (3,) [m/s^2].

        Returns a (3,) view overwritten by the next ``gravity_torque`` call.
        """
        return self._arm.gravity_torque(q, g_s)

    def all_terms(self, q, qd, g_s):
        """The full recompute: (D (3, 3), h (3,), G (3,)) at one state.

        Parameters
        ----------
        q, qd : sequence of 3 float
            Joint angles [rad] and rates [rad/s].
        g_s : sequence of 3 float
            Gravity in the swing frame [m/s^2].

        Returns
        -------
        D, h, G : numpy.ndarray
            Views overwritten by the next ``all_terms`` call.
        """
        return self._arm.all_terms(q, qd, g_s)

    def forward_dynamics(self, q, qd, tau, g_s):
        """qdd = D^-1 (tau - h - G) [rad/s^2] at one state.

        Returns a (3,) view overwritten by the next ``forward_dynamics`` call.
        """
        return self._arm.forward_dynamics(q, qd, tau, g_s)

    def inverse_kinematics(self, x, z, phi, branch="up"):
        """Closed-form IK in C: q reaching tool point (x, z) [m] with tool angle phi [rad].

        Parameters
        ----------
        x, z : float
            Tool point in the swing frame [m].
        phi : float
            Absolute tool angle q1 + q2 + q3 [rad].
        branch : {'up', 'down'}
            'up': stick angle q2 <= 0 (the working posture).

        Returns
        -------
        numpy.ndarray, shape (3,)
            q [rad] (q1 and q3 wrapped into (-pi, pi]); a view overwritten by
            the next call.  Joint limits are not checked.

        Raises
        ------
        SlopesimError
            ``SLOPESIM_E_UNREACHABLE`` if the target is out of reach.
        """
        return self._arm.inverse_kinematics(x, z, phi, branch)

    # ------------------------------------- the swing model and the moving chassis, one state
    # Bound to the native methods in __init__ as the planar ones; the definitions document them.
    # q = (swing psi, boom, stick, tool) [rad]; g_b the gravity in the chassis frame B [m/s^2]
    # (:meth:`slopesim.ArmModel.chassis_gravity`); omega_b, alpha_b, a_b the chassis motion in B.
    def swing_all_terms(self, q, qd, g_b):
        """Swing model (D (4, 4), h (4,), G (4,)) at one state on a parked chassis.

        Views overwritten by the next ``swing_all_terms`` call.
        """
        return self._arm.swing_all_terms(q, qd, g_b)

    def swing_forward_dynamics(self, q, qd, tau, g_b):
        """Swing model qdd (4,) = D^-1 (tau - h - G), parked chassis (a moving one: pass
        ``tau - swing_base_terms(...)``).  A view overwritten by the next call."""
        return self._arm.swing_forward_dynamics(q, qd, tau, g_b)

    def swing_base_terms(self, q, qd, omega_b, alpha_b, a_b):
        """Swing model base-motion torques (4,).  A view overwritten by the next call."""
        return self._arm.swing_base_terms(q, qd, omega_b, alpha_b, a_b)

    def base_terms(self, q, qd, omega_b, alpha_b, a_b):
        """Planar base-motion torques (3,) at the constructor's (locked) swing angle.  A view
        overwritten by the next call."""
        return self._arm.base_terms(q, qd, omega_b, alpha_b, a_b)

    # ------------------------------------------------------------ batches
    def _rows(self, name, x, n=None, width=3):
        a = _float_array(name, x)
        if a.ndim != 2 or a.shape[1] != width or (n is not None and a.shape[0] != n):
            want = f"({n}, {width})" if n is not None else f"(N, {width})"
            raise ValueError(f"{name}: expected shape {want}, got {np.shape(x)}")
        return a

    def _shared_or_rows(self, name, x, n, width=3):
        """One (width,) vector for all samples (stride 0) or one per sample (N, width)."""
        a = _float_array(name, x)
        if a.ndim == 1 and a.shape == (width,):
            return a, 0
        return self._rows(name, a, n, width), width

    def _base_motion_rows(self, n, omega_b, alpha_b, a_b):
        """The chassis motion of the base-term batches: (arrays, strides), each shared or per sample."""
        rows = [self._shared_or_rows(k, x, n) for k, x in (("omega_b", omega_b), ("alpha_b", alpha_b), ("a_b", a_b))]
        return tuple(a for a, _ in rows), tuple(st for _, st in rows)

    def swing_all_terms_batch(self, q, qd, g_b):
        """Swing model (D (N, 4, 4), h (N, 4), G (N, 4)) for N states in one C call."""
        q = self._rows("q", q, width=4)
        n = q.shape[0]
        qd = self._rows("qd", qd, n, 4)
        ga, gst = self._shared_or_rows("g_b", g_b, n)
        D, h, G = np.empty((n, 4, 4)), np.empty((n, 4)), np.empty((n, 4))
        self._call_batch("swing_all_terms", n, (q, qd, self.p, self.ps, ga), (4, 4, 0, 0, gst), (D, h, G))
        return D, h, G

    def swing_base_terms_batch(self, q, qd, omega_b, alpha_b, a_b):
        """Swing model base-motion torques (N, 4); each base-motion input (3,) shared or (N, 3)."""
        q = self._rows("q", q, width=4)
        n = q.shape[0]
        qd = self._rows("qd", qd, n, 4)
        base, bst = self._base_motion_rows(n, omega_b, alpha_b, a_b)
        out = np.empty((n, 4))
        self._call_batch("swing_base_terms", n, (q, qd, self.p, self.ps, *base), (4, 4, 0, 0, *bst), (out,))
        return out

    def base_terms_batch(self, q, qd, omega_b, alpha_b, a_b, swing=None):
        """Planar base-motion torques (N, 3); ``swing`` a number or (N,) (default: the constructor's)."""
        q = self._rows("q", q)
        n = q.shape[0]
        qd = self._rows("qd", qd, n)
        sw, sst = self._per_sample("swing", self.swing if swing is None else swing, n)
        base, bst = self._base_motion_rows(n, omega_b, alpha_b, a_b)
        out = np.empty((n, 3))
        self._call_batch("base_terms", n, (q, qd, self.p, self.ps, sw, *base), (3, 3, 0, 0, sst, *bst), (out,))
        return out

    def _per_sample(self, name, x, n):
        """A scalar (stride 0) or one value per sample (stride 1)."""
        a = _float_array(name, x)
        if a.ndim == 0:
            return a.reshape(1), 0
        if a.shape != (n,):
            raise ValueError(f"{name}: expected a number or shape ({n},), got {np.shape(x)}")
        return a, 1

    def _call_batch(self, name, n, inputs, strides, outputs):
        status = native.batch(name, n, inputs, strides, outputs)
        native.raise_for_status(f"slopesim_{name}_batch", status)

    def gravity_swing_batch(self, pitch, roll):
        """g^S (N, 3) for N attitudes (pitch, roll: (N,) arrays or numbers) at this swing angle."""
        n = int(np.broadcast(np.asarray(pitch), np.asarray(roll)).size)
        pa, ps = self._per_sample("pitch", pitch, n)
        ra, rs = self._per_sample("roll", roll, n)
        sw, g = np.array([self.swing]), np.array([self.params.g])
        g_s = np.empty((n, 3))
        self._call_batch("gravity_swing_from_pitch_roll", n, (pa, ra, sw, g), (ps, rs, 0, 0), (g_s,))
        return g_s

    def _out(self, name, out, shape, inputs=()):
        """A new output array, or ``out`` checked: float64, C-contiguous, writeable, of ``shape``,
        and sharing no memory with ``inputs`` (the C would overwrite an input it still reads)."""
        if out is None:
            return np.empty(shape)
        if not (isinstance(out, np.ndarray) and out.dtype == np.float64 and out.shape == shape
                and out.flags.c_contiguous and out.flags.writeable):
            raise ValueError(f"{name}: expected a writeable C-contiguous float64 array of shape {shape}")
        for x_name, x in inputs:
            if np.shares_memory(out, x):
                raise ValueError(f"{name}: must not share memory with the input {x_name}")
        return out

    def gravity_update_batch(self, q, pitch, roll, out=None, g_s=None):
        """Gravity-only update for N states: one batch call for g^S, one for G.

        Parameters
        ----------
        q : array_like, shape (N, 3)
            Joint angles [rad].
        pitch, roll : float or array_like, shape (N,)
            Chassis attitude per sample (or one for all) [rad].
        out : numpy.ndarray, shape (N, 3), optional
            Receives G (float64, C-contiguous); a new array if not given.
        g_s : numpy.ndarray, shape (N, 3), optional
            Receives the swing-frame gravity used per sample (work array).

        Returns
        -------
        numpy.ndarray, shape (N, 3)
            G [N m] (``out`` if given).
        """
        q = self._rows("q", q)
        n = q.shape[0]
        pa, ps = self._per_sample("pitch", pitch, n)
        ra, rs = self._per_sample("roll", roll, n)
        G = self._out("out", out, (n, 3), (("q", q), ("pitch", pa), ("roll", ra)))
        gs = self._out("g_s", g_s, (n, 3), (("q", q), ("pitch", pa), ("roll", ra), ("out", G)))
        sw, g = np.array([self.swing]), np.array([self.params.g])
        self._call_batch("gravity_swing_from_pitch_roll", n, (pa, ra, sw, g), (ps, rs, 0, 0), (gs,))
        self._call_batch("gravity_torque", n, (q, self.p, gs), (3, 0, 3), (G,))
        return G

    def gravity_torque_batch(self, q, g_s, out=None):
        """G (N, 3) for N states; g_s one (3,) vector or one per sample (N, 3); ``out`` as above."""
        q = self._rows("q", q)
        n = q.shape[0]
        ga, gst = self._shared_or_rows("g_s", g_s, n)
        G = self._out("out", out, (n, 3), (("q", q), ("g_s", ga)))
        self._call_batch("gravity_torque", n, (q, self.p, ga), (3, 0, gst), (G,))
        return G

    def all_terms_batch(self, q, qd, g_s, out=None):
        """(D (N, 3, 3), h (N, 3), G (N, 3)) for N states in one C call.

        ``out``, if given, is a tuple of three such arrays that receive the results.
        """
        q = self._rows("q", q)
        n = q.shape[0]
        qd = self._rows("qd", qd, n)
        ga, gst = self._shared_or_rows("g_s", g_s, n)
        outs = (None, None, None) if out is None else tuple(out)
        if len(outs) != 3:
            raise ValueError(f"out: expected a tuple of three arrays (D, h, G), got {len(outs)}")
        ins = (("q", q), ("qd", qd), ("g_s", ga))
        D = self._out("out[0]", outs[0], (n, 3, 3), ins)
        h = self._out("out[1]", outs[1], (n, 3), ins + (("out[0]", D),))
        G = self._out("out[2]", outs[2], (n, 3), ins + (("out[0]", D), ("out[1]", h)))
        self._call_batch("all_terms", n, (q, qd, self.p, ga), (3, 3, 0, gst), (D, h, G))
        return D, h, G  # D symmetric: column-major per sample reads the same row-major

    def forward_dynamics_batch(self, q, qd, tau, g_s, out=None):
        """qdd (N, 3) for N states in one C call; ``out`` as above."""
        q = self._rows("q", q)
        n = q.shape[0]
        qd = self._rows("qd", qd, n)
        tau = self._rows("tau", tau, n)
        ga, gst = self._shared_or_rows("g_s", g_s, n)
        qdd = self._out("out", out, (n, 3), (("q", q), ("qd", qd), ("tau", tau), ("g_s", ga)))
        self._call_batch("forward_dynamics", n, (q, qd, tau, self.p, ga), (3, 3, 3, 0, gst), (qdd,))
        return qdd
