"""The generated tree: manifest integrity, strict C99 compile, byte-for-byte regeneration."""

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from slopesim.generated import c_include_dirs, c_library_sources, generated_dir

ROOT = Path(__file__).resolve().parent.parent
# what issue 10 promises of every shipped C file, under gcc and clang (Makefile CSTRICT)
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wmissing-prototypes", "-Wredundant-decls",
          "-Wshadow", "-Wstrict-prototypes", "-Werror"]
FLOAT = ["-Dcasadi_real=float", "-DSLOPESIM_REAL=float", "-Wdouble-promotion", "-Wfloat-conversion"]
INCLUDES = [f"-I{d}" for d in c_include_dirs()]
LIBRARY = {f.name: f for f in c_library_sources()}
COMPILERS = [c for c in ("gcc", "clang") if shutil.which(c)]


def test_manifest_hashes_match_files():
    gen = generated_dir()
    man = json.loads((gen / "manifest.json").read_text())
    on_disk = sorted(str(f.relative_to(gen)) for f in gen.rglob("*")
                     if f.is_file() and f.name != "manifest.json" and "__pycache__" not in f.parts)
    assert sorted(man["files"]) == on_disk
    for name, digest in man["files"].items():
        assert hashlib.sha256((gen / name).read_bytes()).hexdigest() == digest, name


# (-O2: the warnings that need the optimiser's analysis are on; compiling the SIMD units takes
# ~10 s per configuration, so one build per compiler and precision)
@pytest.mark.skipif(not COMPILERS, reason="neither gcc nor clang installed")
@pytest.mark.parametrize("cc", COMPILERS or ["gcc"])
@pytest.mark.parametrize("extra", [["-O2"], ["-O2", *FLOAT]])
def test_library_c_compiles_strictly(tmp_path, cc, extra):
    for name, src in LIBRARY.items():
        res = subprocess.run([cc, *STRICT, *extra, *INCLUDES, "-c", str(src), "-o", str(tmp_path / "x.o")],
                             capture_output=True, text=True)
        assert res.returncode == 0, f"{name}: {res.stderr}"
        assert res.stderr == "", name


# nm symbol types of writable storage: initialised data (D, d), BSS (B, b), common (C), small
# initialised / uninitialised data (G, g, S, s).  Read-only data (R, r) and code (T, t) are fine.
WRITABLE_NM_TYPES = frozenset("DdBbCGgSs")


def writable_symbols(src, workdir, extra=()):
    """Compile src strictly and return the (type, name) of every writable data/BSS symbol nm lists.

    -fno-pic: under the default -fPIE a const table of pointers goes to .data.rel.ro, which nm
    reports as 'd' although the program cannot write it; without PIC it is plain .rodata ('r'),
    so every symbol of a writable type is really mutable state.
    """
    obj = Path(workdir) / (Path(src).stem + ".o")
    res = subprocess.run(["gcc", *STRICT, *INCLUDES, "-fno-pic", *extra, "-c", str(src), "-o", str(obj)],
                         capture_output=True, text=True)
    assert res.returncode == 0 and res.stderr == "", res.stderr
    if obj.read_bytes()[:4] != b"\x7fELF":
        pytest.skip("nm symbol types are checked on ELF objects only")
    out = subprocess.run(["nm", str(obj)], capture_output=True, text=True, check=True).stdout
    syms = [line.split()[-2:] for line in out.splitlines() if len(line.split()) >= 2]
    return [(t, name) for t, name in syms if t in WRITABLE_NM_TYPES]


@pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")
@pytest.mark.skipif(shutil.which("nm") is None, reason="nm not installed")
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="nm symbol types checked on ELF (Linux) only")
@pytest.mark.parametrize("extra", [["-O0"], ["-O0", "-Dcasadi_real=float", "-DSLOPESIM_REAL=float"]])
@pytest.mark.parametrize("src", sorted(LIBRARY))
def test_library_has_no_mutable_static_state(tmp_path, src, extra):
    """The compiled objects define no writable data or BSS (a `static double buf[3];` used anywhere
    in the file, at file or function scope, shows up as 'b'; at -O0, where nothing unused is
    dropped)."""
    assert writable_symbols(LIBRARY[src], tmp_path, extra) == []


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
