"""Emit the derived terms as CasADi Functions (``.casadi``) and as C99.

Pipeline: SymPy expressions -> common-subexpression elimination (SymPy
``cse``) -> CasADi SX graph -> one ``CodeGenerator`` for all functions, plus a
public C API (:mod:`derive.capi`), a layout header and a manifest.  Every function takes the
parameter vector ``p`` as a runtime input; gravity enters only as the
swing-frame vector ``g_s``.

The trig symbols of :mod:`derive.geometry` are bound here: one sin/cos pair
per absolute link angle, relative-angle terms by the difference identities.
"""

import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import sympy as sp

from . import attitude, geometry as geo
from .kinematics import com_jacobians, com_positions, tool_jacobian, tool_point
from .capi import CG_PREFIX, api_name, api_sources
from .terms import derive_terms

__all__ = ["FunctionSpec", "build_functions", "derive_sources_hash", "emit", "PREFIX", "CG_NAME"]

PREFIX = CG_PREFIX  # the CasADi-convention functions; the public C API drops "cg_"
CG_NAME = "slopesim_arm"
ROOT = Path(__file__).resolve().parent.parent


@dataclass
class FunctionSpec:
    """One generated function: CasADi Function plus documentation."""

    function: ca.Function
    doc: str
    in_doc: dict
    out_doc: dict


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


# ----------------------------------------------------------------- numeric building blocks
def _trig_bindings(q):
    """SX values of the trig symbols: one sin/cos per absolute angle, identities for the rest."""
    phi = [q[0], q[0] + q[1], q[0] + q[1] + q[2]]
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
    nq, np_ = geo.NQ, geo.NP
    q = ca.SX.sym("q", nq)
    qd = ca.SX.sym("qd", nq)
    tau = ca.SX.sym("tau", nq)
    p = ca.SX.sym("p", np_)
    g_s = ca.SX.sym("g_s", 3)

    bind = _trig_bindings(q)
    bind.update({geo.qd[i]: qd[i] for i in range(nq)})
    bind.update({geo.p[i]: p[i] for i in range(np_)})
    bind.update({geo.g_s[i]: g_s[i] for i in range(3)})

    D_e = terms.D.applyfunc(_structure)
    h_e = terms.h.applyfunc(_structure)
    C_e = terms.C.applyfunc(_structure)
    G_e = terms.G.applyfunc(_structure)

    def sx(*exprs):
        return _to_sx(list(exprs), bind)

    D, = sx(D_e)
    h, = sx(h_e)
    G, = sx(G_e)
    Cm, = sx(C_e)
    D_all, h_all, G_all = sx(D_e, h_e, G_e)
    T, = sx(sp.Matrix([_structure(terms.T)]))
    V, = sx(sp.Matrix([_structure(terms.V)]))
    pcs = com_positions()
    Jcs = com_jacobians()
    pc_mat, J1, J2, J3 = sx(sp.Matrix.hstack(*pcs), *Jcs)
    tip, Jtip = sx(tool_point(), tool_jacobian())
    phi_tool = q[0] + q[1] + q[2]
    qdd = _ldlt_solve(D_all, tau - h_all - G_all)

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

    def F(name, ins, outs, doc):
        f = ca.Function(PREFIX + name, [v for _, v, _ in ins], [v for _, v, _ in outs],
                        [n for n, _, _ in ins], [n for n, _, _ in outs])
        return FunctionSpec(f, doc, {n: d for n, _, d in ins}, {n: d for n, _, d in outs})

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


def _strip_null_tests(c_src):
    """Drop CasADi's per-element NULL tests on ``arg``/``res`` in the kernels.

    CasADi lets a caller pass NULL for an input (read as zeros) or an output
    (skipped) and tests every element for it.  Those branches cost a trig
    fusion (GCC no longer merges one sin/cos pair into ``sincos``) and ~10 %
    of the run time; the public API (``slopesim.c``) always passes every
    pointer, so the ``slopesim_cg_*`` kernels require them (slopesim_layout.h).
    """
    out, n_arg = _ARG_READ.subn(r"arg[\1][\2]", c_src)
    out, n_res = _RES_GUARD.subn(r"\2", out)
    if n_arg == 0 or n_res == 0:
        raise RuntimeError("CasADi output changed: no arg/res NULL tests found to strip")
    if re.search(r"arg\[\d+\]\?|res\[\d+\]!=0", out):
        raise RuntimeError("CasADi output changed: unrecognised arg/res NULL test left")
    return out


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
        " * and res[i] pointer non-NULL (the per-element NULL tests are stripped).",
        " */",
        "#ifndef SLOPESIM_LAYOUT_H",
        "#define SLOPESIM_LAYOUT_H",
        "",
        f"#define SLOPESIM_NQ {geo.NQ}   /* joints: boom, stick, tool */",
        f"#define SLOPESIM_NP {geo.NP}  /* runtime parameters */",
        "",
        "/* Index of each parameter in p[SLOPESIM_NP]. */",
        "enum slopesim_param_index {",
    ]
    for i, n in enumerate(geo.PARAM_NAMES):
        lines.append(f"  SLOPESIM_P_{n.upper()} = {i},  /* {geo.PARAM_DOC[n]} */")
    lines += ["};", "", "/* Generated functions (CasADi calling convention, see slopesim_arm.h):"]
    for s in specs:
        f = s.function
        lines.append(f" *")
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
    c_code = _strip_null_tests(_silence_unused(cg.dump()))
    _write_atomic(outdir / f"{CG_NAME}.c", c_code)
    # The header of the same generator: regenerate to a scratch dir, copy in.
    tmpdir = outdir / ".cg_tmp"
    tmpdir.mkdir(exist_ok=True)
    cg.generate(str(tmpdir) + "/")
    _write_atomic(outdir / f"{CG_NAME}.h", (tmpdir / f"{CG_NAME}.h").read_text())
    for f in tmpdir.iterdir():
        f.unlink()
    tmpdir.rmdir()

    _write_atomic(outdir / "slopesim_layout.h", _layout_header(specs))
    api_h, api_c = api_sources(specs, derive_sources_hash())
    _write_atomic(outdir / "slopesim.h", api_h)
    _write_atomic(outdir / "slopesim.c", api_c)

    files = sorted(str(f.relative_to(outdir)) for f in outdir.rglob("*")
                   if f.is_file() and f.name != "manifest.json")
    manifest = {
        "generator": "slopesim derive",
        "derive_sources_sha256": derive_sources_hash(),
        "versions": {"sympy": sp.__version__, "casadi": ca.__version__},
        "param_names": list(geo.PARAM_NAMES),
        "nq": geo.NQ,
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
