"""slopesim traverse: the track model, the IMU, the moving-base closed loop and the CLI study."""

import json
import math
import os

import numpy as np
import pytest

from conftest import interrupt_nth_write, interrupt_slopesim
from reference_spatial import rnea_planar_locked
from slopesim import ArmModel, terrain
from slopesim import traverse as tv
from slopesim.attitude import gravity_swing_from_pitch_roll, rotation_from_pitch_roll
from slopesim.cli import main
from slopesim.terrain import ORIGIN_HEIGHT, TRACK_LENGTH, Profile, TrackModel

L = TRACK_LENGTH


@pytest.fixture(scope="module")
def arm():
    return ArmModel(backend="c")


@pytest.fixture(scope="module")
def q_ref(arm):
    return tv.air_gap_posture(arm)


def reference_base_terms(arm):
    """tau_base from the independent spatial Newton-Euler: rnea with the base motion minus rnea without."""
    p, ps, g0 = arm.p, arm.ps, np.zeros(3)

    def base_terms(q, qd, swing, omega_b, alpha_b, a_b):
        z = np.zeros_like(q)
        return (rnea_planar_locked(q, qd, z, swing, p, ps, g0, omega_b, alpha_b, a_b)
                - rnea_planar_locked(q, qd, z, swing, p, ps, g0))
    return base_terms


def zero_base_terms(q, qd, swing, omega_b, alpha_b, a_b):
    return np.zeros_like(q)


def run_study_runs(arm, q_ref, profile, specs, imu, dt, base_terms=None, swing=0.0, v_max=None, settle=tv.SETTLE_S,
                   plant_base_terms=None):
    x_start, x_end = profile.start - L / 2 - tv.LEAD_M, profile.end + L / 2
    v_max = v_max or max(s.speed for s in specs)
    track = TrackModel(profile, (x_start - 0.01, x_end + v_max * (tv.SETTLE_S + dt) + 0.05))
    return tv.simulate(arm, track, specs, q_ref, x_start=x_start, x_end=x_end, imu=imu, dt=dt,
                       base_terms=base_terms, plant_base_terms=plant_base_terms, swing=swing, settle=settle)


IDEAL_IMU = tv.ImuModel(latency=0.0, bandwidth=math.inf, noise_deg=0.0, rate=200.0)


# ----------------------------------------------------------------------------- track model
def _fd_motion(motion, t, h=1e-4):
    sp, s0, sm = motion.state(t + h), motion.state(t), motion.state(t - h)
    Rd = (sp["R_bw"] - sm["R_bw"]) / (2 * h)
    W = np.einsum("nji,njk->nik", s0["R_bw"], Rd)           # R^T R_dot = [omega]_x
    omega = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=1)
    alpha = (sp["omega_b"] - sm["omega_b"]) / (2 * h)
    acc_w = (sp["p_w"] - 2 * s0["p_w"] + sm["p_w"]) / h ** 2
    return s0, omega, alpha, np.einsum("nji,nj->ni", s0["R_bw"], acc_w)


@pytest.mark.parametrize("name", ["ramp", "side-slope", "rough"])
def test_base_motion_equals_finite_differences_of_attitude_and_position(name):
    prof = terrain.builtin_profile(name, seed=3, iso_class="D", rough_length=6.0)
    track = TrackModel(prof, (prof.start - 2.0, prof.end + 4.0))
    motion = track.motion(2.0, prof.start - 1.5)
    t = np.linspace(0.05, float(motion.time_at(prof.end + 2.0)), 60)
    s0, omega, alpha, acc = _fd_motion(motion, t)
    for got, fd in ((s0["omega_b"], omega), (s0["alpha_b"], alpha), (s0["a_b"], acc)):
        scale = np.abs(got).max()
        assert scale > 1e-3                                   # something happens
        np.testing.assert_allclose(got, fd, rtol=0, atol=2e-5 * scale + 1e-7)
    np.testing.assert_allclose(s0["R_bw"], rotation_from_pitch_roll(s0["pitch"], s0["roll"]), atol=1e-15)


def test_constant_ramp_at_constant_speed_has_no_base_motion_after_the_transition():
    prof = terrain.ramp_profile(15.0, 3.0)
    track = TrackModel(prof, (-3.0, 10.0))
    motion = track.motion(1.5, -2.5)
    t_after = float(motion.time_at(prof.end + L / 2 + 0.01))
    t_before = float(motion.time_at(prof.start - L / 2 - 0.01))
    for t in (np.linspace(t_after, float(motion.time_at(9.5)), 40), np.linspace(0.0, t_before, 20)):
        st = motion.state(t)
        for key in ("omega_b", "alpha_b", "a_b"):
            assert np.abs(st[key]).max() < 1e-9, key
    st = motion.state(np.array([float(motion.time_at(9.0))]))
    assert abs(math.degrees(st["pitch"][0]) - 15.0) < 1e-12 and st["roll"][0] == 0.0
    # on the slope the patch centre moves up the slope at the track speed
    v = np.gradient(motion.state(t := np.linspace(t_after, t_after + 1, 11))["p_w"], t, axis=0)
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.5, rtol=1e-9)
    np.testing.assert_allclose(v[:, 2] / v[:, 0], math.tan(math.radians(15.0)), rtol=1e-9)


def _arc(radius, kind):
    def elevation(x):
        x = np.asarray(x, dtype=float)
        z = radius - np.sqrt(radius ** 2 - x ** 2) if kind == "circle" else x * x / (2 * radius)
        return z, z.copy()
    return Profile(name=kind, start=-3.0, end=3.0, elevation=elevation)


def test_parabola_sag_pitch_rate_is_exactly_v_over_r():
    """For z = x^2 / 2R the track's least-squares slope is exactly x / R: pitch rate v / R at the bottom."""
    R, v = 20.0, 2.0
    track = TrackModel(_arc(R, "parabola"), (-3.0, 3.0))
    motion = track.motion(v, -2.0)
    st = motion.state(np.array([float(motion.time_at(0.0))]))
    assert abs(st["x"][0]) < 1e-12 and abs(st["pitch"][0]) < 1e-12
    np.testing.assert_allclose(st["omega_b"][0], [0.0, -v / R, 0.0], atol=1e-9)   # nose-up: -y_B
    x = np.linspace(-2.0, 2.0, 9)
    np.testing.assert_allclose(track.attitude(x)[0], np.arctan(x / R), atol=1e-12)


def test_circular_arc_known_omega_and_centripetal_acceleration():
    """On a circle of radius R the chassis turns at v / R; B's origin, h above the track on the inner
    side, circles at radius R - h: a_B = (v/R)^2 (R - h) along z_B (to the track's O(L^2/R^2) smoothing)."""
    R, v, h = 20.0, 1.5, ORIGIN_HEIGHT
    track = TrackModel(_arc(R, "circle"), (-3.0, 3.0))
    motion = track.motion(v, -2.0)
    t = np.array([float(motion.time_at(x)) for x in (-1.0, 0.0, 1.0)])
    st = motion.state(t)
    np.testing.assert_allclose(st["omega_b"][:, 1], -v / R, rtol=(L / R) ** 2)
    np.testing.assert_allclose(st["omega_b"][:, [0, 2]], 0.0, atol=1e-12)
    np.testing.assert_allclose(st["alpha_b"], 0.0, atol=1e-2 * v * v / R ** 2)
    np.testing.assert_allclose(st["a_b"][:, 2], (v / R) ** 2 * (R - h), rtol=(L / R) ** 2)
    np.testing.assert_allclose(st["a_b"][:, 0:2], 0.0, atol=1e-3 * (v / R) ** 2 * R)


def test_constant_attitude_profile_gives_that_attitude():
    prof = terrain.attitude_profile([0.0, 5.0], [8.0, 8.0], [-6.0, -6.0])
    track = TrackModel(prof, (-1.0, 6.0))
    pitch, roll, _ = track.attitude(np.linspace(-1.0, 6.0, 15))
    np.testing.assert_allclose(np.degrees(pitch), 8.0, atol=1e-12)
    np.testing.assert_allclose(np.degrees(roll), -6.0, atol=1e-12)


def test_rough_profile_is_seeded_and_has_its_iso_class_level():
    a, b = terrain.rough_profile("C", 20.0, seed=5), terrain.rough_profile("C", 20.0, seed=5)
    x = np.linspace(0.0, 20.0, 1001)
    np.testing.assert_array_equal(a.elevation(x)[0], b.elevation(x)[0])
    assert not np.array_equal(a.elevation(x)[0], terrain.rough_profile("C", 20.0, seed=6).elevation(x)[0])
    zl, zr = a.elevation(x)
    assert not np.allclose(zl, zr)                                    # independent tracks
    assert np.all(a.elevation(np.array([-1.0, 0.0, 20.0, 21.0]))[0] == 0.0)   # flat outside, tapered
    d = terrain.rough_profile("D", 20.0, seed=5)
    np.testing.assert_allclose(d.elevation(x)[0], 2 * zl)             # class D = 4x the PSD of C
    # ISO 8608: sigma^2 = G_d(n0) n0^2 (1/n_min - 1/n_max) over the synthesised band
    want = math.sqrt(256e-6 * 0.01 * (1 / 0.05 - 1 / 5.0))
    assert a.info["elevation_std_m"] == pytest.approx(want, rel=1e-3)
    with pytest.raises(ValueError, match="iso_class"):
        terrain.rough_profile("Z")


# ----------------------------------------------------------------------------- CSV input
def _csv(tmp_path, text, name="p.csv"):
    f = tmp_path / name
    f.write_text(text)
    return f


def test_csv_profile_round_trip(tmp_path):
    f = _csv(tmp_path, "# surveyed\ndistance_m,pitch_deg,roll_deg\n0,0,0\n2,5,1\n\n4,10,2\n")
    prof = terrain.read_profile_csv(f)
    assert (prof.start, prof.end) == (0.0, 4.0) and prof.info["points"] == 3
    track = TrackModel(prof, (-1.0, 7.0))
    pitch, roll, _ = track.attitude(np.array([-0.8, 6.8]))
    np.testing.assert_allclose(np.degrees(pitch), [0.0, 10.0], atol=1e-9)
    np.testing.assert_allclose(np.degrees(roll), [0.0, 2.0], atol=1e-9)


@pytest.mark.parametrize("text, match", [
    ("", "empty"),
    ("distance,pitch,roll\n0,0,0\n1,0,0\n", "line 1: expected the header distance_m,pitch_deg,roll_deg"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n", "at least two rows"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n1,abc,0\n", "line 3, column pitch_deg: expected a number"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n1,0,nan\n", "line 3, column roll_deg: must be finite"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n1,0\n", "line 3: expected 3 values"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n1,31,0\n", r"line 3, column pitch_deg: 31 is outside \[-30, 30\] deg"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n1,0,-45\n", r"column roll_deg: -45 is outside \[-30, 30\] deg"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n2,0,0\n2,0,0\n", "line 4, column distance_m: 2 is not greater"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n250,0,0\n", "spans more than 200 m"),
    ("distance_m,pitch_deg,roll_deg\n1e15,0,0\n1.0000000000001e15,0,0\n",
     r"line 2, column distance_m: 1e\+15 is outside \[-1e\+06, 1e\+06\] m"),
    ("distance_m,pitch_deg,roll_deg\n0,0,0\n1,0,0\n-2e6,0,0\n", r"line 4, column distance_m: -2e\+06 is outside"),
    ("distance_m,pitch_deg,roll_deg\n5,0,0\n5.0000000001,0,0\n", "line 3, column distance_m: .* less than 1e-06 m"),
])
def test_csv_errors_name_line_column_and_range(tmp_path, text, match):
    with pytest.raises(ValueError, match=match):
        terrain.read_profile_csv(_csv(tmp_path, text))


def test_csv_far_from_the_origin_within_the_bound_works(tmp_path):
    f = _csv(tmp_path, "distance_m,pitch_deg,roll_deg\n999990,0,0\n999995,6,0\n1000000,6,0\n")
    prof = terrain.read_profile_csv(f)
    track = TrackModel(prof, (prof.start - 1.0, prof.end + 1.0))
    assert math.degrees(float(track.attitude(np.array([prof.end + 0.9]))[0][0])) == pytest.approx(6.0, abs=1e-6)


@pytest.mark.parametrize("call, match", [
    (lambda: terrain.attitude_profile([0.0, 1e15], [0, 0], [0, 0]), r"distance: \|distance\| must be at most 1e\+06"),
    (lambda: terrain.attitude_profile([0.0, 1e-9], [0, 0], [0, 0]), "distance: must increase strictly, by at least"),
    (lambda: terrain.attitude_profile([0.0, 300.0], [0, 0], [0, 0]), "distance: the profile spans 300 m"),
    (lambda: terrain.attitude_profile([0.0, 1.0], [0, 89], [0, 0]), r"pitch_deg: must be in \[-30, 30\] deg"),
    (lambda: terrain.attitude_profile([0.0, 1.0], [0, 0], [0, float("nan")]), "roll_deg"),
    (lambda: terrain.ramp_profile(float("nan")), "angle_deg: expected a finite number"),
    (lambda: terrain.ramp_profile(15.0, -1.0), r"length: must be in \(0, 200\] m"),
    (lambda: terrain.side_slope_profile(45.0), r"angle_deg: must be in \[-30, 30\] deg"),
    (lambda: terrain.rough_profile("C", 10.0, seed=-1), "seed: must be an integer in"),
    (lambda: terrain.rough_profile("C", "10"), "length: expected a finite number"),
    (lambda: Profile("p", 0.0, float("inf"), lambda x: (x, x)), "end: expected a finite number"),
    (lambda: TrackModel(terrain.ramp_profile(), (0.0, float("nan"))), "x_range end: expected a finite number"),
    (lambda: TrackModel(terrain.ramp_profile(), (0.0, 1e5)), "x_range: the end must exceed the start by at most 500 m"),
    (lambda: TrackModel(terrain.ramp_profile(), (0.0, 5.0), grid_step=1e-7),
     r"grid_step: must be in \[0.001, 0.05\] m"),
    (lambda: TrackModel(terrain.ramp_profile(), (0.0, 5.0)).motion(float("nan"), 1.0), "speed: expected a finite"),
    (lambda: TrackModel(terrain.ramp_profile(), (0.0, 5.0)).motion(1.0, -3.0), r"x_start: must be in \[0, 5\] m"),
])
def test_terrain_api_refuses_bad_numbers_by_name(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_csv_size_limits(tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="cannot read"):
        terrain.read_profile_csv(tmp_path / "missing.csv")
    (tmp_path / "bin.csv").write_bytes(b"distance_m,pitch_deg,roll_deg\n\xff\xfe,0,0\n")
    with pytest.raises(ValueError, match="not UTF-8"):
        terrain.read_profile_csv(tmp_path / "bin.csv")
    rows = "distance_m,pitch_deg,roll_deg\n" + "".join(f"{i},0,0\n" for i in range(6))
    monkeypatch.setattr(terrain, "MAX_CSV_ROWS", 5)
    with pytest.raises(ValueError, match="more than 5 rows"):
        terrain.read_profile_csv(_csv(tmp_path, rows))
    monkeypatch.setattr(terrain, "MAX_CSV_BYTES", 50)
    with pytest.raises(ValueError, match="at most 50 are read"):
        terrain.read_profile_csv(_csv(tmp_path, rows))


# ----------------------------------------------------------------------------- model pieces
def test_kernels_are_the_generated_functions_and_base_terms_match_the_spatial_reference(arm, rng):
    n = 40
    q, qd = rng.uniform(-1, 1, (n, 3)), rng.normal(size=(n, 3))
    om, al, ac, gs = (rng.normal(size=(n, 3)) for _ in range(4))
    for swing in (0.0, 0.7):
        k = tv._Kernels(arm.params, swing, n)
        D, h, G = (x.copy() for x in k.all_terms(q, qd, gs, n))
        D0, h0, G0 = arm.all_terms(q, qd, gs)
        np.testing.assert_array_equal(D, D0)
        np.testing.assert_array_equal(h, h0)
        np.testing.assert_array_equal(G, G0)
        np.testing.assert_array_equal(k.forward_dynamics(q, qd, h, gs, n), arm.forward_dynamics(q, qd, h, gs))
        tb = k.base_terms(q, qd, om, al, ac, n).copy()
        np.testing.assert_array_equal(tb, arm.base_terms(q, qd, swing, om, al, ac))
        ref = reference_base_terms(arm)(q, qd, swing, om, al, ac)
        np.testing.assert_allclose(tb, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


def test_loop_gravity_is_the_package_function(rng):
    """The loop's unchecked g^S equals slopesim's (its tip error uses ArmModel.tool_point itself)."""
    p, r = rng.uniform(-0.5, 0.5, 30), rng.uniform(-0.5, 0.5, 30)
    np.testing.assert_allclose(tv._gravity(p, r, 0.4, 9.81), gravity_swing_from_pitch_roll(p, r, 0.4, 9.81),
                               rtol=0, atol=1e-14)


def test_air_gap_posture(arm):
    q = tv.air_gap_posture(arm, gap=0.12)
    np.testing.assert_allclose(arm.tool_point(q), [tv.AIR_GAP_REACH, 0.12 - ORIGIN_HEIGHT], atol=1e-12)
    assert math.degrees(float(np.sum(q))) == pytest.approx(tv.AIR_GAP_TOOL_ANGLE_DEG)
    with pytest.raises(ValueError, match="--air-gap"):
        tv.air_gap_posture(arm, reach=6.0)


def test_imu_model_delays_filters_and_adds_seeded_noise(arm, q_ref):
    prof = terrain.ramp_profile(15.0, 1.5)

    def estimates(imu, seeds, dt=0.005):
        specs = [tv.RunSpec(3.0, "a", 0.1, (sd,), record=True) for sd in seeds]
        return [r.estimate[:, 0] for r in run_study_runs(arm, q_ref, prof, specs, imu, dt, settle=0.2)]
    a, b, c = estimates(tv.ImuModel(0.0, 5.0, 0.2, 200.0), (1, 1, 2))
    np.testing.assert_array_equal(a, b)                                  # same seed, same estimate
    assert not np.array_equal(a, c)
    (smooth,) = estimates(tv.ImuModel(0.0, 5.0, 0.0, 200.0), (1,))
    # the filter is linear: noisy minus noise-free is the low-passed noise, std 0.2 deg sqrt(dt / 2 tau)
    want = math.radians(0.2) * math.sqrt(0.005 / (2 / (2 * math.pi * 5.0)))
    assert 0.7 * want < np.std(a - smooth) < 1.3 * want
    rec = run_study_runs(arm, q_ref, prof, [tv.RunSpec(3.0, "a", 0.1, (1,), record=True)],
                         tv.ImuModel(0.0, math.inf, 0.0, 200.0), 0.001, settle=0.2)[0]
    assert np.abs(np.diff(rec.chassis["pitch"])).max() > 0
    np.testing.assert_allclose(rec.estimate[100:, 0], rec.chassis["pitch"][:-100], atol=1e-15)   # 100 ms late
    (raw,) = estimates(tv.ImuModel(0.0, math.inf, 0.2, 200.0), (1,), dt=0.001)
    noise = raw - rec.estimate[:, 0]
    blocks = noise[:5 * (noise.size // 5)].reshape(-1, 5)                # held over the 5 ms IMU period
    np.testing.assert_allclose(blocks, blocks[:, :1] * np.ones(5), atol=1e-15)
    assert np.std(blocks[:, 0]) == pytest.approx(math.radians(0.2), rel=0.1)


# ----------------------------------------------------------------------------- closed loop
def test_full_model_controller_holds_the_tip(arm, q_ref):
    prof = terrain.ramp_profile(10.0, 1.0)
    specs = [tv.RunSpec(3.0, "b"), tv.RunSpec(3.0, "a", 0.0)]
    b, a = run_study_runs(arm, q_ref, prof, specs, IDEAL_IMU, 0.005, settle=0.2)
    assert a.metrics["tip_err_max_cm"] > 0.05                         # the terrain does disturb (a); measured 1.98
    # plant and (b) share the generated base terms here, so (b)'s 0 holds by construction: this
    # checks the loop's wiring only (b gets the true attitude, no IMU delay or noise, the same gravity)
    assert b.metrics["tip_err_max_cm"] == 0.0
    # the model check: the plant's base terms from the independent spatial Newton-Euler, (b)'s
    # from the generated code.  Measured: 0.0 cm (the two differ by < 1e-12 N m, which moves no
    # joint angle by one ulp); the tip error is 1.98 cm x the relative mismatch (1e-9 -> 2.0e-9 cm)
    ref = reference_base_terms(arm)
    b_ref, a_ref = run_study_runs(arm, q_ref, prof, specs, IDEAL_IMU, 0.005, settle=0.2, plant_base_terms=ref)
    assert b_ref.metrics["tip_err_max_cm"] < 1e-12
    np.testing.assert_allclose(a_ref.tip_err, a.tip_err, rtol=1e-8, atol=1e-13)
    (b_off,) = run_study_runs(arm, q_ref, prof, specs[:1], IDEAL_IMU, 0.005, settle=0.2,
                              plant_base_terms=lambda *x: (1 + 1e-9) * arm.base_terms(*x))
    assert 1e-10 < b_off.metrics["tip_err_max_cm"] < 1e-8                # the check resolves it; measured 2.0e-9


def test_parked_model_is_exact_without_base_motion_and_its_error_vanishes_as_v_squared(arm, q_ref):
    # a constant 10 deg slope driven at constant speed: no base motion, the parked model is exact
    slope = terrain.attitude_profile([0.0, 3.0], [10.0, 10.0], [4.0, 4.0])
    run = run_study_runs(arm, q_ref, slope, [tv.RunSpec(1.0, "a", 0.0)], IDEAL_IMU, 0.005)[0]
    assert run.metrics["tip_err_max_cm"] < 2e-12                       # measured 1.7e-13 (rounding)
    # the ramp, exact attitude: only the neglected base terms (~ v^2) remain -> 0 as v -> 0
    specs = [tv.RunSpec(v, "a", 0.0) for v in (0.5, 1.0, 2.0)]
    e = [r.metrics["tip_err_max_cm"] for r in run_study_runs(arm, q_ref, terrain.ramp_profile(), specs,
                                                              IDEAL_IMU, 0.005)]
    assert e[0] < e[1] < e[2]
    assert e[0] / e[1] == pytest.approx(0.25, rel=0.1) and e[1] / e[2] == pytest.approx(0.25, rel=0.1)


def test_error_grows_with_speed_and_latency_on_the_ramp(arm, q_ref):
    imu = tv.ImuModel(0.0, 10.0, 0.0, 200.0)
    speeds, lats = (0.5, 1.0, 2.0), (0.0, 0.1, 0.2)
    specs = [tv.RunSpec(v, "a", lat) for v in speeds for lat in lats]
    full = np.array([r.metrics["tip_err_p95_cm"] for r in
                     run_study_runs(arm, q_ref, terrain.ramp_profile(), specs, imu, 0.005)]).reshape(3, 3)
    assert np.all(np.diff(full, axis=0) > 0)                          # every latency: grows with speed
    # the latency's own share (plant and model without base terms: only the attitude lag is wrong)
    lag = np.array([r.metrics["tip_err_p95_cm"] for r in
                    run_study_runs(arm, q_ref, terrain.ramp_profile(), specs, imu, 0.005,
                                   base_terms=zero_base_terms)]).reshape(3, 3)
    assert np.all(np.diff(lag, axis=0) > 0) and np.all(np.diff(lag, axis=1) > 0)
    # the lag's error scales as v (pitch rate x delay), the neglected base terms' as v^2
    np.testing.assert_allclose(lag[1:, 2] / lag[:-1, 2], 2.0, rtol=0.1)
    np.testing.assert_allclose(full[1:, 0] / full[:-1, 0], 4.0, rtol=0.1)
    assert lag[-1, 2] < 0.25 * full[-1, 2]          # at 2 m/s the base terms dominate (docs/TRAVERSE.md)


def test_rk4_converges_at_fourth_order(arm, q_ref):
    imu = tv.ImuModel(0.0, 10.0, 0.05, 200.0)
    prof = terrain.ramp_profile(15.0, 1.5)
    errs = {}
    for dt in (0.005, 0.0025, 0.00125):
        r = run_study_runs(arm, q_ref, prof, [tv.RunSpec(2.0, "a", 0.05, (4,))], imu, dt)[0]
        step = int(round(0.005 / dt))
        errs[dt] = r.tip_err[::step]
    n = min(len(e) for e in errs.values())
    d1 = np.abs(errs[0.005][:n] - errs[0.0025][:n]).max()
    d2 = np.abs(errs[0.0025][:n] - errs[0.00125][:n]).max()
    assert d2 < d1 / 10                                               # 16 for a 4th-order method
    assert d1 < 1e-6 * errs[0.00125].max()                            # measured 1.1e-7


def test_first_crossing_interpolates():
    assert tv.first_crossing([1, 2, 3], [0.2, 0.4, 0.8], 0.5) == (2.25, "interpolated")
    assert tv.first_crossing([1, 2], [0.2, 0.4], 0.5) == (None, "not reached up to 2 m/s")
    assert tv.first_crossing([1, 2], [0.6, 0.9], 0.5) == (None, "exceeded at the lowest speed 1 m/s")


@pytest.mark.parametrize("kw, match", [
    ({"speed": float("nan")}, "RunSpec speed: expected a finite number"),
    ({"speed": 0.0}, r"RunSpec speed: must be in \(0, 10\] m/s"),
    ({"speed": 1.0, "latency": -0.01}, r"RunSpec latency: must be in \[0, 1\] s"),
    ({"speed": 1.0, "latency": float("nan")}, "RunSpec latency: expected a finite number"),
    ({"speed": 1.0, "controller": "c"}, "RunSpec controller: expected 'a' or 'b'"),
    ({"speed": 1.0, "seed": (-1,)}, "RunSpec seed: expected a tuple of 1 to 8 integers >= 0"),
    ({"speed": 1.0, "seed": 3}, "RunSpec seed"),
    ({"speed": 1.0, "record": "yes"}, "RunSpec record"),
])
def test_run_spec_refuses_bad_values_by_name(kw, match):
    with pytest.raises(ValueError, match=match):
        tv.RunSpec(**kw)


def test_simulate_and_study_refuse_bad_numbers_by_name(arm, q_ref):
    prof = terrain.ramp_profile(10.0, 1.0)
    track = TrackModel(prof, (-1.5, 4.0))
    ok = dict(x_start=-1.4, x_end=1.75, imu=IDEAL_IMU, dt=0.005, settle=0.2)
    for kw, match in (({"dt": float("nan")}, "dt: expected a finite number"),
                      ({"settle": -1.0}, r"settle: must be in \[0, 100\] s"),
                      ({"x_end": -2.0}, "x_end: must be in"),
                      ({"swing": float("inf")}, "swing: expected a finite number"),
                      ({"settle": 2.0}, r"track: its x_range ends at 4 m; the runs reach 5.76 m")):
        with pytest.raises(ValueError, match=match):
            tv.simulate(arm, track, [tv.RunSpec(2.0)], q_ref, **{**ok, **kw})
    with pytest.raises(ValueError, match="q_ref: expected 3 joint angles"):
        tv.simulate(arm, track, [tv.RunSpec(2.0)], q_ref[:2], **ok)
    with pytest.raises(ValueError, match="specs: expected a non-empty sequence of RunSpec"):
        tv.simulate(arm, track, [], q_ref, **ok)
    for kw, match in (({"ts_speed": float("nan")}, "ts_speed: expected a finite number"),
                      ({"ts_latency_ms": -5.0}, r"ts_latency_ms: must be in \[0, 1000\] ms"),
                      ({"speeds": [1.0, float("nan")]}, r"speeds: nan is outside \(0, 10\] m/s"),
                      ({"latencies_ms": ["0"]}, "latencies_ms: expected numbers"),
                      ({"seed": 1.5}, "seed: must be an integer")):
        with pytest.raises(ValueError, match=match):
            tv.traverse_study(arm, prof, **{"speeds": [2.0], "latencies_ms": [0.0], **kw})


def test_the_last_partial_step_stays_inside_the_track_range(arm, q_ref):
    """At 10 m/s and dt = 10 ms the last step ends up to 0.1 m past x_end + v x settle (it once
    ran off the track model: 'time outside the track model's range')."""
    study = tv.traverse_study(arm, terrain.rough_profile("C", 10.0, 0), speeds=[10.0], latencies_ms=[0.0],
                              ts_speed=10.0, dt=0.01, imu=tv.ImuModel(0.0, 10.0, 0.05, 100.0), q_ref=q_ref)
    ts = study["timeseries"]["a"]
    assert ts.chassis["x"][-1] > study["x_end"] + 10.0 * tv.SETTLE_S + 0.05   # past the old margin
    assert ts.chassis["x"][-1] <= study["track"].x_range[1]


def test_memory_guard_refuses_before_allocating(arm, q_ref):
    """A 200 m profile at four speeds near 0.11 m/s with 10 latencies (about 2.4 GB of arrays) is
    refused with the options to change, before the big arrays exist (measured traced peak 14 MB)."""
    import tracemalloc
    prof = terrain.attitude_profile([0.0, 100.0, 200.0], [0.0, 5.0, 0.0], [0.0, 0.0, 0.0])
    tracemalloc.start()
    try:
        with pytest.raises(ValueError, match=r"about \d+\.\d GB of arrays \(at most 1\.5 GB.*--speeds.*--latencies.*"
                                             r"shorter profile.*--dt"):
            tv.traverse_study(arm, prof, speeds=[0.11, 0.12, 0.13, 0.14], latencies_ms=list(range(0, 100, 10)),
                              q_ref=q_ref)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 50e6


def test_bad_imu_rate_is_refused(arm, q_ref):
    with pytest.raises(ValueError, match="--imu-rate"):
        run_study_runs(arm, q_ref, terrain.ramp_profile(), [tv.RunSpec(3.0)], tv.ImuModel(rate=300.0), 0.001)


# ----------------------------------------------------------------------------- CLI and result folder
FAST = ["--speeds", "1.5,3", "--latencies", "0,100", "--dt", "0.005", "--speed", "3"]


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("traverse") / "res"
    assert main(["traverse", "--quick", *FAST, "--out", str(out)]) == 0
    return out


def test_cli_writes_the_result_folder(cli_run, capsys):
    out = cli_run
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(["map.csv", "map.png", "provenance.json", "summary.md", "thresholds.json",
                            "timeseries.csv", "timeseries.png"])
    for png in ("map.png", "timeseries.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    prov = json.loads((out / "provenance.json").read_text())
    assert prov["command"] == "traverse" and prov["quick"] is True and prov["slopesim_version"]
    assert prov["seeds"]["seed"] == 0 and prov["options"]["speeds_m_s"] == [1.5, 3.0]
    assert prov["options"]["dt_s"] == 0.005 and prov["options"]["profile"]["name"] == "ramp"
    assert prov["parameters"] and prov["options"]["imu"]["latency_s"] == 0.05
    rows = (out / "map.csv").read_text().splitlines()
    assert rows[0] == "speed_m_s,latency_ms,tip_err_p95_a_cm,tip_err_max_a_cm,tip_err_p95_b_cm,tip_err_max_b_cm"
    assert len(rows) == 5
    vals = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    assert np.all(vals[:, 3] >= vals[:, 2])
    # (b) shares the plant's model here, so 0 by construction: checks that the columns are (b)'s and
    # that no IMU delay or noise reaches it (the model check: test_full_model_controller_holds_the_tip)
    assert np.all(vals[:, 4:6] == 0.0)
    thr = json.loads((out / "thresholds.json").read_text())
    assert [r["latency_ms"] for r in thr["per_latency"]] == [0.0, 100.0]
    entry = thr["per_latency"][0]["p95"]["0.5cm"]
    assert 1.5 < entry["speed_m_s"] < 3.0 and entry["note"] == "interpolated"
    ts = (out / "timeseries.csv").read_text().splitlines()
    assert ts[0] == "t_s,x_m,pitch_deg,roll_deg,pitch_imu_deg,roll_imu_deg,tip_err_a_m,tip_err_b_m"
    last = [float(v) for v in ts[-1].split(",")]
    assert last[2] == pytest.approx(15.0, abs=1e-9)
    md = (out / "summary.md").read_text()
    assert "| 0 | " in md and "| 100 | " in md and "p95 > 0.5 cm" in md


def test_cli_replaces_the_folder_as_a_unit(cli_run, tmp_path, monkeypatch):
    out = cli_run
    before = {f.name: f.read_bytes() for f in out.iterdir()}
    from slopesim import results
    interrupt_nth_write(monkeypatch, results, 3)
    assert main(["traverse", *FAST, "--seed", "7", "--out", str(out)]) == 130
    assert {f.name: f.read_bytes() for f in out.iterdir()} == before
    assert sorted(p.name for p in out.parent.iterdir()) == ["res"]     # no staging folder left
    monkeypatch.undo()
    assert main(["traverse", *FAST, "--seed", "7", "--out", str(out)]) == 0
    assert json.loads((out / "provenance.json").read_text())["seeds"]["seed"] == 7
    assert sorted(p.name for p in out.parent.iterdir()) == ["res"]


def test_cli_refuses_foreign_folders_and_bad_options(tmp_path, capsys):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("x")
    assert main(["traverse", *FAST, "--out", str(tmp_path / "mine")]) == 2
    assert "not a slopesim" in capsys.readouterr().err
    for args, msg in ((["--speeds", "0,1"], "--speeds: 0 is outside (0, 10] m/s"),
                      (["--latencies", "50,50"], "--latencies: values must be distinct"),
                      (["--imu-rate", "300"], "--imu-rate"),
                      (["--profile-csv", str(tmp_path / "none.csv")], "--profile-csv: cannot read")):
        assert main(["traverse", *FAST, *args, "--out", str(tmp_path / "o")]) == 2
        err = capsys.readouterr().err
        assert msg in err, err
    assert not (tmp_path / "o").exists()
    with pytest.raises(SystemExit):
        main(["traverse", "--imu-bandwidth", "-1"])
    assert "--imu-bandwidth: must be in" in capsys.readouterr().err


@pytest.mark.skipif(os.name != "posix", reason="SIGINT delivery")
def test_sigint_is_one_line_and_keeps_results(cli_run, tmp_path):
    out = cli_run
    before = {f.name: f.read_bytes() for f in out.iterdir()}
    code, err = interrupt_slopesim(["traverse", "--speeds", "0.1", "--latencies", "0", "--out", str(out)],
                                   "traverse: step", tmp_path)
    assert code == 130 and err.strip().splitlines()[-1] == \
        f"slopesim: interrupted; results in {out} unchanged", err
    assert "Traceback" not in err
    assert {f.name: f.read_bytes() for f in out.iterdir()} == before
