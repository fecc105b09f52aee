"""Property-based tests of the contract (docs/CONTRACT.md) with Hypothesis.

Whatever goes in -- any shape, dtype, extreme finite value, NaN or inf, any object, any edit of a
parameter file, any command line -- what comes out is a correct result or a clear error (a
ValueError / TypeError naming the argument, or SlopesimError naming the C function and status):
never a wrong number, a NaN in a result, another exception type or a traceback.  "Correct" is
checked where an independent answer exists (the two backends agree; IK round-trips through
forward kinematics; D is symmetric positive definite).
"""

import contextlib
import io
import json
import math
import re
import tomllib

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

from slopesim import ArmModel, FastArm, SlopesimError, default_params, default_params_text  # noqa: E402
from slopesim.cli import main  # noqa: E402
from slopesim.params import params_from_toml  # noqa: E402

# derandomize: CI runs the same examples every time (a failure is reproducible, never flaky);
# explore with e.g. `pytest tests/test_properties.py --hypothesis-seed=$RANDOM` and more examples.
SETTINGS = settings(max_examples=300, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])
ARMS = {"c": ArmModel(backend="c"), "reference": ArmModel(backend="reference")}
CLEAR = (ValueError, TypeError, SlopesimError)

extreme = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, 1e300, -1e300, 1e154, 5e-324, np.pi, -4 * np.pi]),
    st.floats(-10.0, 10.0),
)
states = st.one_of(
    hnp.arrays(np.float64, st.sampled_from([(3,), (1, 3), (4, 3), (2,), (3, 1), (0, 3), (2, 2, 3)]), elements=extreme),
    hnp.arrays(st.sampled_from([np.int64, np.float32, np.int8, np.bool_]), (3,)),
    st.lists(extreme, min_size=0, max_size=4),
    st.sampled_from([None, "abc", {0: 1.0}, {1.0, 2.0, 3.0}, object()]),
)


def clear_message(exc):
    msg = str(exc)
    return bool(msg) and ":" in msg.split("\n")[0]


def check_result(value, shape_tail):
    arr = np.asarray(value)
    assert arr.dtype == np.float64 and np.isfinite(arr).all()
    assert arr.shape[len(arr.shape) - len(shape_tail):] == shape_tail


@SETTINGS
@given(q=states, qd=states, backend=st.sampled_from(["c", "reference"]))
def test_model_calls_give_a_result_or_a_clear_error(q, qd, backend):
    arm = ARMS[backend]
    g = arm.gravity_vector(0.17, -0.05)
    try:
        D, h, G = arm.all_terms(q, qd, g)
    except CLEAR as exc:
        assert clear_message(exc), exc
        return
    for y, tail in ((D, (3, 3)), (h, (3,)), (G, (3,))):
        check_result(y, tail)
    other = ARMS["reference" if backend == "c" else "c"].all_terms(q, qd, g)
    for a, b in zip((D, h, G), other):          # the twin agrees whenever one succeeds
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9 * max(1.0, np.max(np.abs(b))))
    Ds = np.asarray(D).reshape(-1, 3, 3)
    np.testing.assert_allclose(Ds, Ds.transpose(0, 2, 1), rtol=1e-12, atol=0)
    assert (np.linalg.eigvalsh(Ds) > 0).all()


@SETTINGS
@given(q=states, pitch=extreme, roll=extreme)
def test_fastarm_gives_a_result_or_a_clear_error(q, pitch, roll):
    fa = FastArm()
    try:
        G = fa.gravity_update(q, pitch, roll).copy()
    except CLEAR as exc:
        assert clear_message(exc), exc
        return
    check_result(G, (3,))
    arm = ARMS["c"]
    np.testing.assert_allclose(G, arm.gravity_torque(np.asarray(q, dtype=float), arm.gravity_vector(pitch, roll)),
                               rtol=1e-12, atol=1e-9)


@SETTINGS
@given(x=extreme, z=extreme, phi=extreme, branch=st.sampled_from(["up", "down", "left"]))
def test_inverse_kinematics_round_trips_or_refuses(x, z, phi, branch):
    arm = ARMS["c"]
    try:
        q = arm.inverse_kinematics(x, z, phi, branch=branch, check_limits=False)
    except CLEAR as exc:
        assert clear_message(exc), exc
        return
    check_result(q, (3,))
    tip, _, phi_back = arm.tool_kinematics(q)
    # the angles carry phi's own rounding (ulp(phi) ~ 2.2e-16 |phi|) into the tool point
    np.testing.assert_allclose(tip, [x, z], rtol=0, atol=1e-9 * max(1.0, abs(x), abs(z)) + 4e-16 * abs(phi))
    # phi_back = q1 + q2 + q3 with q wrapped into (-pi, pi]: equal to phi modulo 2 pi, up to the
    # rounding of the wrap of a large phi
    assert math.remainder(float(phi_back) - phi, 2 * math.pi) == pytest.approx(0.0, abs=1e-9 + 4e-16 * abs(phi))


PARAM_KEYS = [(s, k) for s in ("boom", "stick", "tool") for k in ("mass", "length", "com", "inertia")] + \
             [("gravity", "g"), ("base", "x"), ("base", "z")]
toml_values = st.one_of(extreme.filter(math.isfinite), st.integers(-10**30, 10**30), st.booleans(),
                        st.text(max_size=5), st.lists(st.floats(-1.0, 1.0), max_size=3))


@SETTINGS
@given(edits=st.lists(st.tuples(st.sampled_from(PARAM_KEYS), toml_values), min_size=1, max_size=3))
def test_parameter_files_are_valid_or_name_the_key(edits):
    data = tomllib.loads(default_params_text())
    for (section, key), value in edits:
        data[section][key] = value
    try:
        prm = params_from_toml(data, source="fuzz.toml")
    except ValueError as exc:
        named = {f"{s}.{k}" for (s, k), _ in edits}
        assert re.match(r"^\w+\.\w+: ", str(exc)) and any(n in str(exc) for n in named), exc
        return
    # accepted: the C library agrees it is in range, and the model is well-posed at a mid posture
    fa = FastArm(prm)
    D, _, G = fa.all_terms([0.6, -0.9, 0.2], [0.1, 0.1, 0.1], [0.0, 0.0, -prm.g])
    assert np.isfinite(G).all() and (np.linalg.eigvalsh(D) > 0).all()


cli_number = st.one_of(extreme.map(repr), st.sampled_from(["1e400", "-1e400", "nan", "inf", "", "x", "--", "1,2"]))
cli_triple = st.lists(cli_number, min_size=1, max_size=4).map(",".join)


def run_cli(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:          # argparse's usage errors
            code = exc.code
    return code, out.getvalue(), err.getvalue()


@SETTINGS
@given(q=cli_triple, qd=cli_triple, pitch=cli_number, backend=st.sampled_from(["c", "reference"]),
       allow=st.booleans())
def test_cli_eval_prints_strict_json_or_one_error_line(q, qd, pitch, backend, allow):
    argv = ["eval", "--q", q, "--qd", qd, "--pitch", pitch, "--backend", backend, "--json"]
    code, out, err = run_cli(argv + (["--allow-outside-limits"] if allow else []))
    if code == 0:
        res = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-JSON constant {c} for {argv}"))
        assert np.isfinite(np.asarray(res["G"])).all()
    else:
        assert code == 2 and "Traceback" not in err and err.strip(), (argv, err)
        assert err.splitlines()[-1].startswith(("slopesim: error:", "slopesim eval: error:")), err


@settings(max_examples=100, deadline=None, derandomize=True)
@given(mass_rel=st.floats(-0.5, 1.5), com_rel=st.floats(-0.5, 1.5), payload_sd=st.floats(-1.0, 20.0),
       attitude_sd=st.floats(-1.0, 30.0), n=st.integers(-2, 300), pitch=st.floats(-120.0, 120.0))
def test_monte_carlo_gives_finite_statistics_or_a_clear_error(mass_rel, com_rel, payload_sd, attitude_sd, n, pitch):
    from slopesim.montecarlo import monte_carlo
    try:
        res = monte_carlo(ARMS["c"], np.radians([35.0, -50.0, 10.0]), n=n, pitch_deg=pitch, mass_rel=mass_rel,
                          com_rel=com_rel, payload_sd=payload_sd, attitude_sd_deg=attitude_sd, n_boot=20)
    except ValueError as exc:
        assert clear_message(exc), exc
        return
    for m, s in res["summary"].items():
        assert all(math.isfinite(v) for v in (s["p95"], s["max"], s["mean"])), m
        assert s["p95"] <= s["max"] and s["ci"][0] <= s["ci"][1] <= s["max"], (m, s)


def test_default_parameters_pass_the_same_checks():
    prm = default_params()
    assert params_from_toml(tomllib.loads(default_params_text())) == prm.replace(source="<dict>")
