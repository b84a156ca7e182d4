"""vgas.Scene: the CLI's loader, its validation and its error text."""
import pathlib

import pytest

import vgas
from conftest import ROOT, SHORT, cli

BROKEN = sorted((ROOT / "data/scenes/broken").glob("*.toml"))


def test_default_scene_is_the_embedded_one(vgas_exe):
    s = vgas.Scene()
    assert s.source == "<embedded default>"
    assert s.toml == (ROOT / "data/scenes/default.toml").read_text()
    assert s.check()["N"] == 200
    code, out, _ = cli(vgas_exe, "check")
    assert code == 0 and out.startswith(s.describe())


def test_file_text_and_dict_read_the_same_values():
    path = ROOT / "data/scenes/fig2b.toml"
    from_file = vgas.Scene(path)
    assert from_file.source == str(path)
    from_text = vgas.Scene(path.read_text())
    assert from_text.source == "<string>"
    from_dict = vgas.Scene({"box": {"width": 0.2, "gap": 0.015}, "grains": {"layers": 2}, "gravity": {"g": 9.8},
                            "run": {"cycles": 20, "transient": 5}, "measure": {"profiles": {"bins": 30}}})
    assert from_dict.source == "<dict>"
    assert from_file.values() == from_text.values() == vgas.Scene.from_file(path).values()
    v = from_dict.values()
    assert v["grains"]["layers"] == 2 and v["run"]["cycles"] == 20 and v["measure"]["profiles"]["bins"] == 30
    assert v["derived"]["N"] == 200


def test_set_is_the_cli_set(vgas_exe):
    s = vgas.Scene().set("piston.frequency", 25).set("measure.profiles", {"bins": 40, "phase_bins": 4})
    s.set("restitution.law", "constant").set("run.rel_error_of", ["P", "T_bed"])
    assert s.overrides == ["piston.frequency=25", "measure.profiles={ bins = 40, phase_bins = 4 }",
                           "restitution.law='constant'", "run.rel_error_of=[ 'P', 'T_bed' ]"]
    v = s.values()
    assert v["piston"]["frequency"] == 25 and v["measure"]["profiles"] == {"bins": 40, "phase_bins": 4}
    assert v["restitution"]["law"] == "constant"
    code, out, _ = cli(vgas_exe, "check", *sum((["--set", o] for o in s.overrides), []))
    assert code == 0 and out.startswith(s.describe())
    assert vgas.Scene(overrides={"piston.frequency": 25}).values() == vgas.Scene(overrides=["piston.frequency=25"]).values()


@pytest.mark.parametrize("path", BROKEN, ids=[p.name for p in BROKEN])
def test_errors_are_the_cli_errors(vgas_exe, path):
    code, _, err = cli(vgas_exe, "check", str(path))
    assert code == 2
    with pytest.raises(vgas.InputError) as e:
        vgas.Scene(str(path))
    assert err == f"vgas: error: {e.value}\n"
    assert e.value.file == str(path) and str(e.value).startswith(str(path))
    assert e.value.problem and e.value.problem in str(e.value)


def test_set_errors_are_the_cli_errors(vgas_exe):
    code, _, err = cli(vgas_exe, "check", "--set", "grains.layers=-1")
    assert code == 2
    with pytest.raises(vgas.InputError) as e:
        vgas.Scene().set("grains.layers", -1)
    assert err == f"vgas: error: {e.value}\n"
    assert (e.value.file, e.value.key) == ("--set", "grains.layers")


def test_dict_errors_name_the_dict_and_the_key():
    with pytest.raises(vgas.InputError) as e:
        vgas.Scene({"grains": {"layers": 0}})
    assert str(e.value).startswith("<dict>") and e.value.key == "grains.layers"
    with pytest.raises(vgas.InputError) as e:
        vgas.Scene({"grains": {"layers": object()}})
    assert e.value.key == "grains.layers" and "allowed: a bool, int, float, str, list or dict" in str(e.value)
    with pytest.raises(vgas.InputError) as e:
        vgas.Scene({"grain": {"layers": 2}})
    assert "grain" in str(e.value)


def test_check_returns_the_derived_quantities_and_refuses_as_the_cli(vgas_exe):
    c = vgas.Scene(overrides=SHORT).check()
    for key in ("N", "h0", "h", "z_lid", "area_fraction", "V", "Gamma", "knudsen"):
        assert key in c
    assert c["N"] == 200 and c["h0"] == pytest.approx(2 * 0.002) and c["V"] == pytest.approx(0.025 * 20 * 4)
    assert set(c["memory_bytes"]) == {l.name for l in vgas.levels()}
    assert all(b > 0 for b in c["memory_bytes"].values())
    # A bed too large for this machine's memory: the same refusal as `vgas check`.
    huge = ["grains.layers=20", "dsmc.sim_per_real=1e6"]
    code, _, err = cli(vgas_exe, "check", *sum((["--set", o] for o in huge), []))
    assert code == 2
    with pytest.raises(vgas.InputError) as e:
        vgas.Scene(overrides=huge).check()
    assert err == f"vgas: error: {e.value}\n"


def test_scene_text_round_trip_and_repr():
    s = vgas.Scene("[grains]\nlayers = 3\n", overrides={"run.cycles": 20})
    assert s.values()["grains"]["layers"] == 3 and s.values()["run"]["cycles"] == 20
    assert "overrides=['run.cycles=20']" in repr(s)
    copy = s.copy().set("grains.layers", 1)
    assert s.values()["grains"]["layers"] == 3 and copy.values()["grains"]["layers"] == 1
    with pytest.raises(TypeError):
        vgas.Scene(3.5)
    with pytest.raises(TypeError):
        vgas.Scene().set(1, 2)
