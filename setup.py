"""Build of slopesim's one native extension, ``slopesim._native`` (metadata: pyproject.toml).

It is compiled from the generated C (``generated/``), the simulation kernels and the
extension glue (``slopesim/csrc/``).  After ``make derive`` or an edit in ``slopesim/csrc/``,
rebuild it in an editable checkout with ``make native`` (or ``pip install -e .`` again).
"""

import os
import sys
import warnings
from pathlib import Path

import numpy
from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

try:
    # The editable install of a checkout maps slopesim._generated to generated/ through a meta
    # path finder, and setuptools then notes that folders named like the package in the working
    # directory may shadow it: here that folder *is* the package, so the note only adds noise.
    from setuptools.warnings import InformationOnly
    warnings.filterwarnings("ignore", message="Editable installation", category=InformationOnly)
except ImportError:  # pragma: no cover - older setuptools (the build requires >= 77)
    pass

# The C library (its hand-written API core in slopesim/csrc/api, its derived kernels and
# tables in generated/; slopesim.generated lists the same files) and the extension's own C.
LIBRARY_SOURCES = [
    "slopesim/csrc/api/slopesim_api.c",
    "slopesim/csrc/api/slopesim_rls.c",
    "slopesim/csrc/api/ss_simd_sse2.c",
    "slopesim/csrc/api/ss_simd_avx2.c",
    "slopesim/csrc/api/ss_simd_avx512.c",
    "generated/slopesim_arm.c",
    "generated/slopesim_functions.c",
]
SOURCES = [
    "slopesim/csrc/native.c",
    "slopesim/csrc/ctc_sim.c",
    "slopesim/csrc/mc_kernels.c",
    "slopesim/csrc/mc_sampling.c",
    *LIBRARY_SOURCES,
]
DEPENDS = sorted(str(p) for d in ("generated", "slopesim/csrc", "slopesim/csrc/api")
                 for p in Path(d).glob("*.h"))

# The Monte Carlo samples are drawn in C with NumPy's own distribution functions (its static
# library npyrandom, shipped in numpy/random/lib with its headers under numpy.get_include()),
# over the bit generators of numpy.random.Generator objects: the same streams as
# Generator.uniform / standard_normal.  Only the bitgen_t struct is shared at run time, so the
# module built with a newer NumPy runs with any numpy >= 1.26.
NUMPY_INCLUDE = numpy.get_include()
NPYRANDOM_LIB = os.path.join(os.path.dirname(numpy.__file__), "random", "lib")
# its functions stay local to the module (direct calls, nothing exported but PyInit__native)
NPYRANDOM_LINK_ARGS = ["-Wl,--exclude-libs,libnpyrandom.a"] if sys.platform.startswith("linux") else []

# The kernels mirror NumPy/SciPy expressions operation by operation: no contraction
# into FMAs, no fast-math (the C API relies on IEEE NaN semantics).
UNIX_FLAGS = ["-std=c99", "-O3", "-ffp-contract=off", "-fvisibility=hidden"]
MSVC_FLAGS = ["/O2", "/fp:precise"]


class BuildExt(build_ext):
    """Compiler-specific flags (gcc/clang or MSVC)."""

    def build_extensions(self):
        flags = MSVC_FLAGS if self.compiler.compiler_type == "msvc" else UNIX_FLAGS
        for ext in self.extensions:
            ext.extra_compile_args = flags
        super().build_extensions()


setup(
    ext_modules=[Extension("slopesim._native", sources=SOURCES, depends=DEPENDS,
                           include_dirs=["slopesim/csrc/api", "generated", "slopesim/csrc", NUMPY_INCLUDE],
                           library_dirs=[NPYRANDOM_LIB],
                           libraries=["npyrandom"],
                           extra_link_args=NPYRANDOM_LINK_ARGS)],
    cmdclass={"build_ext": BuildExt},
)
