"""slopesim: rigid-body dynamics of a compact-excavator arm on a static slope.

D(q), h(q, qd), G(q; g^S), CoM Jacobians and tool kinematics come from a SymPy
Lagrangian derivation (``derive/``) emitted as CasADi Functions and C
(``generated/``); this package calls them.
"""

from .attitude import (check_rotation, gravity_swing_frame, gravity_swing_from_pitch_roll,
                       rotation_from_pitch_roll, rotation_from_quaternion)
from .ik import forward_kinematics, inverse_kinematics
from .model import ArmModel
from .params import ArmParams, PARAM_NAMES, default_params, default_params_text, load_params

__version__ = "0.1.0"

__all__ = [
    "ArmModel",
    "ArmParams",
    "PARAM_NAMES",
    "check_rotation",
    "default_params",
    "default_params_text",
    "forward_kinematics",
    "gravity_swing_frame",
    "gravity_swing_from_pitch_roll",
    "inverse_kinematics",
    "load_params",
    "rotation_from_pitch_roll",
    "rotation_from_quaternion",
    "__version__",
]
