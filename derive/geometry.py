"""Symbols of the planar boom-stick-tool chain and the runtime parameter layout.

Everything the derivation talks about is declared here, once, in a fixed
order: joint coordinates, rates, torques, the runtime parameter vector ``p``
and the swing-frame gravity vector ``g_s``.  The order of ``PARAM_NAMES`` *is*
the ABI of every generated function (Python, CasADi and C): it is written to
``generated/manifest.json`` and ``generated/slopesim_layout.h``.

Trigonometry is carried by symbols rather than by ``sin``/``cos`` calls so
that the emitted code evaluates exactly one sine/cosine pair per *absolute*
link angle ``phi_k = q_1 + ... + q_k`` and obtains every relative-angle term
by the angle-difference identities (see :mod:`derive.trig`).
"""

import sympy as sp

__all__ = [
    "NQ",
    "PARAM_NAMES",
    "PARAM_DOC",
    "NP",
    "q",
    "qd",
    "qdd",
    "tau",
    "p",
    "P",
    "g_s",
    "S",
    "C",
    "Cd",
    "Sd",
]

NQ = 3  # boom, stick, tool

# Runtime parameter vector layout (index order is the ABI).
PARAM_NAMES = (
    "m1", "m2", "m3",      # link masses [kg] (m3: terminal payload assembly)
    "c1", "c2", "c3",      # CoM distance from the proximal joint along the link [m]
    "L1", "L2", "L3",      # link lengths [m]
    "I1", "I2", "I3",      # rotational inertia about the link CoM, normal to the plane [kg m^2]
    "bx", "bz",            # first-joint offset in the swing frame (x forward, z up) [m]
    "cn1", "cn2", "cn3",   # CoM offset normal to the pivot-to-pivot line, in the arm plane [m]
)
NP = len(PARAM_NAMES)

PARAM_DOC = {
    "m1": "boom effective mass [kg]",
    "m2": "stick effective mass [kg]",
    "m3": "tool link / sensing payload mass [kg]",
    "c1": "boom CoM distance from the boom pivot [m]",
    "c2": "stick CoM distance from the stick pivot [m]",
    "c3": "tool CoM distance from the tool pivot [m]",
    "L1": "boom length, boom pivot to stick pivot [m]",
    "L2": "stick length, stick pivot to tool pivot [m]",
    "L3": "tool length, tool pivot to tool point [m]",
    "I1": "boom rotational inertia about its CoM [kg m^2]",
    "I2": "stick rotational inertia about its CoM [kg m^2]",
    "I3": "tool rotational inertia about its CoM [kg m^2]",
    "bx": "boom pivot x offset in the swing frame [m]",
    "bz": "boom pivot z offset in the swing frame [m]",
    "cn1": "boom CoM offset normal to the pivot line, toward +z at zero angle [m]",
    "cn2": "stick CoM offset normal to the pivot line [m]",
    "cn3": "tool CoM offset normal to the pivot line [m]",
}

# Generalised coordinates (relative joint angles), rates, accelerations, torques.
q = sp.Matrix(sp.symbols("q1:4", real=True))
qd = sp.Matrix(sp.symbols("qd1:4", real=True))
qdd = sp.Matrix(sp.symbols("qdd1:4", real=True))
tau = sp.Matrix(sp.symbols("tau1:4", real=True))

# Parameters, both as a vector (ABI order) and by name.
p = sp.Matrix(sp.symbols(" ".join(PARAM_NAMES), real=True))
P = {name: p[i] for i, name in enumerate(PARAM_NAMES)}

# Gravity vector expressed in the swing frame (x forward, y left, z up).
g_s = sp.Matrix(sp.symbols("gx gy gz", real=True))

# Sine/cosine of the absolute link angles phi_k = q_1 + ... + q_k.
S = sp.symbols("S1:4", real=True)
C = sp.symbols("C1:4", real=True)

# Relative-angle trigonometry: Cd[(i, j)] = cos(phi_j - phi_i),
# Sd[(i, j)] = sin(phi_j - phi_i) for i < j (0-based link indices).
Cd = {(i, j): sp.Symbol(f"Cd{i + 1}{j + 1}", real=True) for i in range(NQ) for j in range(i + 1, NQ)}
Sd = {(i, j): sp.Symbol(f"Sd{i + 1}{j + 1}", real=True) for i in range(NQ) for j in range(i + 1, NQ)}
