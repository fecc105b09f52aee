"""Parameter files: defaults, overrides, and a clear ValueError for every kind of mistake."""

import tomllib

import numpy as np
import pytest

from slopesim import ArmModel, default_params, default_params_text, load_params
from slopesim.params import params_from_toml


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
