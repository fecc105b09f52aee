"""Export reference vectors for the C unit tests (tests/c/test_api.c).

    .venv/bin/python tests/c/export_vectors.py [--out tests/c/reference_vectors.h]
                                               [--out-rnea tests/c/rnea_vectors.h]

Two headers, from the same seeded cases:

- reference_vectors.h: every public function, from the project's own Python side (below);
- rnea_vectors.h: D, h, G and qdd of the same cases from tests/reference.py, the independent
  recursive Newton-Euler formulation that shares no code with the derivation (D column by
  column as rnea(q, 0, e_i, p, 0), h = rnea(q, qd, 0, p, 0), G = rnea(q, 0, 0, p, g_s); qdd
  solves D qdd = tau - h - G by Gaussian elimination with partial pivoting in plain Python
  floats, and must reproduce tau through rnea(q, qd, qdd, p, g_s) to 1e-12); and its
  regressors and inertial parameters at the same inputs (the case's qdd input): Y (standard,
  each column a Newton-Euler pass with a unit parameter), Y_b, the gravity base regressor Y_G,
  the energy regressors Y_T, Y_V, pi, beta and beta_G.

The references of reference_vectors.h come from the Python side, never from the C under test:

- every generated function (slopesim_cg_*, wrapped by the public C API as
  slopesim_<name>) is evaluated by the reference (CasADi) backend of
  ``slopesim.ArmModel(backend="reference")`` on the saved ``.casadi`` Functions;
- g^S from ``slopesim.attitude`` (gravity_swing_from_pitch_roll and
  gravity_swing_frame of a random rotation from a random unit quaternion);
  the CasADi Functions of the same name must agree with it to 1e-14;
- the gravity-only update is g^S from ``slopesim.attitude`` followed by the
  CasADi gravity torque;
- the inverse kinematics from ``slopesim.ik.inverse_kinematics`` (both
  branches, joint limits not checked, as in C) at the tool point and angle the
  CasADi tool kinematics gives for the case's q.

Cases (seeded, so both outputs are byte-for-byte deterministic; %.17g):
  0 .. REF_N_E20-1       E20 parameters (Table 2), q within the joint limits
  REF_N_E20 .. +N_RAND-1 random valid parameters (masses and lengths 0.5x-2x
                         E20, CoM anywhere on the link, inertia 0-2x the
                         slender-rod value, one case with zero inertias, boom
                         pivot anywhere in [-1, 1]^2 m), q within the limits
  the rest               random valid parameters, "wide" states: q in
                         [-pi, pi], qd in [-6, 6] rad/s, plus two with |q| ~ 50 rad
Attitudes: pitch and roll uniform in [-35, 35] deg, swing in [-pi, pi],
g in [9.7, 9.9] m/s^2.  Every array is flat, sample after sample, matrices
column-major per sample: the layout of the C API's *_batch outputs.

The swing model (issue 13: slopesim_swing_* and slopesim_base_terms) on the same REF_N cases, its
inputs drawn from a generator of its own (SEED + 13), so the planar inputs above are unchanged:
  q4 = (psi, q) with psi = the case's swing angle (the last two cases: + 16 and - 10 turns),
  qd4 = (psi_dot, qd), qdd4 = (psi_ddot, qdd), tau4 = (tau_psi, tau); psi_dot in [-1, 1] rad/s
  ([-3, 3] for the wide cases), psi_ddot in [-2, 2] rad/s^2, tau_psi in [-2e4, 2e4] N m;
  ps: the default swing vector ArmParams().swing_vector() for the E20 cases, else
  tests/reference_spatial.py random_swing_params (zero link inertias where p has them);
  g_b = g^B of (pitch, roll) (slopesim.attitude, swing 0); the wide cases: g^B of the random
  rotation R_bw (any attitude, upside down included);
  omega_b, alpha_b, a_b (chassis motion, in B): uniform in [-0.5, 0.5] rad/s, [-3, 3] rad/s^2,
  [-3, 3] m/s^2 (wide: [-2, 2], [-10, 10], [-10, 10]).
Their references: reference_vectors.h ref_swing_* / ref_base_terms_* from the CasADi backend (the
raw interface, checked bitwise against the ArmModel methods swing_* and base_terms), and
rnea_vectors.h rnea_swing_* from tests/reference_spatial.py, a spatial recursive Newton-Euler
formulation with a moving base (no code shared with derive/): D column by column, h, G, the base
terms (rnea_swing with the base motion minus without), the full inverse dynamics tau(q4, qd4,
qdd4; g_b, omega_b, alpha_b, a_b), qdd of the parked chassis (Gaussian elimination, as for the
planar model; it must reproduce tau4 through rnea_swing to 1e-12 and agree with
forward_dynamics_swing), the planar base terms at the locked swing angle (rnea_planar_locked with
minus without the base motion), the CoM positions and the tool point in B.
"""

import argparse
import os
import sys
import types
from pathlib import Path

# numpy dispatches some float64 ufuncs (arctan2 and exp among them) to AVX-512 kernels whose last
# bit differs from libm's, which would make this output depend on the CPU it runs on.  Pin numpy to
# its baseline kernels (libm) before it is imported: the vectors are then the same on every x86-64
# machine with the same glibc (CasADi and math use libm anyway).
os.environ["NPY_DISABLE_CPU_FEATURES"] = "X86_V3 X86_V4 AVX512_ICL AVX512_SPR"

import numpy as np  # noqa: E402

from slopesim import ArmModel  # noqa: E402
from slopesim.attitude import (gravity_swing_frame, gravity_swing_from_pitch_roll,  # noqa: E402
                               rotation_from_quaternion)
from slopesim.generated import manifest  # noqa: E402
from slopesim.ik import inverse_kinematics  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))   # tests/: the independent reference
import reference as rnea_reference  # noqa: E402
import reference_spatial as spatial  # noqa: E402

SEED = 20260505
N_E20 = 8
N_RAND = 24
N_WIDE = 8
N = N_E20 + N_RAND + N_WIDE
PREFIX = "slopesim_cg_"
HERE = Path(__file__).resolve().parent
DEFAULT_OUT = HERE / "reference_vectors.h"
DEFAULT_OUT_RNEA = HERE / "rnea_vectors.h"

# joint limits (Table 2) [deg]: boom, stick, tool
LIMITS_DEG = np.array([[-20.0, 60.0], [-100.0, 50.0], [-120.0, 60.0]])


def _random_params(rng, e20, zero_inertia=False):
    m = e20[0:3] * rng.uniform(0.5, 2.0, 3)
    L = e20[6:9] * rng.uniform(0.5, 2.0, 3)
    c = L * rng.uniform(0.0, 1.0, 3)
    inertia = np.zeros(3) if zero_inertia else m * L * L / 12.0 * rng.uniform(0.0, 2.0, 3)
    base = rng.uniform(-1.0, 1.0, 2)
    normal = L * rng.uniform(-0.3, 0.3, 3)      # a bent link's CoM off its pivot line
    return np.concatenate([m, c, L, inertia, base, normal])


def build_cases():
    """Inputs of every case, as a dict of (N, width) arrays."""
    rng = np.random.default_rng(SEED)
    e20 = ArmModel(backend="reference").p.copy()
    lo, hi = np.radians(LIMITS_DEG[:, 0]), np.radians(LIMITS_DEG[:, 1])
    p = np.empty((N, e20.size))
    q = np.empty((N, 3))
    qd = np.empty((N, 3))
    for k in range(N):
        if k < N_E20:
            p[k] = e20
        else:
            p[k] = _random_params(rng, e20, zero_inertia=(k == N_E20 + 1))
        if k < N_E20 + N_RAND:
            q[k] = rng.uniform(lo, hi)
            qd[k] = rng.uniform(-2.0, 2.0, 3)
        else:
            q[k] = rng.uniform(-np.pi, np.pi, 3)
            qd[k] = rng.uniform(-6.0, 6.0, 3)
    q[N - 2] += np.array([16.0, -8.0, 12.0]) * np.pi * 2.0 + 0.25   # |q| ~ 50-100 rad
    q[N - 1] -= np.array([10.0, 6.0, 14.0]) * np.pi * 2.0 - 0.5
    tau = rng.uniform(-3000.0, 3000.0, (N, 3))
    pitch = np.radians(rng.uniform(-35.0, 35.0, N))
    roll = np.radians(rng.uniform(-35.0, 35.0, N))
    swing = rng.uniform(-np.pi, np.pi, N)
    g = rng.uniform(9.7, 9.9, N)
    quat = rng.normal(size=(N, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    R = rotation_from_quaternion(quat)                       # (N, 3, 3)
    R_bw = np.array([R[k].ravel(order="F") for k in range(N)])  # column-major
    qdd = rng.uniform(-5.0, 5.0, (N, 3))
    # the g^S used by the dynamics: the pitch/roll attitude, from slopesim.attitude
    g_s = np.array([gravity_swing_from_pitch_roll(float(pitch[k]), float(roll[k]), float(swing[k]),
                                                  float(g[k])) for k in range(N)])
    cases = {"q": q, "qd": qd, "qdd": qdd, "tau": tau, "p": p, "g_s": g_s,
             "pitch": pitch[:, None], "roll": roll[:, None], "swing": swing[:, None],
             "g": g[:, None], "R_bw": R_bw}
    cases.update(_swing_cases(cases))
    return cases


def _swing_cases(cases):
    """The swing model's inputs of every case (their own generator: the planar ones stay as they were)."""
    rng = np.random.default_rng(SEED + 13)
    ps_e20 = ArmModel(backend="reference").ps.copy()
    ps = np.empty((N, ps_e20.size))
    for k in range(N):
        ps[k] = ps_e20 if k < N_E20 else spatial.random_swing_params(rng, cases["p"][k])
    lim = N_E20 + N_RAND
    psi = cases["swing"][:, 0].copy()
    psi[N - 2] += 16.0 * np.pi * 2.0
    psi[N - 1] -= 10.0 * np.pi * 2.0
    wide = (np.arange(N) >= lim)[:, None]
    psid = np.where(wide[:, 0], rng.uniform(-3.0, 3.0, N), rng.uniform(-1.0, 1.0, N))
    psidd = rng.uniform(-2.0, 2.0, N)
    tau_psi = rng.uniform(-2e4, 2e4, N)
    omega = np.where(wide, rng.uniform(-2.0, 2.0, (N, 3)), rng.uniform(-0.5, 0.5, (N, 3)))
    alpha = np.where(wide, rng.uniform(-10.0, 10.0, (N, 3)), rng.uniform(-3.0, 3.0, (N, 3)))
    a_b = np.where(wide, rng.uniform(-10.0, 10.0, (N, 3)), rng.uniform(-3.0, 3.0, (N, 3)))
    g_b = np.empty((N, 3))
    for k in range(N):
        if k < lim:
            g_b[k] = gravity_swing_from_pitch_roll(float(cases["pitch"][k, 0]), float(cases["roll"][k, 0]), 0.0,
                                                   float(cases["g"][k, 0]))
        else:
            g_b[k] = gravity_swing_frame(cases["R_bw"][k].reshape(3, 3, order="F"), 0.0, float(cases["g"][k, 0]))
    return {"q4": np.column_stack([psi, cases["q"]]), "qd4": np.column_stack([psid, cases["qd"]]),
            "qdd4": np.column_stack([psidd, cases["qdd"]]), "tau4": np.column_stack([tau_psi, cases["tau"]]),
            "ps": ps, "g_b": g_b, "omega_b": omega, "alpha_b": alpha, "a_b": a_b}


def _case_input(api, name):
    """The case array of a generated function's input: the swing model's q, qd, tau are q4, qd4, tau4."""
    return name + "4" if api.startswith("swing_") and name in ("q", "qd", "tau") else name


def compute(cases):
    """Reference outputs: {"<function>_<output>": (N, width) array}.

    The generated functions are evaluated by the CasADi backend of ArmModel on its raw,
    manifest-ordered interface (inputs and outputs flattened column-major per sample),
    which is exactly the layout of the C API.
    """
    backend = ArmModel(backend="reference").backend
    out = {}
    for fname, info in sorted(manifest()["functions"].items()):
        api = info["c_api"][len("slopesim_"):]
        rows = [np.ascontiguousarray(cases[_case_input(api, name)]) for name, _ in info["inputs"]]
        res = backend.evaluate(fname, rows, N)          # (N, nnz) each, column-major per sample
        if api.startswith("gravity_swing_from_"):
            continue  # reference from slopesim.attitude below (checked against CasADi there)
        for (oname, _), y in zip(info["outputs"], res):
            out[f"{api}_{oname}"] = y
        if api == "gravity_torque":
            cg_gravity = res[0]

    _check_swing_methods(cases, out)

    # g^S: slopesim.attitude is the reference; the CasADi Functions must agree
    gs_pr = cases["g_s"]
    gs_rot = np.array([gravity_swing_frame(cases["R_bw"][k].reshape(3, 3, order="F"),
                                           float(cases["swing"][k, 0]), float(cases["g"][k, 0]))
                       for k in range(N)])
    for fname, ref in ((PREFIX + "gravity_swing_from_pitch_roll", gs_pr),
                       (PREFIX + "gravity_swing_from_rotation", gs_rot)):
        info = manifest()["functions"][fname]
        rows = [np.ascontiguousarray(cases[name]) for name, _ in info["inputs"]]
        cg = backend.evaluate(fname, rows, N)[0]
        err = np.max(np.abs(cg - ref)) / np.max(np.abs(ref))
        if err > 1e-14:
            sys.exit(f"export_vectors: {fname}: CasADi and slopesim.attitude differ by {err:.3g}")
    out["gravity_swing_from_pitch_roll_g_s"] = gs_pr
    out["gravity_swing_from_rotation_g_s"] = gs_rot
    # the gravity-only update: g^S of the pitch/roll attitude, then G (that is cases["g_s"])
    out["gravity_update_G"] = cg_gravity
    out["gravity_update_g_s"] = gs_pr

    # closed-form IK (slopesim.ik) at the CasADi tool point
    x_tool = out["tool_kinematics_x_tool"]
    phi = out["tool_kinematics_phi_tool"][:, 0]
    for branch in ("up", "down"):
        qs = np.empty((N, 3))
        for k in range(N):
            prm = types.SimpleNamespace(length=tuple(cases["p"][k, 6:9]), base=tuple(cases["p"][k, 12:14]))
            qs[k] = inverse_kinematics(float(x_tool[k, 0]), float(x_tool[k, 1]), float(phi[k]), prm,
                                       branch=branch, check_limits=False)
        out[f"inverse_kinematics_{branch}_q"] = qs
    return out


def _check_swing_methods(cases, out):
    """The raw interface of the swing functions is what the ArmModel methods give (bitwise)."""
    arm = ArmModel(backend="reference")
    c = cases
    cm = lambda a: np.ascontiguousarray(np.swapaxes(a, -1, -2)).reshape(N, -1)  # noqa: E731
    D, h, G = arm.swing_all_terms(c["q4"], c["qd4"], c["g_b"], p=c["p"], ps=c["ps"])
    pc, J = arm.swing_com_kinematics(c["q4"], p=c["p"], ps=c["ps"])
    xt, Jt = arm.swing_tool_kinematics(c["q4"], p=c["p"])
    pairs = [
        ("swing_gravity_torque_G", arm.swing_gravity_torque(c["q4"], c["g_b"], p=c["p"], ps=c["ps"])),
        ("swing_inertia_matrix_D", cm(arm.swing_inertia_matrix(c["q4"], p=c["p"], ps=c["ps"]))),
        ("swing_coriolis_vector_h", arm.swing_coriolis_vector(c["q4"], c["qd4"], p=c["p"], ps=c["ps"])),
        ("swing_all_terms_D", cm(D)), ("swing_all_terms_h", h), ("swing_all_terms_G", G),
        ("swing_forward_dynamics_qdd", arm.swing_forward_dynamics(c["q4"], c["qd4"], c["tau4"], c["g_b"], p=c["p"],
                                                                  ps=c["ps"])),
        ("swing_base_terms_tau_base", arm.swing_base_terms(c["q4"], c["qd4"], c["omega_b"], c["alpha_b"], c["a_b"],
                                                           p=c["p"], ps=c["ps"])),
        ("swing_com_kinematics_p_c", pc.reshape(N, -1)),
        ("swing_com_kinematics_J_c", np.concatenate([cm(J[:, k]) for k in range(4)], axis=1)),
        ("swing_tool_kinematics_x_tool", xt), ("swing_tool_kinematics_J_tool", cm(Jt)),
        ("base_terms_tau_base", arm.base_terms(c["q"], c["qd"], c["swing"][:, 0], c["omega_b"], c["alpha_b"], c["a_b"],
                                               p=c["p"], ps=c["ps"])),
    ]
    for name, y in pairs:
        if not np.array_equal(np.asarray(y).reshape(N, -1), out[name]):
            sys.exit(f"export_vectors: {name}: the ArmModel method differs from the raw CasADi interface")


def _fmt(x):
    s = format(float(x), ".17g")
    if s in ("nan", "inf", "-inf"):
        raise ValueError(f"non-finite reference value {s}")
    if "e" not in s and "." not in s:
        s += ".0"
    return s


def _array(name, a, comment):
    a = np.asarray(a, dtype=float)
    width = a.shape[1]
    lines = [f"/* {comment} */", f"static const double {name}[REF_N * {width}] = {{"]
    for k in range(a.shape[0]):
        lines.append("  " + ", ".join(_fmt(v) for v in a[k]) + ",")
    lines.append("};")
    return "\n".join(lines)


def render():
    cases = build_cases()
    out = compute(cases)
    fn = manifest()["functions"]
    text = [
        "/* reference_vectors.h -- generated by tests/c/export_vectors.py; do not edit.",
        " * Regenerate: .venv/bin/python tests/c/export_vectors.py",
        " * (tests/test_c_vectors.py fails if this file is stale).",
        " *",
        " * Reference values from the Python side: the CasADi backend of",
        " * slopesim.ArmModel (saved .casadi Functions), slopesim.attitude for g^S and",
        " * slopesim.ik for the inverse kinematics.  Seeded random cases; see the",
        " * docstring of export_vectors.py.  Flat arrays, sample after sample,",
        " * matrices column-major per sample (the C API's batch layout).",
        " */",
        "#ifndef SLOPESIM_REFERENCE_VECTORS_H",
        "#define SLOPESIM_REFERENCE_VECTORS_H",
        "",
        f"#define REF_N {N}      /* cases */",
        f"#define REF_N_E20 {N_E20}   /* cases 0 .. REF_N_E20-1 use the E20 parameter vector */",
        f"#define REF_N_LIMITS {N_E20 + N_RAND}  /* cases 0 .. REF_N_LIMITS-1 have q within the joint limits */",
        "",
        "/* ---- inputs ---- */",
    ]
    for name, comment in (("q", "joint angles [rad]"), ("qd", "joint rates [rad/s]"),
                          ("qdd", "joint accelerations [rad/s^2] (the regressors)"),
                          ("tau", "joint torques [N m]"), ("p", "parameter vector (slopesim_layout.h)"),
                          ("g_s", "g^S of (pitch, roll, swing, g) [m/s^2]"),
                          ("pitch", "chassis pitch [rad]"), ("roll", "chassis roll [rad]"),
                          ("swing", "swing angle [rad]"), ("g", "gravity magnitude [m/s^2]"),
                          ("R_bw", "a random rotation R_B^W, column-major"),
                          ("q4", "swing model joint angles (psi, boom, stick, tool) [rad]"),
                          ("qd4", "swing model joint rates [rad/s]"),
                          ("qdd4", "swing model joint accelerations [rad/s^2] (the spatial inverse dynamics)"),
                          ("tau4", "swing model joint torques [N m]"),
                          ("ps", "swing parameter vector (slopesim_layout.h)"),
                          ("g_b", "gravity in the chassis frame B [m/s^2]"),
                          ("omega_b", "chassis angular velocity, in B [rad/s]"),
                          ("alpha_b", "chassis angular acceleration, in B [rad/s^2]"),
                          ("a_b", "acceleration of B's origin, gravity excluded, in B [m/s^2]")):
        text += [_array(f"ref_in_{name}", cases[name], comment), ""]
    text.append("/* ---- outputs: ref_<function>_<output> ---- */")
    for name in sorted(out):
        src = "CasADi backend"
        if name.startswith("gravity_swing") or name == "gravity_update_g_s":
            src = "slopesim.attitude"
        elif name.startswith("inverse_kinematics"):
            src = "slopesim.ik at (tool_kinematics_x_tool, tool_kinematics_phi_tool)"
        elif name.startswith("gravity_update"):
            src = "CasADi gravity torque at g^S of slopesim.attitude"
        for fname, info in fn.items():
            api = info["c_api"][len("slopesim_"):]
            if name.startswith(api + "_"):
                oname = name[len(api) + 1:]
                for on, shape in info["outputs"]:
                    if on == oname and shape[1] > 1:
                        src += f", {shape[0]}x{shape[1]} column-major"
        text += [_array(f"ref_{name}", out[name], src), ""]
    text += ["#endif /* SLOPESIM_REFERENCE_VECTORS_H */", ""]
    return "\n".join(text)


def _solve(A, b):
    """x with A x = b for a small square A: Gaussian elimination with partial pivoting in Python
    floats (no LAPACK, whose kernels differ between builds and CPUs: the output stays byte-stable)."""
    n = len(b)
    M = [[float(A[i][j]) for j in range(n)] + [float(b[i])] for i in range(n)]
    for c in range(n):
        r = max(range(c, n), key=lambda i: abs(M[i][c]))
        M[c], M[r] = M[r], M[c]
        for i in range(c + 1, n):
            f = M[i][c] / M[c][c]
            for j in range(c, n + 1):
                M[i][j] -= f * M[c][j]
    x = [0.0] * n
    for i in reversed(range(n)):
        x[i] = (M[i][n] - sum(M[i][j] * x[j] for j in range(i + 1, n))) / M[i][i]
    return x


_solve3 = _solve


def compute_rnea(cases):
    """D (column-major per sample), h, G and qdd of every case from tests/reference.py."""
    out = {"D": np.empty((N, 9)), "h": np.empty((N, 3)), "G": np.empty((N, 3)), "qdd": np.empty((N, 3))}
    for k in range(N):
        q, qd, tau = cases["q"][k], cases["qd"][k], cases["tau"][k]
        p, g_s = cases["p"][k], cases["g_s"][k]
        D = rnea_reference.inertia_matrix(q, p)
        h = rnea_reference.coriolis_vector(q, qd, p)
        G = rnea_reference.gravity_torque(q, p, g_s)
        qdd = np.array(_solve3(D, tau - h - G))
        res = rnea_reference.rnea(q, qd, qdd, p, g_s) - tau
        scale = np.max(np.abs(tau)) + np.max(np.abs(h)) + np.max(np.abs(G))
        if np.max(np.abs(res)) > 1e-12 * scale:
            sys.exit(f"export_vectors: case {k}: rnea(q, qd, qdd) misses tau by {np.max(np.abs(res)):.3g}")
        out["D"][k] = D.ravel(order="F")
        out["h"][k], out["G"][k], out["qdd"][k] = h, G, qdd
    # the independent regressors at the case's (q, qd, qdd input, p, g_s): column-major per sample
    q, qd, qdd, p, g_s = (cases[n] for n in ("q", "qd", "qdd", "p", "g_s"))
    colmajor = lambda a: np.ascontiguousarray(np.swapaxes(a, -1, -2)).reshape(N, -1)  # noqa: E731
    out["Y"] = colmajor(rnea_reference.regressor(q, qd, qdd, p, g_s))
    out["Y_b"] = colmajor(rnea_reference.base_regressor(q, qd, qdd, p, g_s))
    out["Y_G"] = colmajor(rnea_reference.gravity_base_regressor(q, p, g_s))
    out["Y_T"], out["Y_V"] = rnea_reference.energy_regressors(q, qd, p, g_s)
    out["pi"] = rnea_reference.standard_parameters(p)
    out["beta"] = rnea_reference.base_parameters(p)
    out["beta_G"] = rnea_reference.gravity_base_parameters(p)
    out.update(compute_swing_spatial(cases))
    return out


def compute_swing_spatial(cases):
    """The swing model's references from tests/reference_spatial.py (spatial Newton-Euler, moving base)."""
    c = cases
    out = {name: np.empty((N, w)) for name, w in (("swing_D", 16), ("swing_h", 4), ("swing_G", 4),
                                                  ("swing_qdd", 4), ("swing_tau_base", 4), ("swing_tau", 4),
                                                  ("base_terms", 3), ("swing_p_c", 12), ("swing_x_tool", 3))}
    zero3 = np.zeros(3)
    for k in range(N):
        q4, qd4, qdd4, tau4 = c["q4"][k], c["qd4"][k], c["qdd4"][k], c["tau4"][k]
        p, ps, g_b = c["p"][k], c["ps"][k], c["g_b"][k]
        w, al, a = c["omega_b"][k], c["alpha_b"][k], c["a_b"][k]
        D = spatial.mass_matrix_swing(q4, p, ps)
        h = spatial.coriolis_swing(q4, qd4, p, ps)
        G = spatial.gravity_swing(q4, p, ps, g_b)
        qdd = np.array(_solve(D, tau4 - h - G))
        res = spatial.rnea_swing(q4, qd4, qdd, p, ps, g_b) - tau4
        scale = np.max(np.abs(tau4)) + np.max(np.abs(h)) + np.max(np.abs(G))
        if np.max(np.abs(res)) > 1e-12 * scale:
            sys.exit(f"export_vectors: swing case {k}: rnea_swing(q, qd, qdd) misses tau by {np.max(np.abs(res)):.3g}")
        fd = spatial.forward_dynamics_swing(q4, qd4, tau4, p, ps, g_b)
        if np.max(np.abs(fd - qdd)) > 1e-10 * np.max(np.abs(qdd)):
            sys.exit(f"export_vectors: swing case {k}: forward_dynamics_swing and the elimination differ")
        psi = float(c["swing"][k, 0])
        bt = (spatial.rnea_planar_locked(c["q"][k], c["qd"][k], zero3, psi, p, ps, zero3, w, al, a)
              - spatial.rnea_planar_locked(c["q"][k], c["qd"][k], zero3, psi, p, ps, zero3))
        out["swing_D"][k] = D.ravel(order="F")
        out["swing_h"][k], out["swing_G"][k], out["swing_qdd"][k] = h, G, qdd
        out["swing_tau_base"][k] = spatial.base_terms_swing(q4, qd4, p, ps, w, al, a)
        out["swing_tau"][k] = spatial.rnea_swing(q4, qd4, qdd4, p, ps, g_b, w, al, a)
        out["base_terms"][k] = bt
        out["swing_p_c"][k] = spatial.com_positions_swing(q4, p, ps).ravel()   # (body, xyz): 3x4 column-major
        out["swing_x_tool"][k] = spatial.tool_point_swing(q4, p)
    return out


def render_rnea():
    out = compute_rnea(build_cases())
    text = [
        "/* rnea_vectors.h -- generated by tests/c/export_vectors.py; do not edit.",
        " * Regenerate: .venv/bin/python tests/c/export_vectors.py",
        " * (tests/test_c_vectors.py fails if this file is stale).",
        " *",
        " * INDEPENDENT references for the inputs of reference_vectors.h (the same REF_N",
        " * cases): D, h, G and qdd from tests/reference.py, a recursive Newton-Euler",
        " * formulation that shares no code with the SymPy/CasADi derivation behind every",
        " * number of reference_vectors.h.  qdd solves D qdd = tau - h - G (Gaussian",
        " * elimination with partial pivoting) and reproduces tau through the Newton-Euler",
        " * recursion to 1e-12.  The regressors: each column a Newton-Euler pass with a",
        " * unit inertial parameter (tests/reference.py regressor), at the qdd INPUT of",
        " * reference_vectors.h.  Flat arrays, sample after sample, matrices column-major.",
        " * rnea_swing_*, rnea_base_terms: the swing model and the moving chassis from",
        " * tests/reference_spatial.py, a spatial recursive Newton-Euler formulation with a moving",
        " * base, at the swing inputs of reference_vectors.h (ref_in_q4, ..., ref_in_a_b).",
        " */",
        "#ifndef SLOPESIM_RNEA_VECTORS_H",
        "#define SLOPESIM_RNEA_VECTORS_H",
        "",
        '#include "reference_vectors.h"',
        "",
        f"#define RNEA_N {N}      /* cases: must be REF_N */",
        "typedef char rnea_vectors_match_reference_vectors[(RNEA_N == REF_N) ? 1 : -1];",
        "",
    ]
    for name, comment in (("D", "D(q) = [rnea(q, 0, e_i, p, 0)]_i, 3x3 column-major"),
                          ("h", "h(q, qd) = rnea(q, qd, 0, p, 0)"),
                          ("G", "G(q; g_s) = rnea(q, 0, 0, p, g_s)"),
                          ("qdd", "qdd with rnea(q, qd, qdd, p, g_s) = tau"),
                          ("Y", "standard regressor at (q, qd, ref_in_qdd, p, g_s), 3x12 column-major"),
                          ("Y_b", "base regressor, 3x9 column-major"),
                          ("Y_G", "gravity base regressor at (q, g_s), 3x6 column-major"),
                          ("Y_T", "kinetic-energy regressor at (q, qd, p), 1x12"),
                          ("Y_V", "potential-energy regressor at (q, p, g_s), 1x12"),
                          ("pi", "standard inertial parameters of p"),
                          ("beta", "base parameters of p"),
                          ("beta_G", "gravity base parameters of p (beta at MXR_k, MZR_k)"),
                          ("swing_D", "swing model D(q4) = [rnea_swing(q4, 0, e_i, p, ps, 0)]_i, 4x4 column-major"),
                          ("swing_h", "swing model h(q4, qd4) = rnea_swing(q4, qd4, 0, p, ps, 0)"),
                          ("swing_G", "swing model G(q4; g_b) = rnea_swing(q4, 0, 0, p, ps, g_b)"),
                          ("swing_qdd", "swing model qdd with rnea_swing(q4, qd4, qdd, p, ps, g_b) = tau4 (parked)"),
                          ("swing_tau_base", "swing model base terms: rnea_swing with minus without omega_b, "
                                             "alpha_b, a_b (qdd = 0, g = 0)"),
                          ("swing_tau", "full inverse dynamics rnea_swing(q4, qd4, qdd4, p, ps, g_b, omega_b, "
                                        "alpha_b, a_b)"),
                          ("base_terms", "planar base terms at the locked swing angle ref_in_swing: "
                                         "rnea_planar_locked with minus without the base motion"),
                          ("swing_p_c", "CoM positions in B (swing body, boom, stick, tool), 3x4 column-major"),
                          ("swing_x_tool", "tool point in B")):
        text += [_array(f"rnea_{name}", out[name], comment), ""]
    text += ["#endif /* SLOPESIM_RNEA_VECTORS_H */", ""]
    return "\n".join(text)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output header (default: %(default)s)")
    ap.add_argument("--out-rnea", type=Path, default=DEFAULT_OUT_RNEA,
                    help="output header of the Newton-Euler references (default: %(default)s)")
    args = ap.parse_args(argv)
    args.out.write_text(render())
    args.out_rnea.write_text(render_rnea())
    print(f"export_vectors: wrote {args.out} and {args.out_rnea} ({N} cases)")


if __name__ == "__main__":
    main()
