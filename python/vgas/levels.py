"""The level registry (compare/levels.cpp): the levels vgas can run and the knobs that set each
level's error on a scene (the ladders of `vgas accuracy`)."""
from typing import NamedTuple, Optional

from . import _vgas
from .errors import input_error
from .scene import scene_of


class Knob(NamedTuple):
    key: str                # the scene key, e.g. "dsmc.dt_per_collision"
    values: list            # its ladder, coarse to fine (scene text)
    scene_value: str        # the scene's own setting
    kind: str               # statistical, transient, discretisation or model
    order: Optional[float]  # error ~ h^order where the method's order is known
    held: list              # "key=value" settings held along the ladder


class Level(NamedTuple):
    name: str                  # for vgas.run(level=...), scan and compare
    description: str
    section: str               # its own [section] of a scene ("" when it has none)
    stochastic: bool           # noisy: takes a precision target (run.rel_error)
    continues_along_scan: bool  # a frequency sweep starts each point from the previous one
    exact_dynamics: bool       # the reference of comparisons

    def knobs(self, scene=None):
        """Its knobs on `scene` (default: the default scene)."""
        return [Knob(**k) for k in _vgas.knobs(self.name, scene_of(scene)._s)]


def levels():
    """The registered levels, in the order reports list them."""
    return [Level(**l) for l in _vgas.levels()]


def level(name):
    """The level named `name`; vgas.InputError with the allowed names otherwise."""
    for l in levels():
        if l.name == name:
            return l
    names = ", ".join(l.name for l in levels())
    raise input_error("--level", "level", f'"{name}" is not a level; allowed: {names}')
