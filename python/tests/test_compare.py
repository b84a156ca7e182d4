"""vgas.compare: the levels side by side, as `vgas compare` runs them; its file the CLI's."""
import h5py
import numpy as np

import vgas
from conftest import SHORT


def test_compare_particles_and_dsmc(tmp_path):
    c = vgas.compare(vgas.Scene(overrides=SHORT), levels=["particles", "dsmc"], threads=2, out=tmp_path / "compare.h5")
    assert set(c.results) == {"particles", "dsmc"} and c.reference == "particles" and c.failures == {}
    assert set(c.profile_distance) == {"dsmc"} and c.profile_distance["dsmc"]["n"] >= 0
    ph = c.phases  # 8 phase bins switched on by the comparison
    assert len(ph["phase"]) == 8 and set(ph["z_cm"]) == {"particles", "dsmc"} and ph["z_cm"]["dsmc"].shape == (8,)
    assert set(ph["n_distance"]) == {"dsmc"} and ph["thermal_T_bed"]["particles"] > 0
    assert c.results["dsmc"].phase_profiles["n"].shape == (8, 60)
    t = c.table()
    row = (t["level"] == "dsmc") & (t["observable"] == "P")
    assert t["relative_difference"][row][0] == (t["value"][row][0] - t["reference"][row][0]) / t["reference"][row][0]
    assert "| P |" in c.markdown() or "P" in c.markdown()
    with h5py.File(tmp_path / "compare.h5") as f:
        assert f.attrs["kind"].decode() == "compare" and set(f) == {"particles", "dsmc"}
    back = vgas.load(tmp_path / "compare.h5")
    assert isinstance(back, vgas.Comparison) and back.reference == "particles"
    assert back.results["dsmc"]["P"] == c.results["dsmc"]["P"]
    assert np.array_equal(back.phases["z_cm"]["dsmc"], ph["z_cm"]["dsmc"])


def test_compare_reports_a_level_that_fails():
    c = vgas.compare(vgas.Scene(overrides=dict(SHORT, **{"gravity.g": 0})), levels=["particles", "hydro"], threads=2)
    assert "particles" in c.results
    assert set(c.results) | set(c.failures) == {"particles", "hydro"}
