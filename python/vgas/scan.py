"""vgas.scan: a scan over (level, n, f) as `vgas scan` runs it, its points as NumPy columns and its
theta(n) fits; resumable through its file."""
import os
import tempfile

import numpy as np

from . import _vgas
from .errors import Interrupted
from .result import Result
from .scene import scene_of


def _text(values, what):
    """A list as the CLI's text ("0.5,1,1.5"), or the CLI's own text ("0.5:3:0.5") as it is."""
    if isinstance(values, str):
        return values
    try:
        items = list(values)
    except TypeError:
        items = [values]
    return ",".join(repr(float(v)) if what == "number" else str(v) for v in items)


def _column(values, dtype=float):
    return np.array(values, dtype=dtype)


class ScanResult:
    """The points of a scan and its theta(n) fits.

    points   {key: Result}, key as in the scan file, e.g. "particles/n=1.5,f=20"
    table    {column: array}, one row per point ordered by level, n, f: key, level, layers,
             frequency, V, complete, wall_s, and for every observable X: X and X_err (NaN where a
             point lacks it)
    fits     {column: array}, one row per (level, n, observable): level, layers, observable, theta,
             theta_err, max_log_residual, is_power_law (the paper's 0.25 rule)
    summary  requested, skipped (already stored), ran, incomplete, failed, failures
    path     the scan file (None when the scan kept no file)
    """

    def __init__(self, points, fits, summary=None, path=None):
        self.points = {k: Result(r) for k, r in points.items()}
        self.summary = summary or {}
        self.path = path
        self.table = self._table()
        self.fits = {
            "level": _column([f[0] for f in fits], object),
            "layers": _column([f[1] for f in fits]),
            "observable": _column([f[2] for f in fits], object),
            "theta": _column([f[3] for f in fits]),
            "theta_err": _column([f[4] for f in fits]),
            "max_log_residual": _column([f[5] for f in fits]),
            "is_power_law": _column([f[6] for f in fits], bool),
        }

    @classmethod
    def load(cls, path):
        points, fits = _vgas.read_scan(os.fspath(path))
        return cls(points, fits, path=os.fspath(path))

    def _table(self):
        rows = sorted(self.points.items(), key=lambda kv: (kv[1].level, kv[1].scene.values()["grains"]["layers"],
                                                          kv[1].scene.values()["piston"]["frequency"]))
        names = sorted({name for _, r in rows for name in r.observables})
        table = {"key": _column([k for k, _ in rows], object), "level": _column([r.level for _, r in rows], object)}
        values = [r.scene.values() for _, r in rows]
        table["layers"] = _column([v["grains"]["layers"] for v in values])
        table["frequency"] = _column([v["piston"]["frequency"] for v in values])
        table["V"] = _column([v["derived"]["V"] for v in values])
        table["complete"] = _column([r.complete for _, r in rows], bool)
        table["wall_s"] = _column([r.cost.wall_s for _, r in rows])
        for name in names:
            obs = [r.observables.get(name) for _, r in rows]
            table[name] = _column([o.value if o else np.nan for o in obs])
            table[name + "_err"] = _column([o.error if o else np.nan for o in obs])
        return table

    def fit(self, level, observable):
        """theta(n) of one observable at one level: {layers, theta, theta_err, is_power_law}."""
        pick = (self.fits["level"] == level) & (self.fits["observable"] == observable)
        return {k: self.fits[k][pick] for k in ("layers", "theta", "theta_err", "is_power_law")}

    def __len__(self):
        return len(self.points)

    def __repr__(self):
        where = f" in {self.path}" if self.path else ""
        return f"<vgas.ScanResult {len(self.points)} points, {len(self.fits['theta'])} fits{where}>"


def scan(scene, layers, freq, levels=("particles",), *, threads=None, out=None, theta_error=None, theta_of=None,
         progress=False):
    """Runs a level at every (n, f) of the grid, as `vgas scan` does (same seeds, same points).

    layers, freq   lists of numbers, or the CLI's text ("0.5:3:0.5", "10,20")
    levels         level names (a list or "particles,dsmc")
    threads        points at once (default: the machine's cores)
    out            the scan file (HDF5, the CLI's): every finished point is stored at once, and a
                   call with the same scene and out= skips the points already there (resume after
                   Ctrl-C, or a wider grid); `vgas scan SCENE --out FILE` resumes it too. None: a
                   temporary file, removed afterwards.
    theta_error, theta_of   the CLI's --theta-error and --theta-of (precision-targeted points)

    Ctrl-C stops the scan after the points running (they are not stored) and raises
    vgas.Interrupted, whose .result is the ScanResult of the points stored.
    """
    s = scene_of(scene)
    threads = threads or os.cpu_count() or 1
    args = (_text(layers, "number"), _text(freq, "number"), _text(levels, "word"), threads)
    of = _text(theta_of, "word") if theta_of is not None else ""
    if out is None:
        with tempfile.TemporaryDirectory(prefix="vgas-scan-") as folder:
            points, fits, summary, interrupted = _vgas.scan(s._s, *args, os.path.join(folder, "scan.h5"), theta_error, of,
                                                            progress)
        result = ScanResult(points, fits, summary)
    else:
        points, fits, summary, interrupted = _vgas.scan(s._s, *args, os.fspath(out), theta_error, of, progress)
        result = ScanResult(points, fits, summary, os.fspath(out))
    if interrupted:
        kept = f"; they are in {os.fspath(out)}: call again with the same out= to resume" if out is not None else ""
        raise Interrupted(result, f"scan interrupted by SIGINT or SIGTERM: {len(result)} points finished{kept}")
    return result
