"""Ways to call the generated C from Python, one state per call: which is fastest here?

Run: ``.venv/bin/python bench/ctypes_options.py`` (about 20 s; a C compiler
is needed).  Prints a Markdown table of ns per ``slopesim_gravity_update``
call (median of interleaved rounds, inputs cycling through 1024 random states),
used by docs/PERFORMANCE.md to choose the style of ``slopesim/fast.py``.
"""

import ctypes
import os
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from slopesim import ArmModel, default_params
from slopesim.cbuild import build_shared_library
from slopesim.fast import FastArm
from slopesim.generated import generated_dir

ROUNDS, CALLS, K = 9, 20000, 1024

# A shim taking q as three doubles, to compare with passing a buffer.
SHIM = r"""
#include "slopesim.h"
int shim_gravity_update_q3(double q1, double q2, double q3, const double *p, double pitch,
                           double roll, double swing, double g, double *G) {
  const double q[3] = {q1, q2, q3};
  return slopesim_gravity_update(q, p, pitch, roll, swing, g, G, 0);
}
"""


def build_shim(tmp):
    gen = generated_dir()
    src = Path(tmp) / "shim.c"
    src.write_text(SHIM)
    out = Path(tmp) / "libshim.so"
    cc = os.environ.get("CC", "cc")
    subprocess.run([*shlex.split(cc), "-std=c99", "-O3", "-fPIC", "-shared", f"-I{gen}", str(src),
                    str(gen / "slopesim.c"), str(gen / "slopesim_arm.c"), "-lm", "-o", str(out)], check=True)
    return str(out)


def main():
    prm = default_params()
    rng = np.random.default_rng(0)
    lim = prm.limits_array
    qn = list(rng.uniform(lim[:, 0], lim[:, 1], (K, 3)))   # (3,) numpy arrays, as a user has them
    qt = [tuple(q.tolist()) for q in qn]                      # the same as tuples of floats
    pitch, roll = rng.uniform(-0.3, 0.3, (2, K)).tolist()
    d, vp = ctypes.c_double, ctypes.c_void_p
    path = str(build_shared_library())
    p14 = (d * 14)(*prm.vector())
    G = (d * 3)()
    qb = (d * 3)()
    qb_np = np.frombuffer(qb)
    sw, g = d(0.0), d(prm.g)
    cases = {}

    arm = ArmModel(prm, backend="c")
    cases["ArmModel(backend='c'): gravity_vector + gravity_torque (validating, ndpointer)"] = (
        lambda q, a, b: arm.gravity_torque(q, arm.gravity_vector(a, b)), qn)

    nd = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
    f_nd = ctypes.CDLL(path).slopesim_gravity_update
    f_nd.argtypes = [nd, nd, d, d, d, d, nd, vp]
    p_np, G_np = prm.vector(), np.empty(3)
    cases["CDLL, argtypes ndpointer, q numpy"] = (
        lambda q, a, b: f_nd(q, p_np, a, b, 0.0, prm.g, G_np, None), qn)

    f_vp = ctypes.CDLL(path).slopesim_gravity_update
    f_vp.argtypes = [vp, vp, d, d, d, d, vp, vp]
    pa, Ga = ctypes.addressof(p14), ctypes.addressof(G)
    cases["CDLL, argtypes c_void_p/c_double, q numpy .ctypes.data"] = (
        lambda q, a, b: f_vp(q.ctypes.data, pa, a, b, 0.0, prm.g, Ga, None), qn)

    def vp_copy(q, a, b):
        qb[:] = q
        return f_vp(qb, pa, a, b, 0.0, prm.g, Ga, None)
    cases["CDLL, argtypes c_void_p/c_double, q copied into c_double*3"] = (vp_copy, qn)

    for cls in (ctypes.CDLL, ctypes.PyDLL):
        f_na = cls(path).slopesim_gravity_update  # no argtypes: every argument a ctypes object

        def no_argtypes(q, a, b, f=f_na):
            qb[:] = q
            return f(qb, p14, d(a), d(b), sw, g, G, None)
        cases[f"{cls.__name__}, no argtypes, c_double(x), q copied into c_double*3 (numpy q)"] = (no_argtypes, qn)
        if cls is ctypes.PyDLL:
            cases["PyDLL, no argtypes, c_double(x), q copied into c_double*3 (tuple q)"] = (no_argtypes, qt)

            def numpy_view_copy(q, a, b, f=f_na):
                qb_np[:] = q
                return f(qb, p14, d(a), d(b), sw, g, G, None)
            cases["PyDLL, no argtypes, q copied through a numpy view of the buffer"] = (numpy_view_copy, qn)

    with tempfile.TemporaryDirectory() as tmp:
        shim = ctypes.PyDLL(build_shim(tmp)).shim_gravity_update_q3
        shim.argtypes = [d, d, d, vp, d, d, d, d, vp]

        def q3(q, a, b):
            return shim(q[0], q[1], q[2], pa, a, b, 0.0, prm.g, Ga)
        cases["PyDLL, argtypes, q as 3 doubles (shim), tuple q"] = (q3, qt)

        fa_c = FastArm(prm, impl="ctypes")
        cases["FastArm(impl='ctypes').gravity_update, numpy q"] = (fa_c.gravity_update, qn)
        cases["FastArm(impl='ctypes').gravity_update, tuple q"] = (fa_c.gravity_update, qt)
        try:
            fa_e = FastArm(prm, impl="ext")
        except RuntimeError as exc:
            print(f"(FastArm extension unavailable: {exc})", file=sys.stderr)
        else:
            cases["FastArm(impl='ext').gravity_update, numpy q  [CPython extension]"] = (fa_e.gravity_update, qn)
            cases["FastArm(impl='ext').gravity_update, tuple q  [CPython extension]"] = (fa_e.gravity_update, qt)

        plans = {}
        for name, (fn, qs) in cases.items():
            calls = CALLS if "ArmModel" not in name else CALLS // 20
            args = [(qs[i % K], pitch[i % K], roll[i % K]) for i in range(calls)]
            for a in args[:100]:
                fn(*a)
            plans[name] = (fn, args, [])
        for _ in range(ROUNDS):
            for fn, args, t in plans.values():
                t0 = time.perf_counter_ns()
                for a in args:
                    fn(*a)
                t.append((time.perf_counter_ns() - t0) / len(args))
    print("| call style (slopesim_gravity_update, one state) | median | min |")
    print("|---|---:|---:|")
    for name, (_, _, t) in plans.items():
        print(f"| {name} | {np.median(t):.0f} ns | {min(t):.0f} ns |")


if __name__ == "__main__":
    main()
