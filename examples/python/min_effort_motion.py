"""Minimum-effort motion between two postures on a slope, with CasADi Opti + IPOPT.

Shows that the shipped CasADi Functions (``slopesim.casadi_function``) are
symbolic and differentiable, so they drop straight into an optimal-control
problem:

- direct multiple shooting, N intervals over T seconds, states (q, qd),
  piecewise-constant joint torques tau, a few RK4 sub-steps per interval
  through ``slopesim_cg_forward_dynamics`` called on Opti (MX) variables;
- objective sum_k |tau_k|^2 dt (effort), rest-to-rest between the two
  postures, joint limits from ``arm.params.limits_array`` at every node;
- gravity g^S from the slope pitch (``ArmModel.gravity_vector``).

It prints the Jacobian dG/dq from ``casadi.jacobian`` (checked against finite
differences of the compiled C), whether IPOPT converged, the shooting defect
re-integrated finely on the compiled C, the effort and the peak torques, and
compares them with a naive minimum-jerk trajectory between the same postures
(``ArmModel.inverse_dynamics`` on the same slope).  Exit status 1 if IPOPT
does not converge.

The effort is dominated by holding the arm up against gravity, so the optimum
folds the arm towards the joint limits to shorten its lever arms: it roughly
halves the effort but raises the peak torque.  The problem is not convex; the
result is the local optimum reached from the minimum-jerk initial guess.

Run::

    python examples/python/min_effort_motion.py
    python examples/python/min_effort_motion.py --pitch 15 --T 2.5 --N 30
    python examples/python/min_effort_motion.py --start=30,-60,0 --end=45,-35,-10

Postures are in degrees (write ``--start=...`` when the first angle is negative).
"""

import argparse
import time

import casadi as ca
import numpy as np

import slopesim

JOINTS = ("boom", "stick", "tool")
TAU_SCALE = 100.0                             # torque unit of the decision variables [N m]


def parse_triple(text):
    """'20,-80,60' -> array of three floats (degrees)."""
    values = [float(v) for v in text.split(",")]
    if len(values) != 3:
        raise argparse.ArgumentTypeError(f"expected three comma-separated angles, got {text!r}")
    return np.array(values)


def min_jerk(t, q0, q1, T):
    """Quintic rest-to-rest reference: (q, qd, qdd) at times t, shape (len(t), 3)."""
    s = (np.asarray(t) / T)[:, None]
    d = q1 - q0
    return (q0 + (10 * s**3 - 15 * s**4 + 6 * s**5) * d,
            (30 * s**2 - 60 * s**3 + 30 * s**4) / T * d,
            (60 * s - 180 * s**2 + 120 * s**3) / T**2 * d)


def rk4(f, q, v, u, h):
    """One RK4 step of (q, qd)' = (qd, f(q, qd, u)) with u held; works on numbers and on MX."""
    a1 = f(q, v, u)
    v2 = v + h / 2 * a1
    a2 = f(q + h / 2 * v, v2, u)
    v3 = v + h / 2 * a2
    a3 = f(q + h / 2 * v2, v3, u)
    v4 = v + h * a3
    a4 = f(q + h * v3, v4, u)
    return q + h / 6 * (v + 2 * v2 + 2 * v3 + v4), v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--start", type=parse_triple, default=parse_triple("20,-80,60"),
                    help="start posture boom,stick,tool [deg]")
    ap.add_argument("--end", type=parse_triple, default=parse_triple("45,-35,-10"),
                    help="end posture boom,stick,tool [deg]")
    ap.add_argument("--pitch", type=float, default=10.0, help="chassis pitch [deg]")
    ap.add_argument("--T", type=float, default=3.0, help="duration of the motion [s]")
    ap.add_argument("--N", type=int, default=40, help="shooting intervals")
    ap.add_argument("--substeps", type=int, default=4,
                    help="RK4 steps per interval (1 is too coarse: the optimizer exploits its error)")
    args = ap.parse_args()
    if args.N < 2 or args.substeps < 1 or not args.T > 0:
        ap.error("need N >= 2, substeps >= 1 and T > 0")

    arm = slopesim.ArmModel()
    p = ca.DM(arm.params.vector())                         # the 14 parameters, fixed here
    g_s = arm.gravity_vector(np.radians(args.pitch))      # (3,) swing-frame gravity
    q0, q1 = np.radians(args.start), np.radians(args.end)
    lo, hi = arm.params.limits_array.T
    if np.any(np.r_[q0, q1] < np.r_[lo, lo]) or np.any(np.r_[q0, q1] > np.r_[hi, hi]):
        ap.error("start/end posture outside the joint limits")

    fd = slopesim.casadi_function("slopesim_cg_forward_dynamics")   # (q, qd, tau, p, g_s) -> qdd
    grav = slopesim.casadi_function("slopesim_cg_gravity_torque")   # (q, p, g_s) -> G

    # Differentiability: dG/dq symbolically, compared with central differences of the C.
    qs = ca.SX.sym("q", 3)
    dGdq = ca.Function("dGdq", [qs], [ca.jacobian(grav(qs, p, g_s), qs)])
    J = np.array(dGdq(q0))
    eps = 1e-6
    J_fd = np.column_stack([(arm.gravity_torque(q0 + eps * e, g_s) - arm.gravity_torque(q0 - eps * e, g_s))
                            / (2 * eps) for e in np.eye(3)])
    print(f"dG/dq at the start posture, pitch {args.pitch:g} deg [N m/rad] (casadi.jacobian):")
    for row in J:
        print("   " + "  ".join(f"{v:10.3f}" for v in row))
    print(f"   max |difference| to finite differences of the C: {np.max(np.abs(J - J_fd)):.1e}")

    # ------------------------------------------------------------ the optimal-control problem
    N, T = args.N, args.T
    dt = T / N
    opti = ca.Opti()
    Q, V = opti.variable(3, N + 1), opti.variable(3, N + 1)
    # Torques as multiples of TAU_SCALE so IPOPT sees O(1) unknowns (far fewer iterations).
    W = opti.variable(3, N)
    U = TAU_SCALE * W

    def qdd(q, v, tau):
        return fd(q, v, tau, p, g_s)          # the SX Function, called on MX expressions

    for k in range(N):
        # Integrate the interval; continuity of the state is the shooting constraint.
        q, v = Q[:, k], V[:, k]
        for _ in range(args.substeps):
            q, v = rk4(qdd, q, v, U[:, k], dt / args.substeps)
        opti.subject_to(Q[:, k + 1] == q)
        opti.subject_to(V[:, k + 1] == v)
    opti.subject_to(Q[:, 0] == q0)
    opti.subject_to(Q[:, N] == q1)
    opti.subject_to(V[:, 0] == 0)
    opti.subject_to(V[:, N] == 0)
    for k in range(1, N):                     # the end nodes are fixed above (one may sit on a limit)
        opti.subject_to(opti.bounded(lo, Q[:, k], hi))
    opti.minimize(ca.sumsqr(W) * dt)          # = sum |tau|^2 dt / TAU_SCALE^2

    # Initial guess: the minimum-jerk path, holding its gravity torque.
    t_nodes = np.linspace(0.0, T, N + 1)
    q_mj, qd_mj, _ = min_jerk(t_nodes, q0, q1, T)
    opti.set_initial(Q, q_mj.T)
    opti.set_initial(V, qd_mj.T)
    opti.set_initial(W, arm.gravity_torque(q_mj[:-1], g_s).T / TAU_SCALE)

    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    t0 = time.perf_counter()
    try:
        sol = opti.solve()
        converged = True
    except RuntimeError:                      # not converged: report the last iterate
        sol, converged = opti.debug, False
    wall = time.perf_counter() - t0
    stats = opti.stats()
    tau_opt = sol.value(U).reshape(3, N).T                  # (N, 3) [N m]
    effort_opt = np.sum(tau_opt**2) * dt
    print(f"\nminimum effort, N = {N}, T = {T:g} s, pitch {args.pitch:g} deg: "
          f"{'converged' if converged else 'NOT converged'} ({stats['return_status']}, "
          f"{stats['iter_count']} iterations, {wall:.2f} s)")

    # Check the plan on the compiled C: re-integrate every interval from its node, 10x finer,
    # all intervals as one batch.  (A single open-loop replay from the start would drift
    # away: the arm under gravity is open-loop unstable, and real use would close a loop.)
    Q_opt, V_opt = sol.value(Q), sol.value(V)
    q, v = Q_opt[:, :-1].T, V_opt[:, :-1].T
    fine = 10 * args.substeps
    for _ in range(fine):
        q, v = rk4(lambda q, v, u: arm.forward_dynamics(q, v, u, g_s), q, v, tau_opt, dt / fine)
    print(f"shooting defect re-integrated 10x finer (ArmModel, C): "
          f"{np.degrees(np.max(np.abs(q - Q_opt[:, 1:].T))):.1e} deg")

    # Where the optimum takes the arm (see the module docstring).
    lo_used, hi_used = np.degrees(Q_opt.min(axis=1)), np.degrees(Q_opt.max(axis=1))
    print("joint range used [deg]: " + ", ".join(
        f"{j} {a:.0f}..{b:.0f}" for j, a, b in zip(JOINTS, lo_used, hi_used)))

    # The naive plan: minimum-jerk reference on a fine grid, torque from inverse dynamics.
    t_fine = np.linspace(0.0, T, 20 * N + 1)
    tau_mj = arm.inverse_dynamics(*min_jerk(t_fine, q0, q1, T), g_s)
    effort_mj = np.trapezoid(np.sum(tau_mj**2, axis=1), t_fine)

    print(f"\n{'':<19}{'effort [N^2 m^2 s]':>19}" + "".join(f"{j + ' max|tau| [N m]':>22}" for j in JOINTS))
    for label, effort, tau in (("minimum effort", effort_opt, tau_opt),
                               ("minimum jerk (ID)", effort_mj, tau_mj)):
        print(f"{label:<19}{effort:19.4g}" + "".join(f"{v:22.1f}" for v in np.max(np.abs(tau), axis=0)))
    print(f"effort ratio {effort_opt / effort_mj:.3f}, overall peak-torque ratio "
          f"{np.max(np.abs(tau_opt)) / np.max(np.abs(tau_mj)):.3f} (minimum effort / minimum jerk)")
    return 0 if converged else 1


if __name__ == "__main__":
    raise SystemExit(main())
