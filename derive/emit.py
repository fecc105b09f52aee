"""Emit the derived terms as CasADi Functions (``.casadi``) and as C99.

Pipeline: SymPy expressions -> common-subexpression elimination (SymPy
``cse``) -> CasADi SX graph -> one ``CodeGenerator`` for all functions, plus a
generated part of the public C API (:mod:`derive.capi`: prototypes and shape tables
over the hand-written core in ``slopesim/csrc/api/``), the SIMD twins of the kernels
(:mod:`derive.vkernels`), a layout header and a manifest.  Every function takes the
parameter vector ``p`` as a runtime input; gravity enters only as the
swing-frame vector ``g_s``.

The trig symbols of :mod:`derive.geometry` are bound here: one sin/cos pair
per absolute link angle, relative-angle terms by the difference identities.
D, h and G are evaluated in absolute link coordinates (M, h_abs, G_abs of
:mod:`derive.terms`, parameter combinations factored and shared) and taken
to joint space in the graph: w = S qd and phi = S q are prefix sums,
S^T x is a suffix sum from the tip, D = S^T M S two of them.
"""

import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import sympy as sp

from . import attitude, geometry as geo, swing as sw
from .kinematics import com_jacobians, com_positions, tool_jacobian, tool_point, w as w_sym
from .capi import CG_PREFIX, api_name, functions_sources
from .regressor import BASE_NAMES, GRAVITY_BASE_NAMES, STANDARD_NAMES, base_expressions, base_parameters, \
    derive_regressors, standard_parameters
from .terms import derive_terms
from .vkernels import vkernels_source

__all__ = ["FunctionSpec", "build_functions", "derive_sources_hash", "emit", "PREFIX", "CG_NAME"]

PREFIX = CG_PREFIX  # the CasADi-convention functions; the public C API drops "cg_"
CG_NAME = "slopesim_arm"
ROOT = Path(__file__).resolve().parent.parent


@dataclass
class FunctionSpec:
    """One generated function: CasADi Function plus documentation.

    ``simd``: whether its batch gets SIMD twins (:mod:`derive.vkernels`); the
    regressors' wide outputs would widen every SIMD driver's lane buffers.
    """

    function: ca.Function
    doc: str
    in_doc: dict
    out_doc: dict
    simd: bool = True


# --------------------------------------------------------------------------- SymPy -> SX
class _Translator:
    """Translate SymPy expressions to CasADi SX, sharing every repeated subtree."""

    def __init__(self, bindings):
        self.memo = dict(bindings)

    def __call__(self, e):
        if e in self.memo:
            return self.memo[e]
        if e.is_Number:
            out = ca.SX(float(e))
        elif e.is_Add:
            args = [self(a) for a in e.args]
            out = args[0]
            for a in args[1:]:
                out = out + a
        elif e.is_Mul:
            args = [self(a) for a in e.args]
            out = args[0]
            for a in args[1:]:
                out = out * a
        elif e.is_Pow:
            base, ex = self(e.base), e.exp
            if ex == 2:
                out = base * base
            elif ex == -1:
                out = 1 / base
            elif ex.is_Integer and ex > 0:
                out = base ** int(ex)
            elif ex == sp.Rational(1, 2):
                out = ca.sqrt(base)
            else:
                raise NotImplementedError(f"power {e}")
        elif isinstance(e, sp.sin):
            out = ca.sin(self(e.args[0]))
        elif isinstance(e, sp.cos):
            out = ca.cos(self(e.args[0]))
        elif e.is_Symbol:
            raise KeyError(f"unbound symbol {e}")
        else:
            raise NotImplementedError(f"cannot translate {type(e).__name__}: {e}")
        self.memo[e] = out
        return out


def _to_sx(exprs, bindings):
    """CSE a list of SymPy matrices and translate them to SX matrices."""
    flat, shapes = [], []
    for m in exprs:
        m = sp.Matrix(m)
        shapes.append(m.shape)
        flat.extend(m.T)  # column-major, CasADi's storage order
    replacements, reduced = sp.cse(flat, symbols=sp.numbered_symbols("t"), order="canonical")
    tr = _Translator(bindings)
    for sym, sub in replacements:
        tr.memo[sym] = tr(sub)
    values = [tr(e) for e in reduced]
    out, k = [], 0
    for r, c in shapes:
        n = r * c
        out.append(ca.reshape(ca.vertcat(*values[k:k + n]), r, c))
        k += n
    return out


def _structure(e):
    """Group a polynomial by trig symbols and rates so CSE sees shared coefficients."""
    e = sp.expand(e)
    keys = list(geo.qd) + list(geo.g_s)
    e = sp.collect(e, [t for t in _trig_syms() if e.has(t)], evaluate=True)
    return sp.collect(e, keys) if any(e.has(k) for k in keys) else e


def _trig_syms():
    return list(geo.S) + list(geo.C) + list(geo.Cd.values()) + list(geo.Sd.values())


_GEOMETRIC_PARAMS = [geo.P[f"{x}{k + 1}"] for x in ("L", "c", "cn") for k in range(geo.NQ)]


def _factor_params(c):
    """A parameter polynomial with its products factored: L1*m2 + L1*m3 -> L1*(m2 + m3)."""
    return sp.collect(sp.expand(c), _GEOMETRIC_PARAMS, func=sp.factor)


def _moment_combinations(b):
    """Named parameter combinations from the first moments b_k of :mod:`derive.terms`.

    b_k = m_k c_k + L_k sum_{i>k} m_i (factored by :func:`_factor_params`) and
    each of its terms get a symbol.  Returns the definitions, in dependency
    order, and the rewrite that puts them into a factored coefficient: the
    inertia coefficients become a_jk = L_j b_k and the diagonal
    M_kk = I_k + c_k (m_k c_k) + L_k (L_k sum_{i>k} m_i), sharing the products
    of the gravity moments.
    """
    defs, whole, parts = [], [], []
    for k, bk in enumerate(b):
        f = _factor_params(bk)
        terms = list(f.args) if f.is_Add else []
        names = [sp.Symbol(f"b{k + 1}_{i + 1}", real=True) for i in range(len(terms))]
        defs += list(zip(names, terms))
        sym = sp.Symbol(f"b{k + 1}", real=True)
        defs.append((sym, sp.Add(*names) if terms else f))
        whole.append((f, sym))
        parts += list(zip(terms, names))

    def rewrite(c):
        out = _factor_params(c).subs(whole).subs(parts)
        unfolded = out
        for sym, e in reversed(defs):
            unfolded = unfolded.xreplace({sym: e})
        if sp.expand(unfolded - c) != 0:
            raise AssertionError(f"parameter rewrite changed {c} into {out}")
        return out
    return defs, rewrite


def _structure_params(e, rewrite):
    """Group a polynomial in the state (trig, rates, gravity) by its parameter coefficients.

    Monomials whose coefficients agree up to sign share one coefficient,
    factored and rewritten through the first moments (:func:`_moment_combinations`):
    b_k (gx S_k - gz C_k), a_jk Cd_jk, a_jk Sd_jk w_k^2, so CSE sees b_k and
    the inertia coefficients a_jk as common subexpressions of M, h_abs and G_abs.
    """
    state = [s for s in _trig_syms() + list(w_sym) + list(geo.qd) + list(geo.g_s) if e.has(s)]
    if not state:
        return rewrite(e)
    groups = {}
    for mono, coeff in sp.Poly(sp.expand(e), *state).terms():
        sign = -1 if coeff.could_extract_minus_sign() else 1
        key = sp.expand(sign * coeff)
        term = sign * sp.Mul(*[s ** k for s, k in zip(state, mono)])
        groups.setdefault(key, []).append(term)
    return sp.Add(*[rewrite(c) * sp.Add(*terms) for c, terms in groups.items()])


# ----------------------------------------------------------------- numeric building blocks
def _prefix_sums(x):
    """S x for the lower-triangular ones S of phi = S q: (x1, x1 + x2, x1 + x2 + x3)."""
    out = [x[0]]
    for i in range(1, len(x)):
        out.append(out[-1] + x[i])
    return out


def _suffix_sums(x):
    """S^T x: (x1 + x2 + x3, x2 + x3, x3), summed from the tip so the partial sums are shared."""
    out = [x[-1]]
    for i in reversed(range(len(x) - 1)):
        out.insert(0, x[i] + out[0])
    return out


def _congruence(M):
    """S^T M S for a symmetric 3x3 SX M: suffix sums down the columns, then along the rows."""
    n = M.shape[0]
    cols = [_suffix_sums([M[i, j] for i in range(n)]) for j in range(n)]  # cols[j][i] = (S^T M)_ij
    rows = [_suffix_sums([cols[j][i] for j in range(n)]) for i in range(n)]  # rows[i][j] = D_ij
    # D is symmetric: evaluate the upper half only and mirror it.
    return ca.vertcat(*[ca.horzcat(*[rows[min(i, j)][max(i, j)] for j in range(n)]) for i in range(n)])


def _transpose_apply(v):
    """S^T v for an SX column v: the joint-space generalised force of an absolute-coordinate one."""
    return ca.vertcat(*_suffix_sums(ca.vertsplit(v)))


def _check_chain(S):
    """The prefix/suffix sums above are S and S^T only for this S."""
    if S != sp.Matrix(geo.NQ, geo.NQ, lambda i, j: 1 if j <= i else 0):
        raise AssertionError("link angles are not phi = S q with S lower-triangular ones")


def _trig_bindings(phi):
    """SX values of the trig symbols: one sin/cos per absolute angle, identities for the rest."""
    b = {}
    for k in range(geo.NQ):
        b[geo.S[k]] = ca.sin(phi[k])
        b[geo.C[k]] = ca.cos(phi[k])
    for (i, j), cd in geo.Cd.items():
        b[cd] = b[geo.C[i]] * b[geo.C[j]] + b[geo.S[i]] * b[geo.S[j]]
        b[geo.Sd[(i, j)]] = b[geo.S[j]] * b[geo.C[i]] - b[geo.C[j]] * b[geo.S[i]]
    return b


def _ldlt_solve(D, b):
    """Solve D x = b for a 3x3 symmetric positive-definite D by LDL^T (numeric, in the graph)."""
    n = D.shape[0]
    L = [[None] * n for _ in range(n)]
    d = [None] * n
    for j in range(n):
        d[j] = D[j, j] - sum((L[j][k] * L[j][k] * d[k] for k in range(j)), ca.SX(0))
        for i in range(j + 1, n):
            L[i][j] = (D[i, j] - sum((L[i][k] * L[j][k] * d[k] for k in range(j)), ca.SX(0))) / d[j]
    y = [None] * n
    for i in range(n):
        y[i] = b[i] - sum((L[i][k] * y[k] for k in range(i)), ca.SX(0))
    x = [None] * n
    for i in reversed(range(n)):
        x[i] = y[i] / d[i] - sum((L[k][i] * x[k] for k in range(i + 1, n)), ca.SX(0))
    return ca.vertcat(*x)


# ------------------------------------------------------------------------ the functions
def build_functions():
    """Derive everything and return the ordered list of :class:`FunctionSpec`."""
    terms = derive_terms()
    regs = derive_regressors(terms)
    nq, np_ = geo.NQ, geo.NP
    q = ca.SX.sym("q", nq)
    qd = ca.SX.sym("qd", nq)
    qdd_in = ca.SX.sym("qdd", nq)
    tau = ca.SX.sym("tau", nq)
    p = ca.SX.sym("p", np_)
    g_s = ca.SX.sym("g_s", 3)

    _check_chain(terms.S)
    phi = _prefix_sums([q[i] for i in range(nq)])  # absolute link angles phi = S q
    bind = _trig_bindings(phi)
    bind.update({geo.qd[i]: qd[i] for i in range(nq)})
    bind.update({w_sym[i]: wi for i, wi in enumerate(_prefix_sums([qd[i] for i in range(nq)]))})
    bind.update({geo.p[i]: p[i] for i in range(np_)})
    bind.update({geo.g_s[i]: g_s[i] for i in range(3)})
    bind.update({geo.qdd[i]: qdd_in[i] for i in range(nq)})
    moments, rewrite = _moment_combinations(terms.b)
    tr = _Translator(bind)
    for sym, e in moments:
        bind[sym] = tr.memo[sym] = tr(e)

    M_e = terms.M.applyfunc(lambda e: _structure_params(e, rewrite))
    h_abs_e = terms.h_abs.applyfunc(lambda e: _structure_params(e, rewrite))
    G_abs_e = terms.G_abs.applyfunc(lambda e: _structure_params(e, rewrite))
    C_e = terms.C.applyfunc(_structure)

    def sx(*exprs):
        return _to_sx(list(exprs), bind)

    # Joint space: D = S^T M S, h = S^T h_abs(w = S qd), G = S^T G_abs.
    D = _congruence(sx(M_e)[0])
    h = _transpose_apply(sx(h_abs_e)[0])
    G = _transpose_apply(sx(G_abs_e)[0])
    Cm, = sx(C_e)
    M_all, h_abs_all, G_abs_all = sx(M_e, h_abs_e, G_abs_e)
    D_all, h_all, G_all = _congruence(M_all), _transpose_apply(h_abs_all), _transpose_apply(G_abs_all)
    T, = sx(sp.Matrix([_structure(terms.T)]))
    V, = sx(sp.Matrix([_structure(terms.V)]))
    pcs = com_positions()
    Jcs = com_jacobians()
    pc_mat, J1, J2, J3 = sx(sp.Matrix.hstack(*pcs), *Jcs)
    tip, Jtip = sx(tool_point(), tool_jacobian())
    phi_tool = phi[2]
    qdd = _ldlt_solve(D_all, tau - h_all - G_all)
    Y, = sx(regs.Y)
    Yb, = sx(regs.Yb)
    YG, = sx(regs.YG)
    YT, YV = sx(regs.YT, regs.YV)
    pi_p, beta_p = sx(standard_parameters(), base_parameters())

    # Attitude -> g^S.
    R = ca.SX.sym("R_bw", 3, 3)
    psi = ca.SX.sym("swing")
    gmag = ca.SX.sym("g")
    pitch, roll = ca.SX.sym("pitch"), ca.SX.sym("roll")
    abind = {attitude.R_bw[i, j]: R[i, j] for i in range(3) for j in range(3)}
    abind.update({attitude.swing: psi, attitude.g: gmag, attitude.pitch: pitch, attitude.roll: roll})
    gs_R, = _to_sx([attitude.gravity_swing(attitude.R_bw, attitude.swing, attitude.g)], abind)
    gs_pr, = _to_sx([attitude.gravity_swing(
        attitude.rotation_from_pitch_roll(attitude.pitch, attitude.roll), attitude.swing, attitude.g)], abind)

    Q = "joint angles (boom, stick, tool), relative [rad]"
    QD = "joint rates [rad/s]"
    PD = f"parameter vector, order {', '.join(geo.PARAM_NAMES)}"
    GS = "gravity vector in the swing frame (x fwd, y left, z up) [m/s^2]"

    QDD = "joint accelerations [rad/s^2]"
    PI = f"standard inertial parameters pi, order {', '.join(STANDARD_NAMES)} (docs/IDENTIFICATION.md)"
    BETA = f"base parameters beta, order {', '.join(BASE_NAMES)}"
    BETA_G = f"gravity base parameters, order {', '.join(GRAVITY_BASE_NAMES)}"
    npi, nb = len(STANDARD_NAMES), len(BASE_NAMES)

    F = _spec
    return [
        F("gravity_torque", [("q", q, Q), ("p", p, PD), ("g_s", g_s, GS)],
          [("G", G, "generalised gravity torque dV/dq [N m] (eq. 4)")],
          "Generalised gravity torque G(q; g^S). The gravity-only update: recompute g_s, call this."),
        F("inertia_matrix", [("q", q, Q), ("p", p, PD)],
          [("D", D, "joint-space inertia matrix, 3x3 column-major, symmetric [kg m^2]")],
          "Joint-space inertia matrix D(q) = d^2T/dqd^2; independent of attitude (Lemma 1)."),
        F("coriolis_vector", [("q", q, Q), ("qd", qd, QD), ("p", p, PD)],
          [("h", h, "Coriolis/centrifugal torque [N m], no gravity")],
          "Coriolis/centrifugal torque h(q, qd) = D_dot qd - dT/dq (gravity excluded)."),
        F("coriolis_matrix", [("q", q, Q), ("qd", qd, QD), ("p", p, PD)],
          [("C", Cm, "Christoffel-form matrix, 3x3 column-major [N m s]")],
          "Christoffel-form Coriolis matrix C(q, qd) with C qd = h and D_dot - 2C skew."),
        F("all_terms", [("q", q, Q), ("qd", qd, QD), ("p", p, PD), ("g_s", g_s, GS)],
          [("D", D_all, "inertia matrix, 3x3 column-major"), ("h", h_all, "Coriolis/centrifugal torque"),
           ("G", G_all, "gravity torque")],
          "D, h and G together, sharing subexpressions: the full recompute."),
        F("forward_dynamics", [("q", q, Q), ("qd", qd, QD), ("tau", tau, "joint torques [N m]"),
                               ("p", p, PD), ("g_s", g_s, GS)],
          [("qdd", qdd, "joint accelerations [rad/s^2]")],
          "qdd = D^-1 (tau - h - G), solved numerically by an LDL^T factorisation of D."),
        F("com_kinematics", [("q", q, Q), ("p", p, PD)],
          [("p_c", pc_mat, "CoM positions in the swing frame, column k = link k, 3x3 column-major [m]"),
           ("J_c1", J1, "boom CoM Jacobian dp_c1/dq, 3x3 column-major [m/rad]"),
           ("J_c2", J2, "stick CoM Jacobian, 3x3 column-major [m/rad]"),
           ("J_c3", J3, "tool CoM Jacobian, 3x3 column-major [m/rad]")],
          "Centre-of-mass positions p_ck^S(q) and translational Jacobians J_ck^S(q)."),
        F("tool_kinematics", [("q", q, Q), ("p", p, PD)],
          [("x_tool", tip, "tool point (x, z) in the swing frame [m]"),
           ("J_tool", Jtip, "d(x, z)/dq, 2x3 column-major [m/rad]"),
           ("phi_tool", phi_tool, "tool orientation q1+q2+q3 [rad]")],
          "Tool-point position, its Jacobian and the absolute tool angle."),
        F("kinetic_energy", [("q", q, Q), ("qd", qd, QD), ("p", p, PD)],
          [("T", T, "kinetic energy [J]")], "Kinetic energy T(q, qd)."),
        F("potential_energy", [("q", q, Q), ("p", p, PD), ("g_s", g_s, GS)],
          [("V", V, "potential energy [J] (zero at the swing-frame origin)")],
          "Potential energy V(q; g^S) = -sum m_k g^S . p_ck (eq. 3)."),
        F("gravity_swing_from_rotation",
          [("R_bw", R, "body-to-world rotation R_B^W, 3x3 column-major"),
           ("swing", psi, "swing angle about z_B [rad]"), ("g", gmag, "gravity magnitude [m/s^2]")],
          [("g_s", gs_R, GS)], "g^S = R_z(swing)^T (R_B^W)^T (0, 0, -g)   (eq. 1)."),
        F("gravity_swing_from_pitch_roll",
          [("pitch", pitch, "chassis pitch, nose-up positive [rad]"),
           ("roll", roll, "chassis roll, right-hand about x_B [rad]"),
           ("swing", psi, "swing angle about z_B [rad]"), ("g", gmag, "gravity magnitude [m/s^2]")],
          [("g_s", gs_pr, GS)], "g^S for R_B^W = R_y(-pitch) R_x(roll)   (eq. 1)."),
        F("regressor", [("q", q, Q), ("qd", qd, QD), ("qdd", qdd_in, QDD), ("p", p, PD), ("g_s", g_s, GS)],
          [("Y", Y, f"regressor, 3x{npi} column-major: tau = Y pi [N m per unit parameter]; "
                    "uses only the geometry L1..L3, bx, bz of p")],
          f"Joint-torque regressor Y(q, qd, qdd; g^S), tau = D qdd + h + G = Y pi; pi: {PI}.", simd=False),
        F("base_regressor", [("q", q, Q), ("qd", qd, QD), ("qdd", qdd_in, QDD), ("p", p, PD), ("g_s", g_s, GS)],
          [("Y_b", Yb, f"base regressor, 3x{nb} column-major: tau = Y_b beta")],
          f"Regressor of the identifiable base parameters, tau = Y_b beta; beta: {BETA}.", simd=False),
        F("gravity_regressor", [("q", q, Q), ("g_s", g_s, GS)],
          [("Y_G", YG, f"gravity regressor, 3x{len(GRAVITY_BASE_NAMES)} column-major: G = Y_G beta_G")],
          f"Static (gravity) regressor Y_G(q; g^S), G = Y_G beta_G; beta_G: {BETA_G}. "
          "Needs no parameters: the static torque is linear in the first moments alone.", simd=False),
        F("energy_regressor", [("q", q, Q), ("qd", qd, QD), ("p", p, PD), ("g_s", g_s, GS)],
          [("Y_T", YT, f"kinetic-energy regressor, 1x{npi}: T = Y_T pi"),
           ("Y_V", YV, f"potential-energy regressor, 1x{npi}: V = Y_V pi")],
          f"Energy regressors: T and V linear in the standard parameters pi ({PI}).", simd=False),
        F("inertial_parameters", [("p", p, PD)],
          [("pi", pi_p, f"standard parameters [{npi}]: {PI}"), ("beta", beta_p, f"base parameters [{nb}]: {BETA}")],
          "Standard and base inertial parameters of a runtime parameter vector.", simd=False),
    ] + _swing_specs(p)


def _spec(name, ins, outs, doc, simd=True):
    """A FunctionSpec from (name, SX, doc) triples of the inputs and outputs."""
    f = ca.Function(PREFIX + name, [v for _, v, _ in ins], [v for _, v, _ in outs],
                    [n for n, _, _ in ins], [n for n, _, _ in outs])
    return FunctionSpec(f, doc, {n: d for n, _, d in ins}, {n: d for n, _, d in outs}, simd)


def _swing_specs(p):
    """The 4-DOF swing model and the moving-chassis terms (derive/swing.py), as FunctionSpecs.

    Evaluated from the unexpanded projected Newton-Euler sums of :mod:`derive.swing`, CSE'd:
    the expanded polynomials are ~30x larger.  Scalar batches (no SIMD twins).  The parked
    functions take no base motion, so they stay the cheap ones; the base-motion terms are
    functions of their own (``swing_base_terms``, and ``base_terms`` for the planar model
    at a locked swing angle).
    """
    t = sw.derive_swing_terms(simplify=False)
    nq4, nps = sw.NQ4, len(sw.SWING_PARAM_NAMES)
    q = ca.SX.sym("q", nq4)
    qd = ca.SX.sym("qd", nq4)
    tau = ca.SX.sym("tau", nq4)
    ps = ca.SX.sym("ps", nps)
    g_b = ca.SX.sym("g_b", 3)
    omega_b, alpha_b, a_b = ca.SX.sym("omega_b", 3), ca.SX.sym("alpha_b", 3), ca.SX.sym("a_b", 3)
    bind = {sw.q4[i]: q[i] for i in range(nq4)}
    bind.update({sw.qd4[i]: qd[i] for i in range(nq4)})
    bind.update({geo.p[i]: p[i] for i in range(geo.NP)})
    bind.update({sw.ps[i]: ps[i] for i in range(nps)})
    for sym, val in ((sw.g_b, g_b), (sw.omega_b, omega_b), (sw.alpha_b, alpha_b), (sw.a_b, a_b)):
        bind.update({sym[i]: val[i] for i in range(3)})

    def sx(*exprs):
        return _to_sx(list(exprs), bind)

    D, = sx(t["D"])
    h, = sx(t["h"])
    G, = sx(t["G"])
    D_all, h_all, G_all = sx(t["D"], t["h"], t["G"])
    qdd = _ldlt_solve(D_all, tau - h_all - G_all)
    base, = sx(t["tau_base"])
    bodies = sw.bodies()
    pc, Jc = sx(sp.Matrix.hstack(*[b[1] for b in bodies]), sp.Matrix.hstack(*[b[2] for b in bodies]))
    tip, Jtip = sx(sw.tool_point(), sw.tool_point().jacobian(sw.q4))

    # the planar model at a locked swing angle: rows boom..tool, psid = 0, psi an input
    q3, qd3 = ca.SX.sym("q", geo.NQ), ca.SX.sym("qd", geo.NQ)
    swing = ca.SX.sym("swing")
    pbind = dict(bind)
    pbind.update({sw.q4[0]: swing})
    pbind.update({sw.q4[i + 1]: q3[i] for i in range(geo.NQ)})
    pbind.update({sw.qd4[i + 1]: qd3[i] for i in range(geo.NQ)})
    pbind.update({sw.qd4[0]: ca.SX(0)})
    planar_base, = _to_sx([sw.planar_base_terms(t)], pbind)

    Q4 = "joint angles (swing psi about z_B, boom, stick, tool), relative [rad]"
    QD4 = "joint rates [rad/s]"
    PD = f"parameter vector, order {', '.join(geo.PARAM_NAMES)}"
    PS = f"swing-model parameters, order {', '.join(sw.SWING_PARAM_NAMES)}"
    GB = "gravity vector in the chassis frame B (x fwd, y left, z up) [m/s^2]"
    BASE_IN = [("omega_b", omega_b, "angular velocity of B relative to the world, in B [rad/s]"),
               ("alpha_b", alpha_b, "angular acceleration of B, in B [rad/s^2]"),
               ("a_b", a_b, "linear acceleration of B's origin (on the swing axis), in B, gravity excluded [m/s^2]")]
    F = _spec
    return [
        F("swing_gravity_torque", [("q", q, Q4), ("p", p, PD), ("ps", ps, PS), ("g_b", g_b, GB)],
          [("G", G, "generalised gravity torque dV/dq [N m]; G[0]: the swing drive's gravity torque")],
          "Swing model: generalised gravity torque G(q; g_B), incl. the swing gravity torque on a slope.",
          simd=False),
        F("swing_inertia_matrix", [("q", q, Q4), ("p", p, PD), ("ps", ps, PS)],
          [("D", D, "joint-space inertia matrix, 4x4 column-major, symmetric [kg m^2]")],
          "Swing model: inertia matrix D(q); independent of attitude (Lemma 1, parked chassis).", simd=False),
        F("swing_coriolis_vector", [("q", q, Q4), ("qd", qd, QD4), ("p", p, PD), ("ps", ps, PS)],
          [("h", h, "Coriolis/centrifugal torque [N m], no gravity")],
          "Swing model: Coriolis/centrifugal torque h(q, qd) (parked chassis, gravity excluded).", simd=False),
        F("swing_all_terms", [("q", q, Q4), ("qd", qd, QD4), ("p", p, PD), ("ps", ps, PS), ("g_b", g_b, GB)],
          [("D", D_all, "inertia matrix, 4x4 column-major"), ("h", h_all, "Coriolis/centrifugal torque"),
           ("G", G_all, "gravity torque")],
          "Swing model: D, h and G together, sharing subexpressions (parked chassis).", simd=False),
        F("swing_forward_dynamics", [("q", q, Q4), ("qd", qd, QD4), ("tau", tau, "joint torques [N m]"),
                                     ("p", p, PD), ("ps", ps, PS), ("g_b", g_b, GB)],
          [("qdd", qdd, "joint accelerations [rad/s^2]")],
          "Swing model: qdd = D^-1 (tau - h - G) on a parked chassis, by an LDL^T factorisation of D "
          "(a moving chassis: subtract swing_base_terms from tau).", simd=False),
        F("swing_base_terms", [("q", q, Q4), ("qd", qd, QD4), ("p", p, PD), ("ps", ps, PS)] + BASE_IN,
          [("tau_base", base, "every base-motion torque [N m]: tau = D qdd + h + G + tau_base")],
          "Swing model on a moving chassis: the base-motion torques tau_base(q, qd; omega_B, alpha_B, a_B); "
          "zero when the chassis is parked, and a_B enters as the gravity change g_B -> g_B - a_B.", simd=False),
        F("swing_com_kinematics", [("q", q, Q4), ("p", p, PD), ("ps", ps, PS)],
          [("p_c", pc, "CoM positions in B, 3x4 column-major: column 0 the swing body, 1..3 the links [m]"),
           ("J_c", Jc, "CoM Jacobians dp_ck/dq, 3x16 column-major: columns 4k..4k+3 body k [m/rad]")],
          "Swing model: centre-of-mass positions and translational Jacobians in the chassis frame.", simd=False),
        F("swing_tool_kinematics", [("q", q, Q4), ("p", p, PD)],
          [("x_tool", tip, "tool point in the chassis frame B [m]"),
           ("J_tool", Jtip, "dx_tool/dq, 3x4 column-major [m/rad]")],
          "Swing model: tool-point position in the chassis frame and its Jacobian.", simd=False),
        F("base_terms", [("q", q3, "joint angles (boom, stick, tool), relative [rad]"),
                         ("qd", qd3, "joint rates [rad/s]"), ("p", p, PD), ("ps", ps, PS),
                         ("swing", swing, "locked swing angle about z_B [rad]")] + BASE_IN,
          [("tau_base", planar_base, "base-motion torques on boom, stick, tool [N m]: "
                                     "tau = D qdd + h + G + tau_base")],
          "Planar model at a locked swing angle on a moving chassis: the base-motion torques "
          "tau_base(q, qd; swing, omega_B, alpha_B, a_B); zero when the chassis is parked.", simd=False),
    ]


# ------------------------------------------------------------------------------ writers
_FN_DEF = re.compile(r"^((?:static |CASADI_SYMBOL_EXPORT )\w[\w ]*?\**\s*\w+)\(([^)]*)\) \{$", re.M)


def _silence_unused(c_src):
    """Add ``(void)arg;`` for each parameter so -Wextra -Werror accepts CasADi's output."""
    def fix(m):
        params = [s.strip() for s in m.group(2).split(",") if s.strip() and s.strip() != "void"]
        names = [re.split(r"[\s*]+", s)[-1] for s in params]
        casts = "".join(f" (void){n};" for n in names)
        return f"{m.group(1)}({m.group(2)}) {{{casts}" if names else m.group(0)
    return _FN_DEF.sub(fix, c_src)


_ARG_READ = re.compile(r"arg\[(\d+)\]\? arg\[\1\]\[(\d+)\] : 0")
_RES_GUARD = re.compile(r"if \(res\[(\d+)\]!=0\) (res\[\1\]\[\d+\]=)")


_PRECISION_KNOB = """/* One precision knob for the whole library: SLOPESIM_REAL (slopesim.h) sets
 * casadi_real here too, so the two files cannot disagree. */
#if defined(SLOPESIM_REAL) && !defined(casadi_real)
#define casadi_real SLOPESIM_REAL
#endif
"""


def _precision_knob(src):
    """Let ``-DSLOPESIM_REAL=float`` alone select the kernels' precision as well."""
    marker = "#ifndef casadi_real\n"
    if src.count(marker) != 1:
        raise RuntimeError("CasADi output changed: expected one '#ifndef casadi_real'")
    return src.replace(marker, _PRECISION_KNOB + marker)


def _strip_null_tests(c_src):
    """Drop CasADi's per-element NULL tests on ``arg``/``res`` in the kernels.

    CasADi lets a caller pass NULL for an input (read as zeros) or an output
    (skipped) and tests every element for it.  Those branches cost a trig
    fusion (GCC no longer merges one sin/cos pair into ``sincos``) and ~10 %
    of the run time; the public API (``slopesim/csrc/api/ss_core.h``) always passes every
    pointer, so the ``slopesim_cg_*`` kernels require them (slopesim_layout.h).
    """
    out, n_arg = _ARG_READ.subn(r"arg[\1][\2]", c_src)
    out, n_res = _RES_GUARD.subn(r"\2", out)
    if n_arg == 0 or n_res == 0:
        raise RuntimeError("CasADi output changed: no arg/res NULL tests found to strip")
    if re.search(r"arg\[\d+\]\?|res\[\d+\]!=0", out):
        raise RuntimeError("CasADi output changed: unrecognised arg/res NULL test left")
    return out


_MATH_INCLUDE = "#include <math.h>\n"
_PRECISION_MATH = """/* sin/cos in the build's precision: sinf/cosf when casadi_real is float (`make lib
 * PRECISION=float`), so a float build calls no double libm function.  Chosen by the
 * preprocessor, not by <tgmath.h>: GCC's <tgmath.h> needs the long double complex functions
 * (csinl, ...), which newlib (arm-none-eabi) does not declare. */
#define SLOPESIM_ARM_PRECISION_float 1
#define SLOPESIM_ARM_PRECISION_double 2
#define SLOPESIM_ARM_CAT_(a, b) a##b
#define SLOPESIM_ARM_CAT(a, b) SLOPESIM_ARM_CAT_(a, b)
#if SLOPESIM_ARM_CAT(SLOPESIM_ARM_PRECISION_, casadi_real) == 1
#define slopesim_arm_sin sinf
#define slopesim_arm_cos cosf
#elif SLOPESIM_ARM_CAT(SLOPESIM_ARM_PRECISION_, casadi_real) == 2
#define slopesim_arm_sin sin
#define slopesim_arm_cos cos
#else
#error "slopesim: casadi_real (SLOPESIM_REAL) must be float or double"
#endif

"""
_MATH_CALL = re.compile(r"(?<![\w.])(sin|cos)\(")
_SQ_DEF = "casadi_real casadi_sq(casadi_real x) { return x*x;}"
_LITERAL = re.compile(r"(?<![\w.])(\d+\.\d*(?:e[+-]?\d+)?)(?![\w.])")
_KERNEL_LINE = re.compile(r"^  a\d+=.*;$", re.M)


def _strict_c(c_src, header_name):
    """The CasADi output made clean under -Wmissing-prototypes and a float build's warnings.

    It includes its own header (every exported function then has a prototype), its
    helper ``casadi_sq`` becomes static, the math calls take the build's precision
    (``slopesim_arm_sin``/``_cos``: ``sinf``/``cosf`` in a float build) and the kernels'
    literals are cast to ``casadi_real``, so a float build computes in float without a
    silent promotion to double.
    """
    if c_src.count(_MATH_INCLUDE) != 1 or c_src.count(_SQ_DEF) != 1:
        raise RuntimeError("CasADi output changed: expected one '#include <math.h>' and one casadi_sq")
    int_marker = "#ifndef casadi_int\n"
    if c_src.count(int_marker) != 1:
        raise RuntimeError("CasADi output changed: expected one '#ifndef casadi_int'")
    out = c_src.replace(int_marker, _PRECISION_MATH + int_marker, 1)
    out = out.replace(_SQ_DEF, "static " + _SQ_DEF)
    marker = "/* Symbol visibility in DLLs */"
    if out.count(marker) != 1:
        raise RuntimeError("CasADi output changed: expected one symbol-visibility block")
    out = out.replace(marker, "/* its own prototypes (-Wmissing-prototypes); tests/c/double_api.h compiles a\n"
                              " * static copy of this file and skips them */\n"
                              "#ifndef SLOPESIM_ARM_STATIC_COPY\n"
                              f'#include "{header_name}"\n#endif\n\n' + marker)
    out = _KERNEL_LINE.sub(lambda m: _MATH_CALL.sub(r"slopesim_arm_\1(", _LITERAL.sub(r"((casadi_real)\1)", m[0])),
                           out)
    code = out.split("/* Add prefix", 1)
    if len(code) != 2:
        raise RuntimeError("CasADi output changed: expected one '/* Add prefix' block")
    # every libm call is the build's precision: none of a double name is left in the code
    if re.search(r"(?<![\w.])(a?sin|a?cos|a?tan|atan2|sinh|cosh|tanh|sqrt|cbrt|exp|exp2|expm1|log|log2|log10|log1p|"
                 r"pow|hypot|fabs|fmin|fmax|fmod|floor|ceil|round|trunc|copysign|erf)\(", code[1]):
        raise RuntimeError("CasADi output changed: a libm call not mapped to the build's precision")
    return out


def _dedupe_declarations(h_src):
    """CasADi's header declares the configuration functions twice and has no include guard
    (-Wredundant-decls, in the file itself and wherever it is included twice)."""
    seen, out = set(), []
    for line in h_src.split("\n"):
        if line.endswith(");") and not line.startswith(" ") and "(" in line:
            if line in seen:
                continue
            seen.add(line)
        out.append(line)
    body = "\n".join(out).rstrip("\n")
    return f"#ifndef SLOPESIM_ARM_H\n#define SLOPESIM_ARM_H\n{body}\n#endif /* SLOPESIM_ARM_H */\n"


def _write_atomic(path, text):
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


def _layout_header(specs):
    lines = [
        "/* slopesim_layout.h -- generated by `make derive`; do not edit.",
        " *",
        " * Sizes and the runtime parameter vector layout of the generated functions.",
        " * The public API is slopesim.h (slopesim_<name>, fixed-size arrays and a",
        " * status code); the CasADi-convention functions it wraps are listed below",
        " * and declared in slopesim_arm.h. Arrays are casadi_real (double unless",
        " * built for float), matrices column-major. Units: SI, angles in radians.",
        " * Conventions: docs/MODEL.md and docs/EMBEDDING.md.",
        " * Unlike CasADi's convention, the slopesim_cg_* kernels need every arg[i]",
        " * and res[i] pointer non-NULL (the per-element NULL tests are stripped);",
        " * they need no work arrays (iw and w may be NULL).",
        " */",
        "#ifndef SLOPESIM_LAYOUT_H",
        "#define SLOPESIM_LAYOUT_H",
        "",
        f"#define SLOPESIM_NQ {geo.NQ}   /* joints: boom, stick, tool */",
        f"#define SLOPESIM_NP {geo.NP}  /* runtime parameters */",
        f"#define SLOPESIM_NPI {len(STANDARD_NAMES)}  /* standard inertial parameters pi (slopesim_regressor) */",
        f"#define SLOPESIM_NBASE {len(BASE_NAMES)}  /* base parameters beta (slopesim_base_regressor) */",
        f"#define SLOPESIM_NBASE_G {len(GRAVITY_BASE_NAMES)}  /* gravity base parameters (slopesim_gravity_regressor) */",
        "",
        f"#define SLOPESIM_NQ4 {sw.NQ4}  /* joints of the swing model (slopesim_swing_*): swing, boom, stick, tool */",
        f"#define SLOPESIM_NPS {len(sw.SWING_PARAM_NAMES)}  /* swing-model parameters ps (slopesim_swing_*, "
        "slopesim_base_terms) */",
        "",
        "/* Index of each parameter in p[SLOPESIM_NP]. */",
        "enum slopesim_param_index {",
    ]
    for i, n in enumerate(geo.PARAM_NAMES):
        lines.append(f"  SLOPESIM_P_{n.upper()} = {i},  /* {geo.PARAM_DOC[n]} */")
    lines += ["};", "", "/* Index of each swing-model parameter in ps[SLOPESIM_NPS]. */",
              "enum slopesim_swing_param_index {"]
    for i, n in enumerate(sw.SWING_PARAM_NAMES):
        lines.append(f"  SLOPESIM_PS_{n.upper()} = {i},  /* {sw.SWING_PARAM_DOC[n]} */")
    lines += ["};", "", "/* Generated functions (CasADi calling convention, see slopesim_arm.h):"]
    for s in specs:
        f = s.function
        lines.append(" *")
        lines.append(f" * {f.name()}: {s.doc}")
        for i in range(f.n_in()):
            n = f.name_in(i)
            lines.append(f" *   in  {n}[{f.nnz_in(i)}]: {s.in_doc[n]}")
        for i in range(f.n_out()):
            n = f.name_out(i)
            lines.append(f" *   out {n}[{f.nnz_out(i)}]: {s.out_doc[n]}")
    lines += [" */", "", "#endif /* SLOPESIM_LAYOUT_H */", ""]
    return "\n".join(lines)


def _sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def derive_sources_hash():
    """sha256 over the derive/ sources (sorted by name), recorded in the manifest."""
    hsh = hashlib.sha256()
    for src in sorted((ROOT / "derive").glob("*.py")):
        hsh.update(src.name.encode() + b"\0" + src.read_bytes() + b"\0")
    return hsh.hexdigest()



def emit(outdir):
    """Write every generated artefact into ``outdir``; return the manifest dict."""
    outdir = Path(outdir)
    (outdir / "casadi").mkdir(parents=True, exist_ok=True)
    specs = build_functions()

    cg = ca.CodeGenerator(CG_NAME, {"with_header": True, "prefix": CG_NAME + "_",
                                    "verbose": False, "casadi_int": "int"})
    for s in specs:
        cg.add(s.function)
        s.function.save(str(outdir / "casadi" / f"{s.function.name()}.casadi"))
    cg_code = _precision_knob(_strip_null_tests(_silence_unused(cg.dump())))
    c_code = _strict_c(cg_code, f"{CG_NAME}.h")
    _write_atomic(outdir / f"{CG_NAME}.c", c_code)
    # The header of the same generator: regenerate to a scratch dir, copy in.
    tmpdir = outdir / ".cg_tmp"
    tmpdir.mkdir(exist_ok=True)
    cg.generate(str(tmpdir) + "/")
    _write_atomic(outdir / f"{CG_NAME}.h",
                  _dedupe_declarations(_precision_knob((tmpdir / f"{CG_NAME}.h").read_text())))
    for f in tmpdir.iterdir():
        f.unlink()
    tmpdir.rmdir()

    _write_atomic(outdir / "slopesim_layout.h", _layout_header(specs))
    vk_h, simd_ids = vkernels_source(cg_code, specs)
    _write_atomic(outdir / "slopesim_vkernels.h", vk_h)
    fn_h, fn_c = functions_sources(specs, derive_sources_hash(), simd_ids)
    _write_atomic(outdir / "slopesim_functions.h", fn_h)
    _write_atomic(outdir / "slopesim_functions.c", fn_c)

    # generated/ ships as the package data of slopesim._generated (pyproject.toml)
    _write_atomic(outdir / "__init__.py", '"""Generated by `make derive`; do not edit. '
                  'The artefacts of slopesim: see slopesim.generated."""\n')
    files = sorted(str(f.relative_to(outdir)) for f in outdir.rglob("*")
                   if f.is_file() and f.name != "manifest.json" and "__pycache__" not in f.parts)
    manifest = {
        "generator": "slopesim derive",
        "derive_sources_sha256": derive_sources_hash(),
        "versions": {"sympy": sp.__version__, "casadi": ca.__version__},
        "param_names": list(geo.PARAM_NAMES),
        "nq": geo.NQ,
        "nq_swing": sw.NQ4,
        "swing_param_names": list(sw.SWING_PARAM_NAMES),
        "standard_parameter_names": list(STANDARD_NAMES),
        "base_parameter_names": list(BASE_NAMES),
        "gravity_base_parameter_names": list(GRAVITY_BASE_NAMES),
        # each base parameter in the standard ones, and each standard one in the runtime p
        "base_parameter_expressions": dict(zip(BASE_NAMES, map(sp.sstr, base_expressions()))),
        "standard_parameter_expressions": dict(zip(STANDARD_NAMES, map(sp.sstr, standard_parameters()))),
        "functions": {
            s.function.name(): {
                "inputs": [[s.function.name_in(i), list(s.function.size_in(i))]
                           for i in range(s.function.n_in())],
                "outputs": [[s.function.name_out(i), list(s.function.size_out(i))]
                            for i in range(s.function.n_out())],
                "doc": s.doc,
                "c_api": api_name(s.function.name()),
            } for s in specs
        },
        "files": {f: _sha256(outdir / f) for f in files},
    }
    _write_atomic(outdir / "manifest.json", json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return manifest
