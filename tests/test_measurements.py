"""Measurement files (slopesim.measurements): reading, every error naming file/row/column, segments,
static/moving classification and the filtered rates."""

import numpy as np
import pytest

from slopesim.measurements import (DEFAULT_STATIC_RATE, load_measurements, lowpass, measurements_from_arrays,
                                   prepare_segments, split_segments)

HEADER = ["t_s", "q1_rad", "q2_rad", "q3_rad", "tau1_Nm", "tau2_Nm", "tau3_Nm", "pitch_rad", "roll_rad"]


def csv_text(rows, header=HEADER):
    return "\n".join([",".join(header)] + [",".join(str(v) for v in r) for r in rows]) + "\n"


def good_rows(n=5, dt=0.01):
    return [[k * dt, 0.1, -0.5, 0.2, 1000.0 + k, 200.0, 10.0, 0.1, 0.0] for k in range(n)]


@pytest.fixture
def write(tmp_path):
    def w(text, name="m.csv", mode="w"):
        p = tmp_path / name
        if isinstance(text, bytes):
            p.write_bytes(text)
        else:
            p.write_text(text)
        return p
    return w


# ----------------------------------------------------------------------------- reading

def test_reads_any_column_order_and_optional_columns(write):
    header = ["tau2_Nm", "segment", "roll_rad", "t_s", "q3_rad", "q1_rad", "q2_rad", "tau1_Nm", "tau3_Nm",
              "pitch_rad", "qd1_rad_s", "qd2_rad_s", "qd3_rad_s"]
    rows = [[20 + k, "A", 0.01, 0.1 * k, 0.3, 0.1, 0.2, 10 + k, 3, -0.05, 0.5, 0.6, 0.7] for k in range(4)]
    p = write("# a comment line\n\n" + csv_text(rows, header))
    m = load_measurements(p)
    assert m.n == 4 and m.source == str(p) and len(m.sha256) == 64
    np.testing.assert_array_equal(m.t, [0.0, 0.1, 0.2, 0.30000000000000004])
    np.testing.assert_array_equal(m.q[0], [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(m.tau[:, 0], [10, 11, 12, 13])
    np.testing.assert_array_equal(m.tau[:, 1], [20, 21, 22, 23])
    assert m.pitch[0] == -0.05 and m.roll[0] == 0.01 and m.qdd is None
    np.testing.assert_array_equal(m.qd[0], [0.5, 0.6, 0.7])
    assert list(m.segment) == ["A"] * 4
    assert list(m.data_rows) == [1, 2, 3, 4] and list(m.lines) == [4, 5, 6, 7]   # comment + blank + header
    assert m.where(2) == "data row 3 (line 6)"


def test_bom_and_crlf_are_accepted(write):
    p = write(("\ufeff" + csv_text(good_rows())).replace("\n", "\r\n").encode("utf-8"))
    assert load_measurements(p).n == 5


@pytest.mark.parametrize("mutate, pattern", [
    (lambda h, r: (h[:3] + h[4:], [x[:3] + x[4:] for x in r]), r"missing column\(s\) q3_rad"),
    (lambda h, r: (h + ["q1_rad"], [x + [0.1] for x in r]), r"duplicate column 'q1_rad' \(columns 2 and 10\)"),
    (lambda h, r: (h + ["temp_C"], [x + [20] for x in r]), r"unknown column\(s\) 'temp_C'"),
    (lambda h, r: (h + ["qd1_rad_s"], [x + [0.0] for x in r]),
     r"columns qd1_rad_s, qd2_rad_s, qd3_rad_s must be given all three or none \(missing qd2_rad_s, qd3_rad_s\)"),
    (lambda h, r: (h[:4] + [""] + h[5:], r), r"column 5 has an empty name"),
])
def test_header_errors(write, mutate, pattern):
    header, rows = mutate(list(HEADER), good_rows())
    p = write(csv_text(rows, header))
    with pytest.raises(ValueError, match=pattern) as err:
        load_measurements(p)
    assert str(p) in str(err.value) and "header (line 1)" in str(err.value)


def test_extra_columns_can_be_ignored(write):
    rows = [r + [20] for r in good_rows()]
    m = load_measurements(write(csv_text(rows, HEADER + ["temp_C"])), allow_extra_columns=True)
    assert m.n == 5


@pytest.mark.parametrize("row, col, cell, pattern", [
    (3, "q2_rad", "abc", r"data row 3 \(line 4\), column 'q2_rad': 'abc', not a number"),
    (2, "tau3_Nm", "", r"data row 2 \(line 3\), column 'tau3_Nm': an empty cell"),
    (4, "t_s", "1,5", None),   # a decimal comma splits the cell: a field-count error on that row
    (1, "pitch_rad", "nan", r"data row 1 \(line 2\), column 'pitch_rad': 'nan' is not finite"),
    (5, "tau1_Nm", "-inf", r"data row 5 \(line 6\), column 'tau1_Nm': '-inf' is not finite"),
    (2, "roll_rad", "10", r"data row 2 \(line 3\), column 'roll_rad': 10 rad is outside .*degrees instead"),
    (2, "q1_rad", "45", r"data row 2 \(line 3\), column 'q1_rad': 45 rad is outside"),
])
def test_cell_errors_name_row_and_column(write, row, col, cell, pattern):
    rows = good_rows()
    rows[row - 1][HEADER.index(col)] = cell
    text = csv_text(rows)
    if cell == "1,5":
        text = text.replace("0.03,", "1,5,", 1)
        pattern = r"data row 4 \(line 5\): 10 fields, the header \(line 1\) has 9"
    p = write(text)
    with pytest.raises(ValueError, match=pattern) as err:
        load_measurements(p)
    assert str(err.value).startswith(f"measurement file {p}:")


def test_rows_are_counted_across_conversion_chunks(write, monkeypatch):
    import slopesim.measurements as sm
    monkeypatch.setattr(sm, "_CHUNK_ROWS", 3)
    rows = good_rows(10)
    m = load_measurements(write(csv_text(rows)))
    np.testing.assert_array_equal(m.tau[:, 0], [1000.0 + k for k in range(10)])
    rows[7][HEADER.index("tau2_Nm")] = "x"
    with pytest.raises(ValueError, match=r"data row 8 \(line 9\), column 'tau2_Nm': 'x', not a number"):
        load_measurements(write(csv_text(rows)))


def test_time_must_increase_within_a_segment(write):
    rows = good_rows(6)
    rows[3][0] = rows[2][0]
    with pytest.raises(ValueError, match=r"m.csv: data row 4 \(line 5\), column 't_s': time 0.02 s is not after "
                                         r"the previous row's 0.02 s"):
        split_segments(load_measurements(write(csv_text(rows))))
    # a restart of time is fine where the segment label changes
    header = HEADER + ["segment"]
    rows = [r + ["a"] for r in good_rows(4)] + [r + ["b"] for r in good_rows(4)]
    assert split_segments(load_measurements(write(csv_text(rows, header)))) == [(0, 4), (4, 8)]


@pytest.mark.parametrize("content, pattern", [
    ("", "empty file"),
    ("\n\n  \n", "empty file"),
    ("# only a comment\n", "empty file"),
    (",".join(HEADER) + "\n", r"too few samples: 0 data row\(s\), need at least 2"),
    (csv_text(good_rows(1)), r"too few samples: 1 data row\(s\), need at least 2"),
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "not a CSV text file"),
    (b"t_s,q1\xff\xfe\n", r"not a CSV text file \(not UTF-8"),
    ("0,0.1,0.2,0.3,1,2,3,0,0\n0.1,0.1,0.2,0.3,1,2,3,0,0\n", "is not a header but numbers"),
    ('t_s,"q1_rad\n', "not valid CSV"),
])
def test_file_errors(write, content, pattern):
    p = write(content)
    with pytest.raises(ValueError, match=pattern) as err:
        load_measurements(p)
    assert str(p) in str(err.value)


def test_missing_file_and_bounded_read(write, tmp_path):
    with pytest.raises(ValueError, match=r"nope.csv: cannot be read"):
        load_measurements(tmp_path / "nope.csv")
    p = write(csv_text(good_rows(50)))
    with pytest.raises(ValueError, match=r"larger than 100 bytes"):
        load_measurements(p, max_bytes=100)
    with pytest.raises(ValueError, match="cannot be read"):
        load_measurements(tmp_path)          # a folder


def test_arrays_are_validated_as_files_are():
    t = np.arange(5) * 0.1
    q = np.zeros((5, 3))
    m = measurements_from_arrays(t, q, q, 0.1, 0.0, source="mine")
    assert m.n == 5 and m.where(0) == "sample 1"
    q_bad = q.copy()
    q_bad[2, 1] = np.nan
    with pytest.raises(ValueError, match="q: must be finite"):
        measurements_from_arrays(t, q_bad, q, 0.1, 0.0)
    with pytest.raises(ValueError, match=r"mine: tau: expected shape \(5, 3\)"):
        measurements_from_arrays(t, q, q[:4], 0.1, 0.0, source="mine")
    with pytest.raises(ValueError, match=r"sample 3, column 'pitch_rad': 12 rad"):
        measurements_from_arrays(t, q, q, [0, 0, 12.0, 0, 0], 0.0)


# ----------------------------------------------------------------------------- segments

def _sweep(t, f=0.3, a=0.3):
    w = 2 * np.pi * f
    q = np.column_stack([a * np.sin(w * t), -0.5 + a * np.cos(w * t), 0.2 * np.sin(0.5 * w * t)])
    qd = np.column_stack([a * w * np.cos(w * t), -a * w * np.sin(w * t), 0.1 * w * np.cos(0.5 * w * t)])
    qdd = np.column_stack([-a * w * w * np.sin(w * t), -a * w * w * np.cos(w * t),
                           -0.05 * w * w * np.sin(0.5 * w * t)])
    return q, qd, qdd


def test_gaps_split_segments_and_holds_are_classified():
    rate = 100.0
    t1 = np.arange(1000) / rate                       # 10 s sweep
    t2 = t1[-1] + 1.0 + np.arange(50) / rate          # a 1 s gap (100 median steps), then a 0.5 s hold
    t3 = t2[-1] + 0.04 + np.arange(800) / rate        # a 4-step gap: the same segment as the hold? no: 4 < 5
    q1, _, _ = _sweep(t1)
    hold = np.tile([0.2, -0.3, 0.1], (50, 1))
    q3, _, _ = _sweep(t3)
    t = np.concatenate([t1, t2, t3])
    q = np.concatenate([q1, hold, q3])
    m = measurements_from_arrays(t, q, np.zeros_like(q), 0.05, 0.0)
    assert split_segments(m) == [(0, 1000), (1000, 1850)]
    assert split_segments(m, gap_factor=3.0) == [(0, 1000), (1000, 1050), (1050, 1850)]
    segs = prepare_segments(m, gap_factor=3.0)
    assert [s.kind for s in segs] == ["moving", "static", "moving"] and all(s.usable for s in segs)
    assert segs[1].n == 50 and np.all(segs[1].qd == 0) and segs[1].max_rate < DEFAULT_STATIC_RATE
    # a filtered segment loses 2/cutoff = 1 s at each end
    assert segs[0].n == 1000 - 2 * 100 and segs[0].data_rows[0] == 101 and segs[0].cutoff_hz == 2.0


def test_short_moving_segment_is_skipped_and_says_why():
    t = np.arange(40) / 100.0
    q, _, _ = _sweep(t, f=1.0)
    segs = prepare_segments(measurements_from_arrays(t, q, np.zeros_like(q), 0.0, 0.0))
    assert len(segs) == 1 and not segs[0].usable and segs[0].kind == "moving"
    assert "too short to filter: 40 samples, need >= 210" in segs[0].note
    # a short static hold is fine
    segs = prepare_segments(measurements_from_arrays(t[:3], np.tile(q[0], (3, 1)), np.zeros((3, 3)), 0.0, 0.0))
    assert segs[0].usable and segs[0].kind == "static"


def test_filtered_rates_and_accelerations_match_the_analytic_ones():
    t = np.arange(3000) / 100.0
    q, qd, qdd = _sweep(t)
    segs = prepare_segments(measurements_from_arrays(t, q, np.zeros_like(q), 0.0, 0.0))
    s = segs[0]
    i = s.data_rows - 1
    assert "low-passed at 2 Hz" in s.note
    # second-order differences at 100 Hz and a 0.3 Hz sweep: ~1e-4 relative; ends are trimmed
    assert np.abs(s.qd - qd[i]).max() < 3e-4 * np.abs(qd).max()
    assert np.abs(s.qdd - qdd[i]).max() < 2e-3 * np.abs(qdd).max()
    assert np.abs(s.q - q[i]).max() < 1e-5
    # noise on the angles is filtered: the estimate stays close
    rng = np.random.default_rng(1)
    segs = prepare_segments(measurements_from_arrays(t, q + rng.normal(0, 1e-4, q.shape), np.zeros_like(q), 0, 0))
    assert np.abs(segs[0].qd - qd[i]).max() < 0.01 * np.abs(qd).max()
    # given rates: accelerations from them, angles used as given
    segs = prepare_segments(measurements_from_arrays(t, q, np.zeros_like(q), 0.0, 0.0, qd=qd))
    assert "accelerations from the given rates" in segs[0].note
    np.testing.assert_array_equal(segs[0].qd, qd[segs[0].data_rows - 1])
    assert np.abs(segs[0].qdd - qdd[segs[0].data_rows - 1]).max() < 3e-3 * np.abs(qdd).max()
    # all given: nothing filtered or trimmed
    segs = prepare_segments(measurements_from_arrays(t, q, np.zeros_like(q), 0.0, 0.0, qd=qd, qdd=qdd))
    assert segs[0].n == 3000 and segs[0].cutoff_hz is None


def test_lowpass_keeps_slow_signals_and_removes_fast_ones():
    t = np.arange(2000) / 100.0
    slow, fast = np.sin(2 * np.pi * 0.2 * t), 0.1 * np.sin(2 * np.pi * 20 * t)
    y = lowpass(np.column_stack([slow + fast]), 100.0, 2.0)[:, 0]
    assert np.abs(y - slow)[100:-100].max() < 1e-3


def test_cutoff_above_nyquist_is_an_error_when_given():
    t = np.arange(500) / 10.0                     # 10 Hz sampling
    q, _, _ = _sweep(t, f=0.1)
    m = measurements_from_arrays(t, q, np.zeros_like(q), 0.0, 0.0, source="slow.csv")
    with pytest.raises(ValueError, match=r"slow.csv: segment 1 \(data rows 1-500\) is sampled at 10 Hz: the "
                                         r"cutoff 6 Hz must be below half of it"):
        prepare_segments(m, cutoff_hz=6.0)
    assert prepare_segments(m)[0].cutoff_hz == 2.0       # default 2 Hz < 0.4 * 10 Hz
    with pytest.raises(ValueError, match="gap_factor: must be a number > 1"):
        prepare_segments(m, gap_factor=0.5)


@pytest.mark.parametrize("col, value, pattern", [
    ("tau1_Nm", "1e200", r"data row 3 \(line 4\), column 'tau1_Nm': 1e\+200 N m is outside \[-1e\+08, 1e\+08\] N m"),
    ("tau3_Nm", "-2e8", r"data row 3 \(line 4\), column 'tau3_Nm': -2e\+08 N m is outside"),
    ("t_s", "1e11", r"data row 3 \(line 4\), column 't_s': 1e\+11 s is outside"),
])
def test_magnitudes_no_arm_shows_are_refused(write, col, value, pattern):
    rows = good_rows()
    rows[2][HEADER.index(col)] = value
    with pytest.raises(ValueError, match=pattern):
        load_measurements(write(csv_text(rows)))


def test_rates_accelerations_and_time_steps_are_bounded(write):
    import warnings
    header = HEADER + ["qd1_rad_s", "qd2_rad_s", "qd3_rad_s", "qdd1_rad_s2", "qdd2_rad_s2", "qdd3_rad_s2"]
    rows = [r + [0.0, 0.0, 0.0, 0.0, 0.0, 0.0] for r in good_rows()]
    rows[1][header.index("qd2_rad_s")] = 2e3
    with pytest.raises(ValueError, match=r"data row 2 \(line 3\), column 'qd2_rad_s': 2000 rad/s is outside "
                                         r"\[-1000, 1000\] rad/s"):
        load_measurements(write(csv_text(rows, header)))
    rows[1][header.index("qd2_rad_s")] = 0.0
    rows[4][header.index("qdd3_rad_s2")] = -1e6
    with pytest.raises(ValueError, match=r"data row 5 \(line 6\), column 'qdd3_rad_s2': -1e\+06 rad/s\^2"):
        load_measurements(write(csv_text(rows, header)))
    # steps of 1e-300 s: refused by name, and no RuntimeWarning on the way
    rows = good_rows(40)
    for k, r in enumerate(rows):
        r[0] = k * 1e-300
        r[1] = 0.1 + 0.01 * k
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match=r"data row 2 \(line 3\), column 't_s': time step 1e-300 s .* below 1e-06 s"):
            split_segments(load_measurements(write(csv_text(rows))))


def test_comment_lines_may_hold_any_text(write):
    text = '# provenance: "a, b" \'c\', d,,\n#"quoted\n' + csv_text(good_rows())
    m = load_measurements(write(text))
    assert m.n == 5 and list(m.lines) == [4, 5, 6, 7, 8]
