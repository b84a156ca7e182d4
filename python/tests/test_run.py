"""vgas.run and vgas.Result: the CLI's run, bit for bit, as NumPy arrays; the CLI's files."""
import threading
import time

import h5py
import numpy as np
import pytest

import vgas
from conftest import SHORT, SHORT_CLI, cli


# The diagnostics that are the run's speed, not what it measured.
SPEED = {"cpu_s", "collisions_per_cpu_s", "collisions_per_wall_s", "events_per_cpu_s", "events_per_wall_s",
         "particle_steps_per_wall_s"}


def same_result(a, b):
    """Every measured number of two results equal bit for bit (not the wall time and speeds)."""
    assert a.level == b.level and a.complete == b.complete
    assert a.scene.values() == b.scene.values() and a.scene.overrides == b.scene.overrides
    for name in ("observables", "power"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.keys() == y.keys()
        for k in x:  # NaN == NaN here: the same bits
            assert np.array_equal([x[k].value, x[k].error], [y[k].value, y[k].error], equal_nan=True), (name, k)
    assert a.diagnostics.keys() == b.diagnostics.keys()
    for k in a.diagnostics.keys() - SPEED:
        assert np.array_equal(a.diagnostics[k], b.diagnostics[k], equal_nan=True), k
    assert (a.cost.events, a.cost.steps) == (b.cost.events, b.cost.steps)
    assert len(a.profiles) == len(b.profiles)
    for p, q in zip(a.profiles, b.profiles):
        assert np.array_equal(p.z, q.z) and p.keys() == q.keys()
        for k in p.keys():
            assert np.array_equal(p[k], q[k], equal_nan=True), k
            assert np.array_equal(p.error(k), q.error(k), equal_nan=True), k
    for f, g in zip(a.snapshots + a.movie, b.snapshots + b.movie):
        assert (f.time, f.phase, f.piston_z) == (g.time, g.phase, g.piston_z)
        assert np.array_equal(f.x, g.x) and np.array_equal(f.z, g.z)
    assert len(a.snapshots) == len(b.snapshots) and len(a.movie) == len(b.movie)


@pytest.mark.parametrize("level", ["particles", "dsmc"])
def test_a_python_run_is_the_cli_run_bit_for_bit(vgas_exe, tmp_path, level):
    extra = ["measure.profiles.phase_bins=4"]
    code, out, err = cli(vgas_exe, "run", "--level", level, *SHORT_CLI, "--set", extra[0], "--out", str(tmp_path / "cli.h5"))
    assert code == 0, err
    from_cli = vgas.load(tmp_path / "cli.h5")
    r = vgas.run(vgas.Scene(overrides=list(SHORT_CLI[1::2]) + extra), level=level)
    assert r.complete and r.messages.get("stopped") is None
    same_result(r, from_cli)
    # The printed summary shows the same values.
    assert f"{r['P'].value:.5g}" in out


def test_result_values_units_and_arrays(short_scene):
    r = vgas.run(short_scene.set("measure.profiles.phase_bins", 4))
    assert r.level == "particles" and r.complete
    P = r["P"]
    assert isinstance(P, vgas.Observable) and P.unit == "N/m" and P.value > 0 and P.error > 0
    value, error, unit = r.observables["T_total"]
    assert unit == "J"
    assert r.observables["N_c"].unit == "1/s" and r.observables["dI"].unit == "N s"
    assert all(o.unit == "W" for o in r.power.values()) and "injected" in r.power
    prof = r.profile
    assert isinstance(prof.z, np.ndarray) and prof.z.shape == (60,) and prof["n"].shape == (60,)
    assert prof.error("n").shape == (60,) and (prof.phase_lo, prof.phase_hi) == (0, 1)
    ph = r.phase_profiles
    assert len(ph) == 4 and ph["n"].shape == (4, 60) and ph.error("T").shape == (4, 60)
    assert np.allclose(ph.phase, [0.125, 0.375, 0.625, 0.875])
    assert len(r.snapshots) == 2 and r.snapshots[0].x.shape == (200,)
    assert r.cost.events > 0 and r.cost.wall_s > 0
    assert isinstance(r.diagnostics, dict) and isinstance(r.messages, dict)
    assert r.to_json()["observables"]["P"]["value"] == P.value
    assert "particles" in repr(r)


def test_save_and_load_are_the_cli_files(vgas_exe, tmp_path, short_scene):
    r = vgas.run(short_scene)
    r.save(tmp_path / "py.h5")
    same_result(vgas.load(tmp_path / "py.h5"), r)
    with h5py.File(tmp_path / "py.h5") as f:  # the layout of docs/hdf5-layout.md
        assert f.attrs["level"].decode() == "particles"
        assert list(f["observables/P"][:]) == [r["P"].value, r["P"].error]
    code, out, err = cli(vgas_exe, "plot", str(tmp_path / "py.h5"), "--xyz", str(tmp_path / "cli.xyz"))
    assert code == 0, err
    r.save_xyz(tmp_path / "py.xyz")
    assert (tmp_path / "py.xyz").read_text() == (tmp_path / "cli.xyz").read_text()
    r.save_json(tmp_path / "py.json")
    assert '"observables"' in (tmp_path / "py.json").read_text()


def test_save_refuses_another_kind_of_file(tmp_path, short_scene):
    other = tmp_path / "notes.txt"
    other.write_text("keep me")
    r = vgas.run(short_scene)
    with pytest.raises(vgas.InputError, match="exists and is a file that is not HDF5"):
        r.save(other)
    assert other.read_text() == "keep me"
    r.save(other, force=True)
    assert vgas.load(other).level == "particles"


def test_the_other_levels_run(short_scene):
    d = vgas.run(short_scene, level="dsmc")
    assert d.level == "dsmc" and d["P"].value > 0
    h = vgas.run(short_scene, level="hydro")
    assert h.level == "hydro" and h["P"].value > 0 and "Kn" in h.profile


def test_the_gil_is_released_while_a_level_runs(short_scene):
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.01)
    before = len(ticks)
    start = time.perf_counter()
    r = vgas.run(short_scene.set("run.cycles", 200))
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # Holding the GIL, the counter could not tick at all while the level ran (> 0.1 s).
    assert end - start > 0.1 and r.cost.wall_s > 0.1
    assert len(during) > 10, (before, len(during), end - start)


def test_wall_time_stops_a_run_flagged_incomplete(short_scene):
    r = vgas.run(short_scene.set("run.cycles", 10**6), wall_time=0.3)
    assert not r.complete and "stopped" in r.messages
