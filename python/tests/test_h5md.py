"""H5MD 1.1 for snapshots and movie frames (particles, DSMC), read back with h5py and checked
against the specification's required elements (H5MD 1.1.0: "H5MD metadata", "Particles group",
"Simulation box", "Time-dependent data"; units module 1.0)."""
import h5py
import numpy as np
import pytest

import vgas
from conftest import cli

FRAMES = {"run.cycles": 20, "run.transient": 5, "measure.movie_frames": 6, "measure.snapshots": {"count": 3}}


def fixed_string(attr):
    return attr.decode() if isinstance(attr, bytes) else str(attr)


def check_h5md(path, result):
    with h5py.File(path, "r") as f:
        # H5MD metadata: version Integer[2]; author/name and creator/{name, version}, scalar
        # fixed-length strings.
        h = f["h5md"]
        version = h.attrs["version"]
        assert version.dtype.kind == "i" and version.shape == (2,) and list(version) == [1, 1]
        for group, names in (("author", ["name"]), ("creator", ["name", "version"])):
            for name in names:
                a = h[group].attrs.get_id(name)
                assert a.shape == () and a.get_type().get_class() == h5py.h5t.STRING
                assert not a.get_type().is_variable_str()
                assert fixed_string(h[group].attrs[name])
        assert fixed_string(h["creator"].attrs["name"]) == "vgas"
        units = h["modules/units"]
        assert list(units.attrs["version"]) == [1, 0] and fixed_string(units.attrs["system"]) == "SI"
        groups = {"snapshots": result.snapshots, "movie": result.movie}
        assert set(f["particles"]) == {g for g, frames in groups.items() if frames}
        for group, frames in groups.items():
            if not frames:
                continue
            g = f["particles"][group]
            # Simulation box: dimension Integer[] (scalar), boundary String[D], edges [D].
            box = g["box"]
            dim = box.attrs.get_id("dimension")
            assert dim.shape == () and dim.get_type().get_class() == h5py.h5t.INTEGER and box.attrs["dimension"] == 2
            boundary = box.attrs.get_id("boundary")
            assert boundary.shape == (2,) and boundary.get_type().get_class() == h5py.h5t.STRING
            assert [fixed_string(b) for b in box.attrs["boundary"]] == ["periodic", "none"]
            s = result.scene.values()
            assert box["edges"].shape == (2,) and box["edges"][0] == s["box"]["width"]
            # Time-dependent position: step Integer[variable] increasing, time Float[variable],
            # value [variable][N][D].
            pos = g["position"]
            step, time, value = pos["step"], pos["time"], pos["value"]
            k, N = len(frames), len(frames[0].x)
            assert step.dtype.kind == "i" and step.shape == (k,) and np.all(np.diff(step[:]) > 0)
            assert time.dtype.kind == "f" and time.shape == (k,) and np.all(np.diff(time[:]) > 0)
            assert value.shape == (k, N, 2) and value.dtype.kind == "f"
            assert fixed_string(value.attrs["unit"]) == "m" and fixed_string(time.attrs["unit"]) == "s"
            for i, fr in enumerate(frames):
                assert time[i] == fr.time
                assert np.array_equal(value[i, :, 0], fr.x) and np.array_equal(value[i, :, 1], fr.z)
            assert np.all((value[:, :, 0] >= 0) & (value[:, :, 0] <= box["edges"][0]))
            # Observables sampled with the positions: step and time hard-linked to theirs.
            for name in ("piston_z", "phase"):
                o = f["observables"][group][name]
                assert o["step"].id == step.id and o["time"].id == time.id
                assert np.array_equal(o["value"][:], [getattr(fr, name) for fr in frames])


@pytest.mark.parametrize("level", ["particles", "dsmc"])
def test_snapshots_and_movie_frames_as_h5md(vgas_exe, tmp_path, level):
    r = vgas.run(vgas.Scene(overrides=FRAMES), level=level)
    assert len(r.snapshots) == 3 and len(r.movie) == 6
    r.save_h5md(tmp_path / "py.h5md", author="A. Tester")
    check_h5md(tmp_path / "py.h5md", r)
    with h5py.File(tmp_path / "py.h5md") as f:
        assert fixed_string(f["h5md/author"].attrs["name"]) == "A. Tester"
        assert fixed_string(f["parameters"].attrs["level"]) == level
    # The CLI writes the same file from the run's result file.
    r.save(tmp_path / "run.h5")
    code, out, err = cli(vgas_exe, "plot", str(tmp_path / "run.h5"), "--h5md", str(tmp_path / "cli.h5md"))
    assert code == 0, err
    assert "3 snapshot(s) and 6 movie frame(s) as H5MD 1.1" in out
    check_h5md(tmp_path / "cli.h5md", r)


def test_a_result_without_frames_is_refused(vgas_exe, tmp_path):
    r = vgas.run(vgas.Scene(overrides={"run.cycles": 20, "run.transient": 5, "measure.snapshots.count": 1}), level="hydro")
    with pytest.raises(vgas.InputError, match="holds no snapshots and no movie frames"):
        r.save_h5md(tmp_path / "x.h5md")
    assert not (tmp_path / "x.h5md").exists()
