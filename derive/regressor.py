"""The dynamics linear in the inertial parameters: regressors and base parameters.

Standard parameters, per link k (link by link, :data:`STANDARD_NAMES`)::

    m_k,  mx_k = m_k c_k,  mz_k = m_k cn_k,  jyy_k = I_k + m_k (c_k^2 + cn_k^2)

(mass, first moments along the link and along its in-plane normal, rotational
inertia about the joint axis through the proximal joint).  The energy of link k
about its proximal joint o_k (velocity v_k, link rate w_k, link axes d_k, n_k of
:mod:`derive.kinematics`) is linear in them::

    T_k = 1/2 m_k |v_k|^2 + w_k v_k . (mx_k n_k - mz_k d_k) + 1/2 jyy_k w_k^2
    V_k = -g^S . (m_k o_k + mx_k d_k + mz_k n_k)

Lagrange's equations on these give tau = Y(q, qd, qdd; g^S) pi, derived here
independently of :mod:`derive.terms` and checked against it symbolically.

Base parameters (:data:`BASE_NAMES`), the regrouping of the masses into the
preceding links (every joint axis is parallel, the base is fixed; M_k = sum_{i>k} m_i)::

    MXR_k = mx_k + L_k M_k,   MZR_k = mz_k,   YYR_k = jyy_k + L_k^2 M_k

The masses themselves leave no trace in tau (their columns are combinations of
the others: checked symbolically), so the 12 standard parameters reduce to 9.
Static holds (qd = qdd = 0) see only G, which holds the 6 first moments
MXR_k, MZR_k (:data:`GRAVITY_BASE_NAMES`): on any slope they cannot identify a
mass or an inertia.
"""

import sympy as sp

from .geometry import NQ, P, g_s, qd, qdd
from .kinematics import link_direction, link_normal, link_rate_matrix, w
from .trig import diff_phi, time_derivative_phi, to_relative

__all__ = [
    "STANDARD_NAMES", "STANDARD_DOC", "BASE_NAMES", "BASE_DOC", "GRAVITY_BASE_NAMES",
    "pi", "beta", "standard_parameters", "base_parameters", "base_expressions", "Regressors",
    "derive_regressors",
]

_FIELDS = ("m", "mx", "mz", "jyy")
STANDARD_NAMES = tuple(f"{f}{k + 1}" for k in range(NQ) for f in _FIELDS)
STANDARD_DOC = {
    **{f"m{k}": f"link {k} mass [kg]" for k in range(1, NQ + 1)},
    **{f"mx{k}": f"link {k} first moment along the link, m c [kg m]" for k in range(1, NQ + 1)},
    **{f"mz{k}": f"link {k} first moment normal to the link, m cn [kg m]" for k in range(1, NQ + 1)},
    **{f"jyy{k}": f"link {k} inertia about its proximal joint axis, I + m (c^2 + cn^2) [kg m^2]"
       for k in range(1, NQ + 1)},
}
_BASE_FIELDS = ("MXR", "MZR", "YYR")
BASE_NAMES = tuple(f"{f}{k + 1}" for k in range(NQ) for f in _BASE_FIELDS)
GRAVITY_BASE_NAMES = tuple(n for n in BASE_NAMES if not n.startswith("YYR"))
BASE_DOC = {
    **{f"MXR{k}": f"link {k} first moment along the link incl. the distal masses [kg m]" for k in range(1, NQ + 1)},
    **{f"MZR{k}": f"link {k} first moment normal to the link [kg m]" for k in range(1, NQ + 1)},
    **{f"YYR{k}": f"link {k} inertia about its proximal joint incl. the distal masses [kg m^2]"
       for k in range(1, NQ + 1)},
}

pi = sp.Matrix(sp.symbols(" ".join(STANDARD_NAMES), real=True))
beta = sp.Matrix(sp.symbols(" ".join(BASE_NAMES), real=True))
_PI = dict(zip(STANDARD_NAMES, pi))


def standard_parameters():
    """pi in terms of the runtime parameters p (a 12-vector of SymPy expressions)."""
    out = []
    for k in range(1, NQ + 1):
        m, c, cn, inertia = P[f"m{k}"], P[f"c{k}"], P[f"cn{k}"], P[f"I{k}"]
        out += [m, m * c, m * cn, inertia + m * (c * c + cn * cn)]
    return sp.Matrix(out)


def base_expressions():
    """beta in terms of the standard parameters pi (9 SymPy expressions, :data:`BASE_NAMES` order)."""
    out = []
    for k in range(1, NQ + 1):
        distal = sum((_PI[f"m{i}"] for i in range(k + 1, NQ + 1)), sp.Integer(0))
        L = P[f"L{k}"]
        out += [_PI[f"mx{k}"] + L * distal, _PI[f"mz{k}"], _PI[f"jyy{k}"] + L * L * distal]
    return sp.Matrix(out)


def base_parameters():
    """beta in terms of the runtime parameters p."""
    return base_expressions().xreplace(dict(zip(pi, standard_parameters())))


class Regressors:
    """Y (3x12), Y_b (3x9), Y_G (3x6), Y_T, Y_V (1x12) as SymPy matrices.

    Y and Y_b are in the joint accelerations qdd, rates qd (via the absolute
    rates w = S qd) and the trig symbols; Y_G in the trig symbols and g^S.
    """

    def __init__(self, Y, Yb, YG, YT, YV, T, V):
        self.Y, self.Yb, self.YG, self.YT, self.YV, self.T, self.V = Y, Yb, YG, YT, YV, T, V


def _energies():
    """T(phi, w; pi) and V(phi; pi, g^S) of the chain, link by link about the proximal joints."""
    T, V = sp.Integer(0), sp.Integer(0)
    origin = sp.Matrix([P["bx"], 0, P["bz"]])
    vel = sp.zeros(3, 1)
    for k in range(NQ):
        d, n = link_direction(k), link_normal(k)
        m, mx, mz, jyy = (_PI[f"{f}{k + 1}"] for f in _FIELDS)
        T += (sp.Rational(1, 2) * m * (vel.T * vel)[0] + w[k] * (vel.T * (mx * n - mz * d))[0]
              + sp.Rational(1, 2) * jyy * w[k] ** 2)
        V -= (g_s.T * (m * origin + mx * d + mz * n))[0]
        origin = origin + P[f"L{k + 1}"] * d
        vel = vel + P[f"L{k + 1}"] * w[k] * n
    return to_relative(sp.expand(T)), sp.expand(V)


def _coefficients(exprs, symbols):
    """Jacobian of expressions linear and homogeneous in ``symbols`` (checked)."""
    J = sp.Matrix(len(exprs), len(symbols), lambda i, j: sp.expand(sp.diff(exprs[i], symbols[j])))
    if any(sp.expand(e - (J[i, :] * sp.Matrix(symbols))[0]) != 0 for i, e in enumerate(exprs)):
        raise AssertionError("expression is not linear and homogeneous in the parameters")
    return J


def derive_regressors(terms):
    """Derive the regressors and check them against the terms of :func:`derive.terms.derive_terms`.

    Symbolic checks (any failure stops ``make derive``): Y pi(p) = D qdd + h + G,
    Y_b beta = Y pi identically in pi (the masses drop out), Y_G beta_G = G,
    Y_T pi = T and Y_V pi = V of :mod:`derive.energy`.
    """
    T, V = _energies()
    Sm = link_rate_matrix()
    wdd = Sm * qdd                                    # absolute link accelerations
    dT_dw = [sp.diff(T, w[k]) for k in range(NQ)]
    tau_abs = sp.Matrix([
        sum((sp.diff(dT_dw[j], w[k]) * wdd[k] for k in range(NQ)), sp.Integer(0))
        + time_derivative_phi(dT_dw[j], w) - diff_phi(T, j) + diff_phi(V, j)
        for j in range(NQ)])
    to_joint = dict(zip(w, Sm * qd))
    tau = (Sm.T * tau_abs).applyfunc(lambda e: sp.expand(e))
    Y = _coefficients(list(tau), list(pi))

    from_p = dict(zip(pi, standard_parameters()))
    ref = terms.D * qdd + terms.h + terms.G
    if any(sp.expand((Y * pi)[i].xreplace(from_p).xreplace(to_joint) - ref[i]) != 0 for i in range(NQ)):
        raise AssertionError("Y(q, qd, qdd) pi(p) differs from D qdd + h + G")

    # Base parameters: substitute jyy_k, mx_k through beta and the masses; the masses must vanish.
    inverse = {}
    for k in range(1, NQ + 1):
        distal = sum((_PI[f"m{i}"] for i in range(k + 1, NQ + 1)), sp.Integer(0))
        L = P[f"L{k}"]
        inverse[_PI[f"mx{k}"]] = sp.Symbol(f"MXR{k}", real=True) - L * distal
        inverse[_PI[f"mz{k}"]] = sp.Symbol(f"MZR{k}", real=True)
        inverse[_PI[f"jyy{k}"]] = sp.Symbol(f"YYR{k}", real=True) - L * L * distal
    tau_b = (Y * pi).xreplace(inverse).applyfunc(sp.expand)
    masses = [_PI[f"m{k}"] for k in range(1, NQ + 1)]
    if any(sp.diff(e, m) != 0 for e in tau_b for m in masses):
        raise AssertionError("a mass is left in tau after the regrouping: the base parameters are wrong")
    Yb = _coefficients(list(tau_b), list(beta))
    if any(sp.expand((Yb * base_expressions() - Y * pi)[i]) != 0 for i in range(NQ)):
        raise AssertionError("Y_b beta(pi) differs from Y pi")

    # Gravity: the qd = qdd = 0 part, in the gravity base parameters only.
    rest = {s: 0 for s in list(qdd) + list(w)}
    YG_full = Yb.xreplace(rest).applyfunc(sp.expand)
    gidx = [BASE_NAMES.index(n) for n in GRAVITY_BASE_NAMES]
    if any(YG_full[i, j] != 0 for i in range(NQ) for j in range(len(BASE_NAMES)) if j not in gidx):
        raise AssertionError("static torque depends on an inertia base parameter")
    YG = YG_full[:, gidx]
    if any(sp.expand((YG * sp.Matrix([beta[j] for j in gidx]))[i].xreplace(
            dict(zip(beta, base_parameters()))) - terms.G[i]) != 0 for i in range(NQ)):
        raise AssertionError("Y_G beta_G(p) differs from G")

    YT = _coefficients([T], list(pi))
    YV = _coefficients([V], list(pi))
    if sp.expand(T.xreplace(from_p).xreplace(to_joint) - terms.T) != 0:
        raise AssertionError("T(pi(p)) differs from the kinetic energy of derive.energy")
    if sp.expand(V.xreplace(from_p) - terms.V) != 0:
        raise AssertionError("V(pi(p)) differs from the potential energy of derive.energy")
    return Regressors(Y, Yb, YG, YT, YV, T, V)
