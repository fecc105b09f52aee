"""Low-overhead calls of the compiled generated C, one state per call (and batches).

:class:`~slopesim.ArmModel` validates and broadcasts every input in Python,
which costs ~20 us per call: right for analyses, too much inside a control
loop or an ODE right-hand side.  :class:`FastArm` calls the public C API
(``generated/slopesim.h``) with preallocated buffers and leaves the checking
to the C library: every call checks its inputs (NaN/inf, parameter ranges)
and its results, and a non-zero status is raised as :class:`SlopesimError`
naming the status.  Python only checks what it must to fill the buffers
(three numbers for a vector, a number for a scalar).

The single-state methods return **views of buffers owned by the FastArm**,
overwritten by the next call of the same method (like Pinocchio's ``data.g``):
copy a result to keep it.  The ``*_batch`` methods return new arrays.  For
the same reason one FastArm must not be shared between threads: give each
thread its own (they are cheap; the compiled code itself is reentrant).

Two implementations of the single-state calls, chosen by measurement
(docs/PERFORMANCE.md):

- ``impl='ext'``: a ~250-line CPython extension (``slopesim/csrc/fast_ext.c``, compiled with
  the system C compiler on first use and cached like the ctypes library,
  :func:`build_extension`) that parses the arguments and calls the C API:
  ~0.2 us per call.  Needs the Python headers (``Python.h``).
- ``impl='ctypes'``: ctypes with preallocated ctypes buffers: pointer
  arguments passed as ctypes arrays and scalars as ``c_double`` objects built
  here, with no ``argtypes`` (ctypes' per-argument ``from_param`` conversion
  was slower), through :class:`ctypes.PyDLL` (the GIL is kept for the ~50 ns
  the C code runs): ~0.9 us per call, ctypes' own argument handling being
  most of it.

``impl='auto'`` (default) uses the extension when it builds and falls back to
ctypes otherwise.  Both give the same results, errors and buffers.  Batch
calls always go through :class:`ctypes.CDLL` (one call per batch; the GIL is
released).

Example
-------
>>> import numpy as np
>>> from slopesim.fast import FastArm
>>> arm = FastArm()                                    # E20 parameters
>>> q = np.radians([35.0, -50.0, 10.0])
>>> G = arm.gravity_update(q, np.radians(10.0), 0.0)   # g^S from pitch/roll, then G [N m]
>>> G = G.copy()                                        # keep it beyond the next call
"""

import ctypes
import functools
import importlib.util
import sysconfig
from pathlib import Path

import numpy as np

from .params import ArmParams, load_params

__all__ = ["FastArm", "SlopesimError", "STATUS_NAMES", "BRANCHES", "IMPLS", "build_extension"]

#: Implementations of the single-state calls (see the module docstring).
IMPLS = ("auto", "ext", "ctypes")

#: enum slopesim_status of generated/slopesim.h.
STATUS_NAMES = {
    0: "SLOPESIM_OK",
    1: "SLOPESIM_E_NULL",
    2: "SLOPESIM_E_NONFINITE",
    3: "SLOPESIM_E_PARAM",
    4: "SLOPESIM_E_RESULT",
    5: "SLOPESIM_E_UNREACHABLE",
    6: "SLOPESIM_E_ARG",
}

#: enum slopesim_ik_branch: 'up' (stick angle q2 <= 0, the working posture) or 'down'.
BRANCHES = {"up": 0, "down": 1}

_D3 = ctypes.c_double * 3
_c_double = ctypes.c_double


class SlopesimError(RuntimeError):
    """A slopesim C function returned an error status.

    Attributes
    ----------
    function : str
        The C function, e.g. ``'slopesim_gravity_update'``.
    status : int
        The ``enum slopesim_status`` code.
    name : str
        Its name, e.g. ``'SLOPESIM_E_NONFINITE'``.
    """

    def __init__(self, function, status, description):
        self.function = function
        self.status = int(status)
        self.name = STATUS_NAMES.get(self.status, "unknown status")
        super().__init__(f"{function}: {self.name} ({self.status}): {description}")


_EXT_NAME = "_slopesim_fast"
_EXT_CFLAGS = ("-O3", "-fPIC", "-Wall", "-Wextra")
_EXT_SOURCE_FILE = Path(__file__).resolve().parent / "csrc" / "fast_ext.c"


def build_extension():
    """Path of the compiled ``_slopesim_fast`` extension (built on first use, cached).

    Compiled from ``slopesim/csrc/fast_ext.c`` and the generated C with ``$CC`` (default
    ``cc``) into :func:`slopesim.cbuild.cache_dir`, keyed by the generated
    tree, the compiler, the flags, this source and the Python ABI.

    Raises
    ------
    RuntimeError
        If there is no C compiler or no Python headers, or compiling fails.
    """
    from .cbuild import compile_cached
    from .generated import generated_dir, manifest_hash
    include = sysconfig.get_paths()["include"]
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    if not (Path(include) / "Python.h").is_file():
        raise RuntimeError(f"Python headers not found ({include}/Python.h): install the Python "
                           "development package, or use impl='ctypes'")
    gen = generated_dir()
    key = "\0".join((manifest_hash(), _EXT_SOURCE_FILE.read_text(), include, suffix))
    return compile_cached(f"{_EXT_NAME}{suffix}", [_EXT_SOURCE_FILE, gen / "slopesim.c", gen / "slopesim_arm.c"],
                          (*_EXT_CFLAGS, f"-I{include}", f"-I{gen}"), key, "the FastArm extension")


_ext_module = None


def _extension():
    global _ext_module
    if _ext_module is None:
        path = build_extension()
        spec = importlib.util.spec_from_file_location(_EXT_NAME, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        _ext_module = mod
    return _ext_module


def _input_error(**named):
    """Raise a clear error for the first malformed single-state input (slow path only)."""
    for name, value in named.items():
        if name in ("pitch", "roll", "x", "z", "phi"):
            try:
                _c_double(value)
            except TypeError:
                raise TypeError(f"{name}: expected a number, got {value!r}") from None
            continue
        try:
            _D3()[:] = value
        except TypeError:
            raise TypeError(f"{name}: expected 3 numbers, got {value!r}") from None
        except ValueError:
            raise ValueError(f"{name}: expected 3 numbers, shape (3,), got shape {np.shape(value)}") from None
    raise TypeError(f"invalid input: {named!r}")


def _raise_status(status_string, function, status):
    raise SlopesimError(function, status, status_string(int(status)).decode())


def _load(library):
    if library is None:
        from .cbuild import build_shared_library
        library = build_shared_library()
    return str(library), ctypes.PyDLL(str(library)), ctypes.CDLL(str(library))


class FastArm:
    """The generated C API with minimal Python overhead.

    Parameters
    ----------
    params : ArmParams, str or path, optional
        Parameters, or a TOML file to load; default: the E20 set (Table 2).
    swing : float, optional
        Swing angle [rad] used by :meth:`gravity_update` (default 0).
    library : str or path, optional
        A compiled slopesim shared library (ctypes calls and batches);
        default: build (or reuse) the cached one of
        :func:`slopesim.cbuild.build_shared_library`.
    impl : {'auto', 'ext', 'ctypes'}
        Single-state call implementation (module docstring); ``'auto'`` uses
        the extension if it builds.  The one in use is ``self.impl``.

    Raises
    ------
    SlopesimError
        If the C library rejects the parameter vector.
    RuntimeError
        If the library is built for ``float`` or cannot be compiled.

    Notes
    -----
    Single-state inputs are 3-sequences of floats (tuple, list or a (3,)
    array) and Python numbers; they are copied into ctypes buffers (a wrong
    length raises ``ValueError``, a non-number ``TypeError``).  Everything
    else, including NaN/inf inputs, is checked by the C library.
    """

    def __init__(self, params=None, swing=0.0, library=None, impl="auto"):
        if impl not in IMPLS:
            raise ValueError(f"impl: expected one of {', '.join(map(repr, IMPLS))}, got {impl!r}")
        if params is None or not isinstance(params, ArmParams):
            params = load_params(params)
        self.params = params
        self.library_path, lib, batch_lib = _load(library)
        self._lib, self._batch = lib, batch_lib
        lib.slopesim_status_string.argtypes = [ctypes.c_int]
        lib.slopesim_status_string.restype = ctypes.c_char_p
        lib.slopesim_real_size.argtypes = []
        if lib.slopesim_real_size() != 8:
            raise RuntimeError(f"{self.library_path}: built for float, FastArm needs double")

        self._p = (ctypes.c_double * 14)(*params.vector())
        st = lib.slopesim_check_params(self._p)
        if st:
            self._raise("slopesim_check_params", st)
        self.p = np.frombuffer(self._p, dtype=np.float64)
        self.p.flags.writeable = False
        self.swing = float(swing)
        self._swing = _c_double(self.swing)
        self._g = _c_double(params.g)

        # input and output buffers, and numpy views of the outputs
        self._q, self._qd, self._tau, self._gs = _D3(), _D3(), _D3(), _D3()
        self._x = (ctypes.c_double * 2)()
        self._G, self._Gt, self._qdd, self._qik = _D3(), _D3(), _D3(), _D3()
        self._D, self._h, self._Ga = (ctypes.c_double * 9)(), _D3(), _D3()
        view = lambda buf: np.frombuffer(buf, dtype=np.float64)  # noqa: E731
        self._G_v, self._Gt_v, self._qdd_v, self._qik_v = map(view, (self._G, self._Gt, self._qdd, self._qik))
        # D is symmetric: its column-major buffer read row-major is the same matrix
        self._D_v, self._h_v, self._Ga_v = view(self._D).reshape(3, 3), view(self._h), view(self._Ga)

        for name in ("gravity_update", "gravity_torque", "all_terms", "forward_dynamics",
                     "inverse_kinematics"):
            fn = getattr(lib, f"slopesim_{name}")
            fn.argtypes = None  # every argument is a ctypes object built here (see module doc)
            fn.restype = ctypes.c_int
        self._f_gu = lib.slopesim_gravity_update
        self._f_gt = lib.slopesim_gravity_torque
        self._f_at = lib.slopesim_all_terms
        self._f_fd = lib.slopesim_forward_dynamics
        self._f_ik = lib.slopesim_inverse_kinematics

        vp, lg = ctypes.c_void_p, ctypes.c_long
        for name, n_in in (("gravity_swing_from_pitch_roll", 4), ("gravity_torque", 3),
                           ("all_terms", 4), ("forward_dynamics", 5)):
            fn = getattr(batch_lib, f"slopesim_{name}_batch")
            n_out = 3 if name == "all_terms" else 1
            fn.argtypes = [lg] + [vp, lg] * n_in + [vp] * n_out
            fn.restype = ctypes.c_int

        self.impl = "ctypes"
        if impl != "ctypes":
            try:
                ext = _extension()
            except (RuntimeError, OSError, ImportError):
                if impl == "ext":
                    raise
            else:
                self._ext = ext.Arm(
                    bytes(self._p), self.swing, float(params.g),
                    (self._G, self._Gt, self._D, self._h, self._Ga, self._qdd, self._qik),
                    (self._G_v, self._Gt_v, (self._D_v, self._h_v, self._Ga_v), self._qdd_v, self._qik_v),
                    functools.partial(_raise_status, lib.slopesim_status_string))
                # the extension's methods shadow the ctypes ones (same arguments, results, errors)
                for name in ("gravity_update", "gravity_torque", "all_terms", "forward_dynamics",
                             "inverse_kinematics"):
                    setattr(self, name, getattr(self._ext, name))
                self.impl = "ext"

    def __repr__(self):
        return f"FastArm(params={self.params.source!r}, swing={self.swing!r}, impl={self.impl!r})"

    # ------------------------------------------------------------------ errors
    def status_string(self, status):
        """The C library's description of a status code."""
        return self._lib.slopesim_status_string(int(status)).decode()

    def _raise(self, function, status):
        _raise_status(self._lib.slopesim_status_string, function, status)

    # ------------------------------------------------------------ one state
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
        try:
            self._q[:] = q
            a, b = _c_double(pitch), _c_double(roll)
        except (TypeError, ValueError):
            _input_error(q=q, pitch=pitch, roll=roll)
        st = self._f_gu(self._q, self._p, a, b, self._swing, self._g, self._G, None)
        if st:
            self._raise("slopesim_gravity_update", st)
        return self._G_v

    def gravity_torque(self, q, g_s):
        """G(q; g^S) for a given swing-frame gravity vector (3,) [m/s^2].

        Returns a (3,) view overwritten by the next ``gravity_torque`` call.
        """
        try:
            self._q[:] = q
            self._gs[:] = g_s
        except (TypeError, ValueError):
            _input_error(q=q, g_s=g_s)
        st = self._f_gt(self._q, self._p, self._gs, self._Gt)
        if st:
            self._raise("slopesim_gravity_torque", st)
        return self._Gt_v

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
        try:
            self._q[:] = q
            self._qd[:] = qd
            self._gs[:] = g_s
        except (TypeError, ValueError):
            _input_error(q=q, qd=qd, g_s=g_s)
        st = self._f_at(self._q, self._qd, self._p, self._gs, self._D, self._h, self._Ga)
        if st:
            self._raise("slopesim_all_terms", st)
        return self._D_v, self._h_v, self._Ga_v

    def forward_dynamics(self, q, qd, tau, g_s):
        """qdd = D^-1 (tau - h - G) [rad/s^2] at one state.

        Returns a (3,) view overwritten by the next ``forward_dynamics`` call.
        """
        try:
            self._q[:] = q
            self._qd[:] = qd
            self._tau[:] = tau
            self._gs[:] = g_s
        except (TypeError, ValueError):
            _input_error(q=q, qd=qd, tau=tau, g_s=g_s)
        st = self._f_fd(self._q, self._qd, self._tau, self._p, self._gs, self._qdd)
        if st:
            self._raise("slopesim_forward_dynamics", st)
        return self._qdd_v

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
        xb = self._x
        try:
            xb[0] = x
            xb[1] = z
            ph = _c_double(phi)
            br = BRANCHES[branch]
        except (TypeError, ValueError, KeyError):
            if branch not in BRANCHES:
                raise ValueError(f"branch: expected 'up' or 'down', got {branch!r}") from None
            _input_error(x=x, z=z, phi=phi)
        st = self._f_ik(xb, ph, self._p, br, self._qik)
        if st:
            self._raise("slopesim_inverse_kinematics", st)
        return self._qik_v

    # ------------------------------------------------------------ batches
    def _rows(self, name, x, n=None):
        a = np.ascontiguousarray(x, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] != 3 or (n is not None and a.shape[0] != n):
            want = f"({n}, 3)" if n is not None else "(N, 3)"
            raise ValueError(f"{name}: expected shape {want}, got {np.shape(x)}")
        return a

    def _per_sample(self, name, x, n):
        """A scalar (stride 0) or one value per sample (stride 1)."""
        a = np.asarray(x, dtype=np.float64)
        if a.ndim == 0:
            return a.reshape(1), 0
        a = np.ascontiguousarray(a)
        if a.shape != (n,):
            raise ValueError(f"{name}: expected a number or shape ({n},), got {np.shape(x)}")
        return a, 1

    def _g_s_rows(self, g_s, n):
        a = np.ascontiguousarray(g_s, dtype=np.float64)
        if a.ndim == 1 and a.shape == (3,):
            return a, 0
        return self._rows("g_s", a, n), 3

    def _call_batch(self, name, *args):
        st = getattr(self._batch, name)(*args)
        if st:
            self._raise(name, st)

    def gravity_swing_batch(self, pitch, roll):
        """g^S (N, 3) for N attitudes (pitch, roll: (N,) arrays or numbers) at this swing angle."""
        n = int(np.broadcast(np.asarray(pitch), np.asarray(roll)).size)
        pa, ps = self._per_sample("pitch", pitch, n)
        ra, rs = self._per_sample("roll", roll, n)
        sw, g = np.array([self.swing]), np.array([self.params.g])
        g_s = np.empty((n, 3))
        self._call_batch("slopesim_gravity_swing_from_pitch_roll_batch", n, pa.ctypes.data, ps,
                         ra.ctypes.data, rs, sw.ctypes.data, 0, g.ctypes.data, 0, g_s.ctypes.data)
        return g_s

    def _out(self, name, out, shape):
        if out is None:
            return np.empty(shape)
        if not (isinstance(out, np.ndarray) and out.dtype == np.float64 and out.shape == shape
                and out.flags.c_contiguous and out.flags.writeable):
            raise ValueError(f"{name}: expected a writeable C-contiguous float64 array of shape {shape}")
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
        G = self._out("out", out, (n, 3))
        gs = self._out("g_s", g_s, (n, 3))
        sw, g = np.array([self.swing]), np.array([self.params.g])
        self._call_batch("slopesim_gravity_swing_from_pitch_roll_batch", n, pa.ctypes.data, ps,
                         ra.ctypes.data, rs, sw.ctypes.data, 0, g.ctypes.data, 0, gs.ctypes.data)
        self._call_batch("slopesim_gravity_torque_batch", n, q.ctypes.data, 3, self.p.ctypes.data, 0,
                         gs.ctypes.data, 3, G.ctypes.data)
        return G

    def gravity_torque_batch(self, q, g_s, out=None):
        """G (N, 3) for N states; g_s one (3,) vector or one per sample (N, 3); ``out`` as above."""
        q = self._rows("q", q)
        n = q.shape[0]
        ga, gst = self._g_s_rows(g_s, n)
        G = self._out("out", out, (n, 3))
        self._call_batch("slopesim_gravity_torque_batch", n, q.ctypes.data, 3, self.p.ctypes.data, 0,
                         ga.ctypes.data, gst, G.ctypes.data)
        return G

    def all_terms_batch(self, q, qd, g_s, out=None):
        """(D (N, 3, 3), h (N, 3), G (N, 3)) for N states in one C call.

        ``out``, if given, is a tuple of three such arrays that receive the results.
        """
        q = self._rows("q", q)
        n = q.shape[0]
        qd = self._rows("qd", qd, n)
        ga, gst = self._g_s_rows(g_s, n)
        outs = (None, None, None) if out is None else tuple(out)
        D = self._out("out[0]", outs[0], (n, 3, 3))
        h = self._out("out[1]", outs[1], (n, 3))
        G = self._out("out[2]", outs[2], (n, 3))
        self._call_batch("slopesim_all_terms_batch", n, q.ctypes.data, 3, qd.ctypes.data, 3,
                         self.p.ctypes.data, 0, ga.ctypes.data, gst, D.ctypes.data, h.ctypes.data,
                         G.ctypes.data)
        return D, h, G  # D symmetric: column-major per sample reads the same row-major

    def forward_dynamics_batch(self, q, qd, tau, g_s, out=None):
        """qdd (N, 3) for N states in one C call; ``out`` as above."""
        q = self._rows("q", q)
        n = q.shape[0]
        qd = self._rows("qd", qd, n)
        tau = self._rows("tau", tau, n)
        ga, gst = self._g_s_rows(g_s, n)
        qdd = self._out("out", out, (n, 3))
        self._call_batch("slopesim_forward_dynamics_batch", n, q.ctypes.data, 3, qd.ctypes.data, 3,
                         tau.ctypes.data, 3, self.p.ctypes.data, 0, ga.ctypes.data, gst, qdd.ctypes.data)
        return qdd
