"""The generated tree: manifest integrity, strict C99 compile, byte-for-byte regeneration."""

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from slopesim.generated import generated_dir

ROOT = Path(__file__).resolve().parent.parent
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]


def test_manifest_hashes_match_files():
    gen = generated_dir()
    man = json.loads((gen / "manifest.json").read_text())
    on_disk = sorted(str(f.relative_to(gen)) for f in gen.rglob("*")
                     if f.is_file() and f.name != "manifest.json" and "__pycache__" not in f.parts)
    assert sorted(man["files"]) == on_disk
    for name, digest in man["files"].items():
        assert hashlib.sha256((gen / name).read_bytes()).hexdigest() == digest, name


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.parametrize("extra", [["-O0"], ["-O2"], ["-O2", "-Dcasadi_real=float", "-DSLOPESIM_REAL=float"]])
def test_generated_c_compiles_strictly(tmp_path, extra):
    gen = generated_dir()
    for src in ("slopesim_arm.c", "slopesim.c"):
        res = subprocess.run(["gcc", *STRICT, *extra, "-c", str(gen / src), "-o", str(tmp_path / "x.o")],
                             capture_output=True, text=True)
        assert res.returncode == 0, res.stderr
        assert res.stderr == ""


def test_generated_code_has_no_mutable_static_state():
    src = "\n".join((generated_dir() / f).read_text() for f in ("slopesim_arm.c", "slopesim.c"))
    for line in src.splitlines():
        if line.startswith("static ") and "(" not in line:
            assert line.startswith("static const"), line


def test_derive_is_byte_for_byte_reproducible(tmp_path):
    pytest.importorskip("sympy")
    res = subprocess.run([sys.executable, "-m", "derive", str(tmp_path)], cwd=ROOT,
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    gen = generated_dir()
    files = sorted(str(f.relative_to(tmp_path)) for f in tmp_path.rglob("*") if f.is_file())
    assert files == sorted(str(f.relative_to(gen)) for f in gen.rglob("*")
                           if f.is_file() and "__pycache__" not in f.parts)
    for name in files:
        assert (tmp_path / name).read_bytes() == (gen / name).read_bytes(), f"{name} differs: run make derive"
