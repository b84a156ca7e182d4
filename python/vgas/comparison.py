"""vgas.compare: the levels side by side on one scene, as `vgas compare` runs them."""
import os

import numpy as np

from . import _vgas
from .errors import Interrupted
from .result import Result
from .scene import Scene, scene_of


class Comparison:
    """The levels on one scene (profiles on, 8 phase bins unless the scene sets them).

    results           {level: Result}
    reference         the level the others are judged against (the exact dynamics when it ran)
    failures          {level: why it did not run}
    profile_distance  {level: {"n": d, "T": d}}: relative L1 distance of the time-averaged profile
                      to the reference's
    phases            {"phase": bin centres, "z_cm": {level: array}, "thermal_T_bed": {level: J},
                       "n_distance": {level: array}} (compare/phase_comparison.hpp)
    """

    def __init__(self, native):
        self._c = native
        self.results = {level: Result(r) for level, r in native.results.items()}
        self.reference = native.reference
        self.failures = dict(native.failures)
        self.profile_distance = {k: dict(v) for k, v in native.profile_distance.items()}
        self.phases = native.phases()

    @classmethod
    def load(cls, path):
        return cls(_vgas.Comparison.load(os.fspath(path)))

    def save(self, path):
        """The compare.h5 of `vgas compare` (atomic)."""
        self._c.save(os.fspath(path))

    @property
    def scene(self):
        return Scene._wrap(self._c.scene)

    def table(self):
        """{column: array}, one row per (level, observable): level, observable, value, error, unit,
        reference (its value at the reference level), relative_difference."""
        rows = []
        ref = self.results.get(self.reference)
        for level, r in self.results.items():
            for name, o in r.observables.items():
                f = ref.observables.get(name) if ref else None
                ref_value = f.value if f else np.nan
                rows.append((level, name, o.value, o.error, o.unit, ref_value, (o.value - ref_value) / ref_value))
        columns = ("level", "observable", "value", "error", "unit", "reference", "relative_difference")
        kinds = (object, object, float, float, object, float, float)
        return {c: np.array([row[i] for row in rows], dtype=k) for i, (c, k) in enumerate(zip(columns, kinds))}

    def markdown(self):
        """The report `vgas compare` prints (compare.md)."""
        return self._c.markdown()

    def __repr__(self):
        return f"<vgas.Comparison {', '.join(self.results)} (reference {self.reference})>"


def compare(scene=None, levels=None, *, threads=None, out=None, progress=False):
    """Runs the levels (default: every registered level) on one scene, as `vgas compare` does.

    out   write the comparison file (the CLI's compare.h5) there; vgas.load reads it back.
    Ctrl-C stops the levels running at their next check and raises vgas.Interrupted with the
    partial Comparison (each result flagged incomplete).
    """
    s = scene_of(scene)
    names = levels if isinstance(levels, str) else ",".join(levels or [l["name"] for l in _vgas.levels()])
    native, interrupted = _vgas.compare(s._s, names, threads or os.cpu_count() or 1, progress)
    comparison = Comparison(native)
    if out is not None:
        comparison.save(out)
    if interrupted:
        raise Interrupted(comparison, "comparison interrupted by SIGINT or SIGTERM; the results are partial")
    return comparison
