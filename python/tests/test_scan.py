"""vgas.scan: the CLI's scan, its table and fits, resumed from its file by Python and by the CLI."""
import numpy as np
import pytest

import vgas
from conftest import SHORT, cli
from test_run import same_result

FREQ = [15, 20, 25]
SCENE = {"run.cycles": 20, "run.transient": 5, "measure.clustering": False}


def test_scan_table_and_fits():
    s = vgas.scan(vgas.Scene(overrides=SCENE), layers=[1, 2], freq=FREQ, threads=2)
    assert len(s) == 6 and s.path is None and s.summary["ran"] == 6 and s.summary["failed"] == 0
    t = s.table
    assert list(t["level"]) == ["particles"] * 6
    assert list(t["layers"]) == [1, 1, 1, 2, 2, 2] and list(t["frequency"]) == FREQ * 2
    assert np.allclose(t["V"], 0.025 * 4 * np.array(FREQ * 2))  # parabolic: V = 4 A f... (A peak to peak)
    assert t["P"].shape == (6,) and np.all(t["P_err"] > 0) and t["complete"].all()
    key = t["key"][0]
    assert s.points[key]["P"].value == t["P"][0]
    theta = s.fit("particles", "P")
    assert list(theta["layers"]) == [1, 2] and np.all(np.isfinite(theta["theta"])) and np.all(theta["theta_err"] >= 0)
    assert set(s.fits["observable"]) == set(["T_total", "T_bed", "N_c", "dI", "P"])


def test_a_scan_resumes_from_its_file_in_python_and_in_the_cli(vgas_exe, tmp_path):
    out = tmp_path / "scan.h5"
    scene = vgas.Scene(overrides=SCENE)
    first = vgas.scan(scene, layers=[1], freq=FREQ[:2], out=out, threads=1)
    assert first.summary["ran"] == 2 and first.path == str(out)
    wider = vgas.scan(scene, layers="1", freq="15:25:5", out=out, threads=1)
    assert wider.summary == {"requested": 3, "skipped": 2, "ran": 1, "incomplete": 0, "failed": 0, "failures": []}
    for key, r in first.points.items():
        same_result(wider.points[key], r)
    # The same points as one scan from scratch (the seed is the point's, not the order's).
    fresh = vgas.scan(scene, layers=[1], freq=FREQ, threads=2)
    for key, r in fresh.points.items():
        same_result(wider.points[key], r)
    loaded = vgas.load(out)
    assert isinstance(loaded, vgas.ScanResult) and len(loaded) == 3
    assert np.array_equal(loaded.fits["theta"], wider.fits["theta"], equal_nan=True)
    code, stdout, err = cli(vgas_exe, "scan", "data/scenes/default.toml", "--layers", "1", "--freq", "15:25:5", "--set", "run.cycles=20", "--set",
                            "run.transient=5", "--set", "measure.clustering=false", "--out", str(out))
    assert code == 0, err
    assert "3 points requested, 3 already done, 0 ran" in stdout


def test_scan_refuses_as_the_cli(vgas_exe, tmp_path):
    with pytest.raises(vgas.InputError, match="layers"):
        vgas.scan(None, layers=[-1], freq=[20])
    with pytest.raises(vgas.InputError, match='"nope" is not a level; allowed: particles, dsmc, hydro'):
        vgas.scan(None, layers=[1], freq=[20], levels=["nope"])
    with pytest.raises(vgas.InputError, match="needs two or more frequencies"):
        vgas.scan(None, layers=[1], freq=[20], theta_error=0.1)
    other = vgas.Scene(overrides=SCENE)
    vgas.scan(other, layers=[1], freq=[20], out=tmp_path / "s.h5")
    with pytest.raises(vgas.InputError, match="holds a scan of a different scene"):
        vgas.scan(vgas.Scene(), layers=[1], freq=[20], out=tmp_path / "s.h5")
