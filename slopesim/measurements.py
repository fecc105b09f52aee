"""Measured joint data for identification: reading CSV logs and preparing segments.

A measurement file is a CSV text file with one header line and one row per sample::

    t_s,q1_rad,q2_rad,q3_rad,tau1_Nm,tau2_Nm,tau3_Nm,pitch_rad,roll_rad

in any column order (:data:`REQUIRED_COLUMNS`).  Optional columns
(:data:`OPTIONAL_COLUMNS`): the joint rates ``qd1_rad_s,qd2_rad_s,qd3_rad_s``, the
joint accelerations ``qdd1_rad_s2,qdd2_rad_s2,qdd3_rad_s2`` (each group all three or
none), ``swing_rad`` (the swing angle, default 0) and ``segment`` (any label; a change
of label starts a new segment).  Blank lines and lines starting with ``#`` are skipped.
``tau`` is the torque applied at each joint (positive tends to increase q, as in
``docs/MODEL.md``); pitch and roll are the chassis attitude of ``docs/MODEL.md``.

Segments
--------
A segment is a run of consecutive rows with the same ``segment`` label and no time gap:
a step larger than ``gap_factor`` (default :data:`DEFAULT_GAP_FACTOR` = 5) times the
file's median time step starts a new segment.  Time must increase strictly within a
segment (it may restart in a new labelled segment).

Rates and accelerations that are not given are estimated within each segment
(:func:`prepare_segments`): the joint angles are low-pass filtered forward and backward
(zero phase, ``scipy.signal.sosfiltfilt``; the ends padded by a fitted quadratic,
:func:`lowpass`) with a Butterworth filter of order :data:`FILTER_ORDER` = 4 and cutoff
``cutoff_hz`` (default :data:`DEFAULT_CUTOFF_HZ` = 2 Hz, meant for slow sweeps whose
motion lies below ~0.6 Hz; lowered to 0.4 times the sampling rate when that is lower),
then differentiated twice with second-order finite differences (``numpy.gradient`` on the
time stamps).  The first and last ``trim_s`` seconds (default 2 / cutoff: 1 s at 2 Hz) of
such a segment are dropped (filter end effects: at 100 Hz and 2 Hz the rates are then within
~3e-4 and the accelerations within ~1e-3 of their peak values for sweeps below 0.6 Hz).
The filter assumes roughly uniform sampling within a segment.  The torques are not
filtered, so their noise stays white (the covariance of :mod:`slopesim.identification`
relies on it).

A segment is a **static hold** when every joint rate (given, or estimated) stays below
``static_rate`` (default :data:`DEFAULT_STATIC_RATE` = 0.02 rad/s) throughout; its rows
are used with q̇ = q̈ = 0 (gravity only) and its raw angles, at any length.  Any other
segment is **moving**; a moving segment whose rates must be estimated needs enough
samples to filter (:func:`min_filter_samples`); a shorter one is skipped and reported
(``Segment.usable`` False, ``Segment.note``), never silently used.

Errors
------
Every problem in a file is a ``ValueError`` naming the file and, where it applies, the
data row (1-based, counting data rows only; the physical line number is given too) and
the column: missing, unknown or duplicate columns, a non-numeric or empty cell, NaN or
inf, an angle out of range (|q| <= 2 pi, |pitch|, |roll| <= pi/2: radians), a magnitude no
arm shows (|tau| <= :data:`MAX_TORQUE_NM` = 1e8 N m, |qd| <= :data:`MAX_RATE` = 1e3 rad/s,
|qdd| <= :data:`MAX_ACCEL` = 1e5 rad/s^2, |t| <= :data:`MAX_TIME_S` = 1e10 s), time not
increasing within a segment by at least :data:`MIN_TIME_STEP_S` = 1e-6 s, too few rows, an
empty file, a file that is not CSV text, or one larger than :data:`MAX_CSV_BYTES`
(read bounded).  The low-level reader (:func:`read_table`) is shared with the trajectory
and holds files of :mod:`slopesim.experiment`.
"""

import csv
import hashlib
import io
import math
from dataclasses import dataclass, field

import numpy as np

__all__ = [
    "REQUIRED_COLUMNS", "RATE_COLUMNS", "ACCEL_COLUMNS", "OPTIONAL_COLUMNS", "SEGMENT_COLUMN",
    "MAX_CSV_BYTES", "DEFAULT_CUTOFF_HZ", "FILTER_ORDER", "DEFAULT_GAP_FACTOR", "DEFAULT_STATIC_RATE",
    "MIN_ROWS", "MAX_TORQUE_NM", "MAX_RATE", "MAX_ACCEL", "MAX_TIME_S", "MIN_TIME_STEP_S", "MAX_TOTAL_SAMPLES",
    "Measurements", "Segment", "Table", "load_measurements", "measurements_from_arrays", "read_table", "read_text",
    "check_time", "check_magnitudes", "prepare_segments", "split_segments", "min_filter_samples", "lowpass",
]

Q_COLUMNS = ("q1_rad", "q2_rad", "q3_rad")
TAU_COLUMNS = ("tau1_Nm", "tau2_Nm", "tau3_Nm")
REQUIRED_COLUMNS = ("t_s", *Q_COLUMNS, *TAU_COLUMNS, "pitch_rad", "roll_rad")
RATE_COLUMNS = ("qd1_rad_s", "qd2_rad_s", "qd3_rad_s")
ACCEL_COLUMNS = ("qdd1_rad_s2", "qdd2_rad_s2", "qdd3_rad_s2")
SEGMENT_COLUMN = "segment"
SWING_COLUMN = "swing_rad"
OPTIONAL_COLUMNS = (*RATE_COLUMNS, *ACCEL_COLUMNS, SWING_COLUMN, SEGMENT_COLUMN)

#: Largest measurement file read (bytes): 256 MiB, ~10^6 samples at full precision.
MAX_CSV_BYTES = 256 << 20
#: Default low-pass cutoff for estimated rates/accelerations [Hz].
DEFAULT_CUTOFF_HZ = 2.0
#: Order of the Butterworth low-pass (applied forward and backward: zero phase).
FILTER_ORDER = 4
#: A time step larger than this many median steps starts a new segment.
DEFAULT_GAP_FACTOR = 5.0
#: A segment whose joint rates all stay below this [rad/s] is a static hold.
DEFAULT_STATIC_RATE = 0.02
#: Fewest data rows in one file.
MIN_ROWS = 2
#: Fewest samples a moving segment keeps after the end trim.
MIN_MOVING_SAMPLES = 10
#: |q| [rad] and |pitch|, |roll| [rad] beyond these are not angles in radians.
MAX_JOINT_ANGLE = 2 * math.pi
MAX_ATTITUDE = math.pi / 2
#: Largest |tau| [N m], |qd| [rad/s], |qdd| [rad/s^2] accepted: beyond these a value is not a
#: measurement of an arm (a unit or column mix-up), and its squares would overflow the fit.
MAX_TORQUE_NM = 1e8
MAX_RATE = 1e3
MAX_ACCEL = 1e5
#: Largest |t| [s] (Unix time stamps fit) and smallest time step within a segment [s].
MAX_TIME_S = 1e10
MIN_TIME_STEP_S = 1e-6
#: Most samples one identification (all files together) or one simulated record holds: the
#: stacked regressor alone takes 216 bytes per sample (about 1 GB at this cap).
MAX_TOTAL_SAMPLES = 5_000_000


@dataclass
class Measurements:
    """One measurement log, validated; arrays in SI, one row per sample.

    Attributes
    ----------
    source : str
        File path (or a description for arrays).
    sha256 : str or None
        SHA-256 of the file's bytes (None for arrays).
    t : ndarray (N,)
        Time [s].
    q, tau : ndarray (N, 3)
        Joint angles [rad] and applied joint torques [N m].
    pitch, roll, swing : ndarray (N,)
        Chassis attitude and swing angle [rad].
    qd, qdd : ndarray (N, 3) or None
        Joint rates [rad/s] and accelerations [rad/s^2] when given.
    segment : ndarray (N,) of str or None
        Segment labels when given.
    data_rows : ndarray (N,) of int
        1-based data row of each sample (the sample number for arrays).
    lines : ndarray (N,) of int or None
        Physical line number of each sample in the file (None for arrays).
    """

    source: str
    t: np.ndarray
    q: np.ndarray
    tau: np.ndarray
    pitch: np.ndarray
    roll: np.ndarray
    swing: np.ndarray
    qd: np.ndarray = None
    qdd: np.ndarray = None
    segment: np.ndarray = None
    data_rows: np.ndarray = None
    lines: np.ndarray = None
    sha256: str = None

    @property
    def n(self):
        """Number of samples."""
        return self.t.shape[0]

    def where(self, i):
        """'data row r (line l)' of sample index ``i``."""
        return _where(self, i)


@dataclass
class Segment:
    """A contiguous piece of one log, prepared for the regressor.

    Attributes
    ----------
    source : str
        File it came from.
    number : int
        1-based segment number within its file.
    kind : {'static', 'moving'}
        Static hold (gravity only) or motion.
    usable : bool
        False when skipped (see ``note``).
    note : str
        How rates were obtained, or why the segment was skipped.
    t, pitch, roll, swing : ndarray (n,)
    q, qd, qdd, tau : ndarray (n, 3)
        The samples kept (after the end trim of filtered segments); qd = qdd = 0 for a
        static hold.
    data_rows : ndarray (n,) of int
        1-based data row of each kept sample in ``source`` (the sample number for arrays).
    lines : ndarray (n,) of int or None
        Its physical line in the file (None for arrays).
    first_row, last_row : int
        Data rows spanned by the whole segment (before trimming).
    label : str or None
        The ``segment`` column's label.
    max_rate : float
        Largest |joint rate| seen [rad/s] (what classified it).
    cutoff_hz : float or None
        Low-pass cutoff used (None when nothing was filtered).
    """

    source: str
    number: int
    kind: str
    usable: bool
    note: str
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    pitch: np.ndarray
    roll: np.ndarray
    swing: np.ndarray
    data_rows: np.ndarray
    lines: np.ndarray
    first_row: int
    last_row: int
    label: str = None
    max_rate: float = 0.0
    cutoff_hz: float = None
    extra: dict = field(default_factory=dict)

    @property
    def n(self):
        """Number of samples kept."""
        return self.t.shape[0]

    @property
    def duration(self):
        """Time spanned by the kept samples [s]."""
        return float(self.t[-1] - self.t[0]) if self.n else 0.0


def _where(m, i):
    if m.lines is not None:
        return f"data row {int(m.data_rows[i])} (line {int(m.lines[i])})"
    return f"sample {int(i) + 1}"


# ----------------------------------------------------------------------------- reading

@dataclass
class Table:
    """A CSV table read by :func:`read_table`: numeric columns as float arrays.

    Attributes: ``source`` (path), ``sha256`` (of the file's bytes), ``header`` (column names
    in file order), ``columns`` (name -> ndarray (n,) of float, or of str for text columns),
    ``data_rows`` (1-based data row of each row), ``lines`` (physical line of each row).
    """

    source: str
    sha256: str
    header: list
    columns: dict
    data_rows: np.ndarray
    lines: np.ndarray

    @property
    def n(self):
        return int(self.data_rows.shape[0])

    def where(self, i):
        """'data row r (line l)' of row index ``i``."""
        return f"data row {int(self.data_rows[i])} (line {int(self.lines[i])})"


def read_text(path, what, max_bytes=MAX_CSV_BYTES):
    """The text and SHA-256 of a CSV file, read bounded; ValueError ``"{what} {path}: ..."``."""
    name = str(path)
    try:
        with open(path, "rb") as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as exc:
        raise ValueError(f"{what} {name}: cannot be read ({exc.strerror or exc})") from None
    if len(raw) > max_bytes:
        raise ValueError(f"{what} {name}: larger than {max_bytes} bytes (the limit for one {what}); split it "
                         f"into several files")
    sha = hashlib.sha256(raw).hexdigest()
    if not raw.strip():
        raise ValueError(f"{what} {name}: empty file (expected a CSV header line and data rows)")
    if b"\x00" in raw:
        raise ValueError(f"{what} {name}: not a CSV text file (it holds NUL bytes)")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{what} {name}: not a CSV text file (not UTF-8: {exc.reason} at byte {exc.start})") from None
    return text, sha


def read_table(path, *, what, required, optional=(), groups=(), text_columns=(), allow_extra_columns=False,
               extra_hint="", min_rows=MIN_ROWS, max_bytes=MAX_CSV_BYTES):
    """Read a CSV table (one header line, one row per record) with every error naming the file,
    the data row (and physical line) and the column.

    Shared by the measurement files and the trajectory / holds files of
    :mod:`slopesim.experiment` (one reader, one set of errors).  Blank lines and lines starting
    with ``#`` are skipped (comments: provenance written by ``simulate-measurements``).

    Parameters
    ----------
    path : path-like
    what : str
        What the file is, starting every message (e.g. ``"measurement file"``).
    required, optional : sequence of str
        Column names; any order in the file.  Unknown columns are an error unless
        ``allow_extra_columns`` (``extra_hint`` is appended to that error); duplicates always are.
    groups : sequence of tuple of str
        Column groups that must be given all together or not at all.
    text_columns : sequence of str
        Columns kept as (stripped) strings; every other column must hold finite numbers.
    min_rows : int
        Fewest data rows.

    Returns
    -------
    Table
    """
    text, sha = read_text(path, what, max_bytes)
    return _parse_table(text, str(path), sha, what=what, required=tuple(required), optional=tuple(optional),
                        groups=tuple(groups), text_columns=tuple(text_columns),
                        allow_extra_columns=allow_extra_columns, extra_hint=extra_hint, min_rows=min_rows)


#: Data rows converted to numbers at a time (bounds the memory held as Python strings).
_CHUNK_ROWS = 20000


def _physical_lines(text):
    """The lines of ``text`` with comment lines (``#`` first) blanked: csv never parses them, and
    its line numbers stay the physical ones."""
    for line in io.StringIO(text, newline=""):
        yield "\n" if line.lstrip().startswith("#") else line


def _parse_table(text, name, sha, *, what, required, optional, groups, text_columns, allow_extra_columns,
                 extra_hint, min_rows):
    reader = csv.reader(_physical_lines(text), strict=True)
    header, header_line, index, width = None, 0, None, 0
    numeric = []                       # (column name, position) of the columns read as numbers
    texts = []
    chunks, labels = {}, {}
    lines, buf, buf_lines = [], [], []
    n_rows = 0

    def flush():
        if not buf:
            return
        cols = list(zip(*buf))
        ln = np.asarray(buf_lines, dtype=np.int64)
        first = n_rows - len(buf) + 1
        for col, pos in numeric:
            chunks.setdefault(col, []).append(_numeric(cols[pos], col, name, ln, first, what))
        for col, pos in texts:
            labels.setdefault(col, []).extend(v.strip() for v in cols[pos])
        lines.append(ln)
        buf.clear()
        buf_lines.clear()

    try:
        for row in reader:
            if not row or (len(row) == 1 and not row[0].strip()) or row[0].lstrip().startswith("#"):
                continue
            if header is None:
                header, header_line = [c.strip() for c in row], reader.line_num
                index = _check_header(header, header_line, name, what, required, optional, groups,
                                      allow_extra_columns, extra_hint)
                width = len(header)
                known = set(required) | set(optional)
                numeric = [(c, i) for c, i in index.items() if c in known and c not in text_columns]
                texts = [(c, i) for c, i in index.items() if c in text_columns]
                continue
            n_rows += 1
            if len(row) != width:
                raise ValueError(f"{what} {name}: data row {n_rows} (line {reader.line_num}): "
                                 f"{len(row)} fields, the header (line {header_line}) has {width}")
            buf.append(row)
            buf_lines.append(reader.line_num)
            if len(buf) >= _CHUNK_ROWS:
                flush()
    except csv.Error as exc:
        raise ValueError(f"{what} {name}: line {reader.line_num}: not valid CSV ({exc})") from None
    if header is None:
        raise ValueError(f"{what} {name}: empty file (only blank or comment lines; expected a CSV header line "
                         f"{','.join(required)})")
    if n_rows < min_rows:
        raise ValueError(f"{what} {name}: too few samples: {n_rows} data row(s), need at least {min_rows}")
    flush()
    columns = {c: np.concatenate(v) for c, v in chunks.items()}
    columns.update({c: np.array(v, dtype=object) for c, v in labels.items()})
    return Table(source=name, sha256=sha, header=header, columns=columns, data_rows=np.arange(1, n_rows + 1),
                 lines=np.concatenate(lines) if lines else np.zeros(0, dtype=np.int64))


def _check_header(header, line, name, what, required, optional, groups, allow_extra_columns, extra_hint):
    where = f"{what} {name}: header (line {line})"
    if all(_is_number(c) for c in header if c):
        raise ValueError(f"{where} is not a header but numbers ({','.join(header)[:80]}); the first line must "
                         f"name the columns: {','.join(required)}")
    index = {}
    for k, col in enumerate(header):
        if not col:
            raise ValueError(f"{where}: column {k + 1} has an empty name")
        if col in index:
            raise ValueError(f"{where}: duplicate column {col!r} (columns {index[col] + 1} and {k + 1})")
        index[col] = k
    missing = [c for c in required if c not in index]
    if missing:
        raise ValueError(f"{where}: missing column(s) {', '.join(missing)} (required: {','.join(required)})")
    unknown = [c for c in header if c not in required and c not in optional]
    if unknown and not allow_extra_columns:
        raise ValueError(f"{where}: unknown column(s) {', '.join(repr(c) for c in unknown)} (known: "
                         f"{','.join(required + optional)}{extra_hint})")
    for group in groups:
        present = [c for c in group if c in index]
        if present and len(present) != len(group):
            raise ValueError(f"{where}: columns {', '.join(group)} must be given all {_COUNT.get(len(group), len(group))} or none "
                             f"(missing {', '.join(c for c in group if c not in index)})")
    return index


_COUNT = {2: "two", 3: "three", 6: "six"}


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def _numeric(values, col, name, lines, first_row=1, what="measurement file"):
    """Strings -> finite floats; ValueError naming the data row (``first_row`` + index) and line."""
    try:
        arr = np.array(values, dtype=float)
    except ValueError:
        for k, v in enumerate(values):
            try:
                float(v)
            except ValueError:
                shown = "an empty cell" if not v.strip() else f"{v.strip()[:40]!r}, not a number"
                raise ValueError(f"{what} {name}: data row {first_row + k} (line {lines[k]}), column "
                                 f"{col!r}: {shown}") from None
        raise
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"{what} {name}: data row {first_row + k} (line {lines[k]}), column {col!r}: "
                         f"{values[k].strip()!r} is not finite (NaN and inf are not measurements)")
    return arr


def check_magnitudes(checks, where, prefix):
    """Each (column, array, limit, unit, hint) must satisfy |array| <= limit; ValueError
    ``"{prefix}: {where(k)}, column 'c': v unit is outside [-lim, lim] unit (hint)"`` for the first
    row k that does not."""
    for col, arr, lim, unit, hint in checks:
        arr = np.asarray(arr)
        if arr.size == 0:
            continue
        bad = np.flatnonzero(np.abs(arr) > lim)
        if bad.size:
            k = int(bad[0])
            raise ValueError(f"{prefix}: {where(k)}, column {col!r}: {float(arr[k]):g} {unit} is outside [-{lim:.4g}, {lim:.4g}] {unit}" + (f" ({hint})" if hint else ""))


def check_time(t, where, prefix, same=None, why="time must increase within a segment; a change of the "
                                               "'segment' column starts a new one"):
    """Time must increase within a run of rows (``same[k]``: rows k and k+1 are in one run; all one
    run if None) by at least :data:`MIN_TIME_STEP_S`, and stay within |t| <= :data:`MAX_TIME_S`.
    Returns the steps ``diff(t)``."""
    check_magnitudes([("t_s", t, MAX_TIME_S, "s", "not a time in seconds")], where, prefix)
    dt = np.diff(t)
    if same is None:
        same = np.ones(dt.shape, dtype=bool)
    bad = np.flatnonzero(same & ~(dt > 0))
    if bad.size:
        k = int(bad[0]) + 1
        raise ValueError(f"{prefix}: {where(k)}, column 't_s': time {t[k]:.9g} s is not after the previous "
                         f"row's {t[k - 1]:.9g} s ({why})")
    bad = np.flatnonzero(same & (dt < MIN_TIME_STEP_S))
    if bad.size:
        k = int(bad[0]) + 1
        raise ValueError(f"{prefix}: {where(k)}, column 't_s': time step {dt[k - 1]:.3g} s from the previous row "
                         f"is below {MIN_TIME_STEP_S:g} s (not a sample time in seconds: sampling above "
                         f"{1 / MIN_TIME_STEP_S:g} Hz)")
    return dt


def load_measurements(path, *, allow_extra_columns=False, max_bytes=MAX_CSV_BYTES):
    """Read and validate one measurement CSV file.

    Parameters
    ----------
    path : str or path-like
        The CSV file (format: module docstring).
    allow_extra_columns : bool
        Ignore columns that are not known (default: an error naming them, which catches
        misspelt column names).
    max_bytes : int
        Largest file read; a larger one is refused (bounded read).

    Returns
    -------
    Measurements

    Raises
    ------
    ValueError
        Naming the file, the data row (and line) and the column of the problem.
    """
    tab = read_table(path, what="measurement file", required=REQUIRED_COLUMNS, optional=OPTIONAL_COLUMNS,
                     groups=(RATE_COLUMNS, ACCEL_COLUMNS), text_columns=(SEGMENT_COLUMN,),
                     allow_extra_columns=allow_extra_columns, extra_hint="; --ignore-extra-columns to ignore them",
                     max_bytes=max_bytes)
    data = tab.columns
    t = data.pop("t_s")

    def stack(cols):
        out = np.empty((t.shape[0], 3))
        for j, c in enumerate(cols):
            out[:, j] = data.pop(c)          # one float64 copy, the column freed
        return out
    m = Measurements(
        source=tab.source, t=t, q=stack(Q_COLUMNS), tau=stack(TAU_COLUMNS), pitch=data.pop("pitch_rad"),
        roll=data.pop("roll_rad"), swing=data.pop(SWING_COLUMN, None),
        qd=stack(RATE_COLUMNS) if RATE_COLUMNS[0] in data else None,
        qdd=stack(ACCEL_COLUMNS) if ACCEL_COLUMNS[0] in data else None,
        segment=data.pop(SEGMENT_COLUMN, None), data_rows=tab.data_rows, lines=tab.lines, sha256=tab.sha256)
    if m.swing is None:
        m.swing = np.zeros_like(t)
    _check_ranges(m, f"measurement file {tab.source}")
    return m


def _check_ranges(m, prefix):
    """Angles in radians, torques, rates, accelerations and times of plausible magnitude."""
    def where(k):
        return _where(m, k)
    hint = "degrees instead of radians?"
    checks = [(Q_COLUMNS[j], m.q[:, j], MAX_JOINT_ANGLE, "rad", hint) for j in range(3)]
    checks += [("pitch_rad", m.pitch, MAX_ATTITUDE, "rad", hint), ("roll_rad", m.roll, MAX_ATTITUDE, "rad", hint),
               (SWING_COLUMN, m.swing, 2 * math.pi, "rad", hint)]
    checks += [(TAU_COLUMNS[j], m.tau[:, j], MAX_TORQUE_NM, "N m", "not a joint torque in N m")
               for j in range(3)]
    if m.qd is not None:
        checks += [(RATE_COLUMNS[j], m.qd[:, j], MAX_RATE, "rad/s", "not a joint rate in rad/s") for j in range(3)]
    if m.qdd is not None:
        checks += [(ACCEL_COLUMNS[j], m.qdd[:, j], MAX_ACCEL, "rad/s^2", "not a joint acceleration in rad/s^2")
                   for j in range(3)]
    checks.append(("t_s", m.t, MAX_TIME_S, "s", "not a time in seconds"))
    check_magnitudes(checks, where, prefix)


def measurements_from_arrays(t, q, tau, pitch, roll, *, qd=None, qdd=None, swing=None, segment=None,
                             source="<arrays>"):
    """Measurements from arrays (for scripts and tests), validated as a file is.

    Parameters
    ----------
    t : array (N,)
        Time [s].
    q, tau : array (N, 3)
        Joint angles [rad], applied torques [N m].
    pitch, roll : float or array (N,)
        Attitude [rad].
    qd, qdd : array (N, 3), optional
        Rates and accelerations, when known.
    swing : float or array (N,), optional
        Swing angle [rad], default 0.
    segment : array (N,), optional
        Segment labels (any values; compared as strings).
    source : str
        Name used in messages.

    Returns
    -------
    Measurements
    """
    from ._validate import as_finite_array
    t = as_finite_array("t", t).reshape(-1)
    n = t.shape[0]
    if n < MIN_ROWS:
        raise ValueError(f"{source}: too few samples: {n}, need at least {MIN_ROWS}")

    def rows(nm, v):
        if v is None:
            return None
        a = as_finite_array(nm, v)
        if a.shape != (n, 3):
            raise ValueError(f"{source}: {nm}: expected shape ({n}, 3), got {a.shape}")
        return a

    def vec(nm, v, default=None):
        if v is None:
            v = default
        a = as_finite_array(nm, v)
        if a.ndim == 0:
            a = np.full(n, float(a))
        if a.shape != (n,):
            raise ValueError(f"{source}: {nm}: expected a number or shape ({n},), got {a.shape}")
        return a

    seg = None
    if segment is not None:
        seg = np.array([str(s) for s in np.asarray(segment).reshape(-1)], dtype=object)
        if seg.shape != (n,):
            raise ValueError(f"{source}: segment: expected shape ({n},), got {seg.shape}")
    m = Measurements(source=str(source), t=t, q=rows("q", q), tau=rows("tau", tau), pitch=vec("pitch", pitch),
                     roll=vec("roll", roll), swing=vec("swing", swing, 0.0), qd=rows("qd", qd),
                     qdd=rows("qdd", qdd), segment=seg, data_rows=np.arange(1, n + 1))
    _check_ranges(m, source)
    return m


# ----------------------------------------------------------------------------- segments

def split_segments(m, gap_factor=DEFAULT_GAP_FACTOR):
    """Index ranges [(start, stop), ...] of the segments of ``m``.

    A new segment starts at a change of the ``segment`` label or after a time step larger
    than ``gap_factor`` times the median step (steps within a label).  Raises ValueError
    naming the row if time does not increase strictly within a segment.
    """
    if not (isinstance(gap_factor, (int, float)) and math.isfinite(gap_factor) and gap_factor > 1):
        raise ValueError(f"gap_factor: must be a number > 1, got {gap_factor!r}")
    n = m.n
    if n == 0:
        return []
    same = np.ones(n - 1, dtype=bool)
    if m.segment is not None:
        same = m.segment[1:] == m.segment[:-1]
    dt = check_time(m.t, lambda k: _where(m, k), f"measurement file {m.source}", same)
    steps = dt[same]
    breaks = ~same
    if steps.size:
        med = float(np.median(steps))
        breaks = breaks | (same & (dt > gap_factor * med))
    starts = np.concatenate(([0], np.flatnonzero(breaks) + 1))
    stops = np.concatenate((starts[1:], [n]))
    return list(zip(starts.tolist(), stops.tolist()))


def _filter_design(fs, cutoff):
    from scipy.signal import butter
    return butter(FILTER_ORDER, cutoff, fs=fs, output="sos")


def _quadratic_extension(x, npad, nfit):
    """x (n, k) extended at both ends by ``npad`` samples of the least-squares quadratic through
    its first / last ``nfit`` samples (keeps value, slope and curvature continuous at the ends)."""
    tt = np.arange(nfit, dtype=float)
    ends = []
    for seg in (x[:nfit], x[::-1][:nfit]):
        c = np.polynomial.polynomial.polyfit(tt, seg, 2)
        ends.append(np.polynomial.polynomial.polyval(-np.arange(npad, 0, -1, dtype=float), c).T)
    return np.concatenate([ends[0], x, ends[1][::-1]])


def lowpass(x, fs, cutoff):
    """Zero-phase Butterworth low-pass of each column of ``x`` (n, k) sampled at ``fs`` [Hz].

    Order :data:`FILTER_ORDER`, run forward and backward (``scipy.signal.sosfiltfilt``).  The
    ends are padded with the quadratic fitted to the first / last 1/cutoff seconds (4/cutoff
    seconds of padding) instead of SciPy's odd reflection, whose curvature jump would spoil the
    second derivative near the ends.
    """
    from scipy.signal import sosfiltfilt
    n = x.shape[0]
    nfit = max(3, min(n, int(math.ceil(fs / cutoff))))
    npad = int(math.ceil(4 * fs / cutoff))
    y = sosfiltfilt(_filter_design(fs, cutoff), _quadratic_extension(x, npad, nfit), axis=0, padtype=None)
    return y[npad:npad + n]


def _trim_samples(fs, trim):
    return int(math.ceil(trim * fs - 1e-9)) if trim > 0 else 0


def min_filter_samples(fs, cutoff_hz=DEFAULT_CUTOFF_HZ, trim_s=None):
    """Fewest samples a moving segment sampled at ``fs`` [Hz] needs for estimated rates."""
    cutoff = min(cutoff_hz, 0.4 * fs)
    trim = 2.0 / cutoff if trim_s is None else trim_s
    return max(6, 2 * _trim_samples(fs, trim) + MIN_MOVING_SAMPLES)


def prepare_segments(m, *, cutoff_hz=None, gap_factor=DEFAULT_GAP_FACTOR, static_rate=DEFAULT_STATIC_RATE,
                     trim_s=None):
    """Split a log into segments, classify them and estimate missing rates/accelerations.

    Parameters
    ----------
    m : Measurements
    cutoff_hz : float, optional
        Low-pass cutoff [Hz] for estimated rates (default :data:`DEFAULT_CUTOFF_HZ`, lowered
        to 0.4 fs for a segment sampled at fs < 5 cutoff; an explicit value must be below
        0.5 fs).
    gap_factor : float
        Time gaps above ``gap_factor`` median steps start a new segment.
    static_rate : float
        Rate threshold [rad/s] below which a segment is a static hold.
    trim_s : float, optional
        Time dropped at each end of a filtered segment [s] (default 2 / cutoff).

    Returns
    -------
    list of Segment
        In file order; skipped segments have ``usable`` False and say why in ``note``.
    """
    if cutoff_hz is not None and not (isinstance(cutoff_hz, (int, float)) and math.isfinite(cutoff_hz)
                                      and cutoff_hz > 0):
        raise ValueError(f"cutoff_hz: must be a number > 0 Hz, got {cutoff_hz!r}")
    if not (isinstance(static_rate, (int, float)) and math.isfinite(static_rate) and static_rate > 0):
        raise ValueError(f"static_rate: must be a number > 0 rad/s, got {static_rate!r}")
    if trim_s is not None and not (isinstance(trim_s, (int, float)) and math.isfinite(trim_s) and trim_s >= 0):
        raise ValueError(f"trim_s: must be a number >= 0 s, got {trim_s!r}")
    out = []
    for number, (a, b) in enumerate(split_segments(m, gap_factor), start=1):
        out.append(_prepare_one(m, number, a, b, cutoff_hz, static_rate, trim_s))
    return out


def _prepare_one(m, number, a, b, cutoff_hz, static_rate, trim_s):
    sl = slice(a, b)
    t, q, tau = m.t[sl], m.q[sl], m.tau[sl]
    n = b - a
    rows = m.data_rows[sl]
    lines = m.lines[sl] if m.lines is not None else None
    label = None if m.segment is None else str(m.segment[a])
    base = dict(source=m.source, number=number, t=t, q=q, tau=tau, pitch=m.pitch[sl], roll=m.roll[sl],
                swing=m.swing[sl], data_rows=rows, lines=lines, first_row=int(rows[0]), last_row=int(rows[-1]),
                label=label)
    given_qd = m.qd[sl] if m.qd is not None else None
    given_qdd = m.qdd[sl] if m.qdd is not None else None
    fs = (n - 1) / float(t[-1] - t[0]) if n > 1 else float("nan")
    cutoff = None
    if n > 1:
        cutoff = DEFAULT_CUTOFF_HZ if cutoff_hz is None else float(cutoff_hz)
        if cutoff >= 0.5 * fs:
            if cutoff_hz is not None:
                raise ValueError(f"measurement file {m.source}: segment {number} (data rows {rows[0]}-{rows[-1]}) "
                                 f"is sampled at {fs:.4g} Hz: the cutoff {cutoff:g} Hz must be below half of it")
        cutoff = min(cutoff, 0.4 * fs)
    trim = (2.0 / cutoff if cutoff else 0.0) if trim_s is None else float(trim_s)
    need = min_filter_samples(fs, cutoff, trim) if n > 1 else None

    # Rates used to classify the segment.
    filtered_q = filtered_qd = None
    if given_qd is not None:
        rates = given_qd
    elif n > 1 and n >= need:
        filtered_q = lowpass(q, fs, cutoff)
        rates = np.gradient(filtered_q, t, axis=0, edge_order=2)
    elif n > 1:
        rates = np.gradient(q, t, axis=0)
    else:
        rates = None
    if rates is None:
        return Segment(kind="static", usable=False, max_rate=float("nan"), qd=np.zeros(q.shape),
                       qdd=np.zeros(q.shape),
                       note="one sample without rates: cannot tell a hold from motion; skipped", **base)
    max_rate = float(np.max(np.abs(rates)))
    if max_rate <= static_rate:
        z = np.zeros(q.shape)
        return Segment(kind="static", usable=True, max_rate=max_rate, qd=z, qdd=np.zeros(q.shape),
                       note=f"static hold (rates <= {static_rate:g} rad/s); gravity only", **base)
    if given_qd is not None and given_qdd is not None:
        return Segment(kind="moving", usable=True, max_rate=max_rate, qd=given_qd, qdd=given_qdd,
                       note="rates and accelerations from the file", **base)
    if n < need:
        return Segment(kind="moving", usable=False, max_rate=max_rate, qd=np.zeros(q.shape), qdd=np.zeros(q.shape),
                       note=f"moving but too short to filter: {n} samples, need >= {need} at {fs:.4g} Hz with "
                            f"a {cutoff:g} Hz cutoff and {trim:g} s trimmed at each end; skipped", **base)
    if given_qd is not None:
        qd = given_qd
        filtered_qd = lowpass(given_qd, fs, cutoff)
        qdd = np.gradient(filtered_qd, t, axis=0, edge_order=2)
        qq = q
        how = f"accelerations from the given rates, low-passed at {cutoff:g} Hz (zero phase) and differentiated"
    else:
        qq = filtered_q
        qd = rates
        qdd = given_qdd if given_qdd is not None else np.gradient(qd, t, axis=0, edge_order=2)
        how = (f"rates{'' if given_qdd is not None else ' and accelerations'} from the angles low-passed at "
               f"{cutoff:g} Hz (zero phase) and differentiated")
    k = _trim_samples(fs, trim)
    keep = slice(k, n - k)
    base.update(t=t[keep], q=qq[keep], tau=tau[keep], pitch=base["pitch"][keep], roll=base["roll"][keep],
                swing=base["swing"][keep], data_rows=rows[keep], lines=None if lines is None else lines[keep])
    return Segment(kind="moving", usable=True, max_rate=max_rate, qd=qd[keep], qdd=qdd[keep], cutoff_hz=cutoff,
                   note=f"{how}; {k} samples ({trim:g} s) trimmed at each end", **base)
