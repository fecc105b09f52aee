"""Compile the generated C (and the simulation kernels) into shared libraries, cached by hash.

Two libraries, each built with the system C compiler (``$CC`` or ``cc``) on
first use and kept in ``$SLOPESIM_CACHE`` (default ``~/.cache/slopesim``):

- :func:`build_shared_library`: the generated model code (``generated/``),
  keyed by the manifest hash; used by the ``'c'`` backend;
- :func:`build_sim_library`: the same generated code plus the kernels of
  ``slopesim/csrc/`` (the closed-loop computed-torque simulation with its RK45
  port, the Monte Carlo evaluation and bootstrap order statistics), keyed by
  the manifest hash and the kernel sources; :func:`sim_library` loads it with
  every ctypes signature declared.

A regenerated tree or an edited kernel gets a fresh build, an unchanged one is
never rebuilt.  Builds go to a temporary name and are renamed into place, so
concurrent or interrupted builds never leave a broken library.
"""

import ctypes
import functools
import hashlib
import os
import shlex
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from .generated import generated_dir, manifest_hash

__all__ = ["CFLAGS", "SOURCES", "SIM_SOURCES", "SIM_CFLAGS", "build_shared_library", "compile_cached",
           "build_sim_library", "sim_library", "sim_status_string", "cache_dir", "csrc_dir"]

CFLAGS = ("-std=c99", "-O3", "-fPIC", "-fno-semantic-interposition", "-Wall", "-Wextra", "-Werror", "-pedantic")
SOURCES = ("slopesim_arm.c", "slopesim.c")
SIM_SOURCES = ("ctc_sim.c", "mc_kernels.c")
SIM_HEADERS = ("ctc_sim.h", "mc_kernels.h")
# The kernels mirror NumPy/SciPy expressions operation by operation: no contraction into FMAs.
SIM_CFLAGS = ("-ffp-contract=off",)


def cache_dir():
    """Root of the build cache."""
    return Path(os.environ.get("SLOPESIM_CACHE", Path.home() / ".cache" / "slopesim"))


def csrc_dir():
    """The folder of the simulation kernels' C sources (``slopesim/csrc``)."""
    return Path(__file__).resolve().parent / "csrc"


def compile_cached(name, sources, flags, key_material, what="the generated C", shared=True):
    """Build ``name`` from ``sources`` unless a cached build with the same key exists.

    The cache key covers ``key_material`` (the caller's description of the
    sources), the compiler (``$CC``, default ``cc``) and ``flags``.  The build
    goes to a temporary name in the cache folder and is renamed into place, so
    concurrent or interrupted builds never leave a broken file.

    Parameters
    ----------
    name : str
        File name of the product (a shared library, or an executable with
        ``shared=False``).
    sources : sequence of path
        C sources to compile and link in one command (with ``-lm``).
    flags : sequence of str
        Compiler flags.
    key_material : str
        Identifies the sources' content (e.g. the manifest hash plus a digest).
    what : str
        What is being built, for error messages.
    shared : bool
        Link with ``-shared`` (default) or as an executable.

    Returns
    -------
    pathlib.Path
        The cached product.

    Raises
    ------
    RuntimeError
        No C compiler, or the build failed (the message carries the command
        and the compiler's output).
    """
    cc = os.environ.get("CC", "cc")
    key = hashlib.sha256((key_material + cc + " ".join(flags)).encode()).hexdigest()[:20]
    out = cache_dir() / key / name
    if out.is_file():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=Path(name).suffix, dir=out.parent)
    os.close(fd)
    cmd = [*shlex.split(cc), *flags, *(["-shared"] if shared else []), "-o", tmp,
           *(str(s) for s in sources), "-lm"]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
    except FileNotFoundError:
        os.unlink(tmp)
        raise RuntimeError(f"C compiler {cc!r} not found: install gcc or set CC") from None
    if proc.returncode != 0:
        os.unlink(tmp)
        raise RuntimeError(f"compiling {what} failed:\n$ {shlex.join(cmd)}\n{proc.stderr}")
    if not shared:
        os.chmod(tmp, 0o755)
    os.replace(tmp, out)
    return out


def build_shared_library():
    """Path of the compiled library for the current generated/ tree (built if missing)."""
    gen = generated_dir()
    return compile_cached("libslopesim_arm.so", [gen / s for s in SOURCES], CFLAGS, manifest_hash())


def build_sim_library():
    """Path of the generated code + ``slopesim/csrc`` kernels library (built if missing)."""
    gen, src = generated_dir(), csrc_dir()
    digest = hashlib.sha256()
    for f in (*SIM_SOURCES, *SIM_HEADERS):
        digest.update(f.encode() + b"\0" + (src / f).read_bytes())
    flags = (*CFLAGS, *SIM_CFLAGS, f"-I{gen}", f"-I{src}")
    return compile_cached("libslopesim_sim.so",
                    [*(gen / s for s in SOURCES), *(src / s for s in SIM_SOURCES)],
                    flags, manifest_hash() + digest.hexdigest(),
                    "the generated C with the slopesim/csrc kernels")


def _f64():
    return np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")


@functools.lru_cache(maxsize=None)
def sim_library():
    """The kernels library loaded through ctypes, every function's argtypes and restype declared.

    Raises
    ------
    RuntimeError
        No C compiler, or the build failed.
    """
    lib = ctypes.CDLL(str(build_sim_library()))
    f64, c_long, c_double = _f64(), ctypes.c_long, ctypes.c_double
    i32 = np.ctypeslib.ndpointer(dtype=np.int32, flags="C_CONTIGUOUS")
    longs = np.ctypeslib.ndpointer(dtype=np.dtype(ctypes.c_long), flags="C_CONTIGUOUS")
    lib.slopesim_sim_status_string.argtypes = [ctypes.c_int]
    lib.slopesim_sim_status_string.restype = ctypes.c_char_p
    lib.slopesim_ctc_simulate.argtypes = [
        f64, f64, c_double,                 # q_start, q_end, T
        f64, f64,                           # Kp, Kd (row-major)
        f64, f64, f64, f64,                 # p_model, g_model, p_plant, g_plant
        c_double, c_double, f64,            # t0, t_final, y0
        c_double, c_double, c_double,       # rtol, atol, max_step
        c_long, f64, f64,                   # n_eval, t_eval, y_eval
        c_long, f64, longs]                 # max_record, t_steps, stats
    lib.slopesim_ctc_simulate.restype = ctypes.c_int
    lib.slopesim_mc_evaluate.argtypes = [
        c_long, f64, f64, f64, c_long, f64,  # n, q, p_model, p, p_stride, g_s
        f64, f64, f64, f64,                  # cos_a, sin_a, cos_b, sin_b
        f64, f64, f64, f64, f64]             # G_model, world_model, G_true, world_true, X
    lib.slopesim_mc_evaluate.restype = ctypes.c_int
    lib.slopesim_order_stats_work.argtypes = [c_long]
    lib.slopesim_order_stats_work.restype = c_long
    lib.slopesim_order_stats_i32.argtypes = [c_long, c_long, i32, c_long, c_long, i32, i32, i32,
                                             c_long]
    lib.slopesim_order_stats_i32.restype = ctypes.c_int
    return lib


def sim_status_string(status):
    """The kernels library's description of a status code."""
    return sim_library().slopesim_sim_status_string(int(status)).decode()
