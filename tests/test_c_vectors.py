"""The C unit tests' reference vectors are current, and the C unit tests pass.

tests/c/reference_vectors.h (the project's CasADi/Python side) and
tests/c/rnea_vectors.h (the independent Newton-Euler reference, tests/reference.py)
are committed (so `make c-test` needs no Python); each must be byte-identical to
what tests/c/export_vectors.py writes from the current generated/ code and
tests/reference.py.  If gcc (or cc) is present, tests/c/test_api.c is
also compiled (the strict flags of `make c-test`, no sanitizers) and run, so
the pytest suite covers the C API too.  The full C suite (sanitizers, fuzz,
float accuracy, valgrind) is `make c-test`.
"""

import difflib
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest


RECORDED_NUMPY = "2.4."   # the committed vectors were exported with this NumPy
ROOT = Path(__file__).resolve().parent.parent
C_DIR = ROOT / "tests" / "c"
HEADERS = ("reference_vectors.h", "rnea_vectors.h")   # written by export_vectors.py --out, --out-rnea
CSTRICT = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wmissing-prototypes", "-Wredundant-decls",
           "-Wshadow", "-Wstrict-prototypes", "-Werror")


def _export(outdir, env=None):
    """Run export_vectors.py into outdir; {header name: bytes}."""
    out, out_rnea = (outdir / name for name in HEADERS)
    subprocess.run([sys.executable, str(C_DIR / "export_vectors.py"), "--out", str(out), "--out-rnea", str(out_rnea)],
                   check=True, cwd=ROOT, capture_output=True, text=True, env=env)
    return {name: (outdir / name).read_bytes() for name in HEADERS}


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    return _export(tmp_path_factory.mktemp("vectors"), env={**os.environ, "PYTHONHASHSEED": "0"})


@pytest.mark.parametrize("name", HEADERS)
def test_reference_vectors_are_current(exported, name):
    new, old = exported[name], (C_DIR / name).read_bytes()
    if new != old and not np.__version__.startswith(RECORDED_NUMPY):
        # another NumPy rounds some references (the Python IK, g^S, the Newton-Euler recursion)
        # differently in the last bits: only a change beyond rounding means a stale file
        assert _max_rel_change(old, new) < 1e-12, f"tests/c/{name} is stale"
        return
    if new != old:
        diff = "".join(list(difflib.unified_diff(
            old.decode().splitlines(keepends=True), new.decode().splitlines(keepends=True),
            f"tests/c/{name} (committed)", "export_vectors.py (now)", n=1))[:40])
        pytest.fail(f"tests/c/{name} is stale: run "
                    "`.venv/bin/python tests/c/export_vectors.py` and commit it "
                    f"(largest relative change of a number: {_max_rel_change(old, new):.3g}; "
                    "~1e-16 would mean a different libm, not a stale file)\n" + diff)


def _max_rel_change(old, new):
    num = re.compile(rb"-?\d+(?:\.\d*)?(?:e[-+]\d+)?")
    a, b = num.findall(old), num.findall(new)
    if len(a) != len(b):
        return float("inf")
    return max((abs(float(x) - float(y)) / max(abs(float(y)), 1e-300) for x, y in zip(a, b)), default=0.0)


def test_reference_vectors_are_deterministic(tmp_path, exported):
    # a second run with another hash seed writes the same bytes
    (tmp_path / "v").mkdir()
    again = _export(tmp_path / "v", env={**os.environ, "PYTHONHASHSEED": "1"})
    assert again == exported




@pytest.mark.parametrize("name", ["test_api", "test_rls"])
def test_c_unit_tests(tmp_path, c_library, name):
    """tests/c/test_api.c (the public API against the reference vectors) and tests/c/test_rls.c
    (the online gravity identification, slopesim_rls.c), double build."""
    cc, includes, objects = c_library
    exe = tmp_path / name
    cmd = [*cc, *CSTRICT, "-O1", *includes, "-I", str(C_DIR), str(C_DIR / f"{name}.c"), *objects,
           "-lm", "-o", str(exe)]
    build = subprocess.run(cmd, capture_output=True, text=True)
    assert build.returncode == 0, f"compiling tests/c/{name}.c failed:\n{build.stderr}"
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, f"tests/c/{name}.c failed:\n{run.stdout}\n{run.stderr}"
    assert " 0 failed" in run.stdout.splitlines()[-1]


def test_online_gravity_id_example(tmp_path, c_library):
    """examples/c/online_gravity_id.c builds strictly and its RLS estimate converges."""
    cc, includes, objects = c_library
    exe = tmp_path / "online_gravity_id"
    cmd = [*cc, *CSTRICT, "-O2", *includes, str(ROOT / "examples" / "c" / "online_gravity_id.c"), *objects,
           "-lm", "-o", str(exe)]
    build = subprocess.run(cmd, capture_output=True, text=True)
    assert build.returncode == 0 and build.stderr == "", build.stderr
    for args in ([], ["--quick"]):
        run = subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stdout + run.stderr
        assert "online_gravity_id: converged" in run.stdout.splitlines()[-1]
    bad = subprocess.run([str(exe), "--bogus"], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "usage" in bad.stderr
