#!/usr/bin/env bash
# The installed wheel is the product: build the sdist and, from it, the wheel; check what the
# wheel holds; install it into a fresh venv and use it as a new user would -- from a folder
# outside the clone, with no C compiler reachable (PATH without cc/gcc, CC unset) and a
# read-only HOME -- then run the test suite against the installed package, once with the
# newest dependencies and once with the lowest versions pyproject.toml admits.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PYTHON="${PYTHON:-python3}"
WORK="$(mktemp -d /tmp/slopesim-wheel.XXXXXX)"
trap 'rm -rf "$WORK"' EXIT
say() { echo "check-wheel: $*"; }

# ------------------------------------------------------------------ build: sdist, then wheel from it
"$PYTHON" -m venv "$WORK/build-venv"
"$WORK/build-venv/bin/pip" install --quiet --upgrade pip build
"$WORK/build-venv/bin/python" -m build --outdir "$WORK/dist" "$ROOT" > "$WORK/build.log" 2>&1 \
  || { cat "$WORK/build.log"; exit 1; }
# every warning of the build fails the check (the two distutils notes about byte-compiling are
# PYTHONDONTWRITEBYTECODE at work, not warnings of ours)
if grep -i "warn" "$WORK/build.log" | grep -v "byte-compiling is disabled" ; then
  say "FAILED: the build printed warnings (above)"; exit 1
fi
WHEEL="$(ls "$WORK"/dist/slopesim-*.whl)"
say "built $(basename "$WHEEL") and $(basename "$(ls "$WORK"/dist/slopesim-*.tar.gz)") without warnings"

# ------------------------------------------------------------------ what the wheel holds
"$PYTHON" - "$WHEEL" "$ROOT/generated/manifest.json" <<'PY'
import fnmatch, json, sys, zipfile
names = zipfile.ZipFile(sys.argv[1]).namelist()
n_functions = len(json.load(open(sys.argv[2]))["functions"])   # one .casadi file per generated function
want = ["slopesim/_native.*", "slopesim/_generated/manifest.json",
        *(f"slopesim/_generated/{f}" for f in ("slopesim_arm.c", "slopesim_arm.h", "slopesim_functions.c",
                                               "slopesim_functions.h", "slopesim_layout.h",
                                               "slopesim_vkernels.h")),
        *(f"slopesim/csrc/api/{f}" for f in ("slopesim.h", "slopesim_api.c", "slopesim_rls.c", "ss_core.h", "ss_simd.h",
                                             "ss_vmath.h", "ss_simd_sse2.c", "ss_simd_avx2.c",
                                             "ss_simd_avx512.c")),
        "slopesim/paper/paper_values.json", "slopesim/data/e20.toml"]
missing = [w for w in want if not fnmatch.filter(names, w)]
n_casadi = len(fnmatch.filter(names, "slopesim/_generated/casadi/*.casadi"))
# the C library's hand-written core ships (slopesim/csrc/api); the extension's own C does not
stray = [n for n in names if n.startswith(("slopesim/csrc", "tests/", "derive/", "generated/"))
         and not n.startswith("slopesim/csrc/api/")]
assert not missing and n_casadi == n_functions and not stray, (missing, n_casadi, n_functions, stray)
print(f"check-wheel: the wheel holds the native module, {n_casadi} .casadi Functions, the C library "
      "(sources and headers), the manifest, the parameters and the paper values")
PY

# ------------------------------------------------------------------ a new user's machine
"$PYTHON" -m venv "$WORK/venv"
"$WORK/venv/bin/pip" install --quiet --upgrade pip
"$WORK/venv/bin/pip" install --quiet "$WHEEL"
mkdir -p "$WORK/home" "$WORK/user" "$WORK/bin"
for tool in sh env grep cat tail cut basename; do ln -s "$(command -v $tool)" "$WORK/bin/$tool"; done
cp "$ROOT/.ci/wheel_user.sh" "$WORK/user/"
# Read-only HOME by a read-only bind mount in a private mount namespace (we are root: file
# modes alone would not stop us); the user script runs with PATH = the venv + a few shell tools, no compiler.
unshare --mount sh -c '
  mount --bind "$1/home" "$1/home" && mount -o remount,bind,ro "$1/home" || exit 90
  touch "$1/home/probe" 2> /dev/null && { echo "check-wheel: HOME is not read-only"; exit 91; }
  cd "$1/user" && exec env -i HOME="$1/home" PATH="$1/venv/bin:$1/bin" LANG=C.UTF-8 \
    SLOPESIM_EXAMPLES="$2/examples/python" sh ./wheel_user.sh
' sh "$WORK" "$ROOT"
if [ -n "$(ls -A "$WORK/home")" ]; then say "FAILED: something was written under HOME"; ls -lA "$WORK/home"; exit 1; fi
say "nothing was written under HOME"

# ------------------------------------------------------------------ the tests, against the installed wheel
# the sweep extra (slopesim sweep: dask[distributed], xarray, zarr), so tests/test_sweep.py runs too
"$WORK/venv/bin/pip" install --quiet pytest hypothesis "sympy==1.14.0" "$WHEEL[sweep]"
(cd "$WORK/user" && "$WORK/venv/bin/python" -m pytest -q -p no:cacheprovider "$ROOT/tests")

# and with the lowest versions pyproject.toml admits
"$PYTHON" -m venv "$WORK/venv-min"
"$WORK/venv-min/bin/pip" install --quiet --upgrade pip
"$WORK/venv-min/bin/pip" install --quiet "numpy==1.26.*" "scipy==1.11.*" "casadi==3.8.2" "matplotlib==3.7.*" pytest hypothesis \
  "dask[distributed]==2024.1.0" "distributed==2024.1.0" "xarray==2024.1.0" "zarr==2.16.1" "fsspec==2023.12.*" \
  "numcodecs==0.15.*"   # zarr 2.x imports numcodecs.blosc.cbuffer_sizes, which numcodecs 0.16 removed
"$WORK/venv-min/bin/pip" install --quiet --no-deps "$WHEEL"
"$WORK/venv-min/bin/pip" check > /dev/null
say "lowest dependency versions: $("$WORK/venv-min/bin/python" -c 'import numpy, scipy, casadi, matplotlib, dask, distributed, xarray, zarr, fsspec; print("numpy", numpy.__version__, "scipy", scipy.__version__, "casadi", casadi.__version__, "matplotlib", matplotlib.__version__, "dask", dask.__version__, "distributed", distributed.__version__, "xarray", xarray.__version__, "zarr", zarr.__version__, "fsspec", fsspec.__version__)')"
(cd "$WORK/user" && "$WORK/venv-min/bin/python" -m pytest -q -p no:cacheprovider "$ROOT/tests")
say "passed"
