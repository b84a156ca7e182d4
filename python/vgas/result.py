"""vgas.Result: what one level measured on one scene (docs/hdf5-layout.md), as Python values and
NumPy arrays, saved to and loaded from the HDF5 files the CLI writes."""
import os
from typing import NamedTuple

import numpy as np

from . import _vgas
from .errors import input_error
from .scene import Scene


class Observable(NamedTuple):
    """A measured value with its standard error and SI unit ("1" for a ratio)."""

    value: float
    error: float
    unit: str

    def __str__(self):
        return f"{self.value:.5g} ± {self.error:.3g} {self.unit}".rstrip()


class Frame(NamedTuple):
    """Disk centres at one instant: a snapshot or a movie frame (m, s)."""

    time: float
    phase: float
    piston_z: float
    x: np.ndarray
    z: np.ndarray


class Cost(NamedTuple):
    wall_s: float
    events: int  # the particle level's events
    steps: int   # DSMC steps, Newton iterations, ...


class Profile:
    """Fields on a z grid (bin centres, m): n (1/m^2), T, T_x, T_z (J), u_z (m/s), Kn (continuum),
    each a NumPy array; `error(name)` its standard errors where the level gives them. One piston
    phase window [phase_lo, phase_hi) ([0, 1) for the time average)."""

    def __init__(self, native):
        self.z = native["z"]
        self.fields = native["fields"]
        self.errors = native["errors"]
        self.phase_lo = native["phase_lo"]
        self.phase_hi = native["phase_hi"]

    def __getitem__(self, name):
        return self.fields[name]

    def __contains__(self, name):
        return name in self.fields

    def error(self, name):
        return self.errors.get(name)

    def keys(self):
        return self.fields.keys()

    def __repr__(self):
        return f"<vgas.Profile phase [{self.phase_lo:g}, {self.phase_hi:g}), {len(self.z)} bins: {', '.join(self.fields)}>"


class PhaseProfiles:
    """The phase-resolved profiles as 2D arrays: `p["n"][k, b]` is n in phase bin k at z[b].
    `phase_lo`, `phase_hi`, `phase` (bin centres) are arrays over k; iterating gives the Profiles."""

    def __init__(self, profiles):
        self._profiles = profiles
        self.z = profiles[0].z
        self.phase_lo = np.array([p.phase_lo for p in profiles])
        self.phase_hi = np.array([p.phase_hi for p in profiles])
        self.phase = 0.5 * (self.phase_lo + self.phase_hi)

    def __getitem__(self, name):
        return np.vstack([p[name] for p in self._profiles])

    def error(self, name):
        if any(p.error(name) is None for p in self._profiles):
            return None
        return np.vstack([p.error(name) for p in self._profiles])

    def keys(self):
        return self._profiles[0].keys()

    def __len__(self):
        return len(self._profiles)

    def __iter__(self):
        return iter(self._profiles)

    def __repr__(self):
        return f"<vgas.PhaseProfiles {len(self)} phase bins x {len(self.z)} z bins: {', '.join(self.keys())}>"


def _estimates(native, unit_of):
    return {k: Observable(v, e, unit_of(k)) for k, (v, e) in native.items()}


def refuse_replacing(path, force):
    """The CLI's rule for `vgas run --out`: replace an earlier run result, never a file of another
    kind (a scan holds hours of points) unless force=True."""
    kind = _vgas.file_kind(os.fspath(path))
    if force or kind in ("", "run"):
        return
    what = {"other": "a file that is not HDF5", "hdf5": "an HDF5 file not written by vgas"}.get(kind, f"a vgas {kind} file")
    raise input_error(os.fspath(path), "path",
                      f"exists and is {what}; allowed: a new path, an earlier run result, or force=True to replace it")


class Result:
    """What one level measured on one scene.

    observables  {name: Observable}: P (N/m), N_c (1/s), dI (N s), T_total, T_bed (J), piston_force
                 (N/m), clustering_contrast (1), ...
    power        {name: Observable} in W per box: injected, dissipated, dissipated_disks, ...
    profile      the time-averaged Profile (None without [measure] profiles)
    phase_profiles  PhaseProfiles (None without phase bins)
    snapshots, movie  lists of Frame
    time_series  {name: array} with "t"
    diagnostics, messages (dicts), cost (Cost), complete (False: stopped early, see messages)
    """

    def __init__(self, native):
        self._r = native

    @classmethod
    def load(cls, path):
        return cls(_vgas.Result.load(os.fspath(path)))

    def save(self, path, force=False):
        """The HDF5 file of `vgas run --out` (atomic); never replaces another kind of file unless force."""
        refuse_replacing(path, force)
        self._r.save(os.fspath(path))

    def save_json(self, path):
        """The JSON summary of `vgas run --json`."""
        self._r.save_json(os.fspath(path))

    def save_h5md(self, path, author=None):
        """The snapshots and movie frames as H5MD 1.1 (`vgas plot --h5md`); `author` defaults to the login name."""
        self._r.save_h5md(os.fspath(path), author or "")

    def save_xyz(self, path):
        """The snapshots as extended XYZ (`vgas plot --xyz`)."""
        self._r.save_xyz(os.fspath(path))

    def to_json(self):
        return self._r.to_json()

    @property
    def level(self):
        return self._r.level

    @property
    def scene(self):
        return Scene._wrap(self._r.scene)

    @property
    def complete(self):
        return self._r.complete

    @property
    def observables(self):
        return _estimates(self._r.observables, _vgas.unit_of)

    @property
    def power(self):
        unit = _vgas.power_unit()
        return _estimates(self._r.power, lambda _: unit)

    def __getitem__(self, name):
        return self.observables[name]

    @property
    def profiles(self):
        return [Profile(p) for p in self._r.profiles]

    @property
    def profile(self):
        profiles = self._r.profiles
        return Profile(profiles[0]) if profiles else None

    @property
    def phase_profiles(self):
        profiles = self.profiles[1:]
        return PhaseProfiles(profiles) if profiles else None

    @property
    def snapshots(self):
        return [Frame(**f) for f in self._r.snapshots]

    @property
    def movie(self):
        return [Frame(**f) for f in self._r.movie]

    @property
    def time_series(self):
        return self._r.time_series

    @property
    def diagnostics(self):
        return self._r.diagnostics

    @property
    def messages(self):
        return self._r.messages

    @property
    def cost(self):
        return Cost(**self._r.cost)

    def __repr__(self):
        s = self._r.scene
        state = "" if self.complete else ", INCOMPLETE"
        P = self._r.observables.get("P")
        shown = f", P = {P[0]:.4g} ± {P[1]:.2g} N/m" if P else ""
        return f"<vgas.Result {self.level} on {s.source_file}{shown}{state}>"
