"""Calculus and identities on the trigonometric symbols of :mod:`derive.geometry`.

Expressions in the derivation are polynomials in ``S_k = sin(phi_k)``,
``C_k = cos(phi_k)`` of the absolute link angles ``phi_k = q_1 + ... + q_k``
and, after :func:`to_relative`, in ``Cd_ij = cos(phi_j - phi_i)`` and
``Sd_ij = sin(phi_j - phi_i)``.  Working with these symbols instead of
``sin(q1 + q2)`` keeps the expressions small, makes the derivative rules
exact and lets the emitter share one sine/cosine pair per link.
"""

import sympy as sp

from .geometry import NQ, S, C, Cd, Sd, q, qd

__all__ = ["diff_phi", "diff_q", "time_derivative", "time_derivative_phi", "to_relative", "TRIG_SYMBOLS"]

TRIG_SYMBOLS = tuple(S) + tuple(C) + tuple(Cd.values()) + tuple(Sd.values())


def _dphi_rules(k):
    """Partial derivatives of every trig symbol with respect to phi_k."""
    rules = {S[k]: C[k], C[k]: -S[k]}
    for (i, j), cd in Cd.items():
        sd = Sd[(i, j)]
        if k == j:  # d/dphi_j cos(phi_j - phi_i) = -sin(phi_j - phi_i)
            rules[cd], rules[sd] = -sd, cd
        elif k == i:
            rules[cd], rules[sd] = sd, -cd
    return rules


_DPHI = [_dphi_rules(k) for k in range(NQ)]


def diff_phi(expr, k):
    """Partial derivative of ``expr`` with respect to the absolute angle phi_k (0-based)."""
    expr = sp.sympify(expr)
    stray = expr.free_symbols & set(q)
    if stray:
        raise ValueError(f"expression depends on q directly ({sorted(map(str, stray))}); "
                         "express angles through the trig symbols")
    return sum((sp.diff(expr, sym) * d for sym, d in _DPHI[k].items()), sp.Integer(0))


def diff_q(expr, i):
    """Partial derivative with respect to the relative joint angle q_i (0-based).

    ``phi_k = q_1 + ... + q_k``, so ``d/dq_i = sum_{k >= i} d/dphi_k``.
    """
    return sum((diff_phi(expr, k) for k in range(i, NQ)), sp.Integer(0))


def time_derivative(expr):
    """d/dt of an expression in the trig symbols and q̇ along q̇ (q̈ terms excluded)."""
    return sum((diff_q(expr, i) * qd[i] for i in range(NQ)), sp.Integer(0))


def time_derivative_phi(expr, rates):
    """d/dt of an expression in the trig symbols along the absolute link rates ``rates`` = dphi/dt."""
    return sum((diff_phi(expr, k) * rates[k] for k in range(NQ)), sp.Integer(0))


def to_relative(expr):
    """Rewrite an expression that depends on relative angles only into Cd/Sd symbols.

    Applies ``S_i^2 + C_i^2 = 1`` and the angle-difference identities to every
    monomial of trig degree two, then checks that no absolute-angle symbol is
    left: a leftover means the expression was not a function of angle
    differences (for D, h and T it must be, since they do not depend on the
    attitude of the whole chain), so that is raised as an error.
    """
    expr = sp.expand(expr)
    gens = tuple(S) + tuple(C)
    poly = sp.Poly(expr, *gens)
    out = sp.Integer(0)
    for exps, coeff in poly.terms():
        sin_e, cos_e = exps[:NQ], exps[NQ:]
        if sum(exps) == 0:
            out += coeff
            continue
        if sum(exps) != 2:
            raise ValueError(f"to_relative expects trig degree 0 or 2, got monomial {exps}")
        links_s = [k for k in range(NQ) for _ in range(sin_e[k])]
        links_c = [k for k in range(NQ) for _ in range(cos_e[k])]
        if len(links_s) == 2:
            i, j = links_s
            if i == j:  # S_i^2 = 1 - C_i^2
                term = 1 - C[i] ** 2
            else:  # S_i S_j = cos(phi_j - phi_i) - C_i C_j
                term = Cd[(i, j)] - C[i] * C[j]
        elif len(links_c) == 2:
            i, j = links_c
            term = C[i] ** 2 if i == j else C[i] * C[j]
        else:
            (ks,), (kc,) = links_s, links_c
            if ks == kc:
                term = S[ks] * C[kc]
            elif ks > kc:  # S_j C_i = sin(phi_j - phi_i) + C_j S_i
                term = Sd[(kc, ks)] + C[ks] * S[kc]
            else:
                term = S[ks] * C[kc]
        out += coeff * term
    out = sp.expand(out)
    leftover = out.free_symbols & set(gens)
    if leftover:
        raise ValueError("expression is not a function of angle differences only; "
                         f"absolute-angle terms left: {sorted(map(str, leftover))}")
    return out
