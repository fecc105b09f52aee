"""The identified posterior as the Monte Carlo's mechanical prior (slopesim mc --identified)."""

import json
import subprocess
import sys

import numpy as np
import pytest

from slopesim import ArmModel, default_params, default_params_text
from slopesim import regressor as rg
from slopesim.montecarlo import monte_carlo
from slopesim.posterior import GravityPosterior, load_identified

Q = np.radians([35.0, -50.0, 10.0])


def _write_folder(path, cov=None, mean=None, names=None, toml=None):
    path.mkdir(parents=True, exist_ok=True)
    (path / "identified.toml").write_text(toml or default_params_text())
    beta = rg.base_parameters(default_params())
    names = list(names or rg.BASE_NAMES)
    values = {n: float(v) for n, v in zip(rg.BASE_NAMES, beta)}
    if mean is not None:
        values.update(mean)
    cov = np.diag([(0.01 * abs(values[n]) + 1e-3) ** 2 for n in names]) if cov is None else cov
    data = {"kind": "full", "names": names,
            "parameters": [{"name": n, "value": values[n], "std": float(np.sqrt(cov[i, i]))}
                           for i, n in enumerate(names)],
            "covariance": np.asarray(cov).tolist()}
    (path / "base_parameters.json").write_text(json.dumps(data))
    return path


def test_parameter_vectors_reproduce_the_sampled_gravity_base_parameters(tmp_path):
    params, post = load_identified(_write_folder(tmp_path / "id"))
    rng = np.random.default_rng(3)
    beta_g = post.sample(rng, 500)
    P = post.parameter_vectors(params.vector(), beta_g)
    got = ArmModel().inertial_parameters(P)[1][:, list(rg.GRAVITY_BASE_INDEX)]
    np.testing.assert_allclose(got, beta_g, rtol=1e-12, atol=1e-12)
    # the sample covariance is the posterior's (500 draws: 4 sigma of the estimator's spread)
    sd = post.std
    assert np.all(np.abs(beta_g.std(axis=0) / sd - 1) < 4 * np.sqrt(1 / 1000))


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_torque_error_is_the_gravity_regressor_times_the_parameter_error(tmp_path, backend):
    """No attitude error: G_true - G_model = Y_G (beta_i - beta_hat), computed here independently."""
    params, post = load_identified(_write_folder(tmp_path / "id"))
    arm = ArmModel(params)
    res = monte_carlo(arm, Q, n=400, seed=7, attitude_sd_deg=0.0, n_boot=0, backend=backend, posterior=post)
    P = res["samples"]["p"]
    beta_i = arm.inertial_parameters(P)[1][:, list(rg.GRAVITY_BASE_INDEX)]
    g_s = arm.gravity_vector(np.radians(10.0))
    YG = arm.gravity_regressor(Q, g_s)
    dG = (beta_i - post.mean) @ YG.T
    G_true = beta_i @ YG.T
    expect = 100 * np.linalg.norm(dG, axis=1) / np.linalg.norm(G_true, axis=1)
    np.testing.assert_allclose(res["metrics"]["torque_pct"], expect, rtol=1e-9, atol=1e-12)
    assert res["config"]["posterior"]["names"] == list(rg.GRAVITY_BASE_NAMES)
    assert "mass_rel" not in res["config"]


def test_backends_streaming_and_attitude_streams_agree(tmp_path):
    params, post = load_identified(_write_folder(tmp_path / "id"))
    arm = ArmModel(params)
    kw = dict(n=300, seed=11, n_boot=0)
    c = monte_carlo(arm, Q, backend="c", posterior=post, **kw)
    r = monte_carlo(arm, Q, backend="reference", posterior=post, **kw)
    for m in c["summary"]:
        assert c["summary"][m]["p95"] == pytest.approx(r["summary"][m]["p95"], rel=1e-12, abs=1e-14)
    s = monte_carlo(arm, Q, backend="c", posterior=post, chunk=70, **kw)
    for m in c["summary"]:
        assert s["summary"][m]["p95"] == c["summary"][m]["p95"]
    prior = monte_carlo(arm, Q, backend="reference", **kw)
    np.testing.assert_array_equal(prior["samples"]["d_pitch"], r["samples"]["d_pitch"])
    # the tip error is attitude-driven: the same with the priors and with the posterior
    np.testing.assert_array_equal(prior["metrics"]["tip_cm"], r["metrics"]["tip_cm"])


def test_a_tighter_posterior_gives_a_smaller_torque_uncertainty(tmp_path):
    params, wide = load_identified(_write_folder(tmp_path / "wide"))
    narrow = GravityPosterior(wide.mean, wide.cov / 100.0)
    arm = ArmModel(params)
    kw = dict(n=2000, seed=5, n_boot=0, attitude_sd_deg=0.0)
    p_wide = monte_carlo(arm, Q, posterior=wide, **kw)["summary"]["torque_pct"]["p95"]
    p_narrow = monte_carlo(arm, Q, posterior=narrow, **kw)["summary"]["torque_pct"]["p95"]
    # linear in the std, up to the denominator ||G_true||, which moves by ~1e-3 of itself too
    assert p_narrow == pytest.approx(p_wide / 10.0, rel=3e-3)


@pytest.mark.parametrize("edit, message", [
    (lambda d: d.pop("covariance"), "missing key 'covariance'"),
    (lambda d: d.update(names=d["names"][:3], covariance=np.eye(3).tolist()),
     "gravity base parameters MXR2, MZR2, MXR3, MZR3 were not identified"),
    (lambda d: d.update(covariance=(-np.eye(9)).tolist()), "covariance: must be positive semi-definite"),
    (lambda d: d.update(covariance=np.eye(4).tolist()), r"covariance: expected shape \(9, 9\)"),
    (lambda d: d["parameters"][0].update(value=float("nan")) or None, "must be finite"),
])
def test_bad_base_parameter_files_are_named(tmp_path, edit, message):
    folder = _write_folder(tmp_path / "id")
    data = json.loads((folder / "base_parameters.json").read_text())
    edit(data)
    (folder / "base_parameters.json").write_text(json.dumps(data))
    with pytest.raises(ValueError, match=message):
        load_identified(folder)


def test_mismatched_identified_toml_is_refused(tmp_path):
    folder = _write_folder(tmp_path / "id", mean={"MXR3": 6.0})
    with pytest.raises(ValueError, match="differ from the estimate"):
        load_identified(folder)
    with pytest.raises(ValueError, match="not a folder"):
        load_identified(tmp_path / "nope")


def test_cli_mc_identified(tmp_path):
    folder = _write_folder(tmp_path / "id")
    run = [sys.executable, "-m", "slopesim", "mc", "--n", "300", "--identified", str(folder)]
    res = subprocess.run(run, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert out["config"]["posterior"]["source"].endswith("base_parameters.json")
    assert out["summary"]["torque_pct"]["p95"] > 0
    res = subprocess.run(run + ["--params", str(folder / "identified.toml")], capture_output=True, text=True)
    assert res.returncode == 2 and "give --params or --identified, not both" in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_a_posterior_too_wide_for_the_masses_is_named(tmp_path):
    """A wide posterior would sample the tool's CoM far outside the link (review: c3 from -1.9 to
    2.6 m with L3 = 0.638 m): refused like the priors' com_rel, naming link and ranges."""
    params, post = load_identified(_write_folder(tmp_path / "id"))
    big = GravityPosterior(post.mean, np.eye(6) * 100.0, source="wide.json")
    with pytest.raises(ValueError, match=r"posterior: stick CoM distance com sampled from .* outside its valid "
                                         r"range \[0, 1.19\] m in \d+ of 200 draws: the identified posterior "
                                         r"\(wide.json\) is too wide for the identified masses"):
        big.parameter_vectors(params.vector(), big.sample(np.random.default_rng(1), 200))
    arm = ArmModel(params)
    with pytest.raises(ValueError, match="too wide for the identified masses"):
        monte_carlo(arm, Q, n=500, seed=1, n_boot=0, backend="reference", posterior=big)


def test_one_inverse_of_the_regrouping():
    """link_com is the inverse used by both the posterior and the identified parameter set."""
    from slopesim.identification import _link_values
    from slopesim.posterior import link_com
    prm = default_params().replace(com_normal=(0.1, -0.05, 0.02))
    beta = dict(zip(rg.BASE_NAMES, rg.base_parameters(prm)))
    c, cn = link_com([beta[f"MXR{k}"] for k in (1, 2, 3)], [beta[f"MZR{k}"] for k in (1, 2, 3)], prm.mass, prm.length)
    np.testing.assert_allclose(c, prm.com, rtol=1e-12)
    np.testing.assert_allclose(cn, prm.com_normal, rtol=1e-12)
    vals = _link_values(beta, np.array(prm.mass), prm.length)
    np.testing.assert_array_equal([v[0] for v in vals], c)
    np.testing.assert_allclose([v[2] for v in vals], prm.inertia, rtol=1e-9)
