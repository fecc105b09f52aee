"""Shared fixtures: seeded RNG, the E20 model on each backend, the independent reference."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import reference  # noqa: E402  (the independent RNEA formulation)

from slopesim import ArmModel  # noqa: E402

_ROOT = str(Path(__file__).resolve().parent.parent)

# The Ctrl-C tests send SIGINT to `slopesim` subprocesses, as a terminal would. A runner started in
# the background by a shell without job control (`cmd &`, nohup) inherits SIGINT ignored, and an
# ignored disposition survives exec: every subprocess would then ignore the test's Ctrl-C. Restore
# Python's handler here so that the children start with the default disposition, as in a terminal.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


def import_derive(*names):
    """The modules ``derive.<name>`` of this checkout (skip without SymPy, a development dependency).

    The checkout is on sys.path only for the import: left there, it would put the checkout's
    slopesim ahead of the installed one in every process started later (Dask workers).
    """
    pytest.importorskip("sympy")
    import importlib
    sys.path.insert(0, _ROOT)
    try:
        return tuple(importlib.import_module(f"derive.{name}") for name in names)
    finally:
        sys.path.remove(_ROOT)


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)


@pytest.fixture(scope="session")
def arm_ref():
    return ArmModel(backend="reference")


@pytest.fixture(scope="session")
def arm_c():
    return ArmModel(backend="c")


@pytest.fixture(scope="session", params=["reference", "c"])
def arm(request):
    """The E20 model on each backend in turn."""
    return ArmModel(backend=request.param)


@pytest.fixture(scope="session")
def ref():
    return reference


def random_cases(rng, n):
    """n random (q, qd, qdd, p, g_s) cases: states within the joint limits, random parameters/attitudes."""
    q, qd, qdd = reference.random_states(rng, n)
    p = np.array([reference.random_params(rng, cn=True) for _ in range(n)])
    g_s = np.array([reference.random_gravity(rng) for _ in range(n)])
    return q, qd, qdd, p, g_s


def load_bench():
    """bench/run.py of the checkout as a module (it is tooling, not part of the package)."""
    import importlib.util
    path = Path(__file__).resolve().parent.parent / "bench" / "run.py"
    if not path.is_file():
        pytest.skip("bench/run.py is not here (not a source checkout)")
    spec = importlib.util.spec_from_file_location("slopesim_bench_run", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


#: What every shipped C file compiles under (Makefile CSTRICT).
C_STRICT = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wmissing-prototypes", "-Wredundant-decls",
            "-Wshadow", "-Wstrict-prototypes", "-Werror")


def c_compiler():
    """The C compiler command ($CC, else gcc, else cc) as a list, or None."""
    import os
    import shlex
    import shutil
    cc = shlex.split(os.environ.get("CC", "")) or None
    if cc and shutil.which(cc[0]):
        return cc
    for name in ("gcc", "cc"):
        if shutil.which(name):
            return [name]
    return None


@pytest.fixture(scope="session")
def c_library(tmp_path_factory):
    """The C library compiled once per session (C_STRICT, -O2): (compiler, include flags, objects).

    Building it takes ~12 s (the SIMD units dominate); the tests that link a C program against
    the library share this build.  Skips without a C compiler.
    """
    import subprocess
    from slopesim.generated import c_include_dirs, c_library_sources
    cc = c_compiler()
    if cc is None:
        pytest.skip("no C compiler (gcc or cc)")
    out = tmp_path_factory.mktemp("c_library")
    includes = [f"-I{d}" for d in c_include_dirs()]
    objects = []
    for src in c_library_sources():
        obj = out / (src.stem + ".o")
        proc = subprocess.run([*cc, *C_STRICT, "-O2", *includes, "-c", str(src), "-o", str(obj)],
                              capture_output=True, text=True)
        assert proc.returncode == 0, f"compiling {src.name} failed:\n{proc.stderr}"
        objects.append(str(obj))
    return cc, includes, objects


@pytest.fixture(scope="session")
def c_loop_exe(tmp_path_factory):
    """bench/c_loop.c built once per session (bench/run.py build_c_loop), or None (no compiler)."""
    bench = load_bench()
    try:
        return bench.build_c_loop(tmp_path_factory.mktemp("c_loop"))
    except RuntimeError:
        return None


def rel_err(a, b):
    """Max error of a vs reference b, relative to the reference's magnitude per sample."""
    a, b = np.asarray(a), np.asarray(b)
    axes = tuple(range(1, b.ndim)) if b.ndim > 1 else None
    scale = np.max(np.abs(b), axis=axes, keepdims=axes is not None)
    return float(np.max(np.abs(a - b) / np.maximum(scale, 1e-300)))


def interrupt_nth_write(monkeypatch, module, n):
    """Make the n-th atomic_write_bytes/_text of ``module`` raise KeyboardInterrupt (Ctrl-C midway
    through writing a result folder); ``monkeypatch.undo()`` restores them."""
    calls = {"n": 0}
    real = module.atomic_write_bytes

    def dies_midway(path, data):
        calls["n"] += 1
        if calls["n"] == n:
            raise KeyboardInterrupt
        real(path, data)
    monkeypatch.setattr(module, "atomic_write_bytes", dies_midway)
    monkeypatch.setattr(module, "atomic_write_text", lambda path, text: dies_midway(path, text.encode()))


def interrupt_slopesim(args, ready, tmp_path, timeout=120):
    """Start ``slopesim *args``, wait until its output shows ``ready``, send SIGINT; (exit code, stderr)."""
    out, err = tmp_path / "stdout.txt", tmp_path / "stderr.txt"
    with open(out, "w") as fo, open(err, "w") as fe:
        proc = subprocess.Popen([sys.executable, "-u", "-m", "slopesim", *args], stdout=fo, stderr=fe)
        t0 = time.monotonic()
        while ready not in out.read_text() + err.read_text():
            if proc.poll() is not None or time.monotonic() - t0 > timeout:
                proc.kill()
                pytest.fail(f"never got {ready!r}: {out.read_text()[-300:]} {err.read_text()[-300:]}")
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=60)
    text = err.read_text()
    out.unlink()
    err.unlink()
    return proc.returncode, text
