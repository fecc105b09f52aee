"""The swing-model parameters survive every path that rebuilds or writes a parameter set."""

import tomllib

import numpy as np

from slopesim import SwingBody, default_params
from slopesim.identification import params_toml
from slopesim.params import params_from_toml
from slopesim.sweep_plot import _params_from_record
from slopesim.tracking import perturbed_params


def _custom():
    return default_params().replace(inertia_axial=(1.0, 0.5, 0.1), inertia_transverse=(27.0, 6.5, 0.6),
                                    swing_body=SwingBody(800.0, -0.3, 0.5, 150.0))


def test_identified_toml_keeps_the_swing_keys():
    """params_toml (identified.toml) writes them; unset inertia_transverse stays unset (= inertia)."""
    p = _custom()
    back = params_from_toml(tomllib.loads(params_toml(p)))
    np.testing.assert_array_equal(back.swing_vector(), p.swing_vector())
    d = default_params()
    back = params_from_toml(tomllib.loads(params_toml(d)))
    assert back.inertia_transverse is None
    np.testing.assert_array_equal(back.swing_vector(), d.swing_vector())


def test_perturbed_params_scales_every_principal_moment():
    """scale_inertia scales inertia_axial and inertia_transverse with the mass too (the tensor stays a body's)."""
    p = _custom()
    q = perturbed_params(p, 1.1)
    np.testing.assert_allclose(q.swing_vector()[:6], 1.1 * p.swing_vector()[:6], rtol=1e-15)
    np.testing.assert_array_equal(q.swing_vector()[6:], p.swing_vector()[6:])
    assert perturbed_params(default_params(), 1.1).inertia_transverse is None


def test_sweep_record_keeps_the_swing_keys():
    """A sweep's recorded parameters (as_dict) rebuild the same swing vector."""
    p = _custom()
    np.testing.assert_array_equal(_params_from_record(p.as_dict()).swing_vector(), p.swing_vector())
