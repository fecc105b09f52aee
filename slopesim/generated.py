"""Where the generated artefacts live and what they promise (``generated/manifest.json``)."""

import functools
import hashlib
import json
import os
from pathlib import Path

from .params import PARAM_NAMES

__all__ = ["generated_dir", "manifest", "manifest_hash"]


def generated_dir():
    """The ``generated/`` folder: ``$SLOPESIM_GENERATED`` or the one beside the package."""
    env = os.environ.get("SLOPESIM_GENERATED")
    path = Path(env) if env else Path(__file__).resolve().parent.parent / "generated"
    if not (path / "manifest.json").is_file():
        raise FileNotFoundError(
            f"generated code not found at {path} (no manifest.json): run `make derive`, "
            "or set SLOPESIM_GENERATED to a generated/ folder")
    return path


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
    """sha256 of manifest.json: identifies one exact generated tree (used as a build-cache key)."""
    return hashlib.sha256((generated_dir() / "manifest.json").read_bytes()).hexdigest()
