"""Terrain profiles and a suspension-free track model: chassis attitude and base motion.

The chassis (frame B, docs/MODEL.md) drives straight ahead over a terrain profile.  Everything
is a function of the horizontal distance ``x`` [m] travelled along the world x axis (the
travel direction); the study (:mod:`slopesim.traverse`) and docs/TRAVERSE.md use it.

Terrain
-------
A :class:`Profile` gives the ground elevation under the left and the right track, z_L(x) and
z_R(x) [m], for every x (extrapolated beyond its data, see each constructor):

- :func:`ramp_profile`: a ramp up onto a slope, ground pitch 0 -> 15 deg over 3 m (a C2
  smoothstep of the slope angle), then the constant slope;
- :func:`side_slope_profile`: the same for the cross slope, roll 0 -> 10 deg over 3 m;
- :func:`rough_profile`: seeded random road roughness of ISO 8608 class A..H (default C), each
  track its own realisation (spectral synthesis, details there), tapered to flat at both ends;
- :func:`attitude_profile` / :func:`read_profile_csv`: a user's distance vs ground pitch and
  roll (the attitude a chassis resting on that ground has; PCHIP interpolation, constant beyond
  the ends).

Track model
-----------
A rigid tracked chassis, no suspension, no track or soil compliance.  Each track touches the
ground over its contact length L_c = :data:`TRACK_LENGTH` (1.50 m), the two tracks are
:data:`TRACK_GAUGE` (1.10 m) apart.  The chassis plane is the least-squares plane of the ground
under the two contact patches (horizontal windows [x - L_c/2, x + L_c/2]):

    s(x)     = mean over the tracks of (12 / L_c^3) int u z_k(x + u) du   (longitudinal slope)
    r(x)     = (mean_L(x) - mean_R(x)) / gauge                          (cross slope)
    zeta(x)  = (mean_L(x) + mean_R(x)) / 2                              (height at the patch centre)

with mean_k the window mean of z_k.  The chassis attitude (R_B^W = R_y(-pitch) R_x(roll)) is the
one whose x_B and y_B lie in that plane: pitch = atan(s), roll = atan(r cos(pitch)).  On a
constant slope this is the slope itself; a wavelength shorter than the track is averaged out
(the slope weight (12/L_c^3) u integrates by parts to a parabolic window on z'), so the attitude
is as smooth as the track length makes it.

Base motion
-----------
The track speed v defines the motion: dx/dt = v cos(pitch) (a definition: the speed along x_B
projected on the ground plan); t(x) is the integral of sec(pitch) / v.  The patch centre is
C = (x, 0, zeta(x)); its speed |dC/dt| = v cos(pitch) sqrt(1 + zeta'^2) equals v where
zeta' = tan(pitch) (on a constant slope), not exactly during a transition, where the smoothed
zeta' differs from tan(pitch).  B's origin (on the swing axis) is
:data:`ORIGIN_HEIGHT` (0.45 m) above C along z_B: P = C + R_B^W (0, 0, h).  The attitude,
zeta and their first two x-derivatives come from a quintic interpolating spline
(``scipy.interpolate.make_interp_spline``, k = 5) of the smoothed values on a 5 mm grid; the
time derivatives follow by the chain rule (exactly, from the spline).  With the body rates of
the project's attitude convention,

    omega_B = (roll_dot, -pitch_dot cos(roll), pitch_dot sin(roll))                (in B)
    alpha_B = d omega_B / dt  (its B components; omega x omega = 0)
    a_B     = R^T C_ddot + alpha_B x r + omega_B x (omega_B x r),   r = (0, 0, h)   (gravity excluded)

with C_ddot = (x_ddot, 0, zeta'' x_dot^2 + zeta' x_ddot) in W, x_dot = v cos(pitch),
x_ddot = -v sin(pitch) pitch_dot.
"""

import csv
import io
import math
import os
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import PchipInterpolator, make_interp_spline

from ._validate import as_finite_array, integer_in_range, number_in_range

__all__ = [
    "TRACK_LENGTH",
    "TRACK_GAUGE",
    "ORIGIN_HEIGHT",
    "GRID_STEP",
    "ISO8608_GD0",
    "MAX_PITCH_DEG",
    "MAX_ROLL_DEG",
    "MAX_CSV_ROWS",
    "MAX_CSV_BYTES",
    "MAX_PROFILE_LENGTH",
    "MAX_ABS_DISTANCE",
    "MIN_DISTANCE_STEP",
    "MAX_TRACK_RANGE",
    "CSV_COLUMNS",
    "Profile",
    "ramp_profile",
    "side_slope_profile",
    "rough_profile",
    "attitude_profile",
    "read_profile_csv",
    "parse_profile_csv",
    "builtin_profile",
    "BUILTIN_PROFILES",
    "TrackModel",
    "ChassisMotion",
]

TRACK_LENGTH = 1.50
"""Track contact length L_c [m]: a Bobcat E20-class rubber track is about 1.95 m long overall
with about 1.5 m between the sprocket and idler centres on the ground (estimate)."""
TRACK_GAUGE = 1.10
"""Distance between the track centrelines [m]: the E20's retractable undercarriage is about
0.98 to 1.36 m wide over 230 mm tracks; 1.10 m is the gauge with it extended (estimate)."""
ORIGIN_HEIGHT = 0.45
"""Height of B's origin (the swing axis at the swing bearing) above the track contact plane [m]
(estimate for an E20-class undercarriage: track frame height plus the bearing)."""
GRID_STEP = 0.005
"""Spacing of the distance grid on which the track model is evaluated [m]."""

ISO8608_GD0 = {c: 16e-6 * 4 ** k for k, c in enumerate("ABCDEFGH")}
"""ISO 8608 geometric-mean displacement PSD G_d(n0) at n0 = 0.1 cycles/m [m^3] per class."""
ISO8608_N0 = 0.1
ROUGH_N_MIN, ROUGH_N_MAX, ROUGH_N_COMPONENTS = 0.05, 5.0, 1000
ROUGH_TAPER = 1.0   # [m] cosine taper to flat ground at each end of a rough profile

MAX_PITCH_DEG = 30.0
"""Largest ground pitch of a profile [deg] (beyond an E20's gradeability)."""
MAX_ROLL_DEG = 30.0
"""Largest ground roll of a profile [deg]."""
MAX_CSV_ROWS = 100_000
MAX_CSV_BYTES = 8 << 20
MAX_PROFILE_LENGTH = 200.0
"""Longest profile [m] (the study simulates it at every grid speed)."""
MAX_ABS_DISTANCE = 1e6
"""Largest |distance| of a profile point [m] (float spacing there is 1e-10 m)."""
MIN_DISTANCE_STEP = 1e-6
"""Smallest step between consecutive profile distances [m]."""
MAX_TRACK_RANGE = 500.0
"""Longest distance range a :class:`TrackModel` covers [m] (memory: a 5 mm grid)."""
CSV_COLUMNS = ("distance_m", "pitch_deg", "roll_deg")


def _smoothstep(u):
    """C2 step 0 -> 1 on [0, 1]: 10 u^3 - 15 u^4 + 6 u^5, clamped outside."""
    u = np.clip(u, 0.0, 1.0)
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u))


@dataclass(frozen=True)
class Profile:
    """A terrain profile: ground elevation under each track as functions of distance.

    Attributes
    ----------
    name : str
    start, end : float
        The distance range where the terrain does something [m]; outside it the ground is a
        constant slope (the study starts with the contact patches before ``start`` and ends
        after ``end``).
    elevation : callable
        ``elevation(x) -> (z_left, z_right)`` for an array of distances [m]; defined for all x.
    description : str
    info : dict
        What defines the profile (for provenance).
    """

    name: str
    start: float
    end: float
    elevation: object = field(repr=False)
    description: str = ""
    info: dict = field(default_factory=dict)

    def __post_init__(self):
        for nm in ("start", "end"):
            number_in_range(nm, getattr(self, nm), -MAX_ABS_DISTANCE, MAX_ABS_DISTANCE, unit="m")
        if not 0 <= self.end - self.start <= MAX_PROFILE_LENGTH:
            raise ValueError(f"end: must be in [start, start + {MAX_PROFILE_LENGTH:g}] m, got start {self.start:g}, "
                             f"end {self.end:g}")
        if not callable(self.elevation):
            raise ValueError("elevation: expected a callable elevation(x) -> (z_left, z_right)")


def attitude_profile(distance, pitch_deg, roll_deg, name="csv", description=None, gauge=TRACK_GAUGE):
    """A profile from the ground attitude along the path (what a chassis resting there has).

    The centreline elevation is the integral of tan(pitch); the tracks are at
    +-(gauge/2) tan(roll) / cos(pitch) from it, so a constant (pitch, roll) gives the chassis
    exactly that attitude.  Between the points the attitude is PCHIP-interpolated (no
    overshoot); beyond the ends it stays at the end values.  The limits are those of the CSV
    (:func:`parse_profile_csv`); a violation raises ValueError naming the argument and the range.
    """
    d = as_finite_array("distance", distance)
    pd = as_finite_array("pitch_deg", pitch_deg)
    rd = as_finite_array("roll_deg", roll_deg)
    p, r = np.radians(pd), np.radians(rd)
    if d.ndim != 1 or d.size < 2 or p.shape != d.shape or r.shape != d.shape:
        raise ValueError("distance, pitch_deg, roll_deg: expected three 1-D arrays of equal length >= 2")
    if np.abs(d).max() > MAX_ABS_DISTANCE:
        raise ValueError(f"distance: |distance| must be at most {MAX_ABS_DISTANCE:g} m, got {d[np.abs(d).argmax()]:g}")
    if np.any(np.diff(d) < MIN_DISTANCE_STEP):
        raise ValueError(f"distance: must increase strictly, by at least {MIN_DISTANCE_STEP:g} m per point")
    if d[-1] - d[0] > MAX_PROFILE_LENGTH:
        raise ValueError(f"distance: the profile spans {d[-1] - d[0]:g} m; at most {MAX_PROFILE_LENGTH:g} m")
    for nm, a, lim in (("pitch_deg", pd, MAX_PITCH_DEG), ("roll_deg", rd, MAX_ROLL_DEG)):
        if np.abs(a).max() > lim:
            raise ValueError(f"{nm}: must be in [{-lim:g}, {lim:g}] deg, got {a[np.abs(a).argmax()]:g}")
    gauge = number_in_range("gauge", gauge, 0.0, 10.0, lo_open=True, unit="m")
    tan_p = PchipInterpolator(d, np.tan(p), extrapolate=False)
    cross = PchipInterpolator(d, np.tan(r) / np.cos(p), extrapolate=False)
    z_int = tan_p.antiderivative()
    d0, d1 = float(d[0]), float(d[-1])
    s0, s1 = math.tan(p[0]), math.tan(p[-1])
    c0, c1 = float(np.tan(r[0]) / np.cos(p[0])), float(np.tan(r[-1]) / np.cos(p[-1]))
    z_end = float(z_int(d1))

    def elevation(x):
        x = np.asarray(x, dtype=float)
        xc = np.clip(x, d0, d1)
        zc = np.where(x < d0, s0 * (x - d0), np.where(x > d1, z_end + s1 * (x - d1), z_int(xc)))
        cr = np.where(x < d0, c0, np.where(x > d1, c1, cross(xc)))
        half = 0.5 * gauge * cr
        return zc + half, zc - half

    return Profile(name=name, start=d0, end=d1, elevation=elevation,
                   description=description or f"user profile: {d.size} points, {d0:g} .. {d1:g} m",
                   info={"points": int(d.size), "distance_m": [d0, d1],
                         "pitch_deg_range": [float(np.degrees(p.min())), float(np.degrees(p.max()))],
                         "roll_deg_range": [float(np.degrees(r.min())), float(np.degrees(r.max()))]})


def _ramp(name, angle_deg, length, axis, description):
    lim = MAX_PITCH_DEG if axis == "pitch" else MAX_ROLL_DEG
    angle_deg = number_in_range("angle_deg", angle_deg, -lim, lim, unit="deg")
    length = number_in_range("length", length, 0.0, MAX_PROFILE_LENGTH, lo_open=True, unit="m")
    a = math.radians(angle_deg)
    n = 241
    d = np.linspace(0.0, length, n)
    ang = np.degrees(a * _smoothstep(d / length))
    zero = np.zeros(n)
    pitch, roll = (ang, zero) if axis == "pitch" else (zero, ang)
    prof = attitude_profile(d, pitch, roll, name=name, description=description)
    return Profile(name=name, start=0.0, end=length, elevation=prof.elevation, description=description,
                   info={f"{axis}_deg": [0.0, angle_deg], "transition_m": length,
                         "shape": "C2 smoothstep of the ground angle"})


def ramp_profile(angle_deg=15.0, length=3.0):
    """Flat ground, then the ground pitch rises 0 -> ``angle_deg`` over ``length`` m, then a constant slope."""
    return _ramp("ramp", angle_deg, length, "pitch",
                 f"ramp up onto a slope: ground pitch 0 -> {angle_deg:g} deg over {length:g} m")


def side_slope_profile(angle_deg=10.0, length=3.0):
    """Level ground, then the cross slope (roll, left side up) rises 0 -> ``angle_deg`` over ``length`` m."""
    return _ramp("side-slope", angle_deg, length, "roll",
                 f"onto a side slope: ground roll 0 -> {angle_deg:g} deg (left side up) over {length:g} m")


def rough_profile(iso_class="C", length=10.0, seed=0):
    """Seeded random road roughness of an ISO 8608 class, one realisation per track.

    Displacement PSD G_d(n) = G_d(n0) (n / n0)^-2, n0 = 0.1 cycles/m, G_d(n0) the class's
    geometric mean (:data:`ISO8608_GD0`: A 16e-6 ... H 262144e-6 m^3).  Spectral synthesis:
    z(x) = sum_i sqrt(2 G_d(n_i) dn) cos(2 pi n_i x + phi_i) over 1000 wavenumbers evenly spaced
    in [0.05, 5] cycles/m (wavelengths 20 m .. 0.2 m; shorter ones are averaged out by the track),
    phases uniform from ``numpy.random.default_rng([seed, track])``, the left and right tracks
    independent.  The roughness is tapered to zero over 1 m at each end (raised cosine), so the
    ground is flat and level before 0 and after ``length``.
    """
    iso_class = str(iso_class).upper()
    if iso_class not in ISO8608_GD0:
        raise ValueError(f"iso_class: expected one of {', '.join(ISO8608_GD0)}, got {iso_class!r}")
    length = number_in_range("length", length, 2 * ROUGH_TAPER, MAX_PROFILE_LENGTH, lo_open=True, unit="m")
    seed = integer_in_range("seed", seed, 0, 2 ** 63 - 1)
    gd0 = ISO8608_GD0[iso_class]
    dn = (ROUGH_N_MAX - ROUGH_N_MIN) / ROUGH_N_COMPONENTS
    n = ROUGH_N_MIN + dn * (np.arange(ROUGH_N_COMPONENTS) + 0.5)
    amp = np.sqrt(2.0 * gd0 * (n / ISO8608_N0) ** -2 * dn)
    phases = [np.random.default_rng([int(seed), k]).uniform(0.0, 2 * np.pi, n.size) for k in (0, 1)]

    def one(x, phi):
        out = np.zeros_like(x)
        for i in range(0, n.size, 100):   # bounded temporary (x.size x 100)
            out += np.cos(2 * np.pi * np.outer(x, n[i:i + 100]) + phi[i:i + 100]) @ amp[i:i + 100]
        return out

    def taper(x):
        w = np.ones_like(x)
        lo, hi = x < ROUGH_TAPER, x > length - ROUGH_TAPER
        w[lo] = 0.5 - 0.5 * np.cos(np.pi * np.clip(x[lo], 0.0, None) / ROUGH_TAPER)
        w[hi] = 0.5 - 0.5 * np.cos(np.pi * np.clip(length - x[hi], 0.0, None) / ROUGH_TAPER)
        return w

    def elevation(x):
        x = np.atleast_1d(np.asarray(x, dtype=float))
        w = taper(x)
        inside = w > 0
        zl, zr = np.zeros_like(x), np.zeros_like(x)
        zl[inside] = w[inside] * one(x[inside], phases[0])
        zr[inside] = w[inside] * one(x[inside], phases[1])
        return zl, zr

    sigma = float(np.sqrt(np.sum(amp ** 2) / 2))
    return Profile(name="rough", start=0.0, end=length, elevation=elevation,
                   description=f"ISO 8608 class {iso_class} random roughness over {length:g} m, seed {seed} "
                               f"(elevation std {1000 * sigma:.1f} mm per track before the taper)",
                   info={"iso_class": iso_class, "Gd_n0_m3": gd0, "n0_cycles_per_m": ISO8608_N0,
                         "waviness": 2.0, "n_range_cycles_per_m": [ROUGH_N_MIN, ROUGH_N_MAX],
                         "components": ROUGH_N_COMPONENTS, "seed": int(seed), "length_m": length,
                         "taper_m": ROUGH_TAPER, "elevation_std_m": sigma})


BUILTIN_PROFILES = ("ramp", "side-slope", "rough")


def builtin_profile(name, seed=0, iso_class="C", rough_length=10.0):
    """One of :data:`BUILTIN_PROFILES` by name."""
    if name == "ramp":
        return ramp_profile()
    if name == "side-slope":
        return side_slope_profile()
    if name == "rough":
        return rough_profile(iso_class, rough_length, seed)
    raise ValueError(f"--profile: expected one of {', '.join(BUILTIN_PROFILES)}, got {name!r}")


# ----------------------------------------------------------------------------- CSV
def read_profile_csv(path, name="--profile-csv", gauge=TRACK_GAUGE):
    """A profile from a CSV file of ``distance_m,pitch_deg,roll_deg`` (see :func:`parse_profile_csv`)."""
    try:
        size = os.path.getsize(path)
        if size > MAX_CSV_BYTES:
            raise ValueError(f"{name}: {path} is {size:,} bytes; at most {MAX_CSV_BYTES:,} are read")
        with open(path, "rb") as fh:
            raw = fh.read(MAX_CSV_BYTES + 1)
    except OSError as exc:
        raise ValueError(f"{name}: cannot read {path} ({exc.strerror or exc})") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{name}: {path} is not UTF-8 text (byte {exc.start})") from None
    d, p, r = parse_profile_csv(text, f"{name} {path}")
    return attitude_profile(d, p, r, name="csv", gauge=gauge,
                            description=f"user profile {os.path.basename(str(path))}: {d.size} points, "
                                        f"{d[0]:g} .. {d[-1]:g} m")


def parse_profile_csv(text, name="profile"):
    """Parse and validate CSV text: header ``distance_m,pitch_deg,roll_deg``, then rows.

    Lines starting with ``#`` and blank lines are ignored.  Every value must be a finite
    number; distance [m] within +-:data:`MAX_ABS_DISTANCE`, increasing by at least
    :data:`MIN_DISTANCE_STEP` per row and spanning at most :data:`MAX_PROFILE_LENGTH` m;
    pitch within +-:data:`MAX_PITCH_DEG` deg and roll within +-:data:`MAX_ROLL_DEG` deg; 2 to
    :data:`MAX_CSV_ROWS` rows.  Errors name the line (1-based, as an editor shows it) and column.

    Returns (distance, pitch_deg, roll_deg) arrays.
    """
    rows = []
    header = None
    reader = csv.reader(io.StringIO(text))
    for row in reader:
        line = reader.line_num
        if not row or not "".join(row).strip() or row[0].lstrip().startswith("#"):
            continue
        cells = [c.strip() for c in row]
        if header is None:
            header = cells
            if tuple(header) != CSV_COLUMNS:
                raise ValueError(f"{name}: line {line}: expected the header {','.join(CSV_COLUMNS)}, "
                                 f"got {','.join(header)!r}")
            continue
        if len(cells) != len(CSV_COLUMNS):
            raise ValueError(f"{name}: line {line}: expected {len(CSV_COLUMNS)} values "
                             f"({','.join(CSV_COLUMNS)}), got {len(cells)}")
        vals = []
        for col, cell in zip(CSV_COLUMNS, cells):
            try:
                v = float(cell)
            except ValueError:
                raise ValueError(f"{name}: line {line}, column {col}: expected a number, got {cell!r}") from None
            if not math.isfinite(v):
                raise ValueError(f"{name}: line {line}, column {col}: must be finite, got {cell!r}")
            vals.append(v)
        d, p, r = vals
        if not -MAX_PITCH_DEG <= p <= MAX_PITCH_DEG:
            raise ValueError(f"{name}: line {line}, column pitch_deg: {p:g} is outside "
                             f"[{-MAX_PITCH_DEG:g}, {MAX_PITCH_DEG:g}] deg")
        if not -MAX_ROLL_DEG <= r <= MAX_ROLL_DEG:
            raise ValueError(f"{name}: line {line}, column roll_deg: {r:g} is outside "
                             f"[{-MAX_ROLL_DEG:g}, {MAX_ROLL_DEG:g}] deg")
        if not abs(d) <= MAX_ABS_DISTANCE:
            raise ValueError(f"{name}: line {line}, column distance_m: {d:g} is outside "
                             f"[{-MAX_ABS_DISTANCE:g}, {MAX_ABS_DISTANCE:g}] m")
        if rows and rows[-1][1] < d < rows[-1][1] + MIN_DISTANCE_STEP:
            raise ValueError(f"{name}: line {line}, column distance_m: {d!r} is less than {MIN_DISTANCE_STEP:g} m "
                             f"after the previous row's {rows[-1][1]!r} (distance must increase by at least that)")
        if rows and not d > rows[-1][1]:
            raise ValueError(f"{name}: line {line}, column distance_m: {d:g} is not greater than the "
                             f"previous row's {rows[-1][1]:g} (distance must increase strictly)")
        if rows and d - rows[0][1] > MAX_PROFILE_LENGTH:
            raise ValueError(f"{name}: line {line}, column distance_m: the profile spans more than "
                             f"{MAX_PROFILE_LENGTH:g} m ({rows[0][1]:g} .. {d:g})")
        if len(rows) >= MAX_CSV_ROWS:
            raise ValueError(f"{name}: more than {MAX_CSV_ROWS:,} rows")
        rows.append((line, d, p, r))
    if header is None:
        raise ValueError(f"{name}: empty; expected the header {','.join(CSV_COLUMNS)} and at least two rows")
    if len(rows) < 2:
        raise ValueError(f"{name}: expected at least two rows after the header, got {len(rows)}")
    a = np.array([row[1:] for row in rows])
    return a[:, 0], a[:, 1], a[:, 2]


# ----------------------------------------------------------------------------- track model
def _window_filters(n_half, ds):
    """Trapezoid weights over u in [-L/2, L/2] (2 n_half + 1 points) for the window mean and
    the least-squares slope (12 / L^3) int u z(x + u) du."""
    u = ds * np.arange(-n_half, n_half + 1)
    w = np.full(u.size, ds)
    w[0] = w[-1] = ds / 2
    # normalised so that both are exact for a linear z (the trapezoid sum of u^2 is L^3/12 only
    # to O(ds^2)): a constant slope gives exactly its own pitch and roll
    return w / w.sum(), u * w / np.sum(u * u * w)


class TrackModel:
    """The suspension-free track model on a profile: attitude, patch-centre height, derivatives.

    Parameters
    ----------
    profile : Profile
    x_range : (float, float)
        Distances of the patch centre to cover [m].
    track_length, gauge, origin_height : float
        L_c, gauge and h [m] (module docstring).
    grid_step : float
        Distance grid spacing [m].
    """

    def __init__(self, profile, x_range, track_length=TRACK_LENGTH, gauge=TRACK_GAUGE,
                 origin_height=ORIGIN_HEIGHT, grid_step=GRID_STEP):
        if not isinstance(profile, Profile):
            raise ValueError(f"profile: expected a Profile, got {type(profile).__name__}")
        self.profile = profile
        self.track_length = number_in_range("track_length", track_length, 0.0, 10.0, lo_open=True, unit="m")
        self.gauge = number_in_range("gauge", gauge, 0.0, 10.0, lo_open=True, unit="m")
        self.origin_height = number_in_range("origin_height", origin_height, -10.0, 10.0, unit="m")
        grid_step = number_in_range("grid_step", grid_step, 1e-3, 0.05, unit="m")
        try:
            x0, x1 = x_range
        except (TypeError, ValueError):
            raise ValueError(f"x_range: expected two distances (start, end) [m], got {x_range!r}") from None
        lim = MAX_ABS_DISTANCE + MAX_TRACK_RANGE
        x0 = number_in_range("x_range start", x0, -lim, lim, unit="m")
        x1 = number_in_range("x_range end", x1, -lim, lim, unit="m")
        if not 0 < x1 - x0 <= MAX_TRACK_RANGE:
            raise ValueError(f"x_range: the end must exceed the start by at most {MAX_TRACK_RANGE:g} m, "
                             f"got {x0:g} .. {x1:g}")
        n_half = max(int(round(self.track_length / (2 * grid_step))), 2)
        ds = self.track_length / (2 * n_half)
        pad = 4 * ds   # spline end effects stay outside x_range
        n = int(math.ceil((x1 - x0 + 2 * pad) / ds)) + 1
        x = x0 - pad + ds * np.arange(n)
        xe = x0 - pad + ds * np.arange(-n_half, n + n_half)   # the windows' reach
        zl, zr = profile.elevation(xe)
        zl, zr = np.asarray(zl, dtype=float), np.asarray(zr, dtype=float)
        if not (np.all(np.isfinite(zl)) and np.all(np.isfinite(zr))):
            raise ValueError(f"profile {profile.name}: elevation is not finite")
        fm, fs = _window_filters(n_half, ds)
        # np.convolve flips the kernel: correlate with u by convolving with the reversed one
        mean_l, mean_r = (np.convolve(z, fm[::-1], mode="valid") for z in (zl, zr))
        slope = 0.5 * sum(np.convolve(z, fs[::-1], mode="valid") for z in (zl, zr))
        cross = (mean_l - mean_r) / self.gauge
        pitch = np.arctan(slope)
        roll = np.arctan(cross * np.cos(pitch))
        zeta = 0.5 * (mean_l + mean_r)
        self.x = x
        self._spl = make_interp_spline(x, np.stack([pitch, roll, zeta], axis=1), k=5)
        self._d1 = self._spl.derivative(1)
        self._d2 = self._spl.derivative(2)
        self._sec = make_interp_spline(x, 1.0 / np.cos(pitch), k=5).antiderivative()
        self.x_range = (x0, x1)

    def attitude(self, x):
        """(pitch, roll, zeta) at distances x, each shaped like x [rad, rad, m]."""
        v = self._spl(np.asarray(x, dtype=float))
        return v[..., 0], v[..., 1], v[..., 2]

    def derivatives(self, x):
        """Values and first two x-derivatives: arrays (..., 3) of (pitch, roll, zeta)."""
        x = np.asarray(x, dtype=float)
        return self._spl(x), self._d1(x), self._d2(x)

    def motion(self, speed, x_start):
        """The chassis driving at track speed ``speed`` [m/s] from patch centre ``x_start`` at t = 0."""
        return ChassisMotion(self, speed, x_start)


class ChassisMotion:
    """Attitude and base motion of the chassis as functions of time (module docstring)."""

    def __init__(self, track, speed, x_start):
        self.track = track
        self.speed = number_in_range("speed", speed, 0.0, 100.0, lo_open=True, unit="m/s")
        lo, hi = track.x_range
        self.x_start = number_in_range("x_start", x_start, lo, hi, unit="m (the track model's x_range)")
        self._t0 = float(track._sec(self.x_start))
        xs = track.x
        self._grid_t = (track._sec(xs) - self._t0) / self.speed   # increasing: sec(pitch) > 0
        self._grid_x = xs

    def time_at(self, x):
        """Time [s] at which the patch centre reaches distance x."""
        return (self.track._sec(np.asarray(x, dtype=float)) - self._t0) / self.speed

    def position(self, t):
        """Patch-centre distance x(t) [m] (t(x) inverted: interpolation, then Newton steps)."""
        t = np.asarray(t, dtype=float)
        x = np.interp(t, self._grid_t, self._grid_x)
        for _ in range(3):
            pitch = self.track._spl(x)[..., 0]
            x = x - (self.time_at(x) - t) * self.speed * np.cos(pitch)
        lo, hi = self.track.x_range
        if np.any(x < lo - 1e-9) or np.any(x > hi + 1e-9):
            raise ValueError(f"time outside the track model's range ({lo:g} .. {hi:g} m)")
        return x

    def state(self, t):
        """Everything at times t (shape (N,)): a dict of arrays.

        ``x`` (N,), ``pitch``, ``roll`` (N,) [rad], ``pitch_dot``, ``roll_dot``, ``pitch_ddot``,
        ``roll_ddot``, ``omega_b``, ``alpha_b``, ``a_b`` (N, 3) in B, ``p_w`` (N, 3) B's origin in W,
        ``R_bw`` (N, 3, 3).
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        x = self.position(t)
        v0, v1, v2 = self.track.derivatives(x)
        th, be, ze = v0[:, 0], v0[:, 1], v0[:, 2]
        v = self.speed
        xd = v * np.cos(th)
        th_d = v1[:, 0] * xd
        xdd = -v * np.sin(th) * th_d
        th_dd = v2[:, 0] * xd * xd + v1[:, 0] * xdd
        be_d = v1[:, 1] * xd
        be_dd = v2[:, 1] * xd * xd + v1[:, 1] * xdd
        ze_dd = v2[:, 2] * xd * xd + v1[:, 2] * xdd
        cb, sb = np.cos(be), np.sin(be)
        omega = np.stack([be_d, -th_d * cb, th_d * sb], axis=1)
        alpha = np.stack([be_dd, -th_dd * cb + th_d * be_d * sb, th_dd * sb + th_d * be_d * cb], axis=1)
        R = rotation_pitch_roll(th, be)
        c_dd = np.stack([xdd, np.zeros_like(x), ze_dd], axis=1)
        r = np.array([0.0, 0.0, self.track.origin_height])
        a_b = (np.einsum("nji,nj->ni", R, c_dd) + np.cross(alpha, r)
               + np.cross(omega, np.cross(omega, r)))
        p_w = np.stack([x, np.zeros_like(x), ze], axis=1) + R @ r
        return {"t": t, "x": x, "pitch": th, "roll": be, "pitch_dot": th_d, "roll_dot": be_d,
                "pitch_ddot": th_dd, "roll_ddot": be_dd, "omega_b": omega, "alpha_b": alpha,
                "a_b": a_b, "p_w": p_w, "R_bw": R}


def rotation_pitch_roll(pitch, roll):
    """R_B^W = R_y(-pitch) R_x(roll) for arrays (N,) -> (N, 3, 3), in closed form
    (:func:`slopesim.attitude.rotation_from_pitch_roll` without its input checks)."""
    cp, sp_, cr, sr = np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    z = np.zeros_like(cp)
    return np.stack([np.stack([cp, -sp_ * sr, -sp_ * cr], -1),
                     np.stack([z, cr, -sr], -1),
                     np.stack([sp_, cp * sr, cp * cr], -1)], -2)
