"""Compile the generated C into a shared library, cached by manifest hash.

The library is built with the system C compiler (``$CC`` or ``cc``) on first
use and kept in ``$SLOPESIM_CACHE`` (default ``~/.cache/slopesim``) under the
manifest hash, so a regenerated tree gets a fresh build and an unchanged one
is never rebuilt.  The build goes to a temporary name and is renamed into
place, so concurrent or interrupted builds never leave a broken library.
"""

import hashlib
import os
import shlex
import subprocess
import tempfile
from pathlib import Path

from .generated import generated_dir, manifest_hash

__all__ = ["CFLAGS", "SOURCES", "build_shared_library", "cache_dir"]

CFLAGS = ("-std=c99", "-O3", "-fPIC", "-Wall", "-Wextra", "-Werror", "-pedantic")
SOURCES = ("slopesim_arm.c", "slopesim.c")


def cache_dir():
    """Root of the build cache."""
    return Path(os.environ.get("SLOPESIM_CACHE", Path.home() / ".cache" / "slopesim"))


def build_shared_library():
    """Path of the compiled library for the current generated/ tree (built if missing)."""
    cc = os.environ.get("CC", "cc")
    key = hashlib.sha256((manifest_hash() + cc + " ".join(CFLAGS)).encode()).hexdigest()[:20]
    out = cache_dir() / key / "libslopesim_arm.so"
    if out.is_file():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    gen = generated_dir()
    fd, tmp = tempfile.mkstemp(suffix=".so", dir=out.parent)
    os.close(fd)
    cmd = [*shlex.split(cc), *CFLAGS, "-shared", "-o", tmp, *(str(gen / s) for s in SOURCES), "-lm"]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
    except FileNotFoundError:
        os.unlink(tmp)
        raise RuntimeError(f"C compiler {cc!r} not found: install gcc or set CC, "
                           "or use backend='casadi'") from None
    if proc.returncode != 0:
        os.unlink(tmp)
        raise RuntimeError(f"compiling the generated C failed:\n$ {' '.join(cmd)}\n{proc.stderr}")
    os.replace(tmp, out)
    return out
