"""vgas.Scene: a scene read and validated by vgas's own loader (the CLI's, docs/scenes.md)."""
import os
from collections.abc import Mapping

from . import _vgas


def _assignment(key, value):
    """A --set KEY=VALUE from a key and a Python value (written as TOML by the C++ side)."""
    if not isinstance(key, str):
        raise TypeError(f"a scene key is a str such as 'piston.frequency', not {type(key).__name__}")
    return f"{key}={_vgas.Scene.toml_value(value, key)}"


def _overrides(overrides):
    """--set values from a mapping {key: value} or a sequence of 'KEY=VALUE' strings."""
    if isinstance(overrides, Mapping):
        return [_assignment(k, v) for k, v in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(o) for o in overrides]


class Scene:
    """One physical setup and what to measure.

    Scene()                        the embedded default scene (data/scenes/default.toml)
    Scene("scenes/x.toml")         a TOML file (a str without '=' or a newline, or a path)
    Scene("[grains]\\nlayers = 2") TOML text (a str with '=' or a newline)
    Scene({"grains": {"layers": 2}})  a dict of sections, as the TOML file would hold them

    `overrides` ({key: value} or ["key=value", ...]) are applied as the CLI's --set. Every scene
    is validated as `vgas check` validates it: a bad value raises vgas.InputError with the CLI's
    text (file, line, key, allowed range).
    """

    def __init__(self, source=None, overrides=()):
        if isinstance(source, Scene):
            self._s = source._s
            for o in _overrides(overrides):
                self._s = self._s.with_override(o)
        elif source is None:
            self._s = _vgas.Scene.default(_overrides(overrides))
        elif isinstance(source, Mapping):
            self._s = _vgas.Scene.from_dict(dict(source), _overrides(overrides))
        elif isinstance(source, str) and ("=" in source or "\n" in source):
            self._s = _vgas.Scene.from_toml(source, "<string>", _overrides(overrides))
        elif isinstance(source, (str, os.PathLike)):
            self._s = _vgas.Scene.from_file(os.fspath(source), _overrides(overrides))
        else:
            raise TypeError(f"a scene is made from None, a path, TOML text or a dict, not {type(source).__name__}")

    @classmethod
    def from_file(cls, path, overrides=()):
        return cls._wrap(_vgas.Scene.from_file(os.fspath(path), _overrides(overrides)))

    @classmethod
    def from_toml(cls, text, overrides=(), source="<string>"):
        return cls._wrap(_vgas.Scene.from_toml(text, source, _overrides(overrides)))

    @classmethod
    def from_dict(cls, values, overrides=()):
        return cls._wrap(_vgas.Scene.from_dict(dict(values), _overrides(overrides)))

    @classmethod
    def default(cls, overrides=()):
        return cls._wrap(_vgas.Scene.default(_overrides(overrides)))

    @classmethod
    def _wrap(cls, native):
        scene = cls.__new__(cls)
        scene._s = native
        return scene

    def set(self, key, value):
        """Sets one value as `--set key=value` does (validated at once); returns the scene."""
        self._s = self._s.with_override(_assignment(key, value))
        return self

    def copy(self):
        return Scene._wrap(self._s)

    def check(self):
        """The derived quantities of `vgas check` (N, h0, h, z_lid, area_fraction, V, Gamma,
        knudsen; SI units) and each level's memory estimate in bytes (`memory_bytes`), after the
        same refusals as `vgas check` (memory, a restitution law a level is not built for)."""
        return self._s.check()

    def describe(self):
        """The text `vgas check` prints for the scene."""
        return self._s.describe()

    def values(self):
        """The parsed values, one dict per section, in SI units (as in the result files)."""
        return self._s.values()

    @property
    def source(self):
        """Where the scene came from: its path, "<embedded default>", "<string>" or "<dict>"."""
        return self._s.source_file

    @property
    def toml(self):
        """The TOML text as read (without the overrides)."""
        return self._s.source_text

    @property
    def overrides(self):
        """The --set values applied on top of the text, as 'KEY=VALUE' strings."""
        return list(self._s.overrides)

    def __str__(self):
        return self.describe()

    def __repr__(self):
        extra = f", overrides={self.overrides!r}" if self.overrides else ""
        return f"vgas.Scene({self.source!r}{extra})"


def scene_of(scene):
    """A Scene from what vgas.run and friends accept: None (the default), a Scene, or anything
    Scene() takes."""
    return scene if isinstance(scene, Scene) else Scene(scene)
