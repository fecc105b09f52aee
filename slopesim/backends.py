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
    """Evaluate the generated C through a cached shared library."""

    name = "c"

    def __init__(self):
        super().__init__()
        from .cbuild import build_shared_library
        self.library_path = build_shared_library()
        self._lib = ctypes.CDLL(str(self.library_path))
        self._fns = {}
        arr = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
        for fname in manifest()["functions"]:
            ins, outs = self.signature(fname)
            fn = getattr(self._lib, f"{fname}_batch")
            fn.argtypes = [ctypes.c_long] + [arr] * (len(ins) + len(outs))
            fn.restype = ctypes.c_int
            self._fns[fname] = fn

    def evaluate(self, fname, inputs, n):
        ins, outs = self.signature(fname)
        args = [x if x.shape[0] == n else np.ascontiguousarray(np.broadcast_to(x, (n, x.shape[1])))
                for x in inputs]
        res = [np.empty((n, _nnz(s))) for s in outs]
        flag = self._fns[fname](n, *args, *res)
        if flag:
            raise RuntimeError(f"{fname}: generated C returned error code {flag}")
        return res


BACKENDS = {"casadi": CasadiBackend, "c": CBackend}


@functools.lru_cache(maxsize=None)
def get_backend(name):
    """A (shared, cached) backend instance by name: 'casadi' or 'c'."""
    if name not in BACKENDS:
        raise ValueError(f"backend: expected one of {', '.join(repr(b) for b in BACKENDS)}, got {name!r}")
    return BACKENDS[name]()
