"""Parameter files: defaults, overrides, and a clear ValueError for every kind of mistake."""

import tomllib

import numpy as np
import pytest

from slopesim import ArmModel, default_params, default_params_text, load_params
from slopesim.params import params_from_toml
from conftest import import_derive


def base_data():
    return tomllib.loads(default_params_text())


def write(tmp_path, text, name="p.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_default_is_table2():
    prm = default_params()
    assert prm.mass == (119.285, 51.290, 15.0)
    assert prm.com == (0.729, 0.476, 0.319)
    assert prm.length == (1.620, 1.190, 0.638)
    assert prm.base == (0.746, 0.551)
    np.testing.assert_allclose(np.degrees(prm.limits_array), [[-20, 60], [-100, 50], [-120, 60]])


def test_default_inertia_is_slender_rod():
    prm = default_params()
    for m, L, inertia in zip(prm.mass, prm.length, prm.inertia):
        assert inertia == pytest.approx(m * L * L / 12.0, rel=1e-15)


def test_load_none_is_default_and_file_roundtrip(tmp_path):
    assert load_params() == default_params()
    assert load_params(write(tmp_path, default_params_text())) == default_params()


def test_user_file_overrides_inertia_and_changes_dynamics(tmp_path):
    text = default_params_text().replace("com = 0.476\n", "com = 0.476\ninertia = 9.5\n")
    prm = load_params(write(tmp_path, text))
    assert prm.inertia[1] == 9.5
    q = np.radians([35.0, -50.0, 10.0])
    D_default = ArmModel().inertia_matrix(q)
    D_user = ArmModel(prm).inertia_matrix(q)
    assert D_user[1, 1] - D_default[1, 1] == pytest.approx(9.5 - default_params().inertia[1])


def _mutate(section, key, value):
    data = base_data()
    if value is KeyError:
        del data[section][key]
    else:
        data[section][key] = value
    return data


@pytest.mark.parametrize("section, key, value, message", [
    ("boom", "mass", KeyError, r"missing key boom\.mass"),
    ("gravity", "g", KeyError, r"missing key gravity\.g"),
    ("stick", "lenght", 1.0, r"unknown key stick\.lenght.*valid keys"),
    ("boom", "mass", 0.0, r"boom\.mass: must be > 0 kg"),
    ("tool", "mass", -15.0, r"tool\.mass: must be > 0 kg"),
    ("stick", "length", -1.19, r"stick\.length: must be > 0 m"),
    ("boom", "com", 1.7, r"boom\.com: must be within \[0, boom\.length\] = \[0, 1\.62\] m"),
    ("tool", "com", -0.1, r"tool\.com: must be within \[0, tool\.length\]"),
    ("boom", "limits_deg", [60.0, -20.0], r"boom\.limits_deg: need -360 <= lower < upper"),
    ("stick", "limits_deg", [10.0, 10.0], r"stick\.limits_deg: need -360 <= lower < upper"),
    ("stick", "limits_deg", [10.0], r"stick\.limits_deg: expected \[lower, upper\]"),
    ("boom", "mass", "heavy", r"boom\.mass: expected a number, got 'heavy'"),
    ("boom", "mass", True, r"boom\.mass: expected a number"),
    ("base", "x", "0.7", r"base\.x: expected a number"),
    ("tool", "inertia", -1.0, r"tool\.inertia: must be > 0 kg m\^2"),
    ("gravity", "g", 0.0, r"gravity\.g: must be > 0"),
    ("boom", "mass", float("nan"), r"boom\.mass: must be finite"),
])
def test_bad_values_name_the_key_and_range(section, key, value, message):
    with pytest.raises(ValueError, match=message):
        params_from_toml(_mutate(section, key, value))


def test_unknown_and_missing_sections():
    data = base_data()
    data["bucket"] = {"mass": 1.0}
    with pytest.raises(ValueError, match=r"unknown section \[bucket\]"):
        params_from_toml(data)
    data = base_data()
    del data["tool"]
    with pytest.raises(ValueError, match=r"missing section \[tool\]"):
        params_from_toml(data)


def test_bad_files(tmp_path):
    with pytest.raises(ValueError, match="cannot be read"):
        load_params(tmp_path / "nope.toml")
    with pytest.raises(ValueError, match="not valid TOML"):
        load_params(write(tmp_path, "[boom\nmass = 1"))
    bad = default_params_text().replace("mass = 51.290", "mass = -51.290")
    with pytest.raises(ValueError, match=r"stick\.mass"):
        load_params(write(tmp_path, bad))


def test_replace_validates():
    prm = default_params()
    assert prm.replace(mass=(120.0, 51.29, 15.0)).mass[0] == 120.0
    with pytest.raises(ValueError, match=r"stick\.com: must be within"):
        prm.replace(com=(0.729, 5.0, 0.319))


def test_vector_layout_matches_manifest():
    from slopesim.generated import manifest
    from slopesim.params import PARAM_NAMES
    assert tuple(manifest()["param_names"]) == PARAM_NAMES
    prm = default_params()
    v = dict(zip(PARAM_NAMES, prm.vector()))
    assert (v["m3"], v["c2"], v["L1"], v["bz"]) == (15.0, 0.476, 1.62, 0.551)


# ---------------------------------------------------------------- swing-model parameters (issue 13)

from slopesim.params import LINKS, SWING_PARAM_NAMES, ArmParams, SwingBody  # noqa: E402


def test_swing_param_names_match_the_derivation():
    """params.SWING_PARAM_NAMES is the order derive/swing.py builds ps in (and the spatial reference's)."""
    sw, = import_derive("swing")
    import reference_spatial as rs
    from slopesim.generated import manifest
    assert SWING_PARAM_NAMES == tuple(sw.SWING_PARAM_NAMES) == tuple(rs.SWING_PARAM_NAMES)
    assert [str(s) for s in sw.ps] == list(SWING_PARAM_NAMES)
    assert tuple(manifest()["swing_param_names"]) == SWING_PARAM_NAMES   # what the generated code was built with


def test_swing_vector_layout_and_defaults():
    prm = default_params()
    ps = prm.swing_vector()
    assert ps.shape == (10,) and ps.dtype == float
    v = dict(zip(SWING_PARAM_NAMES, ps))
    assert (v["ia1"], v["ia2"], v["ia3"]) == (0.0, 0.0, 0.0)
    for k in range(3):   # default transverse = in-plane inertia = m L^2 / 12
        assert v[f"it{k + 1}"] == prm.inertia[k] == pytest.approx(prm.mass[k] * prm.length[k] ** 2 / 12, rel=1e-15)
    assert (v["m0"], v["x0"], v["z0"], v["I0"]) == (950.0, -0.25, 0.45, 190.0)
    assert prm.swing_body == SwingBody() and prm.inertia_transverse is None
    assert prm.vector().shape == (17,)


def test_swing_body_defaults_follow_their_documented_reasoning():
    """m0 = operating mass (1.9 t) - undercarriage (0.75 t) - arm (Table 2 links and payload);
    I0 = a 1.0 m x 1.2 m box in plan: the shipped numbers are these estimates rounded."""
    prm = default_params()
    body = prm.swing_body
    assert body.mass == pytest.approx(1900.0 - 750.0 - sum(prm.mass), rel=0.02)
    assert body.inertia_zz == pytest.approx(body.mass * (1.0 ** 2 + 1.2 ** 2) / 12.0, rel=0.02)
    assert body.com_x < 0 < body.com_z   # behind the swing axis (counterweight), above the bearing


def test_planar_results_unchanged_by_the_swing_keys(tmp_path):
    """A file without any swing key (the pre-swing e20.toml) gives the same parameters, p and ps."""
    lines = default_params_text().split("[swing_body]")[0].splitlines()
    old = "\n".join(ln for ln in lines if not ln.lstrip().startswith("#")) + "\n"
    assert "inertia_" not in old and "swing_body" not in old and "[tool]" in old
    prm = load_params(write(tmp_path, old))
    assert prm == default_params()
    np.testing.assert_array_equal(prm.vector(), default_params().vector())
    np.testing.assert_array_equal(prm.swing_vector(), default_params().swing_vector())


def _sections(text):
    """{section: set of keys, commented-out keys included} of a parameter file's text."""
    import re
    out, section = {}, None
    for ln in text.splitlines():
        m = re.match(r"^\[(\w+)\]", ln)
        if m:
            section = m.group(1)
            out.setdefault(section, set())
            continue
        m = re.match(r"^#?\s*(\w+)\s*=", ln)
        if m and section is not None:
            out[section].add(m.group(1))
    return out


def test_printed_defaults_list_every_key_and_parse_back(tmp_path, capsys):
    from slopesim.cli import main
    from slopesim.params import _SECTION_KEYS
    assert main(["params"]) == 0
    text = capsys.readouterr().out
    assert _sections(text) == {s: set(k) for s, k in _SECTION_KEYS.items()}
    assert load_params(write(tmp_path, text)) == default_params()
    # the commented-out lines state the defaults: uncommented, they give the same model
    import re
    live = re.sub(r"^# (\w+ = [-+.\deE]+ +#)", r"\1", text, flags=re.M)
    assert live.count("inertia_transverse =") == 3 and not re.search(r"^# \w+ = ", live, flags=re.M)
    prm = load_params(write(tmp_path, live, "live.toml"))
    dflt = default_params()
    np.testing.assert_allclose(prm.vector(), dflt.vector(), rtol=1e-12, atol=0)
    np.testing.assert_allclose(prm.swing_vector(), dflt.swing_vector(), rtol=1e-12, atol=0)
    assert prm.inertia_transverse is not None   # given explicitly: no longer linked


def _set(data, section, key, value):
    data.setdefault(section, {})[key] = value
    return data


@pytest.mark.parametrize("section, key, value, name, field", [
    ("boom", "inertia_axial", 2.0, "ia1", lambda p: p.inertia_axial[0]),
    ("tool", "inertia_axial", 0.25, "ia3", lambda p: p.inertia_axial[2]),
    ("stick", "inertia_axial", 0, "ia2", lambda p: p.inertia_axial[1]),
    ("boom", "inertia_transverse", 26.0876295, "it1", lambda p: p.inertia_transverse[0]),
    ("swing_body", "mass", 0.0, "m0", lambda p: p.swing_body.mass),
    ("swing_body", "mass", 1200, "m0", lambda p: p.swing_body.mass),
    ("swing_body", "com_x", 0.1, "x0", lambda p: p.swing_body.com_x),
    ("swing_body", "com_z", -0.2, "z0", lambda p: p.swing_body.com_z),
    ("swing_body", "inertia_zz", 0.0, "I0", lambda p: p.swing_body.inertia_zz),
    ("swing_body", "inertia_zz", 350.5, "I0", lambda p: p.swing_body.inertia_zz),
])
def test_swing_keys_round_trip(section, key, value, name, field):
    prm = params_from_toml(_set(base_data(), section, key, value))
    assert field(prm) == value
    ps = prm.swing_vector()
    k = SWING_PARAM_NAMES.index(name)
    assert ps[k] == value
    # every other entry keeps its default
    others = [i for i in range(10) if i != k]
    np.testing.assert_array_equal(ps[others], default_params().swing_vector()[others])
    np.testing.assert_array_equal(prm.vector(), default_params().vector())


def test_one_transverse_inertia_fixes_the_others_at_their_inertia():
    data = _set(_set(base_data(), "stick", "inertia_axial", 2.0), "stick", "inertia_transverse", 7.0)
    prm = params_from_toml(data)
    assert prm.inertia_transverse == (prm.inertia[0], 7.0, prm.inertia[2])
    assert prm.transverse_inertia == prm.inertia_transverse


def test_a_file_without_swing_body_uses_the_defaults():
    data = base_data()
    del data["swing_body"]
    assert params_from_toml(data).swing_body == SwingBody()
    data = base_data()
    data["swing_body"] = {"mass": 0.0}   # each key optional: only the house mass dropped
    assert params_from_toml(data).swing_body == SwingBody(mass=0.0)


@pytest.mark.parametrize("section, key, value, message", [
    ("boom", "inertia_axial", -1.0, r"^boom\.inertia_axial: must be >= 0 kg m\^2"),
    ("stick", "inertia_axial", "x", r"^stick\.inertia_axial: expected a number, got 'x'"),
    ("tool", "inertia_axial", True, r"^tool\.inertia_axial: expected a number"),
    ("tool", "inertia_axial", float("nan"), r"^tool\.inertia_axial: must be finite"),
    ("boom", "inertia_axial", 2e9, r"^boom\.inertia_axial: must be in \[0, 1e\+09\] kg m\^2"),
    ("boom", "inertia_axial", 60.0, r"^boom\.inertia_axial: the principal moments .* triangle inequality.*"
                                    r"boom\.inertia_axial = 60 > boom\.inertia \+ boom\.inertia_transverse"),
    ("stick", "inertia_transverse", -0.5, r"^stick\.inertia_transverse: must be >= 0 kg m\^2"),
    ("stick", "inertia_transverse", [1.0], r"^stick\.inertia_transverse: expected a number"),
    ("stick", "inertia_transverse", float("inf"), r"^stick\.inertia_transverse: must be finite"),
    ("stick", "inertia_transverse", 7.0, r"^stick\.inertia_transverse: .*triangle inequality.*stick\.inertia_transverse "
                                         r"= 7 > stick\.inertia_axial \+ stick\.inertia = 6\.05"),
    ("stick", "inertia_transverse", 5.0, r"^stick\.inertia: .*triangle inequality.*stick\.inertia = 6\.05.* > "
                                         r"stick\.inertia_axial \+ stick\.inertia_transverse = 5"),
    ("swing_body", "mass", -1.0, r"^swing_body\.mass: must be >= 0 kg"),
    ("swing_body", "mass", 2e6, r"^swing_body\.mass: must be in \[0, 1e\+06\] kg"),
    ("swing_body", "mass", "heavy", r"^swing_body\.mass: expected a number, got 'heavy'"),
    ("swing_body", "com_x", 150.0, r"^swing_body\.com_x: must be in \[-100, 100\] m"),
    ("swing_body", "com_z", float("nan"), r"^swing_body\.com_z: must be finite"),
    ("swing_body", "com_z", False, r"^swing_body\.com_z: expected a number"),
    ("swing_body", "inertia_zz", -190.0, r"^swing_body\.inertia_zz: must be >= 0 kg m\^2"),
    ("swing_body", "inertia_zz", "190", r"^swing_body\.inertia_zz: expected a number"),
    ("swing_body", "volume", 1.0, r"unknown key swing_body\.volume.*valid keys of \[swing_body\]: "
                                  r"com_x, com_z, inertia_zz, mass"),
    ("boom", "inertia_axis", 1.0, r"unknown key boom\.inertia_axis"),
])
def test_bad_swing_values_name_the_key(section, key, value, message):
    with pytest.raises(ValueError, match=message):
        params_from_toml(_set(base_data(), section, key, value))


def test_swing_body_must_be_a_table(tmp_path):
    data = base_data()
    data["swing_body"] = 950.0
    with pytest.raises(ValueError, match=r"swing_body: expected a table \[swing_body\]"):
        params_from_toml(data)
    text = default_params_text().replace("mass = 950.0", "mass = -950.0")
    with pytest.raises(ValueError, match=r"swing_body\.mass: must be >= 0"):
        load_params(write(tmp_path, text))


def test_replace_keeps_transverse_linked_and_validates():
    prm = default_params()
    scaled = prm.replace(inertia=tuple(1.1 * i for i in prm.inertia))   # Monte Carlo's perturbation
    np.testing.assert_array_equal(scaled.swing_vector()[3:6], scaled.inertia)
    assert scaled.replace(swing_body=SwingBody(mass=0.0)).swing_vector()[6] == 0.0
    for changes, message in [
        ({"inertia_axial": (100.0, 0.0, 0.0)}, r"^boom\.inertia_axial: .*triangle inequality"),
        ({"inertia_axial": (-1.0, 0.0, 0.0)}, r"^boom\.inertia_axial: must be >= 0"),
        ({"inertia_axial": (0.0, 0.0)}, r"^inertia_axial: expected 3 values \(boom, stick, tool\)"),
        ({"inertia_transverse": (1.0, 2.0)}, r"^inertia_transverse: expected 3 values"),
        ({"inertia_transverse": (26.0876295, 6.0526474166667, 0.6)}, r"^tool\.inertia_transverse: .*triangle"),
        ({"swing_body": SwingBody(mass=-5.0)}, r"^swing_body\.mass: must be >= 0 kg"),
        ({"swing_body": SwingBody(inertia_zz=float("nan"))}, r"^swing_body\.inertia_zz: must be finite"),
        ({"swing_body": {"mass": 950.0}}, r"^swing_body: expected a SwingBody, got dict"),
    ]:
        with pytest.raises(ValueError, match=message):
            prm.replace(**changes)
    # a consistent explicit tensor is accepted and used as given
    tensor = prm.replace(inertia_axial=(2.0, 1.0, 0.1), inertia_transverse=(27.0, 6.5, 0.55))
    np.testing.assert_array_equal(tensor.swing_vector()[:6], [2.0, 1.0, 0.1, 27.0, 6.5, 0.55])


def test_as_dict_records_the_swing_parameters():
    prm = default_params().replace(inertia_axial=(1.0, 0.5, 0.1), swing_body=SwingBody(mass=800.0, com_x=-0.3))
    d = prm.as_dict()
    assert d["inertia_axial_kg_m2"] == [1.0, 0.5, 0.1]
    assert d["inertia_transverse_kg_m2"] == list(prm.inertia)   # resolved from None
    assert d["swing_body"] == {"mass_kg": 800.0, "com_x_m": -0.3, "com_z_m": 0.45, "inertia_zz_kg_m2": 190.0}
    import json
    json.dumps(d, allow_nan=False)
    assert isinstance(ArmParams.__dataclass_fields__["swing_body"].default, SwingBody)
    assert set(LINKS) <= set(default_params_text().replace("[", " ").replace("]", " ").split())
