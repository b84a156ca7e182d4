"""The level registry from Python: the CLI's levels and their knobs."""
import pytest

import vgas
from conftest import cli


def test_levels_are_the_registry(vgas_exe):
    names = [l.name for l in vgas.levels()]
    assert names == ["particles", "dsmc", "hydro"]
    code, _, err = cli(vgas_exe, "run", "--level", "nope")
    assert code == 2 and "allowed: " + ", ".join(names) in err
    with pytest.raises(vgas.InputError) as e:
        vgas.run(None, level="nope")
    assert err == f"vgas: error: {e.value}\n"
    with pytest.raises(vgas.InputError) as e2:
        vgas.level("nope")
    assert str(e2.value) == str(e.value)
    p = vgas.level("particles")
    assert p.exact_dynamics and p.stochastic and not p.continues_along_scan and p.section == "particles"
    assert vgas.level("hydro").continues_along_scan and not vgas.level("hydro").stochastic


@pytest.mark.parametrize("name", ["particles", "dsmc", "hydro"])
def test_each_level_has_knobs_with_ladders(name):
    knobs = vgas.level(name).knobs()
    assert knobs
    for k in knobs:
        assert k.kind in ("statistical", "transient", "discretisation", "model")
        assert k.scene_value in k.values and len(k.values) >= 2
    cycles = [k for k in vgas.level("particles").knobs(vgas.Scene(overrides={"run.cycles": 100}))
              if k.key == "run.cycles"] if name == "particles" else []
    if cycles:
        assert cycles[0].scene_value == "100"
