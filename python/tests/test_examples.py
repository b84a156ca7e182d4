"""The examples (examples/*.py), run as a user runs them, small (--quick)."""
import subprocess
import sys

import numpy as np
import pytest

import vgas
from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples"))
import custom_observable  # noqa: E402


@pytest.mark.parametrize("name", ["theta_two_laws", "phase_profiles", "custom_observable"])
def test_example_runs_and_draws(tmp_path, name):
    p = subprocess.run([sys.executable, str(ROOT / "examples" / f"{name}.py"), "--quick", "--out", str(tmp_path)],
                       capture_output=True, text=True, cwd=ROOT, timeout=600)
    assert p.returncode == 0, p.stderr
    png = tmp_path / f"{name}.png"
    assert png.stat().st_size > 10000 and png.read_bytes()[:4] == b"\x89PNG"
    assert f"wrote {png}" in p.stdout


@pytest.mark.parametrize("level", ["particles", "dsmc"])
def test_the_custom_observables_agree_with_vgas(level):
    """Criteria written before the numbers: the disks counted from n(z) are the scene's N to
    round-off (1e-9 relative); the temperature about the phase bins' flow is at most that about the
    time-averaged flow (the same samples split finer), and vgas's T_bed (thermal, at 16 phases) lies
    below the time-averaged one, whose coherent part is ~30% of it at this scene."""
    r = vgas.run(vgas.Scene(overrides={"run.cycles": 20, "run.transient": 5, "measure.profiles.phase_bins": 4}), level=level)
    obs = custom_observable.bed_observables(r)
    assert obs["N_profile"] == pytest.approx(200, rel=1e-9)
    assert obs["T_phases"] <= obs["T_mean"] * (1 + 1e-9)
    assert r["T_bed"].value < obs["T_mean"] - 5 * r["T_bed"].error
    assert obs["z_cm"].shape == (4,) and np.all(np.isfinite(obs["z_cm"])) and obs["z_cm_swing"] > 0
