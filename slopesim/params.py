"""Arm parameters: the E20 set of paper Table 2, loading and validation.

A parameter file is TOML with sections ``[gravity]``, ``[base]`` and one per
link (``[boom]``, ``[stick]``, ``[tool]``), and an optional ``[swing_body]``
(house, cab and counterweight of the 4-DOF swing model); the shipped default
is ``slopesim/data/e20.toml`` (print it with ``slopesim params``).  Every
mistake in a file is reported as a ``ValueError`` that names the key and the
valid range.

Two parameter vectors feed the generated functions: ``p`` (17 values,
:data:`PARAM_NAMES`, :meth:`ArmParams.vector`) for the planar model and every
swing function, and ``ps`` (10 values, :data:`SWING_PARAM_NAMES`,
:meth:`ArmParams.swing_vector`) for the swing model only (docs/MODEL.md).
"""

import math
import os
import tomllib
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path

import numpy as np

from ._validate import finite_number, nonnegative_number, positive_number

__all__ = [
    "ArmParams",
    "SwingBody",
    "LINKS",
    "PARAM_NAMES",
    "SWING_PARAM_NAMES",
    "DEFAULT_PARAMS_FILE",
    "default_params",
    "load_params",
    "params_from_toml",
    "default_params_text",
    "read_toml",
]

LINKS = ("boom", "stick", "tool")

# Order of the runtime parameter vector p of every generated function.
# Must match derive/geometry.py; the model checks it against generated/manifest.json.
PARAM_NAMES = ("m1", "m2", "m3", "c1", "c2", "c3", "L1", "L2", "L3",
               "I1", "I2", "I3", "bx", "bz", "cn1", "cn2", "cn3")

# Order of the swing model's parameter vector ps (4-DOF functions only).
# Must match derive/swing.py (tests/test_params.py checks it).
SWING_PARAM_NAMES = ("ia1", "ia2", "ia3", "it1", "it2", "it3", "m0", "x0", "z0", "I0")

DEFAULT_PARAMS_FILE = "e20.toml"

_LINK_KEYS = {"mass", "length", "com", "com_normal", "inertia", "inertia_axial", "inertia_transverse", "limits_deg"}
_SWING_BODY_KEYS = {"mass", "com_x", "com_z", "inertia_zz"}
_SECTION_KEYS = {
    "gravity": {"g"},
    "base": {"x", "z"},
    **{link: _LINK_KEYS for link in LINKS},
    "swing_body": _SWING_BODY_KEYS,
}
_OPTIONAL_SECTIONS = {"swing_body"}   # absent: the SwingBody defaults
_OPTIONAL = ({(link, key) for link in LINKS for key in ("inertia", "com_normal", "inertia_axial", "inertia_transverse")}
             | {("swing_body", key) for key in _SWING_BODY_KEYS})


@dataclass(frozen=True)
class SwingBody:
    """The swing body of the 4-DOF model: house, cab, engine and counterweight.

    It turns with the swing angle about z_B and carries the arm.  The defaults are engineering
    estimates for a Bobcat E20-class machine, not paper values (Table 2 gives none); their
    reasoning is in ``slopesim/data/e20.toml`` and docs/MODEL.md.  The planar model never uses
    them.

    Attributes
    ----------
    mass : float
        Mass [kg], >= 0 (0 drops the house from the swing model).  Default 950: operating mass
        about 1.9 t less undercarriage about 0.75 t less the arm (about 0.19 t).
    com_x, com_z : float
        CoM in the swing frame S [m] (x forward of the swing axis, z above the origin of S).
        Defaults -0.25 (behind the axis, by the counterweight) and 0.45.
    inertia_zz : float
        Rotational inertia about the line through the CoM parallel to the swing axis [kg m^2],
        >= 0; the other two principal moments are taken equal to it.  Default 190: a box of
        1.0 m x 1.2 m in plan, m (a^2 + b^2) / 12 = 193, to two figures.
    """

    mass: float = 950.0
    com_x: float = -0.25
    com_z: float = 0.45
    inertia_zz: float = 190.0

    def as_dict(self):
        """Plain-dict form (SI units in the keys)."""
        return {"mass_kg": self.mass, "com_x_m": self.com_x, "com_z_m": self.com_z,
                "inertia_zz_kg_m2": self.inertia_zz}


@dataclass(frozen=True)
class ArmParams:
    """Physical parameters of the planar arm (SI units, limits in radians).

    Attributes
    ----------
    mass, length, com, inertia : tuple of float
        Per link (boom, stick, tool): mass [kg], length [m], CoM distance from
        the proximal joint along the pivot-to-pivot line [m], rotational
        inertia about the CoM [kg m^2].
    base : tuple of float
        Boom pivot (x, z) in the swing frame [m].
    g : float
        Gravity magnitude [m/s^2].
    limits : tuple of (float, float)
        Joint limits (lower, upper) [rad] per joint.
    com_normal : tuple of float
        Per link: CoM offset normal to the pivot-to-pivot line, in the arm
        plane [m], positive toward +z_S when the link points along +x_S (a
        bent boom); default 0.
    inertia_axial : tuple of float
        Per link: rotational inertia about the link axis d_k through the CoM
        [kg m^2] (swing model only); default 0, a slender rod.
    inertia_transverse : tuple of float or None
        Per link: rotational inertia about the in-plane normal n_k through
        the CoM [kg m^2] (swing model only).  ``None`` (the default) means
        "equal to ``inertia``" and stays linked to it, so that
        ``replace(inertia=...)`` (Monte Carlo, perturbed scenarios) moves
        both; :attr:`transverse_inertia` gives the values.
    swing_body : SwingBody
        House, cab and counterweight (swing model only).
    source : str
        Where the parameters came from (file path or description).

    Notes
    -----
    ``(inertia_axial, inertia, inertia_transverse)`` are the principal moments
    of each link about its CoM, so each is at most the sum of the other two
    (checked).  With the default ``inertia_axial = 0`` this forces
    ``inertia_transverse = inertia``: a slender rod.
    """

    mass: tuple
    length: tuple
    com: tuple
    inertia: tuple
    base: tuple
    g: float
    limits: tuple
    com_normal: tuple = (0.0, 0.0, 0.0)
    inertia_axial: tuple = (0.0, 0.0, 0.0)
    inertia_transverse: tuple = None
    swing_body: SwingBody = SwingBody()
    source: str = field(default="", compare=False)

    def vector(self):
        """Runtime parameter vector p in the generated functions' order (see PARAM_NAMES)."""
        return np.array([*self.mass, *self.com, *self.length, *self.inertia, *self.base, *self.com_normal],
                        dtype=float)

    @property
    def transverse_inertia(self):
        """``inertia_transverse`` with ``None`` resolved to ``inertia`` (tuple of 3 floats) [kg m^2]."""
        return tuple(self.inertia if self.inertia_transverse is None else self.inertia_transverse)

    def swing_vector(self):
        """Swing parameter vector ps in the generated swing functions' order (see SWING_PARAM_NAMES).

        Returns
        -------
        numpy.ndarray, shape (10,)
            ``[ia1, ia2, ia3, it1, it2, it3, m0, x0, z0, I0]``: the links' axial and transverse
            inertias [kg m^2], the swing body's mass [kg], CoM x, z in S [m] and inertia_zz [kg m^2].
        """
        b = self.swing_body
        return np.array([*self.inertia_axial, *self.transverse_inertia, b.mass, b.com_x, b.com_z, b.inertia_zz],
                        dtype=float)

    @property
    def limits_array(self):
        """Joint limits as a (3, 2) array [rad]."""
        return np.array(self.limits, dtype=float)

    def replace(self, **changes):
        """A copy with some fields changed (validated again)."""
        new = replace(self, **changes)
        _validate_values(new)
        return new

    def as_dict(self):
        """Plain-dict form (for provenance records)."""
        return {
            "mass_kg": list(self.mass), "length_m": list(self.length), "com_m": list(self.com),
            "com_normal_m": list(self.com_normal),
            "inertia_kg_m2": list(self.inertia), "base_m": list(self.base), "g_m_s2": self.g,
            "limits_deg": [[math.degrees(a), math.degrees(b)] for a, b in self.limits],
            "inertia_axial_kg_m2": list(self.inertia_axial),
            "inertia_transverse_kg_m2": list(self.transverse_inertia),
            "swing_body": self.swing_body.as_dict(),
            "source": self.source,
        }


def _number(value, key):
    """A finite float from a TOML number: ``int`` or ``float`` (incl. subclasses such as
    ``numpy.float64``) only; bool, str and other NumPy scalars are rejected."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{key}: expected a number, got {value!r}")
    return finite_number(key, value)


# Bounds far beyond any excavator arm (a gram to 1000 t, a millimetre to 100 m), so that every
# derived quantity (m g L torques, m L^2 inertias, their sums in D, h and G) stays finite,
# normal (no underflow) and meaningful.
MIN_VALUE = {"kg": 1e-3, "m": 1e-3, "kg m^2": 0.0, "m/s^2": 1e-3}
MAX_VALUE = {"kg": 1e6, "m": 100.0, "kg m^2": 1e9, "m/s^2": 100.0}
#: A parameter file is a few hundred bytes; anything past this is not one (e.g. /dev/zero).
MAX_FILE_BYTES = 1 << 20


def _positive(value, key, unit):
    v = positive_number(key, _number(value, key), unit)
    lo, hi = MIN_VALUE[unit], MAX_VALUE[unit]
    if not lo <= v <= hi:
        low = f"[{lo:g}" if lo > 0 else "(0"
        raise ValueError(f"{key}: must be in {low}, {hi:g}] {unit}, got {v:g}")
    return v


#: Smallest inertia of a link about its own pivot, I + m c^2, as a fraction of m L^2: below it
#: D(q) is singular to double precision (e.g. a CoM at the pivot with a vanishing inertia).
MIN_PIVOT_INERTIA_FRACTION = 1e-6


def _pivot_inertia(inertia, mass, com, length, link, com_normal=0.0):
    about_pivot = inertia + mass * (com * com + com_normal * com_normal)
    floor = MIN_PIVOT_INERTIA_FRACTION * mass * length * length
    if not about_pivot >= floor:
        raise ValueError(f"{link}.inertia: the link's inertia about its pivot, inertia + mass (com^2 + com_normal^2) = "
                         f"{about_pivot:.3g} kg m^2, must be >= {MIN_PIVOT_INERTIA_FRACTION:g} mass length^2 "
                         f"= {floor:.3g} kg m^2 (else the inertia matrix D(q) is singular)")


def _nonnegative(value, key, unit):
    """A number in [0, MAX_VALUE[unit]] (0 allowed: a slender rod, no house)."""
    v = nonnegative_number(key, _number(value, key), unit)
    hi = MAX_VALUE[unit]
    if not v <= hi:
        raise ValueError(f"{key}: must be in [0, {hi:g}] {unit}, got {v:g}")
    return v


#: Slack of the triangle-inequality check, relative to the largest moment: a tensor written with
#: rounded decimals (e.g. inertia_transverse = inertia at ia = 0) must not fail by one ulp.
TRIANGLE_RTOL = 1e-12


def _principal_moments(axial, inertia, transverse, link):
    """The triangle inequality of a rigid body's principal moments: each <= the sum of the others."""
    moments = {"inertia_axial": axial, "inertia": inertia, "inertia_transverse": transverse}
    slack = TRIANGLE_RTOL * max(moments.values())
    for key, value in moments.items():
        others = [k for k in moments if k != key]
        rest = sum(moments[k] for k in others)
        if value > rest + slack:
            raise ValueError(
                f"{link}.{key}: the principal moments of a rigid body satisfy the triangle inequality, but "
                f"{link}.{key} = {value:g} > {link}.{others[0]} + {link}.{others[1]} = {rest:g} kg m^2 "
                f"(need each of inertia_axial, inertia, inertia_transverse <= the sum of the other two; "
                f"inertia_axial = 0, a slender rod, needs inertia_transverse = inertia)")


def _swing_body(table):
    """SwingBody from the [swing_body] table; absent keys take the SwingBody defaults."""
    d = SwingBody()
    return SwingBody(
        mass=_nonnegative(table.get("mass", d.mass), "swing_body.mass", "kg"),
        com_x=_offset(table.get("com_x", d.com_x), "swing_body.com_x"),
        com_z=_offset(table.get("com_z", d.com_z), "swing_body.com_z"),
        inertia_zz=_nonnegative(table.get("inertia_zz", d.inertia_zz), "swing_body.inertia_zz", "kg m^2"))


def _offset(value, key):
    v = _number(value, key)
    if abs(v) > MAX_VALUE["m"]:
        raise ValueError(f"{key}: must be in [-{MAX_VALUE['m']:g}, {MAX_VALUE['m']:g}] m, got {v:g}")
    return v


def _com(value, length, link):
    value = _number(value, f"{link}.com")
    if not 0.0 <= value <= length:
        raise ValueError(f"{link}.com: must be within [0, {link}.length] = [0, {length:g}] m, got {value:g}")
    return value


def _com_normal(value, length, link):
    """The normal CoM offset of a bent link: within a link length of the pivot line."""
    value = _number(value, f"{link}.com_normal")
    if not -length <= value <= length:
        raise ValueError(f"{link}.com_normal: must be within [-{link}.length, {link}.length] = "
                         f"[{-length:g}, {length:g}] m, got {value:g}")
    return value


def params_from_toml(data, source="<dict>"):
    """Build validated :class:`ArmParams` from parsed TOML (a dict)."""
    if not isinstance(data, dict):
        raise ValueError(f"{source}: expected a TOML table at the top level")
    for section in data:
        if section not in _SECTION_KEYS:
            raise ValueError(f"unknown section [{section}] in {source} "
                             f"(valid sections: {', '.join(_SECTION_KEYS)})")
    for section, keys in _SECTION_KEYS.items():
        if section not in data:
            if section in _OPTIONAL_SECTIONS:
                continue
            raise ValueError(f"missing section [{section}] in {source}")
        table = data[section]
        if not isinstance(table, dict):
            raise ValueError(f"{section}: expected a table [{section}], got {table!r}")
        for key in table:
            if key not in keys:
                raise ValueError(f"unknown key {section}.{key} in {source} "
                                 f"(valid keys of [{section}]: {', '.join(sorted(keys))})")
        for key in sorted(keys):
            if key not in table and (section, key) not in _OPTIONAL:
                raise ValueError(f"missing key {section}.{key} in {source}")

    g = _positive(data["gravity"]["g"], "gravity.g", "m/s^2")
    base = (_offset(data["base"]["x"], "base.x"), _offset(data["base"]["z"], "base.z"))
    mass, length, com, inertia, limits, normal, axial, transverse = [], [], [], [], [], [], [], []
    for link in LINKS:
        t = data[link]
        m = _positive(t["mass"], f"{link}.mass", "kg")
        L = _positive(t["length"], f"{link}.length", "m")
        c = _com(t["com"], L, link)
        cn = _com_normal(t.get("com_normal", 0.0), L, link)
        if "inertia" in t:
            inertia_k = _positive(t["inertia"], f"{link}.inertia", "kg m^2")
        else:
            inertia_k = m * L * L / 12.0  # slender rod about its CoM (Table 2 gives none)
        _pivot_inertia(inertia_k, m, c, L, link, cn)
        ia = _nonnegative(t.get("inertia_axial", 0.0), f"{link}.inertia_axial", "kg m^2")
        it = (_nonnegative(t["inertia_transverse"], f"{link}.inertia_transverse", "kg m^2")
              if "inertia_transverse" in t else None)
        _principal_moments(ia, inertia_k, inertia_k if it is None else it, link)
        lim = t["limits_deg"]
        if not isinstance(lim, list) or len(lim) != 2:
            raise ValueError(f"{link}.limits_deg: expected [lower, upper] in degrees, got {lim!r}")
        lo = _number(lim[0], f"{link}.limits_deg[0]")
        hi = _number(lim[1], f"{link}.limits_deg[1]")
        if not -360.0 <= lo < hi <= 360.0:
            raise ValueError(f"{link}.limits_deg: need -360 <= lower < upper <= 360 deg, got [{lo:g}, {hi:g}]")
        mass.append(m)
        length.append(L)
        com.append(c)
        inertia.append(inertia_k)
        normal.append(cn)
        axial.append(ia)
        transverse.append(it)
        limits.append((math.radians(lo), math.radians(hi)))
    # no inertia_transverse in any link: None, linked to inertia (see ArmParams); some: the others = inertia
    if all(it is None for it in transverse):
        transverse = None
    else:
        transverse = tuple(inertia[k] if it is None else it for k, it in enumerate(transverse))
    swing_body = _swing_body(data.get("swing_body", {}))
    return ArmParams(tuple(mass), tuple(length), tuple(com), tuple(inertia), base, g,
                     tuple(limits), com_normal=tuple(normal), inertia_axial=tuple(axial),
                     inertia_transverse=transverse, swing_body=swing_body, source=source)


def _validate_values(prm):
    """Validate an ArmParams built in code (e.g. by Monte Carlo perturbation)."""
    for name in ("mass", "length", "com", "com_normal", "inertia", "limits", "inertia_axial", "inertia_transverse"):
        value = getattr(prm, name)
        if name == "inertia_transverse" and value is None:
            continue
        if not isinstance(value, (tuple, list)) or len(value) != 3:
            raise ValueError(f"{name}: expected 3 values (boom, stick, tool), got {value!r}")
    if not isinstance(prm.swing_body, SwingBody):
        raise ValueError(f"swing_body: expected a SwingBody, got {type(prm.swing_body).__name__} {prm.swing_body!r}")
    b = prm.swing_body
    _swing_body({"mass": b.mass, "com_x": b.com_x, "com_z": b.com_z, "inertia_zz": b.inertia_zz})
    for k, link in enumerate(LINKS):
        _positive(prm.mass[k], f"{link}.mass", "kg")
        L = _positive(prm.length[k], f"{link}.length", "m")
        _com(prm.com[k], L, link)
        _com_normal(prm.com_normal[k], L, link)
        _positive(prm.inertia[k], f"{link}.inertia", "kg m^2")
        _pivot_inertia(prm.inertia[k], prm.mass[k], prm.com[k], L, link, prm.com_normal[k])
        ia = _nonnegative(prm.inertia_axial[k], f"{link}.inertia_axial", "kg m^2")
        it = _nonnegative(prm.transverse_inertia[k], f"{link}.inertia_transverse", "kg m^2")
        _principal_moments(ia, prm.inertia[k], it, link)
        lo, hi = prm.limits[k]
        if not lo < hi:
            raise ValueError(f"{link}.limits: lower must be < upper, got [{lo:g}, {hi:g}] rad")
    _positive(prm.g, "gravity.g", "m/s^2")
    for v, key in zip(prm.base, ("base.x", "base.z")):
        _offset(v, key)


def default_params_text():
    """Text of the shipped default parameter file (paper Table 2)."""
    return resources.files("slopesim.data").joinpath(DEFAULT_PARAMS_FILE).read_text()


def default_params():
    """The E20 parameter set of paper Table 2."""
    return params_from_toml(tomllib.loads(default_params_text()),
                            source=f"slopesim/data/{DEFAULT_PARAMS_FILE}")


def read_toml(path, what, max_bytes=MAX_FILE_BYTES):
    """(parsed dict, text) of a TOML file read bounded; every failure a ValueError ``"{what} {path}: ..."``."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as exc:
        raise ValueError(f"{what} {path}: cannot be read ({exc.strerror or exc})") from None
    if len(raw) > max_bytes:
        raise ValueError(f"{what} {path}: larger than {max_bytes} bytes, not a {what}")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{what} {path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    try:
        return tomllib.loads(text), text
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{what} {path}: not valid TOML ({exc})") from None
    except RecursionError:
        raise ValueError(f"{what} {path}: not valid TOML (nested too deeply)") from None


def load_params(path=None):
    """Load and validate a parameter file; ``None`` gives :func:`default_params`.

    Raises
    ------
    ValueError
        If the file is missing, is not valid TOML, or any key is missing,
        unknown or out of range (the message names the key and the range).
    """
    if path is None:
        return default_params()
    if not isinstance(path, (str, os.PathLike)):
        raise ValueError(f"params: expected an ArmParams, a parameter file path or None, "
                         f"got {type(path).__name__} {path!r}")
    path = Path(path)
    data, _ = read_toml(path, "parameter file")
    try:
        return params_from_toml(data, source=str(path))
    except ValueError as exc:
        msg = str(exc)
        raise ValueError(msg if str(path) in msg else f"parameter file {path}: {msg}") from None
