"""``python -m derive [OUTDIR]``: regenerate the generated/ tree deterministically."""

import os
import sys
import time
from pathlib import Path


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    # SymPy's CSE and printing iterate over sets; a fixed hash seed makes the
    # output byte-for-byte reproducible. Re-exec once with it pinned.
    if os.environ.get("PYTHONHASHSEED") != "0":
        env = dict(os.environ, PYTHONHASHSEED="0")
        os.execve(sys.executable, [sys.executable, "-m", "derive", *argv], env)
    from .emit import ROOT, emit

    outdir = Path(argv[0]) if argv else ROOT / "generated"
    t0 = time.perf_counter()
    manifest = emit(outdir)
    dt = time.perf_counter() - t0
    print(f"derive: wrote {len(manifest['files'])} files + manifest.json to {outdir} in {dt:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
