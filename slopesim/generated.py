"""The generated artefacts shipped inside the package (``slopesim._generated``).

``make derive`` writes them to ``generated/`` in the source tree; the wheel
carries that folder as the package data of ``slopesim._generated``: the
``.casadi`` Functions, the generated C sources and headers, and the manifest.
The C library a controller embeds is those generated files plus the
hand-written API core shipped beside them (``slopesim/csrc/api``):
:func:`c_library_files` lists them all (``slopesim c-sources`` prints them,
``--copy DIR`` vendors them into one folder).
"""

import functools
import hashlib
import json
from pathlib import Path

from .params import PARAM_NAMES

__all__ = ["generated_dir", "c_api_dir", "c_library_files", "c_library_sources", "c_include_dirs",
           "C_GENERATED_SOURCES", "C_GENERATED_HEADERS", "C_API_SOURCES", "C_API_HEADERS", "manifest",
           "manifest_hash", "casadi_function", "casadi_function_names", "load_casadi_file",
           "CASADI_MIN_VERSION"]

#: The C library: generated kernels, tables and prototypes (generated/) ...
C_GENERATED_SOURCES = ("slopesim_arm.c", "slopesim_functions.c")
C_GENERATED_HEADERS = ("slopesim_arm.h", "slopesim_functions.h", "slopesim_layout.h", "slopesim_vkernels.h")
#: ... and the hand-written API core (slopesim/csrc/api/).  Compile every source;
#: include slopesim.h.
C_API_SOURCES = ("slopesim_api.c", "slopesim_rls.c", "ss_simd_sse2.c", "ss_simd_avx2.c", "ss_simd_avx512.c")
C_API_HEADERS = ("slopesim.h", "ss_core.h", "ss_simd.h", "ss_vmath.h")


@functools.lru_cache(maxsize=None)
def generated_dir():
    """The folder of the generated artefacts inside the installed package.

    Raises
    ------
    FileNotFoundError
        If the package is incomplete (no ``manifest.json``).
    """
    from . import _generated
    path = Path(next(iter(_generated.__path__))).resolve()
    if not (path / "manifest.json").is_file():
        raise FileNotFoundError(f"slopesim is incomplete: no manifest.json in {path} "
                                "(reinstall it; in a checkout run `make derive`)")
    return path


def c_api_dir():
    """The folder of the hand-written C API core (:data:`C_API_SOURCES`, :data:`C_API_HEADERS`)."""
    path = Path(__file__).resolve().parent / "csrc" / "api"
    if not (path / "slopesim.h").is_file():
        raise FileNotFoundError(f"slopesim is incomplete: no slopesim.h in {path} (reinstall it)")
    return path


def c_include_dirs():
    """The two folders to put on the include path when compiling the C library in place."""
    return [c_api_dir(), generated_dir()]


def c_library_sources():
    """Paths of every C source of the library (compile them all, e.g. ``cc -c``)."""
    return ([c_api_dir() / n for n in C_API_SOURCES] +
            [generated_dir() / n for n in C_GENERATED_SOURCES])


def c_library_files():
    """Paths of every C source and header of the library: what a C user vendors."""
    return (c_library_sources() + [c_api_dir() / n for n in C_API_HEADERS] +
            [generated_dir() / n for n in C_GENERATED_HEADERS])


@functools.lru_cache(maxsize=None)
def _load(path):
    data = json.loads((Path(path) / "manifest.json").read_text())
    if tuple(data["param_names"]) != PARAM_NAMES:
        raise RuntimeError(f"{path}/manifest.json: parameter layout {data['param_names']} "
                           f"does not match slopesim {list(PARAM_NAMES)}; run `make derive`")
    return data


def manifest():
    """The parsed manifest of the generated code."""
    return _load(str(generated_dir()))


def manifest_hash():
    """sha256 of manifest.json: identifies one exact generated tree."""
    return hashlib.sha256((generated_dir() / "manifest.json").read_bytes()).hexdigest()


def casadi_function_names():
    """Names of the shipped CasADi Functions (``slopesim_cg_*``), sorted."""
    return sorted(manifest()["functions"])


@functools.lru_cache(maxsize=None)
def casadi_function(name):
    """A shipped CasADi Function by name, e.g. ``'slopesim_cg_gravity_torque'``.

    They are SX Functions with the parameter vector as an input: differentiable
    (``jacobian``, ``Opti``) and embeddable like any CasADi Function.
    """
    names = casadi_function_names()
    if name not in names:
        raise ValueError(f"name: expected one of {', '.join(names)}, got {name!r}")
    return load_casadi_file(generated_dir() / "casadi" / f"{name}.casadi")


#: The oldest CasADi that reads the shipped .casadi files (serialisation format 9).
CASADI_MIN_VERSION = "3.8.2"


def load_casadi_file(path):
    """``casadi.Function.load`` with a clear error when the installed CasADi is too old."""
    import casadi as ca  # deferred: casadi import costs ~0.1 s
    try:
        return ca.Function.load(str(path))
    except RuntimeError as exc:
        if "DeSerialization" in str(exc) or "load_version" in str(exc):
            raise RuntimeError(f"{path}: the shipped CasADi Functions need casadi >= {CASADI_MIN_VERSION}, "
                               f"this is casadi {ca.__version__} (pip install -U casadi)") from None
        raise
