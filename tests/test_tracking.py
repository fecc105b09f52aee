"""Computed-torque tracking (paper Sec. 2.6, Table 6, Table 4's CTC rows), computed not copied.

The Table 6 checks run on the default backend 'c' (the closed loop and RK45 port in C);
the backend-equality tests below hold it to the SciPy ``solve_ivp`` reference.
"""

import math

import numpy as np
import pytest

from slopesim import PARAM_NAMES, default_params
from slopesim.paper.scenarios import SCENARIO_NAMES, run_scenarios, table6_scenarios
from slopesim.tracking import (PAPER_Q_END_DEG, PAPER_Q_START_DEG, _integrate_c, computed_torque,
                               gain_matrix, minimum_jerk, perturbed_params, simulate_tracking,
                               tracking_errors)

Q0 = np.radians(PAPER_Q_START_DEG)
Q1 = np.radians(PAPER_Q_END_DEG)
T = 5.0

# Paper Table 6 (10 deg slope), printed: (max, RMS) per column.  Targets for
# the comparison test only.
TABLE6 = {
    "mass_plus_5pct": {"joint_deg": (0.1338, 0.0627), "tip_cm": (0.1322, 0.1064),
                       "orientation_deg": (0.0792, 0.0563)},
    "mass_plus_5pct_payload_plus_2kg": {"joint_deg": (0.2660, 0.1286), "tip_cm": (0.5852, 0.5484),
                                        "orientation_deg": (0.3308, 0.2932)},
    "mass_plus_5pct_payload_plus_2kg_imu_pitch_1deg": {
        "joint_deg": (0.2979, 0.1475), "tip_cm": (0.6027, 0.5613),
        "orientation_deg": (0.3458, 0.3088)},
}
TABLE4_FLAT_GROUND_TIP_MAX_CM = 0.5375


@pytest.fixture(scope="module")
def results(arm_c):
    """All scenarios with the paper's settings (default interpretation)."""
    return run_scenarios(arm_c)


# ------------------------------------------------------------------ minimum jerk
def test_minimum_jerk_boundary_conditions():
    for t, q_exp in ((0.0, Q0), (T, Q1), (T + 2.0, Q1), (-1.0, Q0)):
        q, qd, qdd = minimum_jerk(t, Q0, Q1, T)
        np.testing.assert_allclose(q, q_exp, atol=1e-15)
        np.testing.assert_allclose(qd, 0.0, atol=1e-15)
        np.testing.assert_allclose(qdd, 0.0, atol=1e-13)
    q, _, _ = minimum_jerk(T / 2, Q0, Q1, T)
    np.testing.assert_allclose(q, (Q0 + Q1) / 2, atol=1e-15)   # s(1/2) = 1/2


def test_minimum_jerk_derivatives_match_finite_differences():
    t = np.linspace(0.05, T - 0.05, 97)
    h = 1e-5
    q_p, qd_p, _ = minimum_jerk(t + h, Q0, Q1, T)
    q_m, qd_m, _ = minimum_jerk(t - h, Q0, Q1, T)
    _, qd, qdd = minimum_jerk(t, Q0, Q1, T)
    assert qd.shape == qdd.shape == (t.size, 3)
    np.testing.assert_allclose((q_p - q_m) / (2 * h), qd, atol=1e-9)
    np.testing.assert_allclose((qd_p - qd_m) / (2 * h), qdd, atol=1e-8)


def test_minimum_jerk_preserves_constant_tool_angle():
    assert sum(PAPER_Q_START_DEG) == 0.0 and sum(PAPER_Q_END_DEG) == 0.0
    t = np.linspace(0.0, T, 501)
    for x in minimum_jerk(t, Q0, Q1, T):
        assert np.max(np.abs(x.sum(axis=1))) < 1e-14


# ------------------------------------------------------------------ control law
def test_computed_torque_on_reference_is_inverse_dynamics(arm_c, rng):
    q, qd, qdd = rng.normal(size=(3, 3))
    g = arm_c.gravity_vector(np.radians(10.0))
    tau = computed_torque(arm_c, q, qd, q, qd, qdd, gain_matrix("Kp", 400), gain_matrix("Kd", 40), g)
    np.testing.assert_allclose(tau, arm_c.inverse_dynamics(q, qd, qdd, g), rtol=1e-12)


# ------------------------------------------------------------------ closed loop
def test_perfect_model_stays_at_integrator_noise(results):
    err = results["nominal"].errors
    assert np.max(err["joint_norm"]) < 1e-5
    assert np.max(err["tip"]) < 1e-6                 # metres
    r = results["nominal"]
    assert r.t[0] == 0.0 and r.t[-1] == pytest.approx(T) and np.allclose(np.diff(r.t), 1e-3)


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_perfect_model_error_is_critically_damped(arm_c, backend):
    e0 = np.array([0.01, -0.02, 0.015])
    r = simulate_tracking(arm_c, q0=Q0 - e0, t_final=1.0, backend=backend)
    assert r.settings["backend"] == backend
    t = r.t[:, None]
    analytic = e0 * (1.0 + 20.0 * t) * np.exp(-20.0 * t)
    np.testing.assert_allclose(r.errors["joint"], analytic, rtol=0, atol=1e-9)


def test_flat_ground_model_much_worse_than_slope_aware(results):
    flat = results["flat_ground"].metrics["tip_err_max_cm"]
    aware = results["nominal"].metrics["tip_err_max_cm"]
    assert flat > 100 * aware
    assert flat == pytest.approx(TABLE4_FLAT_GROUND_TIP_MAX_CM, rel=0.02)   # Table 4


def test_perturbed_scenarios_ordered_as_in_paper(results):
    names = ["nominal", "mass_plus_5pct", "mass_plus_5pct_payload_plus_2kg",
             "mass_plus_5pct_payload_plus_2kg_imu_pitch_1deg"]
    for key in ("joint_err_max_deg", "joint_err_rms_deg", "tip_err_max_cm", "tip_err_rms_cm",
                "orientation_err_max_deg", "orientation_err_rms_deg"):
        values = [results[n].metrics[key] for n in names]
        assert values == sorted(values), key


@pytest.mark.parametrize("name", list(TABLE6))
def test_table6_within_10_percent(results, name):
    """Table 6 under our default reading: all masses +5 %, IMU reads +1 deg.

    Tip and orientation use the brief's definitions; the joint column matches
    the paper only element-wise (max |e_j(t)| and RMS over all joints and
    samples); the Euclidean-norm RMS is ~1.7x the printed value (checked below).
    """
    m, paper = results[name].metrics, TABLE6[name]
    rel = 0.10
    assert m["tip_err_max_cm"] == pytest.approx(paper["tip_cm"][0], rel=rel)
    assert m["tip_err_rms_cm"] == pytest.approx(paper["tip_cm"][1], rel=rel)
    assert m["orientation_err_max_deg"] == pytest.approx(paper["orientation_deg"][0], rel=rel)
    assert m["orientation_err_rms_deg"] == pytest.approx(paper["orientation_deg"][1], rel=rel)
    assert m["joint_err_elementwise_max_deg"] == pytest.approx(paper["joint_deg"][0], rel=rel)
    assert m["joint_err_elementwise_rms_deg"] == pytest.approx(paper["joint_deg"][1], rel=rel)
    assert m["joint_err_max_deg"] == pytest.approx(paper["joint_deg"][0], rel=rel)
    # The Euclidean-norm RMS does not match the printed joint RMS ...
    assert m["joint_err_rms_deg"] > 1.5 * paper["joint_deg"][1]
    # ... it is exactly sqrt(3) times the element-wise RMS.
    assert m["joint_err_rms_deg"] == pytest.approx(math.sqrt(3) * m["joint_err_elementwise_rms_deg"],
                                                   rel=1e-12)


def test_metrics_self_consistent(results, arm_c):
    for r in results.values():
        m = r.metrics
        assert m["joint_err_rms_deg"] <= m["joint_err_max_deg"]
        assert m["joint_err_maxjoint_max_deg"] == m["joint_err_elementwise_max_deg"]
        assert m["joint_err_elementwise_max_deg"] <= m["joint_err_max_deg"] + 1e-15
        assert max(m["joint_err_per_joint_max_deg"]) == pytest.approx(m["joint_err_elementwise_max_deg"])
        # orientation error is the sum of the joint errors
        np.testing.assert_allclose(r.errors["orientation"], np.abs(r.errors["joint"].sum(axis=1)),
                                   atol=1e-13)
    err = tracking_errors(arm_c, results["flat_ground"].q, results["flat_ground"].q_d)
    np.testing.assert_array_equal(err["tip"], results["flat_ground"].errors["tip"])


def test_mechanical_masses_only_reading_differs(arm_c):
    """Only m1, m2 +5 %: a smaller tip error than the all-mass reading (reported, not the paper's)."""
    sc = table6_scenarios(arm_c.params, mass_links=("boom", "stick"))
    r = simulate_tracking(arm_c, p_plant=sc["mass_plus_5pct"].p_plant)
    assert r.metrics["tip_err_max_cm"] < 0.8 * TABLE6["mass_plus_5pct"]["tip_cm"][0]


def test_scenarios_perturb_only_the_plant():
    prm = default_params()
    sc = table6_scenarios(prm)
    assert list(sc) == list(SCENARIO_NAMES)
    p_nom = prm.vector()
    for s in sc.values():
        np.testing.assert_array_equal(s.p_model, p_nom)
        assert s.plant_pitch_deg == 10.0
    m = sc["mass_plus_5pct_payload_plus_2kg"].p_plant
    np.testing.assert_allclose(m[:3], [1.05 * prm.mass[0], 1.05 * prm.mass[1], 1.05 * 15.0 + 2.0])
    np.testing.assert_allclose(m[9:12], np.array(prm.inertia) * m[:3] / np.array(prm.mass))
    np.testing.assert_array_equal(m[3:9], p_nom[3:9])
    assert sc["flat_ground"].model_pitch_deg == 0.0
    assert sc["mass_plus_5pct_payload_plus_2kg_imu_pitch_1deg"].model_pitch_deg == 11.0
    fixed = perturbed_params(prm, 1.05, scale_inertia=False)
    assert fixed.inertia == prm.inertia


# ------------------------------------------------------------------ C engine vs SciPy reference
# Measured on the paper's settings: identical accepted/rejected step counts and nfev, step end
# times within 3e-8 s (the step-size controller amplifies ulp differences of the error
# estimate), states within 1.2e-14 of max |y|, error series within 2e-15 (rad, m), metrics
# within 6.3e-13 relative (or 1e-13 absolute where the metric itself is integrator noise,
# ~1e-14 deg).  With loose tolerances (rtol 1e-3 ... 1e-6): states within 1.7e-12 of max |y|
# (this moves with any last-bit change of the kernels: the step-size controller amplifies it).
# The two differ only by the summation order inside NumPy's BLAS calls.
STATE_TOL = 1e-12      # of max |y|, paper settings
LOOSE_STATE_TOL = 1e-11  # of max |y|, other (looser) integrator settings
ERROR_TOL = 1e-12      # absolute, rad and m
METRIC_RTOL = 1e-11
METRIC_ATOL = 1e-10    # deg / cm: floor for noise-level metrics = ERROR_TOL in cm (and above 1e-12 rad in deg): a
                       # metric cannot be held tighter than the per-sample errors it is computed from
STEP_T_TOL = 1e-6      # s


def assert_engines_agree(a, b, state_tol=STATE_TOL):
    assert a.settings["backend"] == "reference" and b.settings["backend"] == "c"
    assert (a.n_steps, a.n_rejected, a.nfev) == (b.n_steps, b.n_rejected, b.nfev)
    assert a.nfev == 2 + 6 * (a.n_steps + a.n_rejected)
    np.testing.assert_allclose(b.step_t, a.step_t, rtol=0, atol=STEP_T_TOL)
    assert b.step_t[-1] == a.step_t[-1] == a.t[-1]
    np.testing.assert_array_equal(a.t, b.t)
    ya, yb = np.hstack([a.q, a.qd]), np.hstack([b.q, b.qd])
    assert np.max(np.abs(ya - yb)) <= state_tol * np.max(np.abs(ya))
    for k in a.errors:
        np.testing.assert_allclose(b.errors[k], a.errors[k], rtol=0, atol=ERROR_TOL, err_msg=k)
    for k, v in a.metrics.items():
        np.testing.assert_allclose(b.metrics[k], v, rtol=METRIC_RTOL, atol=METRIC_ATOL, err_msg=k)


@pytest.mark.parametrize("name", ["nominal", "flat_ground", "mass_plus_5pct",
                                  "mass_plus_5pct_payload_plus_2kg_imu_pitch_1deg"])
def test_c_engine_equals_scipy_reference_on_scenarios(results, arm_c, name):
    sc = table6_scenarios(arm_c.params)[name]
    ref = simulate_tracking(arm_c, p_plant=sc.p_plant, g_plant=sc.g_plant, p_model=sc.p_model,
                            g_model=sc.g_model, backend="reference")
    assert results[name].settings["backend"] == "c"      # the default
    assert_engines_agree(ref, results[name])


@pytest.mark.parametrize("kwargs", [
    dict(rtol=1e-5, atol=1e-7, max_step=0.05),
    dict(rtol=1e-3, atol=1e-6, max_step=1.0, t_final=6.0),                 # rejections, hold
    dict(Kp=np.array([[400.0, 20.0, 0.0], [10.0, 300.0, 5.0], [0.0, -10.0, 500.0]]),
         Kd=[30.0, 40.0, 50.0], q0=np.radians([22.0, -78.0, 55.0]), qd0=[0.1, -0.2, 0.05],
         t_final=5.3, dt=0.0007),                                          # grid not dividing t
    dict(T=2.0, t_final=2.5, dt=0.01, rtol=1e-6, atol=1e-9, max_step=0.1,
         g_model=np.array([0.0, 0.0, -9.81])),
])
def test_c_engine_equals_scipy_reference_other_settings(arm_c, kwargs):
    a = simulate_tracking(arm_c, backend="reference", **kwargs)
    b = simulate_tracking(arm_c, backend="c", **kwargs)
    assert_engines_agree(a, b, state_tol=LOOSE_STATE_TOL)


def test_default_backend_is_c_whatever_the_arm(arm_c, arm_ref):
    """The backend switch alone chooses the engine; the arm's own backend does not."""
    r = simulate_tracking(arm_ref, t_final=0.05, backend="reference")
    assert r.settings["backend"] == "reference" and r.settings["arm_backend"] == "reference"
    c = simulate_tracking(arm_ref, t_final=0.05)
    assert c.settings["backend"] == "c"
    assert c.n_steps == r.n_steps
    np.testing.assert_allclose(c.q, r.q, rtol=0, atol=1e-12)


def test_tiny_rtol_warns_like_solve_ivp(arm_c):
    for backend in ("c", "reference"):
        with pytest.warns(UserWarning, match="rtol"):
            simulate_tracking(arm_c, rtol=1e-17, t_final=1e-3, dt=1e-3, backend=backend)


def test_c_engine_reports_model_failure(arm_c):
    """A failing model call inside the C loop surfaces as RuntimeError with the C status."""
    p_bad = arm_c.p.copy()
    p_bad[0] = -1.0           # the public wrapper rejects this first (next test); bypass it
    with pytest.raises(RuntimeError, match=r"computed-torque simulation failed: a parameter is "
                                           r"out of range.*C status 3"):
        _integrate_c(np.concatenate([Q0, np.zeros(3)]), 1.0, np.array([0.0, 1.0]), Q0, Q1, T,
                     np.eye(3), np.eye(3), arm_c.p, np.array([0.0, 0.0, -9.81]), p_bad,
                     np.array([0.0, 0.0, -9.81]), 1e-8, 1e-10, 0.01)


def test_step_time_buffer_regrows(arm_c, monkeypatch):
    """More accepted steps than the first guess of the step-time buffer: rerun, same result."""
    import slopesim.tracking as tr
    a = simulate_tracking(arm_c, t_final=1.0)
    monkeypatch.setattr(tr, "_step_buffer_size", lambda t_final, max_step: 16)
    b = simulate_tracking(arm_c, t_final=1.0)
    assert b.n_steps == a.n_steps and np.array_equal(b.step_t, a.step_t)
    np.testing.assert_array_equal(b.q, a.q)


def _ctc_args(arm, **over):
    """Arguments of slopesim_ctc_simulate for a short paper run, with overrides."""
    g = np.array([0.0, 0.0, -9.81])
    a = dict(q_start=Q0, q_end=Q1, T=T, Kp=400.0 * np.eye(3), Kd=40.0 * np.eye(3),
             p_model=arm.p, g_model=g, p_plant=arm.p, g_plant=g, t0=0.0, t_final=0.1,
             y0=np.concatenate([Q0, np.zeros(3)]), rtol=1e-8, atol=1e-10, max_step=0.01,
             t_eval=np.linspace(0.0, 0.1, 11))
    a.update(over)
    return a


def _call_ctc(args):
    from slopesim import native
    f = lambda x: np.ascontiguousarray(x, dtype=float)  # noqa: E731
    te = f(args["t_eval"])
    y = np.zeros((te.size, 6))
    steps = np.zeros(64)
    st, *stats = native.ctc_simulate(
        f(args["q_start"]), f(args["q_end"]), args["T"], f(args["Kp"]), f(args["Kd"]),
        f(args["p_model"]), f(args["g_model"]), f(args["p_plant"]), f(args["g_plant"]),
        args["t0"], args["t_final"], f(args["y0"]), args["rtol"], args["atol"], args["max_step"],
        te, y, steps)
    return st, y, np.array(stats)


@pytest.mark.parametrize("over, status", [
    ({}, 0),
    ({"T": 0.0}, 6), ({"t_final": 0.0}, 6), ({"rtol": 0.0}, 6), ({"atol": -1.0}, 6),
    ({"max_step": 0.0}, 6),
    ({"t_eval": np.array([0.0, 0.05, 0.05])}, 6),          # not strictly increasing
    ({"t_eval": np.array([0.0, 0.2])}, 6),                 # beyond t_final
    ({"y0": np.array([0.0, 0.0, np.nan, 0.0, 0.0, 0.0])}, 2),
    ({"Kp": np.full(9, np.inf)}, 2),
    ({"p_plant": np.where(np.arange(len(PARAM_NAMES)) == 6, 0.0, default_params().vector())}, 3),
])
def test_c_simulate_validates_its_inputs(arm_c, over, status):
    st, y, stats = _call_ctc(_ctc_args(arm_c, **over))
    assert st == status
    if status:
        assert np.all(np.isnan(y))               # outputs are NaN on any error
    else:
        assert np.all(np.isfinite(y)) and stats[0] >= 10 and stats[2] == 2 + 6 * (stats[0] + stats[1])


# ------------------------------------------------------------------ bad inputs
@pytest.mark.parametrize("kwargs, message", [
    ({"T": 0.0}, "T: must be > 0"),
    ({"T": -1.0}, "T: must be > 0"),
    ({"T": np.nan}, "T: must be finite"),
    ({"Kp": np.inf}, "Kp: must be finite"),
    ({"Kd": [40.0, np.nan, 40.0]}, "Kd: must be finite"),
    ({"Kp": np.ones((2, 2))}, r"Kp: expected a scalar, shape \(3,\) or \(3, 3\)"),
    ({"q_start": [0.1, 0.2]}, r"q_start: expected shape \(3,\)"),
    ({"q0": np.zeros((3, 1))}, r"q0: expected shape \(3,\)"),
    ({"g_model": [0.0, -9.81]}, r"g_model: expected shape \(3,\)"),
    ({"p_plant": np.ones(5)}, rf"p_plant: expected shape \({len(PARAM_NAMES)},\)"),
    ({"dt": 0.0}, "dt: must be > 0"),
    ({"t_final": -5.0}, "t_final: must be > 0"),
    ({"max_step": 0.0}, "max_step: must be > 0"),
    ({"backend": "fortran"}, "backend: expected one of 'c', 'reference', got 'fortran'"),
    ({"p_plant": np.where(np.arange(len(PARAM_NAMES)) == 1, -2.0, 1.0)}, r"p_plant: m2 = p\[1\] must be > 0"),
    ({"p_model": np.where(np.arange(len(PARAM_NAMES)) == 10, -1.0, 1.0)}, r"p_model: I2 = p\[10\] must be >= 0"),
    ({"p_model": np.full(len(PARAM_NAMES), np.nan)}, "p_model: must be finite"),
])
def test_simulate_bad_inputs(arm_c, kwargs, message):
    with pytest.raises(ValueError, match=message):
        simulate_tracking(arm_c, **kwargs)


@pytest.mark.parametrize("args, message", [
    ((1.0, Q0, Q1, 0.0), "T: must be > 0"),
    ((1.0, Q0, Q1, np.inf), "T: must be finite"),
    ((1.0, Q0, Q1[:2], T), "q_end: expected shape"),
    ((1.0, np.zeros((3, 1)), Q1, T), r"q_start: expected shape \(n,\)"),
    ((np.zeros((2, 2)), Q0, Q1, T), "t: expected a scalar or shape"),
    ((np.nan, Q0, Q1, T), "t: must be finite"),
])
def test_minimum_jerk_bad_inputs(args, message):
    with pytest.raises(ValueError, match=message):
        minimum_jerk(*args)


def test_other_bad_inputs():
    prm = default_params()
    with pytest.raises(ValueError, match="links: expected a sequence"):
        perturbed_params(prm, 1.05, links=("boom", "arm"))
    with pytest.raises(ValueError, match="mass_scale: must be > 0"):
        perturbed_params(prm, -1.0)
    with pytest.raises(ValueError, match="arm: expected an ArmModel"):
        simulate_tracking("not an arm")
