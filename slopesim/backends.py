"""Two interchangeable evaluators of the generated functions.

``casadi``: the saved CasADi Functions (``generated/casadi/*.casadi``), batched
with ``Function.map``.  ``c``: the generated C, compiled on first use
(:mod:`slopesim.cbuild`) and called through ctypes with explicit argtypes;
one C call loops over the whole batch.

Both evaluate ``name`` on a batch: every input is an (N_i, nnz) float array
with N_i either N or 1 (broadcast), matrices flattened column-major; the
result is a list of (N, nnz) arrays.
"""

import ctypes
import functools

import numpy as np

from .generated import generated_dir, manifest

__all__ = ["BACKENDS", "CasadiBackend", "CBackend", "get_backend"]


def _nnz(shape):
    return int(shape[0]) * int(shape[1])


class _Backend:
    name = ""

    def __init__(self):
        # read once: evaluate() sits on hot paths (ODE right-hand sides)
        self._signatures = {
            fname: ([tuple(s) for _, s in info["inputs"]], [tuple(s) for _, s in info["outputs"]])
            for fname, info in manifest()["functions"].items()}

    def signature(self, fname):
        """(input shapes, output shapes) of a generated function, from the manifest."""
        try:
            return self._signatures[fname]
        except KeyError:
            raise KeyError(f"no generated function {fname!r}") from None


class CasadiBackend(_Backend):
    """Evaluate the saved CasADi Functions (no compiler needed)."""

    name = "casadi"

    def __init__(self):
        super().__init__()
        self._gen = generated_dir()

    @functools.lru_cache(maxsize=None)
    def _function(self, fname):
        import casadi as ca  # deferred: casadi import costs ~0.1 s
        return ca.Function.load(str(self._gen / "casadi" / f"{fname}.casadi"))

    @functools.lru_cache(maxsize=64)
    def _mapped(self, fname, n):
        return self._function(fname).map(n)

    def evaluate(self, fname, inputs, n):
        ins, outs = self.signature(fname)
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
        return out


class CBackend(_Backend):
    """Evaluate the generated C through a cached shared library.

    Each call is one ``slopesim_<name>_batch`` of the public C API
    (``generated/slopesim.h``); an input given once for the whole batch is
    passed with stride 0 instead of being copied N times.
    """

    name = "c"

    def __init__(self):
        super().__init__()
        from .cbuild import build_shared_library
        self.library_path = build_shared_library()
        self._lib = ctypes.CDLL(str(self.library_path))
        self._lib.slopesim_status_string.argtypes = [ctypes.c_int]
        self._lib.slopesim_status_string.restype = ctypes.c_char_p
        self._fns = {}
        arr = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
        for fname, info in manifest()["functions"].items():
            ins, outs = self.signature(fname)
            fn = getattr(self._lib, f"{info['c_api']}_batch")
            fn.argtypes = ([ctypes.c_long] + [arr, ctypes.c_long] * len(ins) + [arr] * len(outs))
            fn.restype = ctypes.c_int
            self._fns[fname] = fn

    def status_string(self, status):
        """The C library's description of a status code."""
        return self._lib.slopesim_status_string(int(status)).decode()

    def evaluate(self, fname, inputs, n):
        ins, outs = self.signature(fname)
        args = []
        for x in inputs:
            args += [x, x.shape[1] if x.shape[0] == n else 0]
        res = [np.empty((n, _nnz(s))) for s in outs]
        status = self._fns[fname](n, *args, *res)
        if status:
            raise RuntimeError(f"{fname}: generated C returned status {status} "
                               f"({self.status_string(status)})")
        return res


BACKENDS = {"casadi": CasadiBackend, "c": CBackend}


@functools.lru_cache(maxsize=None)
def get_backend(name):
    """A (shared, cached) backend instance by name: 'casadi' or 'c'."""
    if name not in BACKENDS:
        raise ValueError(f"backend: expected one of {', '.join(repr(b) for b in BACKENDS)}, got {name!r}")
    return BACKENDS[name]()
