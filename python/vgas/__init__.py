"""vgas from Python (docs/python.md): the levels, scans and comparisons of the `vgas` command line
as functions, their results as NumPy arrays, files the CLI's own.

    import vgas
    scene = vgas.Scene("data/scenes/default.toml").set("run.cycles", 50)
    r = vgas.run(scene, level="particles")
    print(r["P"], r.profile["n"])
"""
import os

from . import _vgas
from .comparison import Comparison, compare
from .errors import InputError, Interrupted, RuntimeFailure, VgasError
from .levels import Knob, Level, level, levels
from .result import Cost, Frame, Observable, PhaseProfiles, Profile, Result
from .scan import ScanResult, scan
from .scene import Scene, scene_of

__version__ = _vgas.version

__all__ = ["Scene", "Result", "Observable", "Profile", "PhaseProfiles", "Frame", "Cost", "ScanResult", "Comparison",
           "Level", "Knob", "run", "scan", "compare", "load", "levels", "level", "VgasError", "InputError",
           "RuntimeFailure", "Interrupted"]


def run(scene=None, level="particles", *, threads=1, wall_time=None, progress=False):
    """Runs one level on one scene, as `vgas run --level LEVEL` does (same seed, same Result, bit
    for bit), with the GIL released while the level runs.

    scene      a vgas.Scene, or anything vgas.Scene() takes (None: the default scene)
    wall_time  stop after this many seconds (flagged incomplete), over the scene's run.wall_time
    progress   the CLI's progress bar on stderr

    Ctrl-C (or SIGTERM) stops the level at its next check, as in the CLI, and raises
    vgas.Interrupted, whose .result is the partial Result (complete False, messages["interrupted"]).
    As in the CLI, a second signal more than a second after the first kills the process.
    """
    native, interrupted = _vgas.run(scene_of(scene)._s, level, threads, wall_time, progress)
    result = Result(native)
    if interrupted:
        raise Interrupted(result, f"the {level} run was interrupted by SIGINT or SIGTERM; the partial result is "
                                  "this exception's .result (flagged incomplete)")
    return result


def load(path):
    """A file the CLI or this module wrote: a run result (vgas.Result), a scan (vgas.ScanResult) or a
    comparison (vgas.Comparison), by the file's kind."""
    kind = _vgas.file_kind(os.fspath(path))
    if kind == "scan":
        return ScanResult.load(path)
    if kind == "compare":
        return Comparison.load(path)
    return Result.load(path)  # a run, or the CLI's error for anything else
