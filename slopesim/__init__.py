"""slopesim: rigid-body dynamics of a compact-excavator arm on a static slope.

D(q), h(q, qd), G(q; g^S), CoM Jacobians and tool kinematics come from a SymPy
Lagrangian derivation (``derive/``) emitted as CasADi Functions and C
(``generated/``, shipped inside the package).  The C is compiled into one
native module when the package is built (:mod:`slopesim.native`); nothing is
compiled or looked up outside the package at run time.

Data flow: derive -> generated -> slopesim (this library) -> results
(:mod:`slopesim.paper`: the paper's study, ``slopesim reproduce``).
"""

from importlib.metadata import PackageNotFoundError, version as _version

from .attitude import (check_rotation, gravity_swing_frame, gravity_swing_from_pitch_roll,
                       rotation_from_pitch_roll, rotation_from_quaternion)
from .backends import BACKENDS
from .fast import FastArm
from .generated import c_library_files, casadi_function, casadi_function_names
from .ik import forward_kinematics, inverse_kinematics
from .model import ArmModel
from .native import SlopesimError, build_info as native_build_info
from .params import ArmParams, PARAM_NAMES, SWING_PARAM_NAMES, SwingBody, default_params, default_params_text, \
    load_params

try:
    __version__ = _version("slopesim")
except PackageNotFoundError:  # pragma: no cover - imported from a tree that was never installed
    __version__ = "0+unknown"

__all__ = [
    "ArmModel",
    "ArmParams",
    "BACKENDS",
    "FastArm",
    "PARAM_NAMES",
    "SWING_PARAM_NAMES",
    "SlopesimError",
    "SwingBody",
    "c_library_files",
    "casadi_function",
    "casadi_function_names",
    "check_rotation",
    "default_params",
    "default_params_text",
    "forward_kinematics",
    "gravity_swing_frame",
    "gravity_swing_from_pitch_roll",
    "inverse_kinematics",
    "load_params",
    "native_build_info",
    "rotation_from_pitch_roll",
    "rotation_from_quaternion",
    "__version__",
]
