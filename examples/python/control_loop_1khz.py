"""A 1 kHz computed-torque loop on FastArm while the chassis attitude changes.

Shows how :class:`slopesim.FastArm` is used inside a real-time style loop:

- the controller runs the computed-torque law of paper eq. 6,
  ``tau = D (qdd_d + Kd (qd_d - qd) + Kp (q_d - q)) + h + G_hat``, every 1 ms;
  ``G_hat`` comes from the *gravity-only update* ``FastArm.gravity_update``
  (g^S from the attitude estimate, then G), ``D`` and ``h`` from
  ``FastArm.all_terms`` (they do not depend on the attitude, Lemma 1);
- the chassis pitch ramps 0 -> 8 deg over the run while the roll oscillates
  by +/-0.5 deg; the controller only sees an attitude estimate refreshed at
  100 Hz with 20 ms latency, the plant feels the true attitude;
- the plant is the same rigid-body model integrated by fixed-step RK4
  (``FastArm.forward_dynamics``) with the torque held over each cycle.

It prints the maximum tracking error and the median cost of each FastArm
call, measured on this machine with ``time.perf_counter_ns`` (indicative only).

Run::

    python examples/python/control_loop_1khz.py
    python examples/python/control_loop_1khz.py --duration 4 --pitch-end 15 --move 10
"""

import argparse
import time

import numpy as np

import slopesim

DT = 1e-3                                 # control period = plant step [s]
IMU_EVERY = 10                            # cycles per attitude estimate (100 Hz)
IMU_LATENCY = 20                          # estimate age [cycles] (20 ms)


def min_jerk(t, q0, q1, T):
    """Quintic minimum-jerk reference (rest to rest), held at q1 after T."""
    s = min(max(t / T, 0.0), 1.0)
    d = q1 - q0
    return (q0 + (10 * s**3 - 15 * s**4 + 6 * s**5) * d,
            (30 * s**2 - 60 * s**3 + 30 * s**4) / T * d,
            (60 * s - 180 * s**2 + 120 * s**3) / T**2 * d)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=2.0, help="simulated time [s]")
    ap.add_argument("--pitch-end", type=float, default=8.0, help="pitch at the end of the ramp [deg]")
    ap.add_argument("--roll-amp", type=float, default=0.5, help="roll oscillation amplitude [deg]")
    ap.add_argument("--roll-freq", type=float, default=1.0, help="roll oscillation frequency [Hz]")
    ap.add_argument("--move", type=float, default=5.0,
                    help="size of the minimum-jerk move on each joint [deg]; 0 holds the posture")
    ap.add_argument("--kp", type=float, default=400.0, help="position gain [1/s^2]")
    ap.add_argument("--kd", type=float, default=40.0, help="velocity gain [1/s]")
    args = ap.parse_args()

    n = round(args.duration / DT)
    if n < 1:
        ap.error("--duration must cover at least one 1 ms cycle")

    # Separate instances for controller and plant: each owns its output buffers.
    ctrl, plant = slopesim.FastArm(), slopesim.FastArm()
    g_level = np.array([0.0, 0.0, -ctrl.params.g])

    # True attitude on a half-step grid (RK4 stages at t, t + dt/2, t + dt).
    t_half = np.arange(2 * n + 1) * (DT / 2)
    pitch_true = np.radians(args.pitch_end) * t_half / args.duration
    roll_true = np.radians(args.roll_amp) * np.sin(2 * np.pi * args.roll_freq * t_half)
    g_true = plant.gravity_swing_batch(pitch_true, roll_true)      # (2n+1, 3), a new array

    q0 = np.radians([35.0, -50.0, 10.0])
    q1 = q0 + np.radians(args.move) * np.array([1.0, 1.0, -1.0])
    T_move = 0.75 * args.duration
    q, qd = q0.copy(), np.zeros(3)                                 # start on the reference, at rest

    def f(qs, qds, tau, g):
        # forward_dynamics returns a view: copy before the next stage overwrites it.
        return plant.forward_dynamics(qs, qds, tau, g).copy()

    err_max = np.zeros(3)
    ns_grav, ns_terms, ns_fd = (np.empty(n, dtype=np.int64) for _ in range(3))
    pitch_hat = roll_hat = att_err = 0.0
    for k in range(n):
        t = k * DT
        q_d, qd_d, qdd_d = min_jerk(t, q0, q1, T_move)
        err_max = np.maximum(err_max, np.abs(q_d - q))

        # Attitude estimate: a sample of the truth IMU_LATENCY cycles old, refreshed at 100 Hz.
        if k % IMU_EVERY == 0:
            j = 2 * max(k - IMU_LATENCY, 0)
            pitch_hat, roll_hat = pitch_true[j], roll_true[j]
        att_err = max(att_err, abs(pitch_hat - pitch_true[2 * k]), abs(roll_hat - roll_true[2 * k]))

        # --- controller: the two FastArm calls of one cycle, timed one by one.
        t0 = time.perf_counter_ns()
        G_hat = ctrl.gravity_update(q, pitch_hat, roll_hat)
        t1 = time.perf_counter_ns()
        # D and h take no gravity input (Lemma 1); the G this call also returns is unused.
        D, h, _ = ctrl.all_terms(q, qd, g_level)
        t2 = time.perf_counter_ns()
        ns_grav[k], ns_terms[k] = t1 - t0, t2 - t1
        # Used immediately, so the views need no copy here.
        tau = D @ (qdd_d + args.kd * (qd_d - qd) + args.kp * (q_d - q)) + h + G_hat

        # --- plant: one RK4 step under the held torque and the TRUE attitude.
        g0, gm, g1 = g_true[2 * k], g_true[2 * k + 1], g_true[2 * k + 2]
        t0 = time.perf_counter_ns()
        a1 = f(q, qd, tau, g0)
        ns_fd[k] = time.perf_counter_ns() - t0
        v2 = qd + DT / 2 * a1
        a2 = f(q + DT / 2 * qd, v2, tau, gm)
        v3 = qd + DT / 2 * a2
        a3 = f(q + DT / 2 * v2, v3, tau, gm)
        v4 = qd + DT * a3
        a4 = f(q + DT * v3, v4, tau, g1)
        q = q + DT / 6 * (qd + 2 * v2 + 2 * v3 + v4)
        qd = qd + DT / 6 * (a1 + 2 * a2 + 2 * a3 + a4)

    q_d, _, _ = min_jerk(n * DT, q0, q1, T_move)
    err_max = np.maximum(err_max, np.abs(q_d - q))

    # Cost of the timer itself, to read the call timings against.
    clock = np.array([-(time.perf_counter_ns() - time.perf_counter_ns()) for _ in range(2000)])

    print(f"{n} cycles at 1 kHz ({args.duration:g} s): pitch 0 -> {args.pitch_end:g} deg, "
          f"roll +/-{args.roll_amp:g} deg at {args.roll_freq:g} Hz; "
          f"estimate at 100 Hz, {IMU_LATENCY} ms old (max error {np.degrees(att_err):.3f} deg)")
    print(f"move {args.move:g} deg per joint (minimum jerk over {T_move:g} s), "
          f"Kp = {args.kp:g}, Kd = {args.kd:g}")
    print("max |q_d - q| [deg]: " + ", ".join(
        f"{name} {np.degrees(e):.4f}" for name, e in zip(("boom", "stick", "tool"), err_max)))
    print("median cost per call, measured on this machine (time.perf_counter_ns, "
          f"timer overhead ~{np.median(clock):.0f} ns included):")
    print(f"  gravity_update (g^S + G)  {np.median(ns_grav):7.0f} ns")
    print(f"  all_terms (D, h, G)       {np.median(ns_terms):7.0f} ns")
    print(f"  forward_dynamics (plant)  {np.median(ns_fd):7.0f} ns  (incl. a 3-vector copy)")


if __name__ == "__main__":
    main()
