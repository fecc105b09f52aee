"""Inertial parameters: standard, base and gravity-base sets, and their regressors.

The dynamics are linear in the *standard* parameters, per link k::

    pi = (m_k, mx_k = m_k c_k, mz_k = m_k cn_k, jyy_k = I_k + m_k (c_k^2 + cn_k^2))

    tau = D qdd + h + G = Y(q, qd, qdd; g^S) pi          (ArmModel.regressor)

Only the *base* parameters (:data:`BASE_NAMES`) are identifiable from joint
torques: every mass is regrouped into the first moment and the inertia of the
links before it (``MXR_k = mx_k + L_k sum_{i>k} m_i``, ``YYR_k = jyy_k + L_k^2
sum_{i>k} m_i``, ``MZR_k = mz_k``), ``tau = Y_b beta`` (ArmModel.base_regressor).
Static holds see only G, linear in the six first moments (:data:`GRAVITY_BASE_NAMES`,
``G = Y_G beta_G``, ArmModel.gravity_regressor): on any slope, static data
identify no mass and no inertia.  Derivation and symbolic checks:
``derive/regressor.py``; the expressions below come from its manifest.
"""

import numpy as np

from .generated import manifest

__all__ = [
    "STANDARD_NAMES", "BASE_NAMES", "GRAVITY_BASE_NAMES", "GRAVITY_BASE_INDEX",
    "BASE_EXPRESSIONS", "STANDARD_EXPRESSIONS", "BASE_UNITS",
    "standard_parameters", "base_parameters", "gravity_base_parameters",
]

_M = manifest()
STANDARD_NAMES = tuple(_M["standard_parameter_names"])
BASE_NAMES = tuple(_M["base_parameter_names"])
GRAVITY_BASE_NAMES = tuple(_M["gravity_base_parameter_names"])
#: Positions of the gravity base parameters in :data:`BASE_NAMES`.
GRAVITY_BASE_INDEX = tuple(BASE_NAMES.index(n) for n in GRAVITY_BASE_NAMES)
#: Each base parameter in the standard parameters (SymPy syntax, as derived).
BASE_EXPRESSIONS = dict(_M["base_parameter_expressions"])
#: Each standard parameter in the runtime parameters (m, c, cn, I of each link).
STANDARD_EXPRESSIONS = dict(_M["standard_parameter_expressions"])
#: Unit of each base parameter.
BASE_UNITS = {n: ("kg m^2" if n.startswith("YYR") else "kg m") for n in BASE_NAMES}


def _model(params):
    from .model import ArmModel
    return params if isinstance(params, ArmModel) else ArmModel(params)


def standard_parameters(params=None):
    """pi (12,) of a parameter set (an ArmParams, a TOML path, an ArmModel or None for the E20 set)."""
    return _model(params).inertial_parameters()[0]


def base_parameters(params=None):
    """beta (9,) of a parameter set, :data:`BASE_NAMES` order."""
    return _model(params).inertial_parameters()[1]


def gravity_base_parameters(params=None):
    """beta_G (6,) of a parameter set, :data:`GRAVITY_BASE_NAMES` order."""
    return np.asarray(base_parameters(params))[list(GRAVITY_BASE_INDEX)]
