"""Monte Carlo uncertainty (paper Section 2.5, Table 5): sampling, metrics, bootstrap, validation.

Independent checks use tests/reference.py (RNEA gravity torque, closed-form
tool point) and closed-form gravity vectors / rotations written out here.
"""

import math

import numpy as np
import pytest
from scipy.special import ndtri

from slopesim import ArmModel, PARAM_NAMES
from slopesim import montecarlo as mc
from slopesim.montecarlo import (METRICS, TIP_VARIANTS, bootstrap_percentile, format_summary,
                                 monte_carlo, p95_convergence, sample_priors)

Q_MID = np.radians([35.0, -50.0, 10.0])
IDX = {name: i for i, name in enumerate(PARAM_NAMES)}
ZERO = dict(mass_rel=0.0, com_rel=0.0, payload_sd=0.0, attitude_sd_deg=0.0)
MECH_ZERO = dict(mass_rel=0.0, com_rel=0.0, payload_sd=0.0)
G0 = 9.81


def gravity_closed_form(pitch, roll, g=G0):
    """g^S for swing 0, written out: R_B^W = R_y(-a) R_x(b) => g^B = -g (sin a, cos a sin b, cos a cos b)."""
    return -g * np.stack([np.sin(pitch), np.cos(pitch) * np.sin(roll), np.cos(pitch) * np.cos(roll)],
                         axis=-1)


# ---------------------------------------------------------------- reproducibility
def test_same_seed_is_bit_identical_and_other_seed_differs(arm_c):
    a = monte_carlo(arm_c, Q_MID, n=400, seed=42, n_boot=300)
    b = monte_carlo(ArmModel(backend="c"), Q_MID, n=400, seed=42, n_boot=300)
    c = monte_carlo(arm_c, Q_MID, n=400, seed=43, n_boot=300)
    for m in METRICS:
        assert a["metrics"][m].tobytes() == b["metrics"][m].tobytes()
        assert a["summary"][m] == b["summary"][m]
        assert not np.array_equal(a["metrics"][m], c["metrics"][m])
        assert a["summary"][m]["p95"] != c["summary"][m]["p95"]
    assert a["samples"]["p"].tobytes() == b["samples"]["p"].tobytes()


def test_sample_sets_are_nested_across_n(arm_c):
    small = sample_priors(arm_c, 100, seed=7)
    big = sample_priors(arm_c, 5000, seed=7)
    for key in ("p", "d_pitch", "d_roll"):
        assert np.array_equal(small[key], big[key][:100])
    r_small = monte_carlo(arm_c, Q_MID, n=100, seed=7, n_boot=0)
    r_big = monte_carlo(arm_c, Q_MID, n=5000, seed=7, n_boot=0)
    for m in METRICS:
        assert np.array_equal(r_small["metrics"][m], r_big["metrics"][m][:100])


def test_random_numbers_do_not_depend_on_prior_widths(arm_c):
    a = sample_priors(arm_c, 300, seed=3)
    b = sample_priors(arm_c, 300, seed=3, mass_rel=0.1, attitude_sd_deg=0.5)
    np.testing.assert_allclose(b["d_pitch"], 2.0 * a["d_pitch"], rtol=1e-15)
    rel_a = a["p"][:, IDX["m1"]] / arm_c.p[IDX["m1"]] - 1.0
    rel_b = b["p"][:, IDX["m1"]] / arm_c.p[IDX["m1"]] - 1.0
    np.testing.assert_allclose(rel_b, 2.0 * rel_a, rtol=1e-9)
    np.testing.assert_array_equal(a["p"][:, IDX["c2"]], b["p"][:, IDX["c2"]])


# ---------------------------------------------------------------- exact cases
@pytest.mark.parametrize("pitch_deg", [0.0, 10.0, -7.5])
def test_zero_priors_give_exactly_zero_error(arm_c, pitch_deg):
    res = monte_carlo(arm_c, Q_MID, n=50, pitch_deg=pitch_deg, n_boot=50, **ZERO)
    for m in METRICS:
        assert np.all(res["metrics"][m] == 0.0), m
        s = res["summary"][m]
        assert s["p95"] == 0.0 and s["max"] == 0.0 and s["ci"] == (0.0, 0.0)
    assert np.array_equal(res["samples"]["p"], np.tile(arm_c.p, (50, 1)))


def test_attitude_only_torque_matches_independent_rnea(arm_c, ref):
    """Mechanical priors zero: G_true, G_model from the RNEA reference at closed-form g^S."""
    alpha0 = math.radians(10.0)
    res = monte_carlo(arm_c, Q_MID, n=300, seed=11, n_boot=0, attitude_sd_deg=1.0, **MECH_ZERO)
    dp, dr = res["samples"]["d_pitch"], res["samples"]["d_roll"]
    G_t = ref.gravity_torque(Q_MID, arm_c.p, gravity_closed_form(alpha0 + dp, dr))
    G_m = ref.gravity_torque(Q_MID, arm_c.p, gravity_closed_form(alpha0, 0.0))
    expected = 100 * np.linalg.norm(G_t - G_m, axis=1) / np.linalg.norm(G_t, axis=1)
    np.testing.assert_allclose(res["metrics"]["torque_pct"], expected, rtol=1e-8)
    # without mechanical priors the total is the attitude-only part, the mechanical part is 0
    assert np.array_equal(res["metrics"]["torque_pct"], res["metrics"]["torque_att_only_pct"])
    assert np.all(res["metrics"]["torque_mech_only_pct"] == 0.0)


def test_roll_only_torque_closed_form(arm_c, ref):
    """Roll error only: g^S_z scales by cos(d_beta), g^S_y does no work, so
    ||G_t - G_m|| = g cos(a0) (1 - cos d_beta) ||G(q; (0, 0, -1))||   (G linear in g)."""
    alpha0 = math.radians(10.0)
    res = monte_carlo(arm_c, Q_MID, n=300, seed=5, n_boot=0, pitch_sd_deg=0.0, roll_sd_deg=2.0,
                      **MECH_ZERO)
    dr = res["samples"]["d_roll"]
    assert np.all(res["samples"]["d_pitch"] == 0.0)
    Gz = ref.gravity_torque(Q_MID, arm_c.p, np.array([0.0, 0.0, -1.0]))
    G_t = ref.gravity_torque(Q_MID, arm_c.p, gravity_closed_form(alpha0 + 0 * dr, dr))
    num = G0 * math.cos(alpha0) * (1.0 - np.cos(dr)) * np.linalg.norm(Gz)
    expected = 100 * num / np.linalg.norm(G_t, axis=1)
    np.testing.assert_allclose(res["metrics"]["torque_pct"], expected, rtol=1e-6)


@pytest.mark.parametrize("pitch_deg", [0.0, 10.0, 15.0])
def test_pitch_only_tip_error_is_chord_of_rotation(arm_c, ref, pitch_deg):
    """Pitch error only: the tool point turns about the pivot's y axis by d_alpha: 2 r sin(|d|/2)."""
    res = monte_carlo(arm_c, Q_MID, n=400, seed=9, pitch_deg=pitch_deg, n_boot=0,
                      pitch_sd_deg=1.0, roll_sd_deg=0.0)
    d = np.abs(res["samples"]["d_pitch"])
    x, z = ref.tool_point(Q_MID, arm_c.p)
    bx, bz = arm_c.params.base
    r = {"swing_origin": math.hypot(x, z), "boom_pivot": math.hypot(x - bx, z - bz)}
    for name, (pivot, _) in TIP_VARIANTS.items():
        np.testing.assert_allclose(res["metrics"][name], 100 * 2 * r[pivot] * np.sin(d / 2),
                                   rtol=1e-9, atol=1e-12)
    # and the small-angle form |d| r, which overestimates the chord by at most |d|^3 r / 24
    arc = 100 * r["swing_origin"] * d
    gap = arc - res["metrics"]["tip_cm"]
    assert np.all(gap >= -1e-12) and np.all(gap <= arc * d ** 2 / 24 + 1e-12)


def test_roll_only_tip_error_closed_form(arm_c, ref):
    """Roll error only: rotation about x_B; distance from that axis is |z| (y = 0):
    3-D chord 2|z| sin(|d|/2), in-plane part |z| (1 - cos d)."""
    res = monte_carlo(arm_c, Q_MID, n=300, seed=2, n_boot=0, pitch_sd_deg=0.0, roll_sd_deg=1.0)
    d = res["samples"]["d_roll"]
    x, z = ref.tool_point(Q_MID, arm_c.p)
    zp = z - arm_c.params.base[1]
    m = res["metrics"]
    np.testing.assert_allclose(m["tip_cm"], 100 * 2 * abs(z) * np.sin(np.abs(d) / 2), rtol=1e-9)
    np.testing.assert_allclose(m["tip_pivot_cm"], 100 * 2 * abs(zp) * np.sin(np.abs(d) / 2), rtol=1e-9)
    np.testing.assert_allclose(m["tip_inplane_cm"], 100 * abs(z) * (1 - np.cos(d)), rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(m["tip_pivot_inplane_cm"], 100 * abs(zp) * (1 - np.cos(d)),
                               rtol=1e-6, atol=1e-12)


def test_tip_error_general_and_independent_of_nominal_pitch(arm_c, ref):
    """Pitch and roll: ||(R_y(-da) R_x(db) - I) [x, 0, z]||, for any nominal pitch."""
    x, z = ref.tool_point(Q_MID, arm_c.p)
    res = {a: monte_carlo(arm_c, Q_MID, n=300, seed=4, pitch_deg=a, n_boot=0, attitude_sd_deg=1.0)
           for a in (0.0, 12.0)}
    da, db = res[0.0]["samples"]["d_pitch"], res[0.0]["samples"]["d_roll"]
    # R_y(-a) R_x(b) [x, 0, z] written out
    v = np.stack([x * np.cos(da) - z * np.sin(da) * np.cos(db),
                  -z * np.sin(db),
                  x * np.sin(da) + z * np.cos(da) * np.cos(db)], axis=-1) - [x, 0.0, z]
    for a in res:
        np.testing.assert_allclose(res[a]["metrics"]["tip_cm"], 100 * np.linalg.norm(v, axis=1),
                                   rtol=1e-8)
        np.testing.assert_allclose(res[a]["metrics"]["tip_inplane_cm"],
                                   100 * np.linalg.norm(v[:, [0, 2]], axis=1), rtol=1e-8)


def test_inertia_cannot_affect_gravity_or_tip(arm_c):
    """Why keeping I_k nominal is harmless: G and the tool point do not read I_k."""
    s = sample_priors(arm_c, 200, seed=1)
    P2 = s["p"].copy()
    P2[:, [IDX["I1"], IDX["I2"], IDX["I3"]]] *= 3.7
    g = arm_c.gravity_vector(np.radians(10.0) + s["d_pitch"], s["d_roll"])
    assert np.array_equal(arm_c.gravity_torque(Q_MID, g, s["p"]), arm_c.gravity_torque(Q_MID, g, P2))
    assert np.array_equal(arm_c.tool_point(Q_MID, s["p"]), arm_c.tool_point(Q_MID, P2))


def test_tool_point_reads_only_the_geometry(arm_c):
    """The premise of the C kernel computing the tool point once for every sample with the
    model's geometry: it does not read masses, CoM distances or inertias (bit for bit)."""
    P = np.tile(arm_c.p, (500, 1))
    rng = np.random.default_rng(3)
    for name in ("m1", "m2", "m3", "c1", "c2", "c3", "I1", "I2", "I3"):
        P[:, IDX[name]] *= rng.uniform(0.5, 1.5, 500)
    for q in (Q_MID, np.radians([-20.0, -70.0, -12.0]), np.radians([57.33, -65.0, 54.0])):
        assert np.array_equal(arm_c.tool_point(q, P), np.tile(arm_c.tool_point(q), (500, 1)))


@pytest.mark.parametrize("name", ["L1", "L2", "L3", "bx", "bz"])
def test_c_kernel_rows_with_their_own_geometry(arm_c, name):
    """Rows whose lengths or boom-pivot offset differ from the model's get their own tool point."""
    nominal = sample_priors(arm_c, 600, seed=8, attitude_sd_deg=0.5)
    P = nominal["p"].copy()
    P[::3, IDX[name]] *= 1.0 + 0.01 * (1 + np.arange(200)) / 200
    smp = {**nominal, "p": P}
    alpha0 = math.radians(10.0)
    a = mc._evaluate_samples(arm_c, Q_MID, smp, alpha0)      # the NumPy reference
    b = mc._evaluate_c(arm_c, Q_MID, smp, alpha0)
    moved = a[3][::3] != mc._evaluate_samples(arm_c, Q_MID, nominal, alpha0)[3][::3]
    assert np.all(np.any(moved, axis=1))                     # every changed row's point moved
    for x, y in zip(a[:5], b[:5]):
        np.testing.assert_allclose(y, x, rtol=0, atol=ENGINE_RTOL * np.max(np.abs(x)))
    if np.__version__.startswith(RECORDED_NUMPY) and numpy_trig_is_the_c_librarys():
        for x, y in zip(a[:5], b[:5]):
            assert x.tobytes() == y.tobytes()


def test_backends_agree(arm_c, arm_ref):
    a = monte_carlo(arm_c, Q_MID, n=200, n_boot=0)
    b = monte_carlo(arm_ref, Q_MID, n=200, n_boot=0)
    for m in METRICS:
        np.testing.assert_allclose(a["metrics"][m], b["metrics"][m], rtol=1e-9, atol=1e-12)


# ---------------------------------------------------------------- C kernel vs NumPy reference
POSTURES = {"mid-range": Q_MID, "extended": np.radians([-20.0, -70.0, -12.0]),
            "tucked": np.radians([57.33, -65.0, 54.0])}


def assert_bit_identical(a, b):
    for m in METRICS:
        assert a["metrics"][m].tobytes() == b["metrics"][m].tobytes(), m
        assert a["summary"][m] == b["summary"][m], m
    for key in ("G_true", "G_model", "tip_world_true", "tip_world_model"):
        assert np.asarray(a[key]).tobytes() == np.asarray(b[key]).tobytes(), key
    assert a["samples"]["p"].tobytes() == b["samples"]["p"].tobytes()


ENGINE_RTOL = 1e-12  # C engine vs NumPy reference, relative to each quantity's largest magnitude


def assert_engines_agree(a, b):
    """The C engine's results equal the NumPy reference's to ENGINE_RTOL (same samples exactly)."""
    assert (a["config"]["backend"], b["config"]["backend"]) == ("reference", "c")
    assert a["samples"]["p"].tobytes() == b["samples"]["p"].tobytes()
    for m in METRICS:
        scale = np.max(np.abs(a["metrics"][m]))
        np.testing.assert_allclose(b["metrics"][m], a["metrics"][m], rtol=0, atol=ENGINE_RTOL * scale,
                                   err_msg=m)
        for k in ("p95", "max", "mean"):
            assert abs(b["summary"][m][k] - a["summary"][m][k]) <= ENGINE_RTOL * scale, (m, k)
        if a["summary"][m]["ci"] is not None:
            np.testing.assert_allclose(b["summary"][m]["ci"], a["summary"][m]["ci"], rtol=0,
                                       atol=ENGINE_RTOL * scale, err_msg=m)
    for key in ("G_true", "G_model", "tip_world_true", "tip_world_model"):
        ref = np.asarray(a[key])
        np.testing.assert_allclose(b[key], ref, rtol=0, atol=ENGINE_RTOL * np.max(np.abs(ref)), err_msg=key)


def numpy_trig_is_the_c_librarys():
    """The C kernel takes sin and cos from the C library (cos(-x) as cos(x), sin(-x) as -sin(x));
    the NumPy reference calls numpy.sin/cos.  True where those are the C library's functions on
    pitch- and roll-like values (math.sin/cos are the C library's)."""
    x = np.random.default_rng(0).normal(0.1, 0.3, 2000)
    c_cos, c_sin = np.array([math.cos(v) for v in x]), np.array([math.sin(v) for v in x])
    return (np.array_equal(np.cos(x), c_cos) and np.array_equal(np.sin(x), c_sin)
            and np.array_equal(np.cos(-x), c_cos) and np.array_equal(np.sin(-x), -c_sin))


# The C kernel mirrors every NumPy operation of the reference (mc_kernels.h); with the NumPy it
# was written against, and where NumPy's float64 sin/cos are the C library's, the two agree bit
# for bit.  Other NumPy versions may round a vectorised sin/cos, sqrt or reduction differently:
# there the tolerance check above is the contract.
RECORDED_NUMPY = "2.4."
bit_exact_numpy = pytest.mark.skipif(
    not np.__version__.startswith(RECORDED_NUMPY) or not numpy_trig_is_the_c_librarys(),
    reason=f"bit-exact C/NumPy agreement is recorded for NumPy {RECORDED_NUMPY}x with the C "
           f"library's sin/cos; this is {np.__version__} "
           f"({'' if numpy_trig_is_the_c_librarys() else 'not '}the C library's sin/cos; "
           f"the 1e-12 tolerance tests still run)")


@pytest.mark.parametrize("posture", list(POSTURES))
def test_c_engine_equals_numpy_reference_paper_setting(arm_c, posture):
    """Table 5 setting (N = 1000, seed 42, 2000 resamples)."""
    a = monte_carlo(arm_c, POSTURES[posture], n=1000, seed=42, backend="reference")
    b = monte_carlo(arm_c, POSTURES[posture], n=1000, seed=42)
    assert_engines_agree(a, b)


def batch_trig_is_libms(arm, q):
    """The C engine's gravity torques run through the SIMD batch, whose sin/cos may differ from
    the C library's by 1 ulp (docs/EMBEDDING.md); the engine is bit-identical to the NumPy
    reference where, for this posture's link angles, they do not: the batch then equals the
    one-state call bit for bit."""
    from slopesim import native
    q = np.ascontiguousarray(q, dtype=float)
    g = np.array([0.3, -0.2, -9.8])
    G_batch = np.empty((16, 3))
    assert native.batch("gravity_torque", 16, (q, np.ascontiguousarray(arm.p), g), (0, 0, 0), (G_batch,)) == 0
    return all(np.array_equal(row, arm.gravity_torque(q, g)) for row in G_batch)


@bit_exact_numpy
@pytest.mark.parametrize("posture", list(POSTURES))
def test_c_engine_bit_identical_with_recorded_numpy(arm_c, posture):
    if not batch_trig_is_libms(arm_c, POSTURES[posture]):
        pytest.skip("the SIMD sin/cos differ from the C library's at this posture's link angles")
    assert_bit_identical(monte_carlo(arm_c, POSTURES[posture], n=1000, seed=42, backend="reference"),
                         monte_carlo(arm_c, POSTURES[posture], n=1000, seed=42))


@bit_exact_numpy
@pytest.mark.parametrize("kwargs", [
    dict(pitch_sd_deg=0.0, pitch_deg=0.0),           # d_pitch = +-0, pitch 0: sin(pitch) = +-0
    dict(roll_sd_deg=0.0, pitch_deg=-7.5),           # d_roll = +-0: sin(roll) = +-0
    dict(attitude_sd_deg=0.0, pitch_deg=0.0, com_rel=0.2),
    dict(attitude_sd_deg=40.0, pitch_deg=60.0),      # pitches beyond 90 deg: cos(pitch) < 0
    dict(n=1, n_boot=0),
])
def test_c_engine_bit_identical_with_recorded_numpy_edge_attitudes(arm_c, kwargs):
    if not batch_trig_is_libms(arm_c, Q_MID):
        pytest.skip("the SIMD sin/cos differ from the C library's at this posture's link angles")
    kwargs = {"n": 2000, "n_boot": 0, "seed": 5, "check_limits": False, **kwargs}
    assert_bit_identical(monte_carlo(arm_c, Q_MID, backend="reference", **kwargs),
                         monte_carlo(arm_c, Q_MID, **kwargs))


@pytest.mark.parametrize("kwargs", [
    dict(n=20_000, n_boot=0, seed=3),
    dict(n=3000, n_boot=50, pitch_sd_deg=0.0, pitch_deg=0.0),
    dict(n=3000, n_boot=0, roll_sd_deg=0.0, pitch_deg=-7.5),
    dict(n=500, n_boot=20, **ZERO),
    dict(n=1, n_boot=5),
])
def test_c_engine_equals_numpy_reference(arm_c, kwargs):
    assert_engines_agree(monte_carlo(arm_c, Q_MID, backend="reference", **kwargs),
                         monte_carlo(arm_c, Q_MID, backend="c", **kwargs))


def test_table5_midrange_values_pinned(arm_c):
    """Table 5 mid-range row as computed before the C fast path (docs/REPRODUCTION.md), to 1e-12
    (robust to ulp-level platform differences, not to any change of sampling or statistics)."""
    s = monte_carlo(arm_c, Q_MID, n=1000, seed=42)["summary"]
    pinned = {"torque_pct": (3.9864808969157774, (3.7920339061297614, 4.241015038355761),
                             6.225448331960028),
              "tip_cm": (3.586487629848023, (3.4407736467583696, 3.805365455259941),
                         5.4904509895686555)}
    for m, (p95, ci, mx) in pinned.items():
        assert s[m]["p95"] == pytest.approx(p95, rel=1e-12)
        assert s[m]["ci"] == pytest.approx(ci, rel=1e-12)
        assert s[m]["max"] == pytest.approx(mx, rel=1e-12)


def test_evaluation_errors_same_in_both_paths(arm_c):
    n = 4
    P = np.tile(arm_c.p, (n, 1))
    smp = {"p": P, "d_pitch": np.zeros(n), "d_roll": np.zeros(n)}
    pitch, roll = np.full(n + 1, 0.1), np.zeros(n + 1)
    with pytest.raises(ValueError, match=r"\|\|G_true\|\| = 0"):   # the relative error is undefined
        mc._evaluate_numpy(arm_c, Q_MID, P, pitch, roll, np.zeros((n + 1, 3)))
    with pytest.raises(ValueError, match=r"\|\|G_true\|\| = 0"):
        mc._evaluate_c(arm_c, Q_MID, smp, 0.1, g=0.0)
    P_bad = P.copy()
    P_bad[2, IDX["m2"]] = -1.0                # a model call fails: RuntimeError with the C status
    with pytest.raises(RuntimeError, match=r"SLOPESIM_E_PARAM \(3\)"):
        mc._evaluate_numpy(arm_c, Q_MID, P_bad, pitch, roll, arm_c.gravity_vector(pitch, roll))
    with pytest.raises(RuntimeError, match=r"slopesim_mc_evaluate: SLOPESIM_E_PARAM \(3\)"):
        mc._evaluate_c(arm_c, Q_MID, {**smp, "p": P_bad}, 0.1)


def test_bootstrap_kernel_equals_partition(rng):
    x = rng.gamma(2.0, size=(30_000, 3))
    fast = bootstrap_percentile(x, 95.0, n_boot=200, seed=7)
    slow = bootstrap_percentile(x, 95.0, n_boot=200, seed=7, backend="reference")
    assert fast["boot"].tobytes() == slow["boot"].tobytes()
    assert np.array_equal(fast["ci_low"], slow["ci_low"])


def _order_stats(pos, k0, k1, work_len=None):
    from slopesim import native
    b, n = pos.shape
    work = np.empty(native.order_stats_work(n) if work_len is None else work_len, dtype=np.int32)
    lo, hi = np.empty(b, dtype=np.int32), np.empty(b, dtype=np.int32)
    st = native.order_stats_i32(b, n, np.ascontiguousarray(pos, dtype=np.int32), k0, k1, lo, hi, work)
    return st, lo, hi


@pytest.mark.parametrize("n", [1, 2, 3, 64, 65, 1000, 4097])
def test_order_stats_kernel_exact(rng, n):
    """Every rank pair, uniform and skewed rows (the latter take the general path)."""
    ks = {(0, 0), (0, min(1, n - 1)), (n - 1, n - 1), (max(n - 2, 0), n - 1), (0, n - 1),
          (int(0.95 * (n - 1)), min(int(0.95 * (n - 1)) + 1, n - 1)), (n // 2, n // 2)}
    rows = [rng.integers(0, n, size=(6, n)), (rng.random((6, n)) ** 4 * n).astype(int),
            np.full((2, n), n - 1)]
    for pos in rows:
        s = np.sort(pos, axis=1)
        for k0, k1 in ks:
            st, lo, hi = _order_stats(pos, k0, k1)
            assert st == 0
            assert np.array_equal(lo, s[:, k0]) and np.array_equal(hi, s[:, k1])


def test_order_stats_kernel_bad_input():
    pos = np.array([[0, 5, 1]])
    assert _order_stats(pos, 0, 1)[0] == 6                  # value outside [0, n)
    assert _order_stats(np.zeros((1, 3)), 0, 3)[0] == 6     # rank outside [0, n)
    with pytest.raises(ValueError, match="work has 1 values, needs at least"):
        _order_stats(np.zeros((1, 3)), 0, 1, work_len=1)


def _order_stats_f64(x, k0, k1):
    from slopesim import native
    x = np.ascontiguousarray(x, dtype=float)
    hist, out = np.empty(native.F64_BINS, dtype=np.int32), np.full(2, -1.0)
    st = native.f64_histogram(x.size, x, hist)
    if st == 0:
        st = native.order_stats_f64(x.size, x, k0, k1, hist, np.empty(x.size), out)
    return st, out


F64_SAMPLES = {
    "normal": lambda rng, n: rng.standard_normal(n),
    "metric-like": lambda rng, n: 4.0 * np.abs(rng.standard_normal(n)),
    "ties": lambda rng, n: rng.integers(-3, 4, n).astype(float),
    "one value": lambda rng, n: np.full(n, 2.5),
    "zeros of both signs": lambda rng, n: np.where(rng.random(n) < 0.5, -0.0, 0.0) + (rng.random(n) < 0.1),
    "infinities": lambda rng, n: np.where(rng.random(n) < 0.3, np.inf * np.sign(rng.random(n) - 0.5),
                                          rng.standard_normal(n)),
    "sorted": lambda rng, n: np.arange(n, dtype=float),
    "reversed": lambda rng, n: np.arange(n, 0, -1, dtype=float),
    "organ pipe": lambda rng, n: -np.abs(np.arange(n) - n / 2.0),
    "tiny and huge": lambda rng, n: rng.standard_normal(n) * 10.0 ** rng.integers(-300, 300, n),
}


@pytest.mark.parametrize("n", [1, 2, 3, 50, 1000, 100_003])
@pytest.mark.parametrize("kind", list(F64_SAMPLES))
def test_order_stats_f64_kernel_equals_partition(rng, kind, n):
    x = F64_SAMPLES[kind](rng, n)
    k95 = int(0.95 * (n - 1))
    ks = {(0, 0), (0, n - 1), (n - 1, n - 1), (k95, min(k95 + 1, n - 1)), (n // 2, n // 3),
          (min(n - 1, 7), 0)}
    for k0, k1 in ks:
        st, out = _order_stats_f64(x, k0, k1)
        assert st == 0
        expected = np.partition(x, (min(k0, k1), max(k0, k1)))[[k0, k1]]
        assert np.array_equal(out, expected), (k0, k1)      # equal as numbers (-0.0 == +0.0)
        assert np.array_equal(out, np.sort(x)[[k0, k1]])


def test_order_stats_f64_kernel_bad_input():
    from slopesim import native
    assert _order_stats_f64([1.0, np.nan, 2.0], 0, 1)[0] == 2     # SLOPESIM_E_NONFINITE
    assert _order_stats_f64([1.0, 2.0], 0, 2)[0] == 6             # SLOPESIM_E_ARG: rank >= n
    x, hist = np.array([1.0, 2.0, 3.0]), np.zeros(native.F64_BINS, np.int32)
    args = (np.empty(3), np.empty(2))
    assert native.order_stats_f64(3, x, 0, 1, hist, *args) == 6   # not a histogram of 3 values
    native.f64_histogram(3, np.array([1.0, 2.0, 9.0]), hist)
    assert native.order_stats_f64(3, x, 0, 2, hist, *args) == 6   # not the histogram of x
    with pytest.raises(ValueError, match=r"x must be a float64 array"):
        native.order_stats_f64(2, np.zeros(2, np.int32), 0, 1, hist, *args)
    with pytest.raises(ValueError, match=r"hist must be a int32 array"):
        native.f64_histogram(2, np.zeros(2), np.zeros(native.F64_BINS))


def test_in_memory_order_statistics_c_equal_numpy(arm_c):
    """The p95 of a run without interval: the C selection, from the histograms the kernel makes
    or from its own, gives numpy.partition's values."""
    smp = sample_priors(arm_c, 20_001, seed=3, attitude_sd_deg=0.4)
    ev = mc._evaluate_c(arm_c, Q_MID, smp, math.radians(10.0), histogram=True)
    for j, row in enumerate(ev.X):                   # the kernel's histograms are the metrics'
        assert np.array_equal(ev.hist[j], _histogram(row))
    for k0, k1 in [(19_000, 19_001), (0, 1), (20_000, 20_000)]:
        expected = mc._order_stats_numpy(ev, k0, k1)
        assert np.array_equal(mc._order_stats_c(ev, k0, k1), expected)
        assert np.array_equal(mc._order_stats_c(ev._replace(hist=None), k0, k1), expected)


def _histogram(x):
    from slopesim import native
    hist = np.empty(native.F64_BINS, np.int32)
    assert native.f64_histogram(x.size, np.ascontiguousarray(x), hist) == 0
    return hist


# ---------------------------------------------------------------- priors
PRIOR_CASES = [
    {},                                                                  # paper Section 2.5
    dict(mass_rel=0.2, com_rel=0.1, payload_mean=40.0, payload_sd=3.0, attitude_sd_deg=1.5),
    dict(mass_rel=0.0, com_rel=0.0, payload_sd=0.0, attitude_sd_deg=0.0),  # zero widths
    dict(pitch_sd_deg=0.0, roll_sd_deg=0.7, com_rel=0.0),
]


def checked_priors(**priors):
    return mc._check_priors(**{**mc.PRIOR_DEFAULTS, "pitch_sd_deg": None, "roll_sd_deg": None,
                               **priors})


def assert_same_draw(a, b):
    for key in ("p", "d_pitch", "d_roll"):
        assert a[key].shape == b[key].shape and a[key].dtype == b[key].dtype, key
        assert a[key].tobytes() == b[key].tobytes(), key


@pytest.mark.parametrize("seed", [0, 7, 42, 2**40 + 3])
@pytest.mark.parametrize("priors", PRIOR_CASES)
def test_c_draw_equals_numpy_draw(arm_c, seed, priors):
    """slopesim_mc_draw (NumPy's distributions over the generators' bit generators) gives the
    NumPy draw's arrays bit for bit and leaves the generators where Generator.uniform /
    standard_normal leave them."""
    pr = checked_priors(**priors)
    numpy_rngs, c_rngs = mc._prior_streams(seed), mc._prior_streams(seed)
    assert_same_draw(mc._draw_priors(arm_c, pr, *numpy_rngs, 3000),
                     mc._draw_priors_c(arm_c, pr, *c_rngs, 3000))
    for a, b in zip(numpy_rngs, c_rngs):
        assert a.bit_generator.state == b.bit_generator.state
    # and the streams continue alike: the next draw (and a plain NumPy call after it) agree
    assert_same_draw(mc._draw_priors(arm_c, pr, *numpy_rngs, 1),
                     mc._draw_priors_c(arm_c, pr, *c_rngs, 1))
    assert numpy_rngs[1].standard_normal() == c_rngs[1].standard_normal()
    if not priors:                                  # the public draw is the NumPy one
        assert_same_draw(sample_priors(arm_c, 3000, seed), mc._draw_priors_c(
            arm_c, pr, *mc._prior_streams(seed), 3000))


@pytest.mark.parametrize("bit_generator", [np.random.PCG64DXSM, np.random.MT19937,
                                           np.random.Philox, np.random.SFC64])
def test_c_draw_over_other_bit_generators(arm_c, bit_generator):
    """Any numpy BitGenerator works (the draw only calls its next_double / next_uint64)."""
    pr = checked_priors(attitude_sd_deg=0.4)
    a = [np.random.Generator(bit_generator(s)) for s in np.random.SeedSequence(9).spawn(2)]
    b = [np.random.Generator(bit_generator(s)) for s in np.random.SeedSequence(9).spawn(2)]
    for m in (1, 999, 2000):
        assert_same_draw(mc._draw_priors(arm_c, pr, *a, m), mc._draw_priors_c(arm_c, pr, *b, m))


def test_c_draw_holds_the_bit_generator_locks(arm_c, monkeypatch):
    """The bit generators are drawn from with their locks held, as Generator methods do."""
    import threading
    from slopesim import native
    rngs = mc._prior_streams(1)
    seen = []

    def held_elsewhere(lock):   # whether another thread could not take the lock now
        free = []

        def probe():
            free.append(lock.acquire(blocking=False))
            if free[0]:
                lock.release()

        t = threading.Thread(target=probe)
        t.start()
        t.join()
        return not free[0]

    def spy(*args):
        seen.append([held_elsewhere(r.bit_generator.lock) for r in rngs])
        return mc_draw(*args)

    mc_draw = native.mc_draw
    monkeypatch.setattr(native, "mc_draw", spy)
    mc._draw_priors_c(arm_c, checked_priors(), *rngs, 10)
    assert seen == [[True, True]]
    assert [held_elsewhere(r.bit_generator.lock) for r in rngs] == [False, False]


def test_c_draw_bad_generators(arm_c):
    from slopesim import native
    rng = np.random.default_rng(0)
    args = (5, np.asarray(arm_c.p), 0.05, 0.05, 15.0, 0.5, 0.01, 0.01, np.empty((5, len(PARAM_NAMES))),
            np.empty(5), np.empty(5))
    cap = rng.bit_generator.capsule
    with pytest.raises(ValueError, match=r"slopesim_mc_draw: mech must be the capsule of a "
                                         r"numpy.random BitGenerator"):
        native.mc_draw(rng, cap, *args)
    with pytest.raises(ValueError, match=r"slopesim_mc_draw: att must be the capsule"):
        native.mc_draw(cap, rng.bit_generator.ctypes, *args)
    with pytest.raises(ValueError, match="mech and att must be two different bit generators"):
        native.mc_draw(cap, cap, *args)
    with pytest.raises(AttributeError):             # a legacy RandomState has no .bit_generator
        mc._draw_priors_c(arm_c, checked_priors(), np.random.RandomState(0), rng, 5)


@pytest.mark.parametrize("priors, arm_com", [
    (dict(payload_mean=1.0, payload_sd=1.0), None),
    (dict(payload_mean=1.0, payload_sd=0.3), None),
    (dict(com_rel=0.5), (0.729, 0.476, 0.5)),       # the tool CoM beyond the tool length
    (dict(com_rel=0.9), (1.5, 0.476, 0.2)),         # the boom's
])
@pytest.mark.parametrize("first", [None, 2000])
def test_c_draw_same_prior_errors(arm_c, priors, arm_com, first):
    """Both draws reject the same samples with the same message (counts and maxima included)."""
    arm = arm_c if arm_com is None else ArmModel(arm_c.params.replace(com=arm_com), backend="c")
    pr = checked_priors(**priors)
    errors = []
    for draw in (mc._draw_priors, mc._draw_priors_c):
        with pytest.raises(ValueError) as e:
            draw(arm, pr, *mc._prior_streams(42), 5000, first)
        errors.append(str(e.value))
    assert errors[0] == errors[1]
    assert errors[0].startswith(("payload_mean/payload_sd: ", "com_rel: "))
    assert ("of a streamed run" in errors[0]) == (first is not None)


def test_sampled_priors_have_requested_statistics(arm_c):
    n = 200_000
    s = sample_priors(arm_c, n, seed=42)
    p, p0 = s["p"], arm_c.p
    se = 1.0 / math.sqrt(n)
    for name in ("m1", "m2", "c1", "c2", "c3"):
        rel = p[:, IDX[name]] / p0[IDX[name]] - 1.0
        assert rel.min() >= -0.05 and rel.max() <= 0.05              # bounds respected
        assert rel.min() < -0.0499 and rel.max() > 0.0499            # and reached
        assert abs(rel.mean()) < 5 * se * 0.05 / math.sqrt(3)
        assert rel.std() == pytest.approx(0.05 / math.sqrt(3), rel=0.01)
        for k in range(5):                                           # deciles of a uniform
            frac = np.mean(rel < -0.05 + 0.1 * (k + 1) / 5)
            assert frac == pytest.approx((k + 1) / 5, abs=0.005)
    m3 = p[:, IDX["m3"]]
    assert abs(m3.mean() - 15.0) < 5 * 0.5 * se
    assert m3.std() == pytest.approx(0.5, rel=0.01)
    sd = math.radians(0.25)
    for key in ("d_pitch", "d_roll"):
        assert abs(s[key].mean()) < 5 * sd * se
        assert s[key].std() == pytest.approx(sd, rel=0.01)
    # unsampled entries exactly nominal
    for name in ("L1", "L2", "L3", "I1", "I2", "I3", "bx", "bz"):
        assert np.all(p[:, IDX[name]] == p0[IDX[name]])
    # independence: all pairwise correlations of the 8 sampled quantities are ~0
    X = np.column_stack([p[:, IDX[k]] for k in ("m1", "m2", "c1", "c2", "c3", "m3")]
                        + [s["d_pitch"], s["d_roll"]])
    C = np.corrcoef(X.T)
    assert np.max(np.abs(C - np.eye(8))) < 5 * se


def test_tip_p95_matches_normal_quantile_at_large_n(arm_c, ref):
    """In-plane tip error ~ r |d_alpha| (roll enters at 2nd order): p95 -> r sigma Phi^-1(0.975)."""
    res = monte_carlo(arm_c, Q_MID, n=100_000, n_boot=0)
    x, z = ref.tool_point(Q_MID, arm_c.p)
    expected = 100 * math.hypot(x, z) * math.radians(0.25) * ndtri(0.975)
    assert res["summary"]["tip_inplane_cm"]["p95"] == pytest.approx(expected, rel=0.015)


# ---------------------------------------------------------------- bootstrap
def test_bootstrap_equals_plain_resampling(rng):
    x = rng.gamma(2.0, size=1000)
    bs = bootstrap_percentile(x, 95.0, n_boot=500, seed=42)
    assert bs["estimate"] == np.percentile(x, 95)
    # the same positions, used the textbook way: percentile of the resampled sorted data
    pos = np.random.default_rng([42, 1]).integers(0, 1000, size=(500, 1000), dtype=np.int32)
    naive = np.percentile(np.sort(x)[pos], 95, axis=1)
    np.testing.assert_allclose(bs["boot"], naive, rtol=1e-15, atol=0)
    lo, hi = np.percentile(naive, [2.5, 97.5])
    assert (bs["ci_low"], bs["ci_high"]) == pytest.approx((lo, hi), rel=1e-15)


def test_bootstrap_chunking_and_columns(rng):
    x = rng.normal(size=(30_000, 2))      # 30000 * n_boot > one chunk
    both = bootstrap_percentile(x, n_boot=300, seed=1)
    first = bootstrap_percentile(x[:, 0], n_boot=300, seed=1)
    assert both["estimate"][0] == first["estimate"]
    assert np.array_equal(both["boot"][:, 0], first["boot"])
    np.testing.assert_allclose(both["estimate"], np.percentile(x, 95, axis=0), rtol=1e-15)


def test_bootstrap_interval_coverage(rng):
    """Percentile interval of the p95 of N(0,1) samples covers the true 1.6449 about 95 % of the time."""
    true = ndtri(0.95)
    hits = [bootstrap_percentile(rng.standard_normal(400), n_boot=400, seed=k)
            for k in range(200)]
    cover = np.mean([h["ci_low"] <= true <= h["ci_high"] for h in hits])
    assert 0.88 <= cover <= 0.99


def test_bootstrap_interval_contains_p95_and_narrows_with_n(arm_c):
    r1 = monte_carlo(arm_c, Q_MID, n=1000)
    r2 = monte_carlo(arm_c, Q_MID, n=10_000)
    for m in METRICS:
        s1, s2 = r1["summary"][m], r2["summary"][m]
        for s in (s1, s2):
            assert s["ci"][0] <= s["p95"] <= s["ci"][1] <= s["max"]
        assert s2["ci"][1] - s2["ci"][0] < s1["ci"][1] - s1["ci"][0]


def test_convergence_helper(arm_c):
    conv = p95_convergence(arm_c, Q_MID, ns=(300, 3000), n_boot=100)
    assert conv["n"] == [300, 3000]
    direct = monte_carlo(arm_c, Q_MID, n=3000, n_boot=100)
    for m in METRICS:
        assert len(conv["summary"][m]) == 2
        assert conv["summary"][m][1] == direct["summary"][m]
    assert "torque_pct" in format_summary(direct)


def test_large_n_c_engine_equals_numpy_engine(arm_c):
    # speed is measured by `make bench`, never here; this checks the large-N path is right
    kwargs = dict(n=100_000, seed=7, n_boot=0)
    assert_engines_agree(monte_carlo(arm_c, Q_MID, backend="reference", **kwargs),
                         monte_carlo(arm_c, Q_MID, backend="c", **kwargs))


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize("kwargs, message", [
    (dict(n=0), r"n: must be an integer >= 1, got 0"),
    (dict(n=-5), r"n: must be an integer >= 1"),
    (dict(n=2.5), r"n: expected an integer >= 1, got 2.5"),
    (dict(n=True), r"n: expected an integer"),
    (dict(seed=-1), r"seed: must be an integer >= 0"),
    (dict(attitude_sd_deg=-0.1), r"attitude_sd_deg: must be >= 0 deg \(valid range \[0, inf\)\)"),
    (dict(attitude_sd_deg=np.inf), r"attitude_sd_deg: must be finite"),
    (dict(pitch_sd_deg=-1.0), r"pitch_sd_deg: must be >= 0"),
    (dict(payload_sd=-0.5), r"payload_sd: must be >= 0 kg"),
    (dict(payload_sd=np.nan), r"payload_sd: must be finite"),
    (dict(payload_mean=0.0), r"payload_mean: must be > 0 kg"),
    (dict(mass_rel=1.0), r"mass_rel: relative bound must be in \[0, 1\)"),
    (dict(mass_rel=-0.01), r"mass_rel: relative bound must be in \[0, 1\)"),
    (dict(com_rel=1.5), r"com_rel: relative bound must be in \[0, 1\)"),
    (dict(com_rel=np.nan), r"com_rel: must be finite"),
    (dict(mass_rel="5%"), r"mass_rel: expected a real number"),
    (dict(pitch_deg=np.nan), r"pitch_deg: must be finite"),
    (dict(pitch_deg=90.0), r"pitch_deg: nominal pitch must be in \(-90, 90\) deg"),
    (dict(n_boot=-1), r"n_boot: must be an integer >= 0"),
    (dict(percentile=100.0), r"percentile: must be in \(0, 100\)"),
    (dict(ci_level=1.0), r"ci_level: must be in \(0, 1\)"),
    (dict(payload_mean=1.0, payload_sd=1.0), r"payload_mean/payload_sd: \d+ of 100 sampled payload"),
])
def test_bad_arguments(arm_c, kwargs, message):
    args = dict(n=100, n_boot=0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        monte_carlo(arm_c, Q_MID, **args)


@pytest.mark.parametrize("q, message", [
    ([0.1, 0.2], r"q: expected one posture of shape \(3,\)"),
    (np.zeros((2, 3)), r"q: expected one posture of shape \(3,\)"),
    ([0.1, np.nan, 0.0], r"q: must be finite"),
    ([35.0, -50.0, 10.0], r"q: boom angle q\[0\] = 2005\.3523 deg is outside its joint limits "
                          r"\[-20, 60\] deg \(q is in radians"),
    (np.radians([35.0, -50.0, 70.0]), r"q: tool angle q\[2\] = 70\.0000 deg .*\[-120, 60\] deg"),
])
def test_bad_posture(arm_c, q, message):
    with pytest.raises(ValueError, match=message):
        monte_carlo(arm_c, q, n=10, n_boot=0)


def test_posture_outside_limits_allowed_on_request(arm_c):
    res = monte_carlo(arm_c, np.radians([35.0, -50.0, 70.0]), n=10, n_boot=0, check_limits=False)
    assert res["metrics"]["tip_cm"].shape == (10,)


def test_other_bad_inputs(arm_c):
    with pytest.raises(ValueError, match="arm: expected a slopesim.ArmModel"):
        monte_carlo("e20", Q_MID)
    with pytest.raises(ValueError, match="backend: expected one of 'c', 'reference', got 'gpu'"):
        monte_carlo(arm_c, Q_MID, n=10, backend="gpu")
    with pytest.raises(ValueError, match=r"ns: must be an integer >= 1, got 0"):
        p95_convergence(arm_c, Q_MID, ns=(100, 0))
    with pytest.raises(ValueError, match="ns: expected a sequence"):
        p95_convergence(arm_c, Q_MID, ns=5)
    with pytest.raises(ValueError, match=r"n_boot: must be an integer >= 1"):
        bootstrap_percentile(np.ones(10), n_boot=0)
    with pytest.raises(ValueError, match="x: must be finite"):
        bootstrap_percentile([1.0, np.nan])
    sample_priors(arm_c, 1000, com_rel=0.99)   # E20: c_k (1 + 0.99) < L_k for every link
    near_tip = ArmModel(arm_c.params.replace(com=(0.729, 0.476, 0.5)), backend="c")
    with pytest.raises(ValueError, match=r"com_rel: tool CoM distance sampled beyond the link length"):
        sample_priors(near_tip, 1000, com_rel=0.5)


# ---------------------------------------------------------------- nominal roll
def rotation_closed_form(pitch, roll):
    """R_B^W = R_y(-a) R_x(b), written out (batched over the leading axis)."""
    ca, sa, cb, sb = np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    zero, one = np.zeros_like(ca), np.ones_like(ca)
    Ry = np.stack([np.stack([ca, zero, -sa], -1), np.stack([zero, one, zero], -1),
                   np.stack([sa, zero, ca], -1)], -2)
    Rx = np.stack([np.stack([one, zero, zero], -1), np.stack([zero, cb, -sb], -1),
                   np.stack([zero, sb, cb], -1)], -2)
    return Ry @ Rx


def test_roll_zero_is_the_roll_free_evaluation(arm_c):
    """roll_deg = 0 (given or default) is the roll-free run bit for bit: the reference's metrics
    equal a direct evaluation at the attitudes (alpha0 + d_alpha, d_beta), -0.0 errors included
    (roll_sd_deg = 0 draws d_beta = +-0), and both backends' explicit roll 0 is the default."""
    alpha0 = math.radians(10.0)
    for kwargs in (dict(n=2000, seed=3), dict(n=500, seed=5, roll_sd_deg=0.0)):
        ref_run = monte_carlo(arm_c, Q_MID, n_boot=0, backend="reference", roll_deg=0.0, **kwargs)
        smp = ref_run["samples"]
        if "roll_sd_deg" in kwargs:
            assert np.any(np.signbit(smp["d_roll"]))          # some -0.0 errors are exercised
        pitch = np.concatenate([[alpha0], alpha0 + smp["d_pitch"]])
        roll = np.concatenate([[0.0], smp["d_roll"]])
        X, G_true, G_model, w_true, w_model = mc._evaluate_numpy(
            arm_c, Q_MID, smp["p"], pitch, roll, arm_c.gravity_vector(pitch, roll))
        for j, m in enumerate(METRICS):
            assert ref_run["metrics"][m].tobytes() == X[j].tobytes(), m
        for key, v in (("G_true", G_true), ("G_model", G_model), ("tip_world_true", w_true),
                       ("tip_world_model", w_model)):
            assert ref_run[key].tobytes() == v.tobytes(), key
        for backend in ("c", "reference"):
            a = monte_carlo(arm_c, Q_MID, n_boot=20, backend=backend, **kwargs)
            b = monte_carlo(arm_c, Q_MID, n_boot=20, backend=backend, roll_deg=0, **kwargs)
            assert_bit_identical(a, b)
            assert a["config"]["roll_deg"] == b["config"]["roll_deg"] == 0.0


ROLL_CASES = [5.0, -12.0, 30.0, 75.0]


@pytest.mark.parametrize("roll_deg", ROLL_CASES)
@pytest.mark.parametrize("posture", list(POSTURES))
def test_c_engine_equals_numpy_reference_with_nominal_roll(arm_c, posture, roll_deg):
    kwargs = dict(n=1000, seed=42, pitch_deg=8.0, roll_deg=roll_deg)
    a = monte_carlo(arm_c, POSTURES[posture], backend="reference", **kwargs)
    b = monte_carlo(arm_c, POSTURES[posture], **kwargs)
    assert_engines_agree(a, b)
    assert a["config"]["roll_deg"] == b["config"]["roll_deg"] == roll_deg


@pytest.mark.parametrize("kwargs", [
    dict(n=3000, n_boot=0, roll_sd_deg=0.0, roll_deg=20.0),        # true roll = the nominal one
    dict(n=3000, n_boot=50, pitch_sd_deg=0.0, pitch_deg=0.0, roll_deg=-40.0),
    dict(n=2000, n_boot=0, attitude_sd_deg=40.0, pitch_deg=30.0, roll_deg=70.0,
         check_limits=False),                                      # rolls beyond 90 deg
    dict(n=500, n_boot=20, roll_deg=15.0, **ZERO),
    dict(n=1, n_boot=5, roll_deg=-3.0),
])
def test_c_engine_equals_numpy_reference_nominal_roll_edges(arm_c, kwargs):
    assert_engines_agree(monte_carlo(arm_c, Q_MID, backend="reference", **kwargs),
                         monte_carlo(arm_c, Q_MID, backend="c", **kwargs))


@bit_exact_numpy
@pytest.mark.parametrize("kwargs", [
    dict(roll_deg=12.0),
    dict(roll_deg=-33.0, pitch_deg=-5.0),
    dict(roll_deg=20.0, roll_sd_deg=0.0),
    dict(roll_deg=70.0, pitch_deg=30.0, attitude_sd_deg=40.0),
])
@pytest.mark.parametrize("posture", list(POSTURES))
def test_c_engine_bit_identical_with_nominal_roll(arm_c, posture, kwargs):
    if not batch_trig_is_libms(arm_c, POSTURES[posture]):
        pytest.skip("the SIMD sin/cos differ from the C library's at this posture's link angles")
    kwargs = {"n": 2000, "n_boot": 0, "seed": 5, "check_limits": False, **kwargs}
    assert_bit_identical(monte_carlo(arm_c, POSTURES[posture], backend="reference", **kwargs),
                         monte_carlo(arm_c, POSTURES[posture], **kwargs))


@pytest.mark.parametrize("backend", ["c", "reference"])
@pytest.mark.parametrize("roll_deg", [-30.0, 15.0, 89.0])
def test_nominal_roll_without_errors_true_equals_model(arm_c, ref, backend, roll_deg):
    """Zero priors and zero attitude errors at a nominal roll: true and model coincide (every
    metric exactly 0), and the model is G(q; g^S(alpha0, beta0)) and R_B^W(alpha0, beta0) r."""
    alpha0, beta0 = math.radians(10.0), math.radians(roll_deg)
    res = monte_carlo(arm_c, Q_MID, n=50, pitch_deg=10.0, roll_deg=roll_deg, n_boot=20,
                      backend=backend, **ZERO)
    for m in METRICS:
        assert np.all(res["metrics"][m] == 0.0), m
        assert res["summary"][m]["p95"] == res["summary"][m]["max"] == 0.0
    assert np.array_equal(res["G_true"], np.tile(res["G_model"], (50, 1)))
    assert np.array_equal(res["tip_world_true"], np.tile(res["tip_world_model"], (50, 1)))
    G_ref = ref.gravity_torque(Q_MID, arm_c.p, gravity_closed_form(alpha0, beta0))
    np.testing.assert_allclose(res["G_model"], G_ref, rtol=1e-10)
    np.testing.assert_allclose(res["G_model"], arm_c.gravity_torque(
        Q_MID, arm_c.gravity_vector(alpha0, beta0)), rtol=1e-12)
    x, z = ref.tool_point(Q_MID, arm_c.p)
    np.testing.assert_allclose(res["tip_world_model"],
                               rotation_closed_form(alpha0, beta0) @ [x, 0.0, z], rtol=1e-12, atol=1e-15)
    # the nominal roll really is applied: the roll-free model differs
    flat = monte_carlo(arm_c, Q_MID, n=5, pitch_deg=10.0, n_boot=0, backend=backend, **ZERO)
    assert not np.allclose(flat["G_model"], res["G_model"])


@pytest.mark.parametrize("roll_deg", [0.0, 20.0, -35.0])
def test_roll_error_torque_at_nominal_roll(arm_c, ref, roll_deg):
    """Roll error only, at a nominal roll beta0: the torque metric from ArmModel.gravity_torque at
    the sampled attitudes, and in closed form (g^S_y does no work, G linear in g^S):
    ||G_t - G_m|| = g cos(a0) |cos(b0 + d) - cos(b0)| ||G(q; (0, 0, -1))||."""
    alpha0, beta0 = math.radians(10.0), math.radians(roll_deg)
    res = monte_carlo(arm_c, Q_MID, n=400, seed=5, n_boot=0, roll_deg=roll_deg, pitch_sd_deg=0.0,
                      roll_sd_deg=1.0, **MECH_ZERO)
    dr = res["samples"]["d_roll"]
    G_t = arm_c.gravity_torque(Q_MID, arm_c.gravity_vector(np.full_like(dr, alpha0), beta0 + dr))
    G_m = arm_c.gravity_torque(Q_MID, arm_c.gravity_vector(alpha0, beta0))
    expected = 100 * np.linalg.norm(G_t - G_m, axis=1) / np.linalg.norm(G_t, axis=1)
    np.testing.assert_allclose(res["metrics"]["torque_pct"], expected, rtol=1e-9)
    np.testing.assert_allclose(res["G_true"], G_t, rtol=1e-12, atol=1e-12 * np.abs(G_t).max())
    Gz = ref.gravity_torque(Q_MID, arm_c.p, np.array([0.0, 0.0, -1.0]))
    # cos(b0 + d) - cos(b0) = -2 sin(b0 + d/2) sin(d/2), without the cancellation
    num = G0 * math.cos(alpha0) * np.abs(2 * np.sin(beta0 + dr / 2) * np.sin(dr / 2)) * np.linalg.norm(Gz)
    # (atol: the metric is a difference of torques, rounded to ~1e-16 of ||G||, i.e. 1e-14 %)
    np.testing.assert_allclose(res["metrics"]["torque_pct"], 100 * num / np.linalg.norm(G_t, axis=1),
                               rtol=1e-6, atol=1e-12)
    # first order in d for a nominal roll, second order without one: doubling the error's sd
    # (same random numbers) doubles resp. quadruples the error
    wide = monte_carlo(arm_c, Q_MID, n=400, seed=5, n_boot=0, roll_deg=roll_deg, pitch_sd_deg=0.0,
                       roll_sd_deg=2.0, **MECH_ZERO)
    ratio = np.median(wide["metrics"]["torque_pct"] / res["metrics"]["torque_pct"])
    assert ratio == pytest.approx(4.0 if roll_deg == 0.0 else 2.0, rel=0.02)


def test_tip_error_at_nominal_roll_independent_of_pitch(arm_c, ref):
    """Pitch and roll errors at nominal (a0, b0): ||(R_y(-da) R_x(db) - I) R_x(b0) [x, 0, z]||,
    the same for every nominal pitch, different for another nominal roll; in-plane (world x, z)
    and about the boom pivot likewise."""
    x, z = ref.tool_point(Q_MID, arm_c.p)
    bx, bz = arm_c.params.base
    beta0 = math.radians(25.0)
    res = {a: monte_carlo(arm_c, Q_MID, n=300, seed=4, pitch_deg=a, roll_deg=25.0, n_boot=0,
                          attitude_sd_deg=1.0) for a in (0.0, 12.0, -20.0)}
    da, db = res[0.0]["samples"]["d_pitch"], res[0.0]["samples"]["d_roll"]
    D = rotation_closed_form(da, db) - np.eye(3)
    Rb0 = rotation_closed_form(0.0, beta0)
    for pivot, (ox, oz) in (("", (0.0, 0.0)), ("pivot_", (bx, bz))):
        v = D @ (Rb0 @ [x - ox, 0.0, z - oz])
        for a in res:
            m = res[a]["metrics"]
            np.testing.assert_allclose(m[f"tip_{pivot}cm"], 100 * np.linalg.norm(v, axis=1), rtol=1e-8)
            np.testing.assert_allclose(m[f"tip_{pivot}inplane_cm"],
                                       100 * np.linalg.norm(v[:, [0, 2]], axis=1), rtol=1e-8)
    flat = monte_carlo(arm_c, Q_MID, n=300, seed=4, n_boot=0, attitude_sd_deg=1.0)
    assert not np.allclose(flat["metrics"]["tip_cm"], res[0.0]["metrics"]["tip_cm"], rtol=1e-3)


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_nominal_roll_streamed_and_convergence(arm_c, backend):
    """The streamed path and p95_convergence pass the nominal roll through."""
    kwargs = dict(seed=11, backend=backend, roll_deg=-18.0, ci_method="order_statistic")
    in_memory = monte_carlo(arm_c, Q_MID, n=20_000, **kwargs)
    streamed = monte_carlo(arm_c, Q_MID, n=20_000, chunk=3_001, **kwargs)
    assert streamed["config"]["streamed"] and streamed["config"]["roll_deg"] == -18.0
    for m in METRICS:
        s, r = streamed["summary"][m], in_memory["summary"][m]
        assert (s["p95"], s["max"], s["ci"]) == (r["p95"], r["max"], r["ci"]), m
        assert s["mean"] == pytest.approx(r["mean"], rel=1e-12)
    assert streamed["G_model"].tobytes() == in_memory["G_model"].tobytes()
    conv = p95_convergence(arm_c, Q_MID, ns=(500, 20_000), n_boot=0, **kwargs)
    for m in METRICS:
        assert conv["summary"][m][1]["p95"] == in_memory["summary"][m]["p95"], m
    flat = monte_carlo(arm_c, Q_MID, n=20_000, **{**kwargs, "roll_deg": 0.0})
    assert flat["summary"]["torque_pct"]["p95"] != in_memory["summary"]["torque_pct"]["p95"]
    assert "roll -18 deg" in format_summary(in_memory)


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_posterior_path_at_nominal_roll(arm_c, backend):
    """With an identified posterior and no attitude error at a nominal roll:
    G_true - G_model = Y_G(q, g^S(a0, b0)) (beta_i - beta_hat), computed here independently."""
    from slopesim import regressor as rg
    from slopesim.posterior import GravityPosterior
    beta_hat = arm_c.inertial_parameters(arm_c.p)[1][list(rg.GRAVITY_BASE_INDEX)]
    post = GravityPosterior(beta_hat, np.diag((0.01 * np.abs(beta_hat) + 1e-3) ** 2), "test")
    alpha0, beta0 = math.radians(10.0), math.radians(22.0)
    kw = dict(n=400, seed=7, n_boot=0, roll_deg=22.0, posterior=post)
    res = monte_carlo(arm_c, Q_MID, attitude_sd_deg=0.0, backend=backend, **kw)
    beta_i = arm_c.inertial_parameters(res["samples"]["p"])[1][:, list(rg.GRAVITY_BASE_INDEX)]
    YG = arm_c.gravity_regressor(Q_MID, arm_c.gravity_vector(alpha0, beta0))
    expect = (100 * np.linalg.norm((beta_i - beta_hat) @ YG.T, axis=1)
              / np.linalg.norm(beta_i @ YG.T, axis=1))
    np.testing.assert_allclose(res["metrics"]["torque_pct"], expect, rtol=1e-9, atol=1e-12)
    assert res["config"]["roll_deg"] == 22.0
    # with attitude errors: both engines agree, and the streamed run gives the same p95
    c = monte_carlo(arm_c, Q_MID, backend="c", **kw)
    r = monte_carlo(arm_c, Q_MID, backend="reference", **kw)
    assert_engines_agree(r, c)
    s = monte_carlo(arm_c, Q_MID, backend=backend, chunk=70, **kw)
    for m in METRICS:
        assert s["summary"][m]["p95"] == (c if backend == "c" else r)["summary"][m]["p95"], m


@pytest.mark.parametrize("roll_deg, message", [
    (90.0, r"roll_deg: nominal roll must be in \(-90, 90\) deg, got 90"),
    (-95.0, r"roll_deg: nominal roll must be in \(-90, 90\) deg, got -95"),
    (np.nan, r"roll_deg: must be finite"),
    (np.inf, r"roll_deg: must be finite"),
    ("5", r"roll_deg: expected a real number"),
    (True, r"roll_deg: expected a real number"),
])
def test_bad_nominal_roll(arm_c, roll_deg, message):
    with pytest.raises(ValueError, match=message):
        monte_carlo(arm_c, Q_MID, n=10, n_boot=0, roll_deg=roll_deg)
