"""A passive simulation (tau = 0, gravity on) conserves T + V through the generated forward dynamics."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp


@pytest.mark.parametrize("pitch_deg, roll_deg", [(0.0, 0.0), (10.0, 4.0)])
def test_passive_swing_conserves_energy(arm_c, pitch_deg, roll_deg):
    arm = arm_c
    g_s = arm.gravity_vector(np.radians(pitch_deg), np.radians(roll_deg))
    zero = np.zeros(3)

    def rhs(_, x):
        return np.concatenate([x[3:], arm.forward_dynamics(x[:3], x[3:], zero, g_s)])

    x0 = np.concatenate([np.radians([40.0, -30.0, 20.0]), [0.3, -0.2, 0.5]])
    sol = solve_ivp(rhs, (0.0, 5.0), x0, method="DOP853", rtol=1e-12, atol=1e-12, dense_output=False,
                    t_eval=np.linspace(0, 5, 201))
    assert sol.success
    q, qd = sol.y[:3].T, sol.y[3:].T
    E = arm.kinetic_energy(q, qd) + arm.potential_energy(q, g_s)
    drift = np.max(np.abs(E - E[0])) / abs(E[0])
    # measured 7.5e-12 (level) and 4.3e-12 (10 deg pitch, 4 deg roll) with DOP853 at rtol = atol =
    # 1e-12 (SciPy 1.17, x86-64): the bound leaves ~13x for another SciPy or libm.  For scale: h
    # off by 1e-8 relative drifts by 2.4e-8 on the tilted case (the former bound 1e-7 let it pass)
    assert drift < 1e-10
    # the arm really moved (a falling chain, not a resting one)
    assert np.ptp(q[:, 0]) > 0.5 and np.max(arm.kinetic_energy(q, qd)) > 100.0
