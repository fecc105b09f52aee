"""The two evaluators of the generated functions, chosen by ``backend=`` everywhere.

``'c'`` (default): the generated C compiled into the package's native module
(:mod:`slopesim.native`); one C call loops over a whole batch.
``'reference'``: the shipped CasADi Functions (``slopesim_cg_*.casadi``),
batched with ``Function.map``; the independent twin the C is tested against.

Both evaluate ``name`` on a batch: every input is an (N_i, nnz) float array
with N_i either N or 1 (broadcast), matrices flattened column-major; the
result is a list of (N, nnz) arrays.  The same ``backend`` switch chooses the
Monte Carlo and computed-torque engines (:mod:`slopesim.montecarlo`,
:mod:`slopesim.tracking`).
"""

import functools

import numpy as np

from .generated import generated_dir, load_casadi_file, manifest
from .params import PARAM_NAMES, SWING_PARAM_NAMES

__all__ = ["BACKENDS", "CBackend", "ReferenceBackend", "check_backend", "get_backend"]

#: Values of every ``backend=`` argument: the compiled C, and its reference twin.
BACKENDS = ("c", "reference")


def check_backend(backend):
    """``backend`` itself if it is one of :data:`BACKENDS`, else a ValueError naming them."""
    if backend not in BACKENDS:
        raise ValueError(f"backend: expected one of {', '.join(map(repr, BACKENDS))}, got {backend!r}")
    return backend


def _nnz(shape):
    return int(shape[0]) * int(shape[1])


class _Backend:
    name = ""

    def __init__(self):
        # read once: evaluate() sits on hot paths (ODE right-hand sides)
        functions = manifest()["functions"]
        self._signatures = {
            fname: ([tuple(s) for _, s in info["inputs"]], [tuple(s) for _, s in info["outputs"]])
            for fname, info in functions.items()}
        # the public C API name of each generated function, e.g. 'slopesim_gravity_torque'
        self._c_api = {fname: info["c_api"] for fname, info in functions.items()}

    def signature(self, fname):
        """(input shapes, output shapes) of a generated function, from the manifest."""
        try:
            return self._signatures[fname]
        except KeyError:
            raise KeyError(f"no generated function {fname!r}") from None


# The parameter ranges of the C API (slopesim_check_params, slopesim/csrc/api/ss_core.h): masses and
# lengths > 0, inertias >= 0, by index of the runtime parameter vector.
_POSITIVE = [PARAM_NAMES.index(k) for k in ("m1", "m2", "m3", "L1", "L2", "L3")]
_NONNEGATIVE = [PARAM_NAMES.index(k) for k in ("I1", "I2", "I3")]
# ... and of the swing-model parameters ps (ss_swing_ranges_ok): every inertia and the swing body's
# mass >= 0 (its CoM, ps[7:9], any finite value).
_PS_NONNEGATIVE = [SWING_PARAM_NAMES.index(k) for k in ("ia1", "ia2", "ia3", "it1", "it2", "it3", "m0", "I0")]
_E_PARAM, _E_RESULT = 3, 4   # enum slopesim_status


class ReferenceBackend(_Backend):
    """Evaluate the shipped CasADi Functions (the reference twin of the C).

    It keeps the C API's contract: a parameter vector out of range is
    ``SLOPESIM_E_PARAM`` and a non-finite result ``SLOPESIM_E_RESULT``, raised
    as :class:`slopesim.native.SlopesimError` naming the same function.
    (Non-finite inputs never get here: :class:`~slopesim.ArmModel` rejects them.)
    """

    name = "reference"

    def __init__(self):
        super().__init__()
        self._gen = generated_dir()
        self._p_index = {fname: [n for n, _ in info["inputs"]].index("p")
                         for fname, info in manifest()["functions"].items()
                         if "p" in [n for n, _ in info["inputs"]]}
        self._ps_index = {fname: [n for n, _ in info["inputs"]].index("ps")
                          for fname, info in manifest()["functions"].items()
                          if "ps" in [n for n, _ in info["inputs"]]}

    @functools.lru_cache(maxsize=None)
    def _function(self, fname):
        return load_casadi_file(self._gen / "casadi" / f"{fname}.casadi")

    @functools.lru_cache(maxsize=64)
    def _mapped(self, fname, n):
        return self._function(fname).map(n)

    def evaluate(self, fname, inputs, n):
        from .native import SlopesimError
        ins, outs = self.signature(fname)
        k = self._p_index.get(fname)
        if k is not None:
            p = inputs[k]
            if not ((p[:, _POSITIVE] > 0).all() and (p[:, _NONNEGATIVE] >= 0).all()):
                raise SlopesimError(self._c_api[fname], _E_PARAM)
        k = self._ps_index.get(fname)
        if k is not None and not (inputs[k][:, _PS_NONNEGATIVE] >= 0).all():
            raise SlopesimError(self._c_api[fname], _E_PARAM)
        f = self._function(fname) if n == 1 else self._mapped(fname, n)
        args = []
        for x, (r, c) in zip(inputs, ins):
            m = x.shape[0]  # 1 (broadcast) or n
            args.append(x.reshape(m * c, r).T)
        res = f(*args)
        if not isinstance(res, (list, tuple)):
            res = [res]
        out = []
        for y, (r, c) in zip(res, outs):
            a = np.asarray(y, dtype=float).reshape(r, n * c)
            out.append(np.ascontiguousarray(a.T.reshape(n, r * c)))
        if not all(np.isfinite(y).all() for y in out):
            raise SlopesimError(self._c_api[fname], _E_RESULT)
        return out


class CBackend(_Backend):
    """Evaluate the generated C of the native module.

    Each call is one ``slopesim_<name>_batch`` of the public C API
    (``slopesim/csrc/api/slopesim.h``); an input given once for the whole batch is
    passed with stride 0 instead of being copied N times.  A non-zero status
    raises :class:`slopesim.native.SlopesimError`.
    """

    name = "c"

    def __init__(self):
        super().__init__()
        from . import native
        self._native = native

    def status_string(self, status):
        """The C library's description of a status code."""
        return self._native.status_string(int(status))

    def evaluate(self, fname, inputs, n):
        ins, outs = self.signature(fname)
        strides = tuple(x.shape[1] if x.shape[0] == n else 0 for x in inputs)
        res = [np.empty((n, _nnz(s))) for s in outs]
        c_api = self._c_api[fname]
        status = self._native.batch(c_api.removeprefix("slopesim_"), n, tuple(inputs), strides, tuple(res))
        self._native.raise_for_status(c_api, status)
        return res


_CLASSES = {"c": CBackend, "reference": ReferenceBackend}


@functools.lru_cache(maxsize=None)
def get_backend(name):
    """A (shared, cached) evaluator by name: ``'c'`` or ``'reference'``."""
    return _CLASSES[check_backend(name)]()
