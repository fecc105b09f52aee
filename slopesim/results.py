"""Writing results: atomic files (temp + rename), result folders replaced as a unit, provenance.

A result folder (``slopesim reproduce --out DIR``) is written whole into a hidden sibling
staging folder and then swapped in (:func:`replace_folder`): a reader sees the previous set
of files or the new one, never a mix, and an interrupted run leaves the previous set whole
and nothing half-written behind.
"""

import csv
import hashlib
import io
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
from datetime import datetime, timezone
from pathlib import Path

__all__ = ["atomic_write_bytes", "atomic_write_text", "atomic_write_json", "atomic_write_csv",
           "provenance", "check_result_folder", "replace_folder",
           "RESULT_MARKER"]

#: The file that marks a folder as a slopesim result folder (and may be replaced as a whole).
RESULT_MARKER = "provenance.json"


def atomic_write_bytes(path, data):
    """Write ``data`` to ``path`` via a temporary file in the same folder and an atomic rename."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; results are ordinary files
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path, text):
    atomic_write_bytes(path, text.encode())


def atomic_write_json(path, obj):
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=False, default=_jsonable) + "\n")


def atomic_write_csv(path, header, rows):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for row in rows:
        w.writerow([f"{v:.10g}" if isinstance(v, float) else v for v in row])
    atomic_write_text(path, buf.getvalue())


def _jsonable(o):
    import numpy as np
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


#: Files that mark a folder as one command's output when its provenance.json predates the
#: ``command`` field (older slopesim versions): only such a folder is replaced by that command.
LEGACY_SIGNATURES = {
    "reproduce": ("tables.json",),
    "identify": ("base_parameters.json", "identified.toml"),
    "excite": ("trajectory.json", "holds.csv"),
}


def _folder_command(path):
    """The command that wrote the result folder ``path`` (its provenance's ``command``), the
    command its files show for an older folder without the field, or None if unknown."""
    try:
        with open(path / RESULT_MARKER, "rb") as fh:
            prov = json.loads(fh.read(16 << 20).decode("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError, RecursionError):
        prov = None
    if isinstance(prov, dict) and isinstance(prov.get("command"), str):
        return prov["command"]
    for command, files in LEGACY_SIGNATURES.items():
        if all((path / f).is_file() for f in files):
            return command
    return None


def check_result_folder(path, name="--out", command=None):
    """Validate a result folder to be (re)placed: its parent writable, itself absent, empty or
    a previous slopesim result (holding :data:`RESULT_MARKER`) of the same ``command``.  Creates
    nothing.

    ``command`` (e.g. ``"identify"``; every command should give it and record it as
    ``provenance["command"]``): an existing result folder is replaced only if its provenance was
    written by the same command.  An older folder whose provenance has no ``command`` is
    replaced only if it holds that command's files (:data:`LEGACY_SIGNATURES`); anything else,
    including an unreadable provenance, is refused.  ``command=None`` accepts any result folder
    (the behaviour before the check; avoid).

    Returns the absolute path.  Raises ValueError naming ``name`` otherwise: replacing a folder
    as a unit must never delete files that are not ours, nor another command's results.
    """
    if path is None or not str(path).strip():
        raise ValueError(f"{name}: expected a folder path, got {str(path)!r}")
    path = Path(path).expanduser().resolve()
    if path.parent == path:
        raise ValueError(f"{name}: {path} is a file system root, not a result folder")
    if path.exists():
        if not path.is_dir():
            raise ValueError(f"{name}: {path} exists and is not a folder")
        if any(path.iterdir()) and not (path / RESULT_MARKER).is_file():
            raise ValueError(f"{name}: {path} is not empty and holds no {RESULT_MARKER} (not a slopesim "
                             "result folder, so it is not replaced); choose a new or empty folder")
        if command is not None and any(path.iterdir()):
            other = _folder_command(path)
            if other != command:
                was = (f"the results of 'slopesim {other}'" if other else
                       "a result folder of an unknown command (its provenance names none)")
                raise ValueError(f"{name}: {path} holds {was}, which 'slopesim {command}' does not replace; "
                                 "choose another --out folder")
    parent = path.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=parent, prefix=f".{path.name}.probe.")
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise ValueError(f"{name}: cannot write to {parent} ({exc.strerror or exc})") from None
    return path


def replace_folder(path, write):
    """Write a result folder as a unit: ``write(staging)`` fills a hidden sibling folder, which
    then replaces ``path`` (the previous folder, if any, is removed only after the swap).

    On any exception, KeyboardInterrupt included, the staging folder is removed and ``path``
    is left as it was.
    """
    path = Path(path)
    _recover(path)
    staging = Path(tempfile.mkdtemp(prefix=f".{path.name}.new-", dir=path.parent))
    try:
        os.chmod(staging, 0o777 & ~_umask())   # mkdtemp makes 0700; results are ordinary folders
        write(staging)
        with _signals_held():   # the two renames run to the end: never a folder missing
            if path.exists():
                old = Path(tempfile.mkdtemp(prefix=f".{path.name}.old-", dir=path.parent))
                os.replace(path, old / path.name)
                os.replace(staging, path)
                shutil.rmtree(old, ignore_errors=True)
            else:
                os.replace(staging, path)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return path


def _recover(path):
    """Undo what a killed run (SIGKILL, power loss) of :func:`replace_folder` left: staging
    folders are removed; a previous set moved aside but not replaced is moved back."""
    for left in path.parent.glob(f".{path.name}.new-*"):
        shutil.rmtree(left, ignore_errors=True)
    for left in sorted(path.parent.glob(f".{path.name}.old-*")):
        inner = left / path.name
        if not path.exists() and inner.is_dir():
            os.replace(inner, path)
        shutil.rmtree(left, ignore_errors=True)


class _signals_held:
    """Hold SIGINT and SIGTERM (POSIX, main thread) for a few renames; delivered right after."""

    def __enter__(self):
        import signal
        import threading
        self._held = (hasattr(signal, "pthread_sigmask") and threading.current_thread() is threading.main_thread())
        if self._held:
            self._old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
        return self

    def __exit__(self, *exc):
        if self._held:
            import signal
            signal.pthread_sigmask(signal.SIG_SETMASK, self._old)
        return False


def _git_commit():
    """The checkout's commit when slopesim runs from a source checkout (editable), else None."""
    root = Path(__file__).resolve().parent.parent
    if not ((root / ".git").exists() and (root / "derive").is_dir() and (root / "pyproject.toml").is_file()):
        return None   # an installed wheel: its version and the manifest hash identify it
    try:
        out = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=5)
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.TimeoutExpired):
        return None
    if out.returncode != 0:
        return None
    return out.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")


def parameter_file_sha256(params):
    """SHA-256 of the parameter file ``params`` came from (of the shipped E20 text if none)."""
    src = params.source
    if src and Path(src).is_file():
        return hashlib.sha256(Path(src).read_bytes()).hexdigest()
    from .params import default_params_text
    return hashlib.sha256(default_params_text().encode()).hexdigest()


def provenance(params, seeds, extra=None):
    """Provenance block: versions, git commit, parameter file hash, seeds, machine."""
    import casadi
    import numpy
    import scipy

    from . import __version__
    from .generated import manifest_hash

    src = params.source
    param_hash = parameter_file_sha256(params)
    return {
        "slopesim_version": __version__,
        "git_commit": _git_commit(),
        "generated_manifest_sha256": manifest_hash(),
        "parameter_file": src,
        "parameter_file_sha256": param_hash,
        "parameters": params.as_dict(),
        "seeds": seeds,
        "versions": {"python": sys.version.split()[0], "numpy": numpy.__version__,
                     "scipy": scipy.__version__, "casadi": casadi.__version__},
        "machine": {"platform": platform.platform(), "processor": _cpu_model()},
        "created_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        **(extra or {}),
    }


def _cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"
